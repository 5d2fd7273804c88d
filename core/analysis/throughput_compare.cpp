#include "core/analysis/throughput_compare.hpp"

#include <algorithm>
#include <numeric>

#include "core/analysis/rank_test.hpp"
#include "core/errors.hpp"

namespace tonerdem::analysis {
namespace {

const BenchmarkSamples* find(const std::vector<BenchmarkSamples>& v, const std::string& name) {
  const auto it =
      std::find_if(v.begin(), v.end(), [&](const BenchmarkSamples& s) { return s.name == name; });
  return it == v.end() ? nullptr : &*it;
}

ThroughputChange change(const BenchmarkSamples& b, const BenchmarkSamples& n,
                        const CompareOptions& o) {
  if (b.counter != n.counter)
    throw InputError("benchmark " + b.name + ": counter " + b.counter + " in the base, " +
                     n.counter + " in the new file");
  ThroughputChange c;
  c.name = b.name;
  c.counter = b.counter;
  c.base_repetitions = b.values.size();
  c.new_repetitions = n.values.size();
  c.base_median = median(b.values);
  c.new_median = median(n.values);
  c.ratio = c.new_median / c.base_median;
  c.p_value = mann_whitney_u(b.values, n.values).p_value;
  std::vector<double> low(b.values.size()), high(n.values.size());
  std::iota(low.begin(), low.end(), 0.0);
  std::iota(high.begin(), high.end(), static_cast<double>(low.size()));
  c.min_p_value = mann_whitney_u(low, high).p_value;
  const double band = o.threshold_pct / 100.0;
  if (c.p_value < o.alpha && c.ratio < 1.0 - band) c.verdict = Verdict::regression;
  if (c.p_value < o.alpha && c.ratio > 1.0 + band) c.verdict = Verdict::faster;
  return c;
}

}  // namespace

std::size_t Comparison::regressions() const {
  return static_cast<std::size_t>(std::count_if(changes.begin(), changes.end(), [](const auto& c) {
    return c.verdict == Verdict::regression;
  }));
}

Comparison compare_throughput(const std::vector<BenchmarkSamples>& base,
                              const std::vector<BenchmarkSamples>& next,
                              const CompareOptions& options) {
  if (!(options.threshold_pct >= 0.0 && options.threshold_pct < 100.0))
    throw InputError("threshold must be in [0, 100) percent");
  if (!(options.alpha > 0.0 && options.alpha < 1.0)) throw InputError("alpha must be in (0, 1)");
  Comparison out;
  for (const BenchmarkSamples& b : base) {
    if (const BenchmarkSamples* n = find(next, b.name))
      out.changes.push_back(change(b, *n, options));
    else
      out.only_base.push_back(b.name);
  }
  for (const BenchmarkSamples& n : next)
    if (!find(base, n.name)) out.only_new.push_back(n.name);
  if (out.changes.empty()) throw InputError("the two files have no benchmark in common");
  return out;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::faster:
      return "faster";
    case Verdict::regression:
      return "REGRESSION";
    case Verdict::unchanged:
      break;
  }
  return "unchanged";
}

}  // namespace tonerdem::analysis
