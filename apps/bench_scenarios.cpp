#include "apps/bench_scenarios.hpp"

#include <omp.h>

#include <chrono>
#include <ctime>
#include <utility>

#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/toner_layer.hpp"

namespace tonerdem::cli {
namespace {

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Timing time_steps(Simulation& sim, long warmup, long steps) {
  sim.run(static_cast<std::uint64_t>(warmup));
  const std::uint64_t rebuilds0 = sim.rebuild_count();
  const double cpu0 = process_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(static_cast<std::uint64_t>(steps));
  Timing t;
  t.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu_seconds = process_cpu_seconds() - cpu0;
  t.steps = steps;
  t.particles = sim.body_count();
  const double n = static_cast<double>(t.particles);
  t.particle_steps_per_s = n * static_cast<double>(steps) / t.wall_seconds;
  t.contacts_per_particle = 2.0 * static_cast<double>(sim.contacts().touching_pairs()) / n;
  t.rebuilds = sim.rebuild_count() - rebuilds0;
  return t;
}

/// Largest benchmark problem: 32-bit sphere IDs, and ~0.5 kB (hex2d) to ~2 kB (toner layer) of
/// memory per particle, i.e. 50-200 GB at this size.
constexpr long kMaxBenchParticles = 100'000'000;

void check_run(long n, long steps, long warmup, int threads) {
  if (n > kMaxBenchParticles)
    throw InputError("--n " + std::to_string(n) + " is above the largest benchmark problem, " +
                     std::to_string(kMaxBenchParticles) + " particles");
  if (steps < 1 || warmup < 0) throw InputError("steps >= 1 and warmup >= 0 are required");
  if (threads < 1) throw InputError("threads >= 1 is required");
  omp_set_num_threads(threads);
}

std::string hex2d_label(const std::string& variant, long n) {
  return "hex2d/variant:" + variant + "/N:" + std::to_string(n);
}

std::string layer_label(const std::string& physics, long n) {
  return "toner-layer/physics:" + physics + "/N:" + std::to_string(n);
}

SuiteScenario hex2d_scenario(const std::string& variant, long steps, long quick_steps) {
  return {hex2d_label(variant, Hex2dOptions{}.n), steps, quick_steps,
          [variant](long s, int threads) {
            Hex2dOptions o;
            o.variant = variant;
            o.steps = s;
            o.threads = threads;
            return time_hex2d(o);
          }};
}

SuiteScenario layer_scenario(const std::string& physics, long steps, long quick_steps) {
  return {layer_label(physics, LayerOptions{}.n), steps, quick_steps,
          [physics](long s, int threads) {
            LayerOptions o;
            o.physics = physics;
            o.steps = s;
            o.threads = threads;
            return time_toner_layer(o);
          }};
}

}  // namespace

Timing time_hex2d(const Hex2dOptions& o) {
  check_run(o.n, o.steps, o.warmup, o.threads);
  Hex2dProblem h =
      build_hex2d(o.variant == "sparse" ? Hex2dVariant::sparse : Hex2dVariant::dense, o.n, o.seed);
  Simulation sim(std::move(h.particles), std::move(h.setup));
  return time_steps(sim, o.warmup, o.steps);
}

Timing time_toner_layer(const LayerOptions& o) {
  check_run(o.n, o.steps, o.warmup, o.threads);
  const Config c = load_config_or_default(o.config);
  Scenario sc = build_toner_layer(c, o.n, o.physics == "full");
  Simulation sim(std::move(sc.particles), std::move(sc.setup));
  return time_steps(sim, o.warmup, o.steps);
}

std::string with_threads(const std::string& name, int threads) {
  return name + "/threads:" + std::to_string(threads);
}

std::string benchmark_name(const Hex2dOptions& o) {
  return with_threads(hex2d_label(o.variant, o.n), o.threads);
}

std::string benchmark_name(const LayerOptions& o) {
  return with_threads(layer_label(o.physics, o.n), o.threads);
}

io::BenchmarkRun benchmark_run(const std::string& name, int threads, const Timing& t) {
  const double per_step_us = 1e6 / static_cast<double>(t.steps);
  return {name,
          threads,
          t.steps,
          t.wall_seconds * per_step_us,
          t.cpu_seconds * per_step_us,
          "us",
          {{"particle_steps_per_s", t.particle_steps_per_s},
           {"contacts_per_particle", t.contacts_per_particle},
           {"particles", static_cast<double>(t.particles)}}};
}

std::vector<SuiteScenario> suite_scenarios() {
  // One row per scenario; a new end-to-end scenario (e.g. a quick line print) is one more row
  // {name, steps, quick_steps, function (steps, threads) -> Timing}.
  return {
      hex2d_scenario("dense", 6000, 500),
      hex2d_scenario("sparse", 10000, 1000),
      layer_scenario("full", 1500, 150),
      layer_scenario("contacts", 3000, 300),
  };
}

}  // namespace tonerdem::cli
