// tonerdem bench: hex2d (the peer benchmark of ../shared/peers) and the toner layer (full physics
// vs contacts), timed loop only.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "apps/commands.hpp"
#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/hex2d.hpp"
#include "core/toner_layer.hpp"

namespace tonerdem::cli {
namespace {

/// The timed part of a benchmark: warm-up, then `steps` steps on the wall clock.
struct Timing {
  std::size_t particles = 0;
  double wall_seconds = 0.0, particle_steps_per_s = 0.0, contacts_per_particle = 0.0;
  std::uint64_t rebuilds = 0;  ///< neighbour rebuilds in the timed steps
};

Timing time_steps(Simulation& sim, long warmup, long steps) {
  if (steps < 1 || warmup < 0) throw InputError("steps >= 1 and warmup >= 0 are required");
  sim.run(static_cast<std::uint64_t>(warmup));
  const std::uint64_t rebuilds0 = sim.rebuild_count();
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(static_cast<std::uint64_t>(steps));
  Timing t;
  t.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.particles = sim.particles().body_count();
  const double n = static_cast<double>(t.particles);
  t.particle_steps_per_s = n * static_cast<double>(steps) / t.wall_seconds;
  t.contacts_per_particle = 2.0 * static_cast<double>(sim.contacts().touching_pairs()) / n;
  t.rebuilds = sim.rebuild_count() - rebuilds0;
  return t;
}

struct Hex2dOptions {
  std::string variant = "dense";
  long n = 10000, steps = 5000, warmup = 200;
  int threads = 1;
  std::uint64_t seed = hex2d_default_seed;
};

void run_hex2d(const Hex2dOptions& o) {
  if (o.threads < 1) throw InputError("threads >= 1 is required");
  omp_set_num_threads(o.threads);
  Hex2dProblem h =
      build_hex2d(o.variant == "sparse" ? Hex2dVariant::sparse : Hex2dVariant::dense, o.n, o.seed);
  Simulation sim(std::move(h.particles), std::move(h.setup));
  const Timing t = time_steps(sim, o.warmup, o.steps);
  std::printf(
      "hex2d N=%zu threads=%d steps=%ld particle_steps_per_s=%.6g contacts_per_particle=%.4g\n",
      t.particles, o.threads, o.steps, t.particle_steps_per_s, t.contacts_per_particle);
  std::fprintf(stderr, "# loop %.4f s, %llu neighbour rebuilds in the timed run, variant %s\n",
               t.wall_seconds, static_cast<unsigned long long>(t.rebuilds), o.variant.c_str());
}

struct LayerOptions {
  std::string physics = "full", config;
  long n = 10000, steps = 1000, warmup = 100;
  int threads = 1;
};

void run_toner_layer(const LayerOptions& o) {
  if (o.threads < 1) throw InputError("threads >= 1 is required");
  omp_set_num_threads(o.threads);
  const Config c = load_config_or_default(o.config);
  Scenario sc = build_toner_layer(c, o.n, o.physics == "full");
  Simulation sim(std::move(sc.particles), std::move(sc.setup));
  const Timing t = time_steps(sim, o.warmup, o.steps);
  std::printf(
      "toner-layer N=%zu physics=%s threads=%d steps=%ld particle_steps_per_s=%.6g "
      "contacts_per_particle=%.4g\n",
      t.particles, o.physics.c_str(), o.threads, o.steps, t.particle_steps_per_s,
      t.contacts_per_particle);
}

}  // namespace

void register_bench(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (particle-steps per second)");
  bench->require_subcommand(1);
  auto o = std::make_shared<Hex2dOptions>();
  CLI::App* hex =
      bench->add_subcommand("hex2d", "Peer benchmark hex2d (../shared/peers/README.md)");
  hex->add_option("--variant", o->variant, "dense | sparse")
      ->check(CLI::IsMember({"dense", "sparse"}));
  hex->add_option("--n", o->n, "target particle count (rounded to the hexagonal lattice)");
  hex->add_option("--steps", o->steps, "timed steps");
  hex->add_option("--warmup", o->warmup, "untimed warm-up steps");
  hex->add_option("--threads", o->threads, "OpenMP threads");
  hex->add_option("--seed", o->seed, "seed of the initial state");
  hex->callback([o] { run_hex2d(*o); });

  auto lo = std::make_shared<LayerOptions>();
  CLI::App* layer = bench->add_subcommand(
      "toner-layer", "Dense toner layer: full field physics or contacts alone");
  layer->add_option("--physics", lo->physics, "full | contacts")
      ->check(CLI::IsMember({"full", "contacts"}));
  layer->add_option("--n", lo->n, "target particle count (20 rows)");
  layer->add_option("--steps", lo->steps, "timed steps");
  layer->add_option("--warmup", lo->warmup, "untimed warm-up steps");
  layer->add_option("--threads", lo->threads, "OpenMP threads");
  layer->add_option("--config", lo->config, "TOML configuration for toner and field parameters");
  layer->callback([lo] { run_toner_layer(*lo); });
}

}  // namespace tonerdem::cli
