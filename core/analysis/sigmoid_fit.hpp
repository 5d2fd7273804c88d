#pragma once
// Sigmoid fits of the edges of an average coverage curve and the edge sharpness read off them
// (papers, "Validation and results": the 10%-90% distance with the maximum coverage scaled to
// 100%). Nonlinear least squares by Levenberg-Marquardt with an analytic Jacobian;
// docs/analysis.md.
#include <cstddef>

#include "core/analysis/coverage.hpp"

namespace tonerdem::analysis {

/// The edge shape. With u = +-(x - x0) / scale (+ for a rising, - for a falling edge):
/// logistic  c = B + A / (1 + exp(-u))                (scale = s)
/// erf       c = B + A/2 (1 + erf(u / sqrt 2))       (scale = sigma), a Gaussian-blurred step.
enum class SigmoidModel { logistic, erf };

/// The default is erf: an ensemble average of 0/1 member curves is the distribution function of
/// the members' edge positions, Gaussian when many small independent effects shift the edge
/// (docs/analysis.md gives the argument and when the logistic's heavier tails fit better).
inline constexpr SigmoidModel kDefaultModel = SigmoidModel::erf;

/// Rising: front edge (0 -> A, the line starts); falling: back edge (A -> 0, the line ends).
enum class EdgeDirection { rising, falling };

/// The 10%-90% distance of a sigmoid of the given scale [same unit as scale]: 2 ln 9 s for the
/// logistic, 2 Phi^-1(0.9) sigma = 2.5631 sigma for erf; independent of A and B.
double width_10_90(SigmoidModel model, double scale);

/// One edge: the model, its direction and its parameters.
struct Sigmoid {
  SigmoidModel model = kDefaultModel;
  EdgeDirection direction = EdgeDirection::rising;
  double amplitude = 1.0;  ///< A: coverage of the plateau above the baseline
  double centre = 0.0;     ///< x0 [m]: where c = B + A/2
  double scale = 1e-6;     ///< s (logistic) or sigma (erf) [m], > 0
  double baseline = 0.0;   ///< B: coverage far outside the line (0 unless fitted)

  double operator()(double x) const;
  /// 10%-90% distance [m].
  double width_10_90() const { return analysis::width_10_90(model, scale); }
};

struct FitOptions {
  bool fit_baseline = false;      ///< fit B too (else B = 0: no toner outside the line)
  int max_iterations = 200;       ///< Levenberg-Marquardt iterations, >= 1
  double step_tolerance = 1e-10;  ///< converged when every |step| <= tol (|param| + tol)
  double cost_tolerance = 1e-14;  ///< ... or the sum of squares falls by <= tol of itself
};

/// Standard errors of the fitted parameters (units as in Sigmoid).
struct SigmoidErrors {
  double amplitude = 0.0;
  double centre = 0.0;
  double scale = 0.0;
  double baseline = 0.0;  ///< 0 when the baseline is not fitted
};

struct EdgeFit {
  Sigmoid curve;
  /// From sigma^2 (J^T J)^-1, sigma^2 = sum of squared residuals / (bins - parameters); infinite
  /// when J^T J is singular (then converged is false).
  SigmoidErrors std_error;
  double residual_rms = 0.0;
  /// The iteration met a tolerance, J^T J is regular, the centre lies inside the fitted bins and
  /// the 10%-90% width is no longer than them.
  bool converged = false;
  int iterations = 0;
  std::size_t first = 0, last = 0;  ///< the bins fitted: [first, last)

  /// Edge sharpness: the 10%-90% distance [um] and its standard error.
  double sharpness_um() const { return 1e6 * curve.width_10_90(); }
  double sharpness_std_error_um() const { return 1e6 * width_10_90(curve.model, std_error.scale); }
};

/// Fits one edge to the bins [first, last) of a curve. Initial guess from the data: plateau and
/// baseline from the extremes of a 5-bin moving average, centre at the 50% crossing, scale from the
/// 10% and 90% crossings. InputError on an invalid curve or range, fewer than 8 bins, or a flat
/// segment; a fit that does not converge returns converged = false.
EdgeFit fit_edge(const CoverageCurve& curve, std::size_t first, std::size_t last,
                 SigmoidModel model, EdgeDirection direction, const FitOptions& options = {});

/// Both edges of one printed line.
struct LineFit {
  EdgeFit front;          ///< rising, bins [0, split)
  EdgeFit back;           ///< falling, bins [split, n)
  std::size_t split = 0;  ///< the first bin of the back edge
  bool converged() const { return front.converged && back.converged; }
};

/// Splits a line's curve on its plateau and fits both edges. Split rule: M = the maximum of the
/// 5-bin moving average; the split is the bin midway between the first and the last bin where
/// that average reaches M/2 (the midpoint of the 50% crossings). InputError as fit_edge, and for a
/// curve without coverage (M <= 0).
LineFit fit_line(const CoverageCurve& curve, SigmoidModel model = kDefaultModel,
                 const FitOptions& options = {});

}  // namespace tonerdem::analysis
