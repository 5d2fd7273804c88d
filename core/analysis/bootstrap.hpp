#pragma once
// Bootstrap confidence intervals of the front and back edge sharpness over the members of a line
// print ensemble (Efron's percentile interval): resample the members with replacement, average,
// fit both edges, and take the quantiles of the resampled sharpness. docs/analysis.md.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/analysis/coverage.hpp"
#include "core/analysis/sigmoid_fit.hpp"

namespace tonerdem::analysis {

struct BootstrapOptions {
  std::size_t resamples = 1000;  ///< B, >= 2
  std::uint64_t seed = 1;        ///< resample b draws from CounterRng(seed, b, bootstrap purpose)
  double confidence = 0.95;      ///< the interval spans its (1 -+ confidence) / 2 quantiles
  SigmoidModel model = kDefaultModel;
  FitOptions fit;
};

/// A percentile interval [um].
struct ConfidenceInterval {
  double lower = 0.0;
  double upper = 0.0;
};

struct BootstrapResult {
  LineFit estimate;             ///< the fit of the average of all members
  ConfidenceInterval front_um;  ///< of the front edge sharpness
  ConfidenceInterval back_um;   ///< of the back edge sharpness
  std::size_t resamples = 0;    ///< B
  /// Resamples whose line fit threw InputError or did not converge; they are left out of both
  /// intervals, which are taken over the B - failed others.
  std::size_t failed = 0;
};

/// Bootstrap of the edge sharpness of an ensemble (members on one grid, as `average` requires).
/// Deterministic: the same members and options give the same result. InputError on fewer than 2
/// members, bad options, when the fit of the full average throws, or when every resample fails.
BootstrapResult bootstrap_sharpness(const std::vector<CoverageCurve>& members,
                                    const BootstrapOptions& options = {});

}  // namespace tonerdem::analysis
