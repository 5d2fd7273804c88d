#include "core/analysis/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace tonerdem::analysis {

namespace {

/// Quantile p of sorted values, linear between order statistics (Hyndman & Fan type 7).
double quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

ConfidenceInterval interval(std::vector<double> samples, double confidence) {
  std::sort(samples.begin(), samples.end());
  const double tail = 0.5 * (1.0 - confidence);
  return {quantile(samples, tail), quantile(samples, 1.0 - tail)};
}

}  // namespace

BootstrapResult bootstrap_sharpness(const std::vector<CoverageCurve>& members,
                                    const BootstrapOptions& options) {
  if (members.size() < 2) throw InputError("bootstrap: needs at least 2 members");
  if (options.resamples < 2) throw InputError("bootstrap: needs at least 2 resamples");
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw InputError("bootstrap: confidence must lie in (0, 1)");
  }
  BootstrapResult result;
  result.estimate = fit_line(average(members), options.model, options.fit);
  result.resamples = options.resamples;

  // Members were validated by `average`; a resample's average weights member k by its draw count.
  const std::size_t m = members.size();
  CoverageCurve mean = members.front();
  std::vector<std::size_t> count(m);
  std::vector<double> front, back;
  front.reserve(options.resamples);
  back.reserve(options.resamples);
  for (std::size_t b = 0; b < options.resamples; ++b) {
    CounterRng rng(options.seed, b, RngPurpose::bootstrap);
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t draw = 0; draw < m; ++draw) {
      const auto k = static_cast<std::size_t>(rng.uniform() * static_cast<double>(m));
      ++count[std::min(k, m - 1)];
    }
    std::fill(mean.value.begin(), mean.value.end(), 0.0);
    for (std::size_t k = 0; k < m; ++k) {
      const double w = static_cast<double>(count[k]) / static_cast<double>(m);
      if (w == 0.0) continue;
      for (std::size_t i = 0; i < mean.value.size(); ++i) mean.value[i] += w * members[k].value[i];
    }
    try {
      const LineFit fit = fit_line(mean, options.model, options.fit);
      if (!fit.converged()) {
        ++result.failed;
        continue;
      }
      front.push_back(fit.front.sharpness_um());
      back.push_back(fit.back.sharpness_um());
    } catch (const InputError&) {
      ++result.failed;
    }
  }
  if (front.empty()) {
    throw InputError("bootstrap: all " + std::to_string(options.resamples) + " resamples failed");
  }
  result.front_um = interval(std::move(front), options.confidence);
  result.back_um = interval(std::move(back), options.confidence);
  return result;
}

}  // namespace tonerdem::analysis
