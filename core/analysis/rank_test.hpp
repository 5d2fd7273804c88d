#pragma once
// The Mann–Whitney U test (Wilcoxon rank-sum test) of two independent samples, two-sided, and the
// sample median: the statistics of `tonerdem bench compare` (docs/PERFORMANCE.md §4).
#include <cstddef>
#include <vector>

namespace tonerdem::analysis {

enum class RankTestMethod {
  automatic,  ///< exact when n + m <= kExactRankTestLimit, else normal
  exact,      ///< the permutation distribution of the midrank sum (ties handled exactly)
  normal,     ///< normal approximation with tie and continuity correction
};

/// Largest n + m for which `automatic` takes the exact distribution.
inline constexpr std::size_t kExactRankTestLimit = 50;

struct RankTestResult {
  double u = 0.0;        ///< U of x: pairs with x_i > y_j, plus half of those with x_i == y_j
  double p_value = 1.0;  ///< two-sided: min(1, 2 min(P(U <= u), P(U >= u))) under H0
  bool exact = false;    ///< whether p_value comes from the exact distribution
};

/// The two-sided Mann–Whitney U test of H0 "x and y come from one distribution". Ties get
/// midranks. Exact: all C(n + m, n) assignments of the pooled midranks to x, equally likely.
/// Normal: z = (|U - nm/2| - 1/2) / sigma, sigma^2 = nm/12 (N + 1 - sum(t^3 - t) / (N (N - 1)))
/// over the tie groups of sizes t, p = erfc(z / sqrt 2), 1 when sigma = 0. InputError when x or y
/// is empty or holds a non-finite value.
RankTestResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y,
                              RankTestMethod method = RankTestMethod::automatic);

/// The median (mean of the two middle values for an even count). InputError when empty.
double median(std::vector<double> values);

}  // namespace tonerdem::analysis
