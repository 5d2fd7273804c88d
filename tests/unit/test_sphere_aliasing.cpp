// Point bodies without field physics: the steps read the body columns in place of the spheres'
// world state and leave the sphere columns stale until someone looks (Simulation::alias_spheres_).
// Checked against the general path, which a store that is not all point bodies takes.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "core/hex2d.hpp"
#include "core/state_archive.hpp"

using namespace tonerdem;

namespace {

struct Run {
  std::vector<double> x, y, theta, vx, vy, omega;  ///< of the lattice's bodies, in storage order
  Diagnostics d;
  std::uint64_t rebuilds = 0;
};

/// A hex2d lattice of 400 discs, periodic along x only, stepped for `steps`. With `far_dimer` the
/// store also holds a dimer at rest 0.2 mm above the lattice, out of everyone's reach: the store
/// is then not all point bodies, so the steps sync and read the sphere columns. With
/// `wall_and_newmark` the lattice's bottom row presses into a plane wall, and the steps take the
/// Newmark scheme.
Run run_lattice(Hex2dVariant kind, bool far_dimer, int threads, std::uint64_t steps,
                bool wall_and_newmark = false) {
  omp_set_num_threads(threads);
  Hex2dProblem h = build_hex2d(kind, 400, 5);
  h.setup.box.period_y = 0.0;
  const std::size_t n = h.particles.body_count();
  if (wall_and_newmark) {
    const auto lowest = std::min_element(h.particles.y.begin(), h.particles.y.end());
    const double r = h.particles.radius[static_cast<std::size_t>(lowest - h.particles.y.begin())];
    kernels::PlaneWall floor;
    floor.py = *lowest - 0.9 * r;  // the bottom row overlaps it by a tenth of a radius
    floor.material = h.particles.material[0];
    h.setup.walls.push_back(floor);
    h.setup.integrator = kernels::Integrator::newmark_explicit;
    h.setup.gy = -2e4;  // [m/s^2], to keep the lattice on the wall
  }
  if (far_dimer)
    h.particles.add_body(ClusterTemplate::dimer(0.8), 4e-6, 1700.0, h.particles.material[0], 1e-4,
                         5e-4, 0.3);
  Simulation sim(std::move(h.particles), std::move(h.setup));
  sim.run(steps);
  const ParticleStore& p = sim.particles();
  const auto lattice = [n](const std::vector<double>& c) {
    return std::vector<double>(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(n));
  };
  return {lattice(p.x),  lattice(p.y),     lattice(p.theta),  lattice(p.vx),
          lattice(p.vy), lattice(p.omega), sim.diagnostics(), sim.rebuild_count()};
}

/// `energies`: whether the energies can be compared (not when gravity moves the dimer).
void check_same(const Run& a, const Run& b, bool energies = true) {
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.theta == b.theta);
  CHECK(a.vx == b.vx);
  CHECK(a.vy == b.vy);
  CHECK(a.omega == b.omega);
  CHECK(a.rebuilds == b.rebuilds);
  if (energies) {
    CHECK(a.d.kinetic_energy == b.d.kinetic_energy);  // the dimer at rest adds an exact 0
    CHECK(a.d.elastic_energy == b.d.elastic_energy);
  }
  CHECK(a.d.pair_contacts == b.d.pair_contacts);
  CHECK(a.d.boundary_contacts == b.d.boundary_contacts);
}

}  // namespace

TEST_CASE("point bodies stepped on their body columns follow the general path bit for bit",
          "[simulation][determinism]") {
  for (const Hex2dVariant kind : {Hex2dVariant::dense, Hex2dVariant::sparse}) {
    const Run general = run_lattice(kind, true, 1, 3000);
    REQUIRE(general.rebuilds > 1);  // the skin test has been met with the body columns too
    REQUIRE(general.d.pair_contacts > 0);
    check_same(run_lattice(kind, false, 1, 3000), general);
    check_same(run_lattice(kind, false, 2, 3000), general);
  }
  omp_set_num_threads(1);
}

TEST_CASE("point bodies against a wall under the Newmark scheme follow the general path",
          "[simulation][determinism]") {
  const Run general = run_lattice(Hex2dVariant::dense, true, 1, 2000, true);
  REQUIRE(general.d.boundary_contacts > 0);
  REQUIRE(general.d.pair_contacts > 0);
  for (const int threads : {1, 2}) {
    CAPTURE(threads);
    check_same(run_lattice(Hex2dVariant::dense, false, threads, 2000, true), general, false);
  }
  omp_set_num_threads(1);
}

TEST_CASE("the sphere columns of point bodies are current whenever they can be read",
          "[simulation]") {
  omp_set_num_threads(1);
  Hex2dProblem h = build_hex2d(Hex2dVariant::sparse, 100, 2);
  Simulation sim(std::move(h.particles), std::move(h.setup));
  sim.run(200);
  const auto current = [](const ParticleStore& p) {
    return p.sx == p.x && p.sy == p.y && p.svx == p.vx && p.svy == p.vy && p.somega == p.omega;
  };
  CHECK(current(sim.particles()));
  sim.run(10);
  bool seen_by_insert = false;
  sim.insert([&](ParticleStore& p) { seen_by_insert = current(p); });
  CHECK(seen_by_insert);
  CHECK(current(sim.particles()));
}

TEST_CASE("a point-body state is saved with current sphere columns", "[simulation]") {
  omp_set_num_threads(1);
  const auto make = [] {
    Hex2dProblem h = build_hex2d(Hex2dVariant::sparse, 100, 2);
    return Simulation(std::move(h.particles), std::move(h.setup));
  };
  Simulation a = make(), b = make();
  a.run(210);
  b.run(200);
  (void)b.particles();  // brings b's sphere columns to step 200
  b.run(10);
  CHECK(state_digest(a) == state_digest(b));
}
