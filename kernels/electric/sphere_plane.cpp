#include "kernels/electric/sphere_plane.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tonerdem::kernels {
namespace {

constexpr double kTailTolerance = 1e-17;  // relative size of the neglected tail of every series

/// Neumaier's compensated sum: the series below add up to ~1e3 positive terms near contact.
class CompensatedSum {
 public:
  void add(double v) {
    const double t = sum_ + v;
    comp_ += std::abs(sum_) >= std::abs(v) ? (sum_ - t) + v : (v - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + comp_; }

 private:
  double sum_ = 0.0, comp_ = 0.0;
};

/// Bispherical coordinate of the sphere, computed without cancellation near contact:
/// sinh(alpha) = sqrt(x (2 + x)), alpha = log1p(x + sinh(alpha)), coth(alpha) = (1 + x)/sinh.
struct Bispherical {
  double alpha, sinh_alpha, coth_alpha;
  explicit Bispherical(double x)
      : alpha(0.0), sinh_alpha(std::sqrt(x) * std::sqrt(2.0 + x)), coth_alpha(0.0) {
    alpha = std::log1p(x + sinh_alpha);
    coth_alpha = (1.0 + x) / sinh_alpha;
  }
};

/// f(x) = F / (pi eps0 V^2) and df/dalpha from the series of sphere_plane_force_series:
///   f = 2 sum_{n>=2} t_n,  t_n = (n coth(n alpha) - coth(alpha)) / sinh(n alpha),
///   dt_n/dalpha = (1/sinh^2(alpha) - n^2/sinh^2(n alpha)) / sinh(n alpha)
///                 - n coth(n alpha) t_n.
/// Terms grow like n/3 up to n alpha ~ 1 and then decay like n exp(-n alpha), so the sum stops
/// past n alpha = 2 once the geometric tail t_n / (exp(alpha) - 1) is negligible.
struct SeriesValue {
  double f, df_dalpha;
};

SeriesValue series(const Bispherical& b) {
  const double inv_sinh1_sq = 1.0 / (b.sinh_alpha * b.sinh_alpha);
  const double tail_factor = 1.0 / std::expm1(b.alpha);
  CompensatedSum f, df;
  for (int n = 2;; ++n) {
    const double na = n * b.alpha;
    const double inv_sinh_n = 1.0 / std::sinh(na);
    const double coth_n = 1.0 / std::tanh(na);
    const double t = (n * coth_n - b.coth_alpha) * inv_sinh_n;
    const double n2 = static_cast<double>(n) * n;  // n exceeds 46341 near contact: no int square
    const double dt = (inv_sinh1_sq - n2 * inv_sinh_n * inv_sinh_n) * inv_sinh_n - n * coth_n * t;
    f.add(t);
    df.add(dt);
    if (na > 2.0 && t * tail_factor <= kTailTolerance * f.value() &&
        std::abs(dt) * tail_factor <= kTailTolerance * std::abs(df.value()))
      break;
  }
  return {2.0 * f.value(), 2.0 * df.value()};
}

/// The series need ~44/sqrt(2 d/R) terms: below d/R = 1e-12 (3e7 terms) use the table's
/// near-contact expansion instead.
void require_geometry(double R, double d, const char* who) {
  if (!(R > 0.0) || !(d > 0.0) || !std::isfinite(R) || !std::isfinite(d))
    throw std::invalid_argument(std::string(who) + ": radius and gap must be positive and finite");
  if (d < 1e-12 * R) throw std::invalid_argument(std::string(who) + ": d/R below 1e-12");
}

/// Large-distance expansion of f in u = R/(R + d) = 1/cosh(alpha): the series rewritten in
/// q = exp(-alpha) = (1 - sqrt(1 - u^2))/u and expanded to O(u^12) (sympy; the first two
/// coefficients are the point charge and its first image: docs/physics-fields.md §1.3).
double far_expansion(double u) {
  constexpr double c[] = {1.0,         1.0,         3.0 / 4.0,    1.0,
                          15.0 / 16.0, 15.0 / 16.0, 63.0 / 64.0,  15.0 / 16.0,
                          63.0 / 64.0, 245.0 / 256, 1001.0 / 1024};  // c_2 ... c_12
  double p = 0.0;
  for (int k = 10; k >= 0; --k) p = c[k] + u * p;
  return u * u * p;
}

}  // namespace

double sphere_plane_capacitance(double R, double d) {
  require_geometry(R, d, "sphere_plane_capacitance");
  const Bispherical b(d / R);
  const double tail_factor = 1.0 / std::expm1(b.alpha);
  CompensatedSum s;
  for (int n = 1;; ++n) {
    const double term = 1.0 / std::sinh(n * b.alpha);
    s.add(term);
    if (n * b.alpha > 2.0 && term * tail_factor <= kTailTolerance * s.value()) break;
  }
  return 4.0 * std::numbers::pi * kEpsilon0 * R * b.sinh_alpha * s.value();
}

double sphere_plane_dimensionless_force(double x) {
  require_geometry(1.0, x, "sphere_plane_dimensionless_force");
  return series(Bispherical(x)).f;
}

double sphere_plane_force_series(double R, double d, double V) {
  require_geometry(R, d, "sphere_plane_force_series");
  return std::numbers::pi * kEpsilon0 * V * V * series(Bispherical(d / R)).f;
}

double sphere_plane_force_images(double R, double d, double V) {
  require_geometry(R, d, "sphere_plane_force_images");
  if (d < 1e-6 * R)
    throw std::invalid_argument("sphere_plane_force_images: d/R < 1e-6 needs > 3e4 images");
  // Lengths in units of R, charges in units of q_0 = 4 pi eps0 R U.
  const double h = 1.0 + d / R;
  const double a_sq = (d / R) * (2.0 + d / R);  // h^2 - 1 without cancellation
  std::vector<double> q{1.0}, s{h};
  double total = 1.0;
  for (;;) {
    const double D = h + s.back();  // distance from the centre to the plane image of q_k
    const double q_next = q.back() / D;
    const double ratio = q_next / q.back();
    q.push_back(q_next);
    s.push_back((a_sq + h * s[s.size() - 1]) / D);
    total += q_next;
    if (q_next / (1.0 - ratio) <= kTailTolerance * total) break;
  }
  // F = q_0^2 / (4 pi eps0 R^2) * sum_{k,l} q_k q_l / (s_k + s_l)^2 = pi eps0 U^2 * 4 sum.
  CompensatedSum sum;
  for (std::size_t k = 0; k < q.size(); ++k) {
    sum.add(q[k] * q[k] / (4.0 * s[k] * s[k]));
    for (std::size_t l = k + 1; l < q.size(); ++l) {
      const double sep = s[k] + s[l];
      sum.add(2.0 * q[k] * q[l] / (sep * sep));
    }
  }
  return std::numbers::pi * kEpsilon0 * V * V * 4.0 * sum.value();
}

SpherePlaneForceTable::SpherePlaneForceTable(int nodes_per_decade, double x_min, double x_max)
    : x_min_(x_min), x_max_(x_max) {
  if (nodes_per_decade < 4 || !(x_min > 0.0) || !(x_max > x_min) || !std::isfinite(x_max))
    throw std::invalid_argument(
        "SpherePlaneForceTable: need nodes_per_decade >= 4 and 0 < x_min < x_max");
  ln_x_min_ = std::log(x_min);
  const double span = std::log(x_max) - ln_x_min_;
  const auto intervals = static_cast<int>(std::ceil(span / std::log(10.0) * nodes_per_decade));
  step_ = span / intervals;
  inv_step_ = 1.0 / step_;
  ln_f_.resize(intervals + 1);
  slope_.resize(intervals + 1);
  for (int i = 0; i <= intervals; ++i) {
    const double x = i == intervals ? x_max : std::exp(ln_x_min_ + i * step_);
    const Bispherical b(x);
    const SeriesValue v = series(b);
    ln_f_[i] = std::log(v.f);
    slope_[i] = x / v.f * v.df_dalpha / b.sinh_alpha;  // dx/dalpha = sinh(alpha)
  }
  near_shift_ = std::exp(ln_f_.front()) - 1.0 / x_min - std::log(x_min) / 3.0;
}

double SpherePlaneForceTable::dimensionless(double x) const {
  if (!(x >= x_min_)) return 1.0 / x + std::log(x) / 3.0 + near_shift_;  // NaN stays NaN
  if (x > x_max_) return far_expansion(1.0 / (1.0 + x));
  const double t = (std::log(x) - ln_x_min_) * inv_step_;
  const std::size_t last = ln_f_.size() - 2;
  const std::size_t i = std::min(static_cast<std::size_t>(t), last);
  const double u = t - static_cast<double>(i);
  // Cubic Hermite basis on [0, 1]: values at both ends and slopes scaled by the step.
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0, h10 = u3 - 2.0 * u2 + u;
  const double h01 = -2.0 * u3 + 3.0 * u2, h11 = u3 - u2;
  return std::exp(h00 * ln_f_[i] + h01 * ln_f_[i + 1] +
                  step_ * (h10 * slope_[i] + h11 * slope_[i + 1]));
}

}  // namespace tonerdem::kernels
