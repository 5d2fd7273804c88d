#pragma once
// The end-to-end scenarios of `tonerdem bench`: each builds its problem, warms up untimed and
// times a number of steps; the suite's table of named scenarios.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/hex2d.hpp"
#include "core/io/benchmark_json.hpp"

namespace tonerdem::cli {

/// One timed run: warm-up, then `steps` steps on the wall clock and the process CPU clock.
struct Timing {
  std::size_t particles = 0;
  long steps = 0;
  double wall_seconds = 0.0, cpu_seconds = 0.0;
  double particle_steps_per_s = 0.0, contacts_per_particle = 0.0;
  std::uint64_t rebuilds = 0;  ///< neighbour rebuilds in the timed steps
};

struct Hex2dOptions {
  std::string variant = "dense";
  long n = 10000, steps = 5000, warmup = 200;
  int threads = 1;
  std::uint64_t seed = hex2d_default_seed;
};

struct LayerOptions {
  std::string physics = "full", config;
  long n = 10000, steps = 1000, warmup = 100;
  int threads = 1;
};

Timing time_hex2d(const Hex2dOptions& o);
Timing time_toner_layer(const LayerOptions& o);

/// Google Benchmark style names, e.g. "hex2d/variant:dense/N:10000/threads:1".
std::string benchmark_name(const Hex2dOptions& o);
std::string benchmark_name(const LayerOptions& o);
/// NAME/threads:T.
std::string with_threads(const std::string& name, int threads);

/// One repetition in GB terms: iterations = steps, times per step [us], counters
/// particle_steps_per_s, contacts_per_particle, particles.
io::BenchmarkRun benchmark_run(const std::string& name, int threads, const Timing& t);

/// A scenario of `tonerdem bench suite`: its name without "/threads:T" (N = 10 000, the options'
/// default), timed steps at full length and at --quick, and the run itself.
struct SuiteScenario {
  std::string name;
  long steps = 0, quick_steps = 0;
  std::function<Timing(long steps, int threads)> time;
};

/// The suite, in the order it runs.
std::vector<SuiteScenario> suite_scenarios();

}  // namespace tonerdem::cli
