// Bitwise-identical trajectories whatever the rebuild frequency, storage order or thread count.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <numeric>

#include "core/hex2d.hpp"
#include "core/line_print.hpp"
#include "support/systems.hpp"
#include "support/tiny_print.hpp"

using namespace tonerdem;

namespace {

struct BodyState {
  double x, y, theta, vx, vy, omega;
  bool operator==(const BodyState&) const = default;
};
using Trajectory = std::map<std::uint32_t, BodyState>;  // by stable body ID

Trajectory state_by_id(const ParticleStore& p) {
  Trajectory t;
  for (std::size_t i = 0; i < p.body_count(); ++i)
    t[p.body_id[i]] = {p.x[i], p.y[i], p.theta[i], p.vx[i], p.vy[i], p.omega[i]};
  return t;
}

/// Reverses-and-interleaves the body order: a permutation far from the identity.
void shuffle_storage(ParticleStore& p) {
  std::vector<std::uint32_t> order(p.body_count());
  std::iota(order.begin(), order.end(), 0u);
  std::reverse(order.begin(), order.end());
  std::stable_partition(order.begin(), order.end(), [](std::uint32_t i) { return i % 3 == 1; });
  p.permute_bodies(order);
}

struct Variant {
  int rebuild_every = 0;
  bool shuffled = false;
  int threads = 1;
};

Trajectory run_hex2d(const Variant& v, std::uint64_t steps,
                     Hex2dVariant kind = Hex2dVariant::dense) {
  omp_set_num_threads(v.threads);
  Hex2dProblem h = build_hex2d(kind, 400, 3);
  h.setup.rebuild_every = v.rebuild_every;
  if (v.shuffled) shuffle_storage(h.particles);
  Simulation sim(std::move(h.particles), std::move(h.setup));
  sim.run(steps);
  if (v.rebuild_every > 0)
    REQUIRE(sim.rebuild_count() >= steps / static_cast<std::uint64_t>(v.rebuild_every));
  return state_by_id(sim.particles());
}

Trajectory run_gas(const Variant& v, std::uint64_t steps,
                   kernels::Integrator integrator = kernels::Integrator::velocity_verlet) {
  omp_set_num_threads(v.threads);
  testing::GasOptions o;
  o.count = 30;
  Simulation base = testing::make_cluster_gas(o);
  ParticleStore p = base.particles();
  SimulationSetup s = base.setup();
  s.rebuild_every = v.rebuild_every;
  s.integrator = integrator;
  if (v.shuffled) shuffle_storage(p);
  Simulation sim(std::move(p), std::move(s));
  sim.run(steps);
  return state_by_id(sim.particles());
}

}  // namespace

TEST_CASE("hex2d trajectories are bitwise identical across rebuilds, storage order, threads",
          "[determinism]") {
  const Trajectory reference = run_hex2d({}, 3000);
  CHECK(run_hex2d({1, false, 1}, 3000) == reference);
  CHECK(run_hex2d({20, false, 1}, 3000) == reference);
  CHECK(run_hex2d({0, true, 1}, 3000) == reference);
  CHECK(run_hex2d({0, false, 2}, 3000) == reference);
  CHECK(run_hex2d({7, true, 2}, 3000) == reference);
}

TEST_CASE(
    "sparse hex2d trajectories (loads summed by the scatter) are bitwise identical across "
    "storage order and threads",
    "[determinism]") {
  const auto sparse = [](const Variant& v) { return run_hex2d(v, 3000, Hex2dVariant::sparse); };
  const Trajectory reference = sparse({});
  CHECK(sparse({0, false, 2}) == reference);
  CHECK(sparse({0, true, 2}) == reference);
  CHECK(sparse({0, true, 3}) == reference);
}

TEST_CASE(
    "clustered-particle trajectories are bitwise identical across rebuilds, storage order, "
    "threads",
    "[determinism]") {
  const Trajectory reference = run_gas({}, 5000);
  CHECK(run_gas({1, false, 1}, 5000) == reference);
  CHECK(run_gas({20, false, 1}, 5000) == reference);
  CHECK(run_gas({0, true, 1}, 5000) == reference);
  CHECK(run_gas({0, false, 2}, 5000) == reference);
}

TEST_CASE(
    "clustered-particle trajectories under the Newmark scheme are bitwise identical across "
    "storage order and threads",
    "[determinism]") {
  const auto newmark = [](const Variant& v) {
    return run_gas(v, 5000, kernels::Integrator::newmark_explicit);
  };
  const Trajectory reference = newmark({});
  CHECK(newmark({0, false, 2}) == reference);
  CHECK(newmark({0, true, 3}) == reference);
  CHECK(reference != run_gas({}, 5000));  // the scheme did change
}

TEST_CASE(
    "a line print (field physics, rollers, inflow, outflow) is bitwise identical on 1, 2 "
    "and 3 threads",
    "[determinism]") {
  const Config c = testing::tiny_print();
  const int saved = omp_get_max_threads();
  const auto digest = [&](int threads) {
    omp_set_num_threads(threads);
    LinePrint print(c, 0);
    for (int k = 0; k < 120000 && !print.finished(); ++k) print.advance();  // the track is on
    return print.result().state_digest;
  };
  const std::uint64_t one = digest(1);
  CHECK(digest(2) == one);
  CHECK(digest(3) == one);
  omp_set_num_threads(saved);
}
