// Google Benchmark micro-benchmarks of the kernels on the hex2d dense state (../shared/peers),
// the compressed packing with about 6 contacts per particle. End-to-end runs: `tonerdem bench
// hex2d` and bench/peer_compare.sh.
//
//   tonerdem_bench_micro [--benchmark_filter=step] [--benchmark_min_time=0.5]
//
// Every benchmark takes the arguments N (target particle count: 10k, 40k) and threads (OpenMP
// threads, set with omp_set_num_threads). items_per_second is particle-steps per second (one
// kernel call over all particles is one "step"), measured on the wall clock (UseRealTime), so it
// compares directly with `tonerdem bench hex2d` and the peers.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/contact_store.hpp"
#include "core/hex2d.hpp"
#include "core/particle_store.hpp"
#include "core/simulation.hpp"
#include "kernels/contact_forces.hpp"
#include "kernels/integrators.hpp"
#include "kernels/neighbor_list.hpp"

namespace tonerdem {
namespace {

constexpr std::uint64_t hex2d_seed = tonerdem::hex2d_default_seed;
constexpr std::uint64_t warmup_steps = 200;  // as the peer benchmark's warm-up

/// The dense hex2d state after the warm-up: particles, setup, pair list and its history.
struct Hex2dState {
  ParticleStore particles;
  SimulationSetup setup;
  std::vector<kernels::SpherePair> pairs;
  std::vector<double> eta;
  double contacts_per_particle = 0.0;
};

/// Built once per N on first use (results do not depend on the thread count).
const Hex2dState& hex2d_state(long n) {
  static std::map<long, std::unique_ptr<Hex2dState>> cache;
  std::unique_ptr<Hex2dState>& slot = cache[n];
  if (!slot) {
    Hex2dProblem h = build_hex2d(Hex2dVariant::dense, n, hex2d_seed);
    Simulation sim(std::move(h.particles), std::move(h.setup));
    sim.run(warmup_steps);
    slot = std::make_unique<Hex2dState>();
    slot->particles = sim.particles();
    slot->setup = sim.setup();
    slot->pairs = sim.contacts().pairs();
    slot->eta = sim.contacts().pair_eta();
    slot->contacts_per_particle = 2.0 * static_cast<double>(sim.contacts().touching_pairs()) /
                                  static_cast<double>(sim.particles().body_count());
  }
  return *slot;
}

/// A private, writable copy of the warmed-up state for the kernel benchmarks: particles, pair
/// list with its incidence lists and tangential history, and one evaluation of the pair forces.
struct KernelFixture {
  const Hex2dState& s;
  ParticleStore p;
  ContactStore contacts{0};

  explicit KernelFixture(const Hex2dState& state) : s(state), p(state.particles) {
    contacts.adopt_pairs(std::vector<kernels::SpherePair>(s.pairs), p.sphere_total());
    kernels::PairState ps = contacts.pair_state();
    std::copy(s.eta.begin(), s.eta.end(), ps.eta);
    compute_forces(0.0);  // touching flags and sphere loads as after a step
  }

  void compute_forces(double dt) {
    kernels::PairState ps = contacts.pair_state();
    kernels::compute_pair_forces(p.spheres(), s.setup.box, s.setup.laws.view(), dt, ps);
    kernels::gather_pair_forces(p.sphere_total(), contacts.incidence_offsets(),
                                contacts.incidence_entries(), ps, p.sphere_forces());
  }
};

/// Sets the OpenMP thread count of the benchmark (second argument) and returns N (first).
long setup_run(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  if (omp_get_max_threads() != threads) state.SkipWithError("omp_set_num_threads had no effect");
  return static_cast<long>(state.range(0));
}

/// items_per_second = particle-steps per second; per-particle pair and contact counts.
void report(benchmark::State& state, std::size_t particles, std::size_t listed_pairs,
            double contacts_per_particle) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(particles));
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["pairs/particle"] =
      static_cast<double>(listed_pairs) / static_cast<double>(particles);
  state.counters["contacts/particle"] = contacts_per_particle;
}

/// Neighbour search alone: cell grid + Verlet pair list (kernels::find_pairs).
void BM_find_pairs(benchmark::State& state) {
  const long n = setup_run(state);
  KernelFixture f(hex2d_state(n));
  const kernels::SphereView sv = f.p.spheres();
  kernels::NeighborScratch scratch;
  std::vector<kernels::SpherePair> out;
  for (auto _ : state) {
    kernels::find_pairs(sv, f.s.setup.box, f.s.setup.skin, scratch, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, f.p.body_count(), out.size(), f.s.contacts_per_particle);
}

/// The whole neighbour rebuild of Simulation: find_pairs, then the history merge-join and the
/// incidence lists (ContactStore::adopt_pairs).
void BM_neighbor_rebuild(benchmark::State& state) {
  const long n = setup_run(state);
  KernelFixture f(hex2d_state(n));
  const kernels::SphereView sv = f.p.spheres();
  kernels::NeighborScratch scratch;
  for (auto _ : state) {
    std::vector<kernels::SpherePair> out;
    kernels::find_pairs(sv, f.s.setup.box, f.s.setup.skin, scratch, out);
    f.contacts.adopt_pairs(std::move(out), f.p.sphere_total());
    benchmark::DoNotOptimize(f.contacts.incidence_entries());
    benchmark::ClobberMemory();
  }
  report(state, f.p.body_count(), f.contacts.pair_count(), f.s.contacts_per_particle);
}

/// Pair forces over the Verlet list (kernels::compute_pair_forces), history advanced by dt.
void BM_compute_pair_forces(benchmark::State& state) {
  const long n = setup_run(state);
  KernelFixture f(hex2d_state(n));
  const kernels::SphereView sv = f.p.spheres();
  const kernels::ContactLawTable laws = f.s.setup.laws.view();
  kernels::PairState ps = f.contacts.pair_state();
  for (auto _ : state) {
    kernels::compute_pair_forces(sv, f.s.setup.box, laws, f.s.setup.dt, ps);
    benchmark::DoNotOptimize(ps.result);
    benchmark::ClobberMemory();
  }
  report(state, f.p.body_count(), ps.n, f.s.contacts_per_particle);
}

/// Per-sphere sums of the pair forces in partner-ID order (kernels::gather_pair_forces).
void BM_gather_pair_forces(benchmark::State& state) {
  const long n = setup_run(state);
  KernelFixture f(hex2d_state(n));
  const kernels::PairState ps = f.contacts.pair_state();
  const kernels::SphereForces sf = f.p.sphere_forces();
  for (auto _ : state) {
    kernels::gather_pair_forces(f.p.sphere_total(), f.contacts.incidence_offsets(),
                                f.contacts.incidence_entries(), ps, sf);
    benchmark::DoNotOptimize(sf.fx);
    benchmark::ClobberMemory();
  }
  report(state, f.p.body_count(), ps.n, f.s.contacts_per_particle);
}

/// Body -> sphere kinematics and sphere -> body loads (kernels::sync_spheres +
/// kernels::reduce_body_loads), the two mappings of every step.
void BM_sync_reduce(benchmark::State& state) {
  const long n = setup_run(state);
  KernelFixture f(hex2d_state(n));
  const kernels::BodyView b = f.p.bodies();
  const kernels::SphereKinematics k = f.p.kinematics();
  const kernels::SphereForces sf = f.p.sphere_forces();
  for (auto _ : state) {
    kernels::sync_spheres(b, k);
    kernels::reduce_body_loads(b, k, sf, f.s.setup.gx, f.s.setup.gy);
    benchmark::DoNotOptimize(b.fx);
    benchmark::ClobberMemory();
  }
  report(state, f.p.body_count(), f.contacts.pair_count(), f.s.contacts_per_particle);
}

/// One full step of the Simulation (integration, sync, rebuild when needed, forces, loads).
void BM_step(benchmark::State& state) {
  const long n = setup_run(state);
  const Hex2dState& s = hex2d_state(n);
  Simulation sim(ParticleStore(s.particles), SimulationSetup(s.setup));
  const std::uint64_t rebuilds0 = sim.rebuild_count();
  for (auto _ : state) {
    sim.step();
    benchmark::ClobberMemory();
  }
  const std::size_t bodies = sim.particles().body_count();
  report(state, bodies, sim.contacts().pair_count(),
         2.0 * static_cast<double>(sim.contacts().touching_pairs()) / static_cast<double>(bodies));
  state.counters["rebuilds/step"] =
      static_cast<double>(sim.rebuild_count() - rebuilds0) /
      static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}

void hex2d_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"N", "threads"})
      ->ArgsProduct({{10000, 40000}, {1, 2}})
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_find_pairs)->Apply(hex2d_args);
BENCHMARK(BM_neighbor_rebuild)->Apply(hex2d_args);
BENCHMARK(BM_compute_pair_forces)->Apply(hex2d_args);
BENCHMARK(BM_gather_pair_forces)->Apply(hex2d_args);
BENCHMARK(BM_sync_reduce)->Apply(hex2d_args);
BENCHMARK(BM_step)->Apply(hex2d_args);

}  // namespace
}  // namespace tonerdem

BENCHMARK_MAIN();
