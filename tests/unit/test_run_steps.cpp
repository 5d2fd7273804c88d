// Simulation::run(n) takes each step's successor's first stage (Verlet's first half, the sphere
// sync, the skin test) into the step's last region. It must give the state of n calls of step(),
// bit for bit, on every path of the step: point bodies finished behind the pair loop (dense
// hex2d), summed by the scatter (sparse), in shuffled storage (the separate pass), clusters under
// both schemes, and field physics (the advance after the field loads).
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <functional>
#include <numeric>
#include <vector>

#include "core/config.hpp"
#include "core/hex2d.hpp"
#include "core/toner_layer.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

namespace {

struct State {
  std::vector<double> x, y, theta, vx, vy, omega, sx, sy;
  std::uint64_t steps = 0, rebuilds = 0;
  std::size_t pair_contacts = 0;
  double kinetic_energy = 0.0, elastic_energy = 0.0;
  bool operator==(const State&) const = default;
};

State state_of(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  const Diagnostics d = sim.diagnostics();
  return {p.x,
          p.y,
          p.theta,
          p.vx,
          p.vy,
          p.omega,
          p.sx,
          p.sy,
          sim.step_count(),
          sim.rebuild_count(),
          d.pair_contacts,
          d.kinetic_energy,
          d.elastic_energy};
}

using Make = std::function<Simulation()>;

/// The state after `steps` calls of step(), and after run() in the given pieces, on `threads`.
void check_run_equals_steps(const Make& make, std::uint64_t steps,
                            const std::vector<std::uint64_t>& pieces) {
  REQUIRE(std::accumulate(pieces.begin(), pieces.end(), std::uint64_t{0}) == steps);
  omp_set_num_threads(1);
  Simulation one_by_one = make();
  for (std::uint64_t k = 0; k < steps; ++k) one_by_one.step();
  const State reference = state_of(one_by_one);
  REQUIRE(reference.rebuilds > 1);
  for (const int threads : {1, 2, 3}) {
    CAPTURE(threads);
    omp_set_num_threads(threads);
    Simulation in_runs = make();
    for (const std::uint64_t n : pieces) in_runs.run(n);
    CHECK(state_of(in_runs) == reference);
  }
  omp_set_num_threads(1);
}

struct Lattice {
  Hex2dVariant kind = Hex2dVariant::dense;
  bool open_y = false;    ///< periodic along x only: the lattice spreads and meets the skin test
  bool shuffled = false;  ///< storage not in ID order
  bool wall_and_newmark = false;  ///< the bottom row pressed into a floor (open in y), Newmark
  int rebuild_every = 0;
};

Make hex2d(Lattice l) {
  return [=] {
    Hex2dProblem h = build_hex2d(l.kind, 400, 7);
    h.setup.rebuild_every = l.rebuild_every;
    if (l.open_y || l.wall_and_newmark) h.setup.box.period_y = 0.0;
    if (l.shuffled) {
      std::vector<std::uint32_t> order(h.particles.body_count());
      std::iota(order.rbegin(), order.rend(), 0u);  // reversed
      h.particles.permute_bodies(order);
    }
    if (l.wall_and_newmark) {
      const double lowest = *std::min_element(h.particles.y.begin(), h.particles.y.end());
      kernels::PlaneWall floor;
      floor.py = lowest - 0.9 * h.particles.radius[0];
      floor.material = h.particles.material[0];
      h.setup.walls.push_back(floor);
      h.setup.integrator = kernels::Integrator::newmark_explicit;
      h.setup.gy = -2e4;
    }
    return Simulation(std::move(h.particles), std::move(h.setup));
  };
}

Make cluster_gas(kernels::Integrator integrator) {
  return [=] {
    testing::GasOptions o;
    o.count = 30;
    testing::GasState g = testing::cluster_gas_state(o);
    g.setup.integrator = integrator;
    return Simulation(std::move(g.particles), std::move(g.setup));
  };
}

}  // namespace

TEST_CASE("run(n) gives the state of n steps on the point-body paths", "[simulation][run]") {
  using enum Hex2dVariant;
  SECTION("dense, periodic: finished behind the pair loop, rows deferred on several threads") {
    check_run_equals_steps(hex2d({.kind = dense, .rebuild_every = 700}), 3000, {1, 1499, 1500});
  }
  SECTION("dense, open in y: the skin test met by the run's first stages") {
    check_run_equals_steps(hex2d({.kind = dense, .open_y = true}), 3000, {3000});
  }
  SECTION("sparse: summed by the scatter") {
    check_run_equals_steps(hex2d({.kind = sparse}), 3000, {3000});
  }
  SECTION("shuffled storage: the separate pass") {
    check_run_equals_steps(hex2d({.open_y = true, .shuffled = true}), 3000, {2000, 0, 1000});
  }
  SECTION("on a wall under the Newmark scheme") {
    check_run_equals_steps(hex2d({.wall_and_newmark = true}), 2000, {2000});
  }
}

TEST_CASE("run(n) gives the state of n steps for clusters", "[simulation][run]") {
  check_run_equals_steps(cluster_gas(kernels::Integrator::velocity_verlet), 4000, {4000});
  check_run_equals_steps(cluster_gas(kernels::Integrator::newmark_explicit), 4000, {999, 3001});
}

TEST_CASE("run(n) gives the state of n steps with field physics", "[simulation][run][fields]") {
  const Make layer = [] {
    Scenario sc = build_toner_layer(Config{}, 300, true);
    return Simulation(std::move(sc.particles), std::move(sc.setup));
  };
  check_run_equals_steps(layer, 400, {400});
}
