// tonerdem bench: hex2d (the peer benchmark of ../shared/peers), the toner layer (full physics vs
// contacts), the suite of end-to-end scenarios, and compare (apps/cmd_bench_compare.cpp). With
// --json the repetitions are written in Google Benchmark's JSON format.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>

#include "apps/bench_scenarios.hpp"
#include "apps/commands.hpp"
#include "core/errors.hpp"

namespace tonerdem::cli {
namespace {

/// --repetitions and --json [FILE] (no FILE: the JSON goes to stdout, the text lines to stderr).
struct Reporting {
  int repetitions = 1;
  std::string json_path;
  CLI::Option* json = nullptr;

  [[nodiscard]] bool json_to_stdout() const { return json->count() > 0 && json_path.empty(); }
  /// Where the human-readable lines go.
  [[nodiscard]] FILE* text() const { return json_to_stdout() ? stderr : stdout; }

  void check() const {
    if (repetitions < 1) throw InputError("repetitions >= 1 is required");
    if (json_path.empty()) return;
    const std::filesystem::path dir = std::filesystem::path(json_path).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
      throw InputError("cannot write " + json_path + ": no directory " + dir.string());
  }

  void write(const std::vector<io::BenchmarkRun>& runs) const {
    if (json->count() == 0) return;
    const std::string text = io::benchmark_json(runs);
    if (json_path.empty()) {
      std::fputs(text.c_str(), stdout);
      return;
    }
    std::ofstream out(json_path, std::ios::binary);
    if (!(out << text)) throw InputError("cannot write " + json_path);
  }
};

void add_reporting(CLI::App* cmd, Reporting& r) {
  cmd->add_option("--repetitions", r.repetitions, "independent runs (each built afresh)");
  r.json = cmd->add_option("--json", r.json_path,
                           "write Google Benchmark JSON to FILE (no FILE: to stdout)")
               ->expected(0, 1);
}

void run_hex2d(const Hex2dOptions& o, const Reporting& r) {
  r.check();
  std::vector<io::BenchmarkRun> runs;
  for (int i = 0; i < r.repetitions; ++i) {
    const Timing t = time_hex2d(o);
    std::fprintf(
        r.text(),
        "hex2d N=%zu threads=%d steps=%ld particle_steps_per_s=%.6g contacts_per_particle=%.4g\n",
        t.particles, o.threads, o.steps, t.particle_steps_per_s, t.contacts_per_particle);
    std::fprintf(stderr, "# loop %.4f s, %llu neighbour rebuilds in the timed run, variant %s\n",
                 t.wall_seconds, static_cast<unsigned long long>(t.rebuilds), o.variant.c_str());
    runs.push_back(benchmark_run(benchmark_name(o), o.threads, t));
  }
  r.write(runs);
}

void run_toner_layer(const LayerOptions& o, const Reporting& r) {
  r.check();
  std::vector<io::BenchmarkRun> runs;
  for (int i = 0; i < r.repetitions; ++i) {
    const Timing t = time_toner_layer(o);
    std::fprintf(r.text(),
                 "toner-layer N=%zu physics=%s threads=%d steps=%ld particle_steps_per_s=%.6g "
                 "contacts_per_particle=%.4g\n",
                 t.particles, o.physics.c_str(), o.threads, o.steps, t.particle_steps_per_s,
                 t.contacts_per_particle);
    runs.push_back(benchmark_run(benchmark_name(o), o.threads, t));
  }
  r.write(runs);
}

struct SuiteOptions {
  bool quick = false;
  int threads = 1;
  std::string filter;
};

/// Rounds over the selected scenarios (A B C A B C ...), so that a drift of the machine hits
/// every scenario alike; the JSON lists each scenario's repetitions together.
void run_suite(const SuiteOptions& o, const Reporting& r) {
  r.check();
  std::regex filter;
  try {
    filter = std::regex(o.filter);
  } catch (const std::regex_error& e) {
    throw InputError("--filter " + o.filter + ": not a regular expression (" + e.what() + ")");
  }
  std::vector<SuiteScenario> selected;
  for (SuiteScenario& s : suite_scenarios())
    if (std::regex_search(with_threads(s.name, o.threads), filter))
      selected.push_back(std::move(s));
  if (selected.empty()) throw InputError("no suite scenario matches --filter " + o.filter);
  std::vector<io::BenchmarkRun> runs(selected.size() * static_cast<std::size_t>(r.repetitions));
  for (int i = 0; i < r.repetitions; ++i)
    for (std::size_t k = 0; k < selected.size(); ++k) {
      const SuiteScenario& s = selected[k];
      const std::string name = with_threads(s.name, o.threads);
      const Timing t = s.time(o.quick ? s.quick_steps : s.steps, o.threads);
      std::fprintf(r.text(), "%s repetition=%d steps=%ld particle_steps_per_s=%.6g\n", name.c_str(),
                   i, t.steps, t.particle_steps_per_s);
      std::fflush(r.text());
      runs[k * static_cast<std::size_t>(r.repetitions) + static_cast<std::size_t>(i)] =
          benchmark_run(name, o.threads, t);
    }
  r.write(runs);
}

}  // namespace

void register_bench(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (particle-steps per second)");
  bench->require_subcommand(1);

  auto o = std::make_shared<Hex2dOptions>();
  auto hr = std::make_shared<Reporting>();
  CLI::App* hex =
      bench->add_subcommand("hex2d", "Peer benchmark hex2d (../shared/peers/README.md)");
  hex->add_option("--variant", o->variant, "dense | sparse")
      ->check(CLI::IsMember({"dense", "sparse"}));
  hex->add_option("--n", o->n, "target particle count (rounded to the hexagonal lattice)");
  hex->add_option("--steps", o->steps, "timed steps");
  hex->add_option("--warmup", o->warmup, "untimed warm-up steps");
  hex->add_option("--threads", o->threads, "OpenMP threads");
  hex->add_option("--seed", o->seed, "seed of the initial state");
  add_reporting(hex, *hr);
  hex->callback([o, hr] { run_hex2d(*o, *hr); });

  auto lo = std::make_shared<LayerOptions>();
  auto lr = std::make_shared<Reporting>();
  CLI::App* layer = bench->add_subcommand(
      "toner-layer", "Dense toner layer: full field physics or contacts alone");
  layer->add_option("--physics", lo->physics, "full | contacts")
      ->check(CLI::IsMember({"full", "contacts"}));
  layer->add_option("--n", lo->n, "target particle count (20 rows)");
  layer->add_option("--steps", lo->steps, "timed steps");
  layer->add_option("--warmup", lo->warmup, "untimed warm-up steps");
  layer->add_option("--threads", lo->threads, "OpenMP threads");
  layer->add_option("--config", lo->config, "TOML configuration for toner and field parameters");
  add_reporting(layer, *lr);
  layer->callback([lo, lr] { run_toner_layer(*lo, *lr); });

  auto so = std::make_shared<SuiteOptions>();
  auto sr = std::make_shared<Reporting>();
  sr->repetitions = 5;
  CLI::App* suite = bench->add_subcommand(
      "suite", "The end-to-end scenarios (hex2d dense and sparse, toner layer full and contacts)");
  suite->add_flag("--quick", so->quick, "short runs (a smoke test, noisier)");
  suite->add_option("--threads", so->threads, "OpenMP threads");
  suite->add_option("--filter", so->filter, "only the benchmarks whose name matches this regex");
  add_reporting(suite, *sr);
  suite->callback([so, sr] { run_suite(*so, *sr); });

  register_bench_compare(*bench);
}

}  // namespace tonerdem::cli
