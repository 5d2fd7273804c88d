#pragma once
// Throughput of two revisions, benchmark by benchmark: the ratio of the medians and the
// Mann–Whitney U test of the repetitions; the verdict of `tonerdem bench compare`.
#include <cstddef>
#include <string>
#include <vector>

namespace tonerdem::analysis {

/// The per-repetition throughput of one benchmark (higher is faster).
struct BenchmarkSamples {
  std::string name;     ///< run_name
  std::string counter;  ///< where the values come from, e.g. "particle_steps_per_s"
  std::vector<double> values;
};

struct CompareOptions {
  double threshold_pct = 5.0;  ///< a change smaller than this is no change
  double alpha = 0.05;         ///< significance level of the rank test
};

enum class Verdict { unchanged, faster, regression };

struct ThroughputChange {
  std::string name, counter;
  std::size_t base_repetitions = 0, new_repetitions = 0;
  double base_median = 0.0, new_median = 0.0;
  double ratio = 1.0;    ///< new_median / base_median
  double p_value = 1.0;  ///< two-sided Mann–Whitney U, base against new
  /// The smallest p these repetition counts allow (completely separated samples): when it is not
  /// below alpha, no change can be significant.
  double min_p_value = 1.0;
  /// regression: ratio < 1 - threshold/100 and p < alpha; faster: ratio > 1 + threshold/100 and
  /// p < alpha; else unchanged.
  Verdict verdict = Verdict::unchanged;
};

struct Comparison {
  std::vector<ThroughputChange> changes;  ///< the common benchmarks, in the base's order
  std::vector<std::string> only_base, only_new;
  [[nodiscard]] std::size_t regressions() const;
};

/// Matches benchmarks by name. InputError when none is common to both, when a common benchmark's
/// counters differ, or on bad options (threshold_pct outside [0, 100), alpha outside (0, 1)).
Comparison compare_throughput(const std::vector<BenchmarkSamples>& base,
                              const std::vector<BenchmarkSamples>& next,
                              const CompareOptions& options = {});

const char* verdict_name(Verdict v);

}  // namespace tonerdem::analysis
