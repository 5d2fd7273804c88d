// tonerdem bench hex2d: the peer benchmark of ../shared/peers, timed loop only.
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

struct Hex2dOptions {
  std::string variant = "dense";
  long n = 10000, steps = 5000, warmup = 200;
  int threads = 1;
  std::uint64_t seed = hex2d_default_seed;
};

void run_hex2d(const Hex2dOptions& o) {
  if (o.steps < 1 || o.warmup < 0 || o.threads < 1)
    throw InputError("steps >= 1, warmup >= 0, threads >= 1");
  omp_set_num_threads(o.threads);
  Hex2dProblem h =
      build_hex2d(o.variant == "sparse" ? Hex2dVariant::sparse : Hex2dVariant::dense, o.n, o.seed);
  Simulation sim(std::move(h.particles), std::move(h.setup));
  sim.run(static_cast<std::uint64_t>(o.warmup));
  const std::uint64_t rebuilds0 = sim.rebuild_count();
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(static_cast<std::uint64_t>(o.steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t n = sim.particles().body_count();
  const double contacts =
      2.0 * static_cast<double>(sim.contacts().touching_pairs()) / static_cast<double>(n);
  std::printf(
      "hex2d N=%zu threads=%d steps=%ld particle_steps_per_s=%.6g contacts_per_particle=%.4g\n", n,
      o.threads, o.steps, static_cast<double>(n) * static_cast<double>(o.steps) / wall, contacts);
  std::fprintf(stderr, "# loop %.4f s, %llu neighbour rebuilds in the timed run, variant %s\n",
               wall, static_cast<unsigned long long>(sim.rebuild_count() - rebuilds0),
               o.variant.c_str());
}

struct LayerOptions {
  std::string physics = "full", config;
  long n = 10000, steps = 1000, warmup = 100;
  int threads = 1;
};

void run_toner_layer(const LayerOptions& o) {
  if (o.steps < 1 || o.warmup < 0 || o.threads < 1)
    throw InputError("steps >= 1, warmup >= 0, threads >= 1");
  omp_set_num_threads(o.threads);
  const Config c = o.config.empty() ? load_config(default_config_toml(), "<embedded default>")
                                    : load_config_file(o.config);
  Scenario sc = build_toner_layer(c, o.n, o.physics == "full");
  Simulation sim(std::move(sc.particles), std::move(sc.setup));
  sim.run(static_cast<std::uint64_t>(o.warmup));
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(static_cast<std::uint64_t>(o.steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t n = sim.particles().body_count();
  std::printf(
      "toner-layer N=%zu physics=%s threads=%d steps=%ld particle_steps_per_s=%.6g "
      "contacts_per_particle=%.4g\n",
      n, o.physics.c_str(), o.threads, o.steps,
      static_cast<double>(n) * static_cast<double>(o.steps) / wall,
      2.0 * static_cast<double>(sim.contacts().touching_pairs()) / static_cast<double>(n));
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
