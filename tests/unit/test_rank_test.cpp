// The Mann–Whitney U test and the throughput comparison of `tonerdem bench compare`
// (core/analysis/rank_test, throughput_compare) against hand-computed exact values.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "core/analysis/rank_test.hpp"
#include "core/analysis/throughput_compare.hpp"
#include "core/errors.hpp"

using namespace tonerdem;
using namespace tonerdem::analysis;

namespace {

std::vector<double> scaled(std::vector<double> v, double f) {
  for (double& a : v) a *= f;
  return v;
}

std::vector<double> range(double first, std::size_t n) {
  std::vector<double> v(n);
  std::iota(v.begin(), v.end(), first);
  return v;
}

}  // namespace

TEST_CASE("Mann-Whitney: completely separated samples have the exact smallest p", "[rank-test]") {
  // P(U = 0) = 1 / C(n + m, n); two-sided: twice that.
  const RankTestResult r3 = mann_whitney_u({1, 2, 3}, {4, 5, 6});
  CHECK(r3.exact);
  CHECK(r3.u == 0.0);
  CHECK(r3.p_value == Approx(2.0 / 20.0).epsilon(1e-12));
  const RankTestResult r5 = mann_whitney_u({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  CHECK(r5.p_value == Approx(2.0 / 252.0).epsilon(1e-12));
  const RankTestResult r4 = mann_whitney_u({10, 20, 30, 40}, {1, 2, 3, 4, 5});
  CHECK(r4.u == 20.0);
  CHECK(r4.p_value == Approx(2.0 / 126.0).epsilon(1e-12));
}

TEST_CASE("Mann-Whitney: symmetric in the samples, invariant under monotone maps", "[rank-test]") {
  const std::vector<double> x{3.1, 0.4, 2.2, 5.0, 1.7}, y{2.5, 4.4, 6.1, 3.9};
  const RankTestResult xy = mann_whitney_u(x, y), yx = mann_whitney_u(y, x);
  CHECK(xy.p_value == Approx(yx.p_value).epsilon(1e-12));
  CHECK(xy.u + yx.u == 20.0);  // U_x + U_y = nm
  std::vector<double> ex, ey;
  for (double a : x) ex.push_back(std::exp(a));
  for (double a : y) ey.push_back(std::exp(a));
  CHECK(mann_whitney_u(ex, ey).p_value == Approx(xy.p_value).epsilon(1e-12));
  CHECK(mann_whitney_u(x, x).p_value == 1.0);
}

TEST_CASE("Mann-Whitney: ties get midranks in the exact distribution", "[rank-test]") {
  // Midranks 1, 2.5, 2.5, 4; x holds 1 and 2.5 (rank sum 3.5, U = 0.5); of the 6 two-element
  // subsets 2 have a rank sum <= 3.5 and all 6 >= 3.5: p = 2 * 2/6.
  const RankTestResult a = mann_whitney_u({1, 2}, {2, 3});
  CHECK(a.u == 0.5);
  CHECK(a.p_value == Approx(2.0 / 3.0).epsilon(1e-12));
  // Tie groups {1,1}, {2,2}, {3,3,3}: U = 2.5, p = 1/9 by enumeration of the C(9,4) subsets.
  const RankTestResult b = mann_whitney_u({1, 1, 2, 3}, {2, 3, 3, 4, 5});
  CHECK(b.u == 2.5);
  CHECK(b.p_value == Approx(1.0 / 9.0).epsilon(1e-12));
  CHECK(mann_whitney_u({3, 3, 3}, {3, 3, 3}).p_value == 1.0);
}

TEST_CASE("Mann-Whitney: normal approximation with tie and continuity correction", "[rank-test]") {
  // z = (|U - nm/2| - 1/2) / sigma, p = erfc(z / sqrt 2): sigma^2 = 9/12 * 7 for n = m = 3;
  // with the tie groups (2, 2, 3, 1, 1) of b above, sigma^2 = 20/12 (10 - 36/72).
  CHECK(mann_whitney_u({1, 2, 3}, {4, 5, 6}, RankTestMethod::normal).p_value ==
        Approx(0.0808555983700523).epsilon(1e-10));
  const RankTestResult b = mann_whitney_u({1, 1, 2, 3}, {2, 3, 3, 4, 5}, RankTestMethod::normal);
  CHECK_FALSE(b.exact);
  CHECK(b.p_value == Approx(0.0785458509511907).epsilon(1e-10));
  CHECK(mann_whitney_u({2, 2}, {2, 2, 2}, RankTestMethod::normal).p_value == 1.0);
  // Automatic: exact up to n + m = 50, normal above; both agree on moderate samples.
  CHECK(mann_whitney_u(range(0, 25), range(10, 25)).exact);
  CHECK_FALSE(mann_whitney_u(range(0, 25), range(10, 26)).exact);
  // x = 0..19, y = 3.5..22.5: exact p = 0.08591402 (the DP recomputed independently).
  const double exact = mann_whitney_u(range(0, 20), range(3.5, 20)).p_value;
  CHECK(exact == Approx(0.08591401998569383).epsilon(1e-10));
  CHECK(mann_whitney_u(range(0, 20), range(3.5, 20), RankTestMethod::normal).p_value ==
        Approx(exact).epsilon(0.01));
}

TEST_CASE("Mann-Whitney and median refuse empty or non-finite samples", "[rank-test]") {
  CHECK_THROWS_AS(mann_whitney_u({}, {1.0}), InputError);
  CHECK_THROWS_AS(mann_whitney_u({1.0, std::numeric_limits<double>::quiet_NaN()}, {1.0}),
                  InputError);
  CHECK_THROWS_AS(median({}), InputError);
  CHECK(median({3, 1, 2}) == 2.0);
  CHECK(median({4, 1, 3, 2}) == 2.5);
}

TEST_CASE("throughput comparison: a regression needs the threshold and significance",
          "[rank-test]") {
  const std::vector<double> base{100, 101, 99, 102, 98};
  const auto one = [&](const std::vector<double>& next, std::size_t reps = 5) {
    const std::vector<double> b(base.begin(), base.begin() + static_cast<long>(reps));
    const std::vector<double> n(next.begin(), next.begin() + static_cast<long>(reps));
    return compare_throughput({{"bm", "items_per_second", b}}, {{"bm", "items_per_second", n}},
                              {5.0, 0.05});
  };
  CHECK(one(base).changes[0].verdict == Verdict::unchanged);
  const Comparison drop20 = one(scaled(base, 0.8));
  CHECK(drop20.changes[0].ratio == Approx(0.8));
  CHECK(drop20.changes[0].p_value == Approx(2.0 / 252.0));
  CHECK(drop20.changes[0].verdict == Verdict::regression);
  CHECK(drop20.regressions() == 1);
  CHECK(one(scaled(base, 0.98)).changes[0].verdict == Verdict::unchanged);  // within 5%
  CHECK(one(scaled(base, 1.2)).changes[0].verdict == Verdict::faster);
  const Comparison few = one(scaled(base, 0.8), 3);  // p >= 0.1 with 3 + 3
  CHECK(few.changes[0].min_p_value == Approx(0.1));
  CHECK(few.changes[0].verdict == Verdict::unchanged);
}

TEST_CASE("throughput comparison matches benchmarks by name", "[rank-test]") {
  const std::vector<BenchmarkSamples> base{{"a", "c", {1, 2}}, {"b", "c", {1, 2}}};
  const std::vector<BenchmarkSamples> next{{"c", "c", {1, 2}}, {"b", "c", {2, 3}}};
  const Comparison c = compare_throughput(base, next);
  REQUIRE(c.changes.size() == 1);
  CHECK(c.changes[0].name == "b");
  CHECK(c.changes[0].ratio == Approx(2.5 / 1.5));
  CHECK(c.only_base == std::vector<std::string>{"a"});
  CHECK(c.only_new == std::vector<std::string>{"c"});
  CHECK_THROWS_AS(compare_throughput({{"a", "c", {1}}}, {{"b", "c", {1}}}), InputError);
  CHECK_THROWS_AS(compare_throughput({{"a", "c", {1}}}, {{"a", "d", {1}}}), InputError);
  CHECK_THROWS_AS(compare_throughput(base, next, {-1.0, 0.05}), InputError);
  CHECK_THROWS_AS(compare_throughput(base, next, {5.0, 0.0}), InputError);
}
