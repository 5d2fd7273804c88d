#include "core/analysis/rank_test.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/errors.hpp"

namespace tonerdem::analysis {
namespace {

/// Twice the midranks of the pooled sample (integers: a tie group over ranks i..j gets i + j),
/// the x entries first, and the sizes of the tie groups.
struct PooledRanks {
  std::vector<long> doubled;  ///< [0, n) for x, [n, n + m) for y
  std::vector<long> tie_sizes;
};

PooledRanks pooled_ranks(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<std::pair<double, std::size_t>> pooled;
  for (std::size_t i = 0; i < x.size(); ++i) pooled.emplace_back(x[i], i);
  for (std::size_t j = 0; j < y.size(); ++j) pooled.emplace_back(y[j], x.size() + j);
  std::sort(pooled.begin(), pooled.end());
  PooledRanks r{std::vector<long>(pooled.size()), {}};
  for (std::size_t lo = 0; lo < pooled.size();) {
    std::size_t hi = lo;
    while (hi + 1 < pooled.size() && pooled[hi + 1].first == pooled[lo].first) ++hi;
    for (std::size_t k = lo; k <= hi; ++k)
      r.doubled[pooled[k].second] = static_cast<long>(lo + 1 + hi + 1);
    r.tie_sizes.push_back(static_cast<long>(hi - lo + 1));
    lo = hi + 1;
  }
  return r;
}

/// Two-sided p of the doubled rank sum s_obs of n of the values `doubled`, from the counts of all
/// n-subsets by sum (dynamic programming over the values, subset size, sum).
double exact_p(const std::vector<long>& doubled, std::size_t n, long s_obs) {
  const long s_max = std::accumulate(doubled.begin(), doubled.end(), 0L);
  std::vector<std::vector<double>> count(n + 1, std::vector<double>(s_max + 1, 0.0));
  count[0][0] = 1.0;
  for (long w : doubled)
    for (std::size_t k = n; k >= 1; --k)
      for (long s = s_max; s >= w; --s) count[k][s] += count[k - 1][s - w];
  double total = 0.0, below = 0.0, above = 0.0;  // P(S <= s_obs), P(S >= s_obs) unnormalised
  for (long s = 0; s <= s_max; ++s) {
    total += count[n][s];
    if (s <= s_obs) below += count[n][s];
    if (s >= s_obs) above += count[n][s];
  }
  return std::min(1.0, 2.0 * std::min(below, above) / total);
}

double normal_p(double u, double n, double m, const std::vector<long>& tie_sizes) {
  const double big_n = n + m;
  double ties = 0.0;
  for (long t : tie_sizes) ties += static_cast<double>(t * t * t - t);
  const double var = n * m / 12.0 * (big_n + 1.0 - ties / (big_n * (big_n - 1.0)));
  if (!(var > 0.0)) return 1.0;
  const double z = std::max(0.0, std::abs(u - 0.5 * n * m) - 0.5) / std::sqrt(var);
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

void check_sample(const std::vector<double>& v, const char* which) {
  if (v.empty()) throw InputError(std::string("rank test: sample ") + which + " is empty");
  for (double a : v)
    if (!std::isfinite(a))
      throw InputError(std::string("rank test: sample ") + which + " holds a non-finite value");
}

}  // namespace

RankTestResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y,
                              RankTestMethod method) {
  check_sample(x, "x");
  check_sample(y, "y");
  const PooledRanks r = pooled_ranks(x, y);
  const std::size_t n = x.size(), m = y.size();
  const long s_obs = std::accumulate(r.doubled.begin(), r.doubled.begin() + n, 0L);
  RankTestResult out;
  const double dn = static_cast<double>(n);
  out.u = 0.5 * static_cast<double>(s_obs) - 0.5 * dn * (dn + 1.0);
  out.exact = method == RankTestMethod::exact ||
              (method == RankTestMethod::automatic && n + m <= kExactRankTestLimit);
  out.p_value = out.exact ? exact_p(r.doubled, n, s_obs)
                          : normal_p(out.u, dn, static_cast<double>(m), r.tie_sizes);
  return out;
}

double median(std::vector<double> values) {
  if (values.empty()) throw InputError("median of an empty sample");
  const std::size_t h = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + h, values.end());
  if (values.size() % 2) return values[h];
  return 0.5 * (values[h] + *std::max_element(values.begin(), values.begin() + h));
}

}  // namespace tonerdem::analysis
