// tonerdem bench compare BASE.json NEW.json: the throughput of two Google Benchmark JSON files,
// benchmark by benchmark (core/analysis/throughput_compare.hpp). Exit status 1 when a benchmark
// regressed, 2 on bad input.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "core/analysis/throughput_compare.hpp"
#include "core/io/benchmark_json.hpp"

namespace tonerdem::cli {
namespace {

struct CompareArgs {
  std::string base, next;
  analysis::CompareOptions options;
  bool json = false;
};

void print_table(const analysis::Comparison& c, const analysis::CompareOptions& o) {
  int w = static_cast<int>(std::string("benchmark").size());
  for (const auto& x : c.changes) w = std::max(w, static_cast<int>(x.name.size()));
  std::printf("%-*s  %-20s  %11s  %11s  %7s  %8s  %7s  %s\n", w, "benchmark", "counter",
              "base median", "new median", "change", "p-value", "reps", "verdict");
  for (const auto& x : c.changes) {
    const std::string reps =
        std::to_string(x.base_repetitions) + "/" + std::to_string(x.new_repetitions);
    std::printf("%-*s  %-20s  %11.4e  %11.4e  %+6.1f%%  %8.4f  %7s  %s\n", w, x.name.c_str(),
                x.counter.c_str(), x.base_median, x.new_median, 100.0 * (x.ratio - 1.0), x.p_value,
                reps.c_str(), analysis::verdict_name(x.verdict));
  }
  for (const auto& name : c.only_base) std::printf("# only in BASE: %s\n", name.c_str());
  for (const auto& name : c.only_new) std::printf("# only in NEW: %s\n", name.c_str());
  const bool too_few = std::any_of(c.changes.begin(), c.changes.end(),
                                   [&](const auto& x) { return x.min_p_value >= o.alpha; });
  if (too_few)
    std::printf("# too few repetitions: some benchmarks cannot reach p < %g (use >= 4 each)\n",
                o.alpha);
  std::printf("%zu of %zu benchmarks regressed (threshold %g%%, alpha %g)\n", c.regressions(),
              c.changes.size(), o.threshold_pct, o.alpha);
}

void print_json(const analysis::Comparison& c, const analysis::CompareOptions& o) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& x : c.changes)
    rows.push_back({{"name", x.name},
                    {"counter", x.counter},
                    {"base_median", x.base_median},
                    {"new_median", x.new_median},
                    {"ratio", x.ratio},
                    {"p_value", x.p_value},
                    {"min_p_value", x.min_p_value},
                    {"base_repetitions", x.base_repetitions},
                    {"new_repetitions", x.new_repetitions},
                    {"verdict", analysis::verdict_name(x.verdict)}});
  const nlohmann::ordered_json doc{{"threshold_pct", o.threshold_pct}, {"alpha", o.alpha},
                                   {"regressions", c.regressions()},   {"benchmarks", rows},
                                   {"only_base", c.only_base},         {"only_new", c.only_new}};
  std::printf("%s\n", doc.dump(2).c_str());
}

void run_compare(const CompareArgs& a) {
  const analysis::Comparison c = analysis::compare_throughput(
      io::read_benchmark_throughput(a.base), io::read_benchmark_throughput(a.next), a.options);
  a.json ? print_json(c, a.options) : print_table(c, a.options);
  std::fflush(stdout);
  if (c.regressions() > 0) throw CLI::RuntimeError(1);
}

}  // namespace

void register_bench_compare(CLI::App& bench) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmp = bench.add_subcommand(
      "compare", "Throughput of NEW against BASE (Google Benchmark JSON); exit 1 on a regression");
  cmp->add_option("BASE", a->base, "GB JSON of the base revision")->required();
  cmp->add_option("NEW", a->next, "GB JSON of the new revision")->required();
  cmp->add_option("--threshold", a->options.threshold_pct,
                  "percent drop of the median throughput that counts as a regression");
  cmp->add_option("--alpha", a->options.alpha, "significance level of the Mann-Whitney U test");
  cmp->add_flag("--json", a->json, "the comparison as JSON");
  cmp->callback([a] { run_compare(*a); });
}

}  // namespace tonerdem::cli
