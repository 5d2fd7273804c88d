#include "core/analysis/sigmoid_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace tonerdem::analysis {

namespace {

/// Phi^-1(0.9), the 90% quantile of the standard normal distribution.
constexpr double kProbit90 = 1.2815515655446004;
constexpr std::size_t kMinBins = 8;
constexpr std::size_t kSmoothHalfWidth = 2;  // 5-bin moving average

/// The standardised shape F(u) (a distribution function) and its derivative f(u).
double shape(SigmoidModel model, double u) {
  if (model == SigmoidModel::logistic) return 1.0 / (1.0 + std::exp(-u));
  return 0.5 * std::erfc(-u / std::numbers::sqrt2);
}

double shape_derivative(SigmoidModel model, double u) {
  if (model == SigmoidModel::logistic) {
    const double e = std::exp(-std::abs(u));
    return e / ((1.0 + e) * (1.0 + e));
  }
  return std::exp(-0.5 * u * u) * std::numbers::inv_sqrtpi / std::numbers::sqrt2;
}

/// Moving average over [first, last), the window clipped at the ends of the range.
std::vector<double> smoothed(const std::vector<double>& v, std::size_t first, std::size_t last) {
  std::vector<double> out(last - first);
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t lo = i >= first + kSmoothHalfWidth ? i - kSmoothHalfWidth : first;
    const std::size_t hi = std::min(last, i + kSmoothHalfWidth + 1);
    double sum = 0.0;
    for (std::size_t j = lo; j < hi; ++j) sum += v[j];
    out[i - first] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

/// Least-squares problem in normalised coordinates xi = (x - x_ref) / length, parameters
/// q = (A, centre, scale[, B]) with centre and scale in units of length.
struct Problem {
  SigmoidModel model;
  double sign;  // +1 rising, -1 falling
  bool baseline;
  Eigen::VectorXd xi, y;

  Eigen::Index parameters() const { return baseline ? 4 : 3; }
  static bool admissible(const Eigen::VectorXd& q) {
    return q.allFinite() && q[0] > 0.0 && q[2] > 0.0;
  }

  /// Residuals r = c(xi; q) - y and, when J is given, the Jacobian dr/dq.
  void evaluate(const Eigen::VectorXd& q, Eigen::VectorXd& r, Eigen::MatrixXd* J) const {
    const double b = baseline ? q[3] : 0.0;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      const double u = sign * (xi[i] - q[1]) / q[2];
      const double f = shape(model, u);
      r[i] = b + q[0] * f - y[i];
      if (J == nullptr) continue;
      const double df = q[0] * shape_derivative(model, u) / q[2];
      (*J)(i, 0) = f;
      (*J)(i, 1) = -sign * df;
      (*J)(i, 2) = -u * df;
      if (baseline) (*J)(i, 3) = 1.0;
    }
  }
};

struct LmResult {
  Eigen::VectorXd q;
  double cost;  // sum of squared residuals
  bool converged;
  int iterations;
};

/// Levenberg-Marquardt with Marquardt's diagonal scaling: solve (H + lambda diag H) dq = -g with
/// H = J^T J, g = J^T r; a step that lowers the cost is taken (lambda / 10), else lambda * 10.
LmResult levenberg_marquardt(const Problem& p, Eigen::VectorXd q, const FitOptions& o) {
  const Eigen::Index n = p.y.size(), m = q.size();
  Eigen::VectorXd r(n), r_new(n);
  Eigen::MatrixXd J(n, m);
  p.evaluate(q, r, &J);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  for (int it = 1; it <= o.max_iterations; ++it) {
    const Eigen::MatrixXd H = J.transpose().lazyProduct(J);
    const Eigen::VectorXd g = J.transpose() * r;
    const double floor = 1e-12 * std::max(H.diagonal().maxCoeff(), 1e-300);
    for (;;) {
      Eigen::MatrixXd A = H;
      for (Eigen::Index k = 0; k < m; ++k) A(k, k) += lambda * std::max(H(k, k), floor);
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      const bool small =
          step.allFinite() &&
          (step.array().abs() <= o.step_tolerance * (q.array().abs() + o.step_tolerance)).all();
      const Eigen::VectorXd q_new = q + step;
      double cost_new = std::numeric_limits<double>::infinity();
      if (Problem::admissible(q_new)) {
        p.evaluate(q_new, r_new, nullptr);
        cost_new = r_new.squaredNorm();
      }
      if (cost_new <= cost) {
        const double reduction = cost - cost_new;
        const double cost_old = cost;
        q = q_new;
        cost = cost_new;
        p.evaluate(q, r, &J);
        lambda = std::max(0.1 * lambda, 1e-15);
        if (small || reduction <= o.cost_tolerance * cost_old) return {q, cost, true, it};
        break;
      }
      if (small) return {q, cost, true, it};  // no lower point nearby: at the minimum
      lambda *= 10.0;
      if (lambda > 1e20) return {q, cost, false, it};
    }
  }
  return {q, cost, false, o.max_iterations};
}

void validate_options(const FitOptions& o) {
  if (o.max_iterations < 1) throw InputError("sigmoid fit: max_iterations must be >= 1");
  if (!std::isfinite(o.step_tolerance) || !(o.step_tolerance > 0.0) ||
      !std::isfinite(o.cost_tolerance) || !(o.cost_tolerance > 0.0)) {
    throw InputError("sigmoid fit: tolerances must be finite and > 0");
  }
}

}  // namespace

double width_10_90(SigmoidModel model, double scale) {
  const double u90 = model == SigmoidModel::logistic ? std::log(9.0) : kProbit90;
  return 2.0 * u90 * scale;
}

double Sigmoid::operator()(double x) const {
  const double sign = direction == EdgeDirection::rising ? 1.0 : -1.0;
  return baseline + amplitude * shape(model, sign * (x - centre) / scale);
}

EdgeFit fit_edge(const CoverageCurve& curve, std::size_t first, std::size_t last,
                 SigmoidModel model, EdgeDirection direction, const FitOptions& options) {
  validate_curve(curve, "fit_edge");
  validate_options(options);
  if (last > curve.value.size() || first >= last || last - first < kMinBins) {
    throw InputError("fit_edge: needs a range of at least " + std::to_string(kMinBins) +
                     " bins inside the curve");
  }
  const std::vector<double> s = smoothed(curve.value, first, last);
  const auto [lo_it, hi_it] = std::minmax_element(s.begin(), s.end());
  const double lo = options.fit_baseline ? *lo_it : 0.0, hi = *hi_it;
  if (!(hi - std::max(lo, *lo_it) > 1e-9)) {
    throw InputError("fit_edge: no edge in bins [" + std::to_string(first) + ", " +
                     std::to_string(last) + "): the curve is flat");
  }
  // Crossing of level p: the bins before it are those below p (rising) or at/above p (falling);
  // for a monotone edge their count places the crossing between two bin centres.
  const bool rising = direction == EdgeDirection::rising;
  const double x_begin = curve.x0 + static_cast<double>(first) * curve.bin_width;
  auto crossing = [&](double p) {
    std::size_t before = 0;
    for (std::size_t i = first; i < last; ++i) {
      const bool below = (curve.value[i] - lo) / (hi - lo) < p;
      before += below == rising ? 1 : 0;
    }
    return x_begin + static_cast<double>(before) * curve.bin_width;
  };
  const double x_ref = crossing(0.5);
  const double length = std::max(std::abs(crossing(0.9) - crossing(0.1)) / width_10_90(model, 1.0),
                                 0.5 * curve.bin_width);

  Problem p{model, rising ? 1.0 : -1.0, options.fit_baseline, {}, {}};
  const Eigen::Index n = static_cast<Eigen::Index>(last - first);
  p.xi.resize(n);
  p.y.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t bin = first + static_cast<std::size_t>(i);
    p.xi[i] = (curve.centre(bin) - x_ref) / length;
    p.y[i] = curve.value[bin];
  }
  Eigen::VectorXd q0(p.parameters());
  q0.head<3>() << hi - lo, 0.0, 1.0;
  if (options.fit_baseline) q0[3] = lo;
  const LmResult lm = levenberg_marquardt(p, q0, options);

  EdgeFit fit;
  fit.first = first;
  fit.last = last;
  fit.iterations = lm.iterations;
  fit.residual_rms = std::sqrt(lm.cost / static_cast<double>(n));
  fit.curve = {.model = model,
               .direction = direction,
               .amplitude = lm.q[0],
               .centre = x_ref + length * lm.q[1],
               .scale = length * lm.q[2],
               .baseline = options.fit_baseline ? lm.q[3] : 0.0};
  // Covariance sigma^2 (J^T J)^-1 through the eigen-decomposition of J^T J.
  Eigen::VectorXd r(n);
  Eigen::MatrixXd J(n, p.parameters());
  p.evaluate(lm.q, r, &J);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J.transpose().lazyProduct(J));
  const Eigen::VectorXd ev = eig.eigenvalues();
  const bool regular = eig.info() == Eigen::Success && ev.minCoeff() > 1e-14 * ev.maxCoeff();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd se = Eigen::VectorXd::Constant(p.parameters(), inf);
  if (regular) {
    const double sigma2 = lm.cost / static_cast<double>(n - p.parameters());
    const Eigen::MatrixXd cov = sigma2 * eig.eigenvectors() * ev.cwiseInverse().asDiagonal() *
                                eig.eigenvectors().transpose();
    se = cov.diagonal().cwiseMax(0.0).cwiseSqrt();
  }
  fit.std_error = {.amplitude = se[0],
                   .centre = length * se[1],
                   .scale = length * se[2],
                   .baseline = options.fit_baseline ? se[3] : 0.0};
  const double x_end = curve.x0 + static_cast<double>(last) * curve.bin_width;
  fit.converged = lm.converged && regular && fit.curve.centre >= x_begin &&
                  fit.curve.centre <= x_end && fit.curve.width_10_90() <= x_end - x_begin;
  return fit;
}

LineFit fit_line(const CoverageCurve& curve, SigmoidModel model, const FitOptions& options) {
  validate_curve(curve, "fit_line");
  const std::size_t n = curve.value.size();
  const std::vector<double> s = smoothed(curve.value, 0, n);
  const double half = 0.5 * *std::max_element(s.begin(), s.end());
  if (!(half > 0.0)) throw InputError("fit_line: the curve has no coverage");
  std::size_t up = 0, down = n - 1;
  while (s[up] < half) ++up;
  while (s[down] < half) --down;
  LineFit line;
  line.split = (up + down + 1) / 2;
  line.front = fit_edge(curve, 0, line.split, model, EdgeDirection::rising, options);
  line.back = fit_edge(curve, line.split, n, model, EdgeDirection::falling, options);
  return line;
}

}  // namespace tonerdem::analysis
