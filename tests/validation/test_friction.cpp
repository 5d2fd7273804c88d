// Coulomb friction through the Cundall-Strack spring: stick/slip on an incline (a dimer, which
// cannot roll) and the sliding-to-rolling transition of a sphere (v -> 5/7 v0).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/simulation.hpp"

using namespace tonerdem;

namespace {

constexpr double r = 4e-6, rho = 1700.0, g = 1000.0, mu_s = 0.5, mu_d = 0.4;

/// A body resting on the plane wall y = 0 (the incline) under gravity g.
Simulation on_plane(const ClusterTemplate& t, double v0) {
  ContactConfig cc;
  cc.restitution = 0.3;
  cc.contact_time = 1e-7;
  cc.mu_static = mu_s;
  cc.mu_dynamic = mu_d;
  const RigidBodyMass mb = cluster_mass(t, r, rho);
  SimulationSetup s;
  s.laws.set(toner, wall, cc, mb.mass, mb.mass / static_cast<double>(t.size()), "toner-wall");
  s.walls.push_back({0.0, 0.0, 0.0, 1.0, 0.0, 0.0, wall});
  s.gy = -g;
  s.dt = 2e-9;
  s.skin = 1e-6;
  ParticleStore p;
  p.add_body(t, r, rho, toner, 0.0, r, 0.0);  // touching the plane
  p.vx[0] = v0;
  return Simulation(std::move(p), std::move(s));
}

/// Settles a dimer on the level plane, then tilts the table quasi-statically (over 100 us, 1000
/// contact times) to the angle theta, as in a tilting-table friction measurement.
Simulation dimer_on_tilted_table(double theta) {
  Simulation sim = on_plane(ClusterTemplate::dimer(0.8), 0.0);
  sim.run(20000);
  for (int k = 1; k <= 500; ++k) {
    const double th = theta * k / 500.0;
    sim.set_body_acceleration(g * std::sin(th), -g * std::cos(th));
    sim.run(100);
  }
  return sim;
}

}  // namespace

TEST_CASE("a dimer sticks on an incline below atan(mu_s)", "[friction]") {
  const double theta = std::atan(0.9 * mu_s);  // mu_d < tan(th) < mu_s
  Simulation sim = dimer_on_tilted_table(theta);
  const double x0 = sim.particles().x[0];
  double excursion = 0.0;
  for (int k = 0; k < 500; ++k) {  // 1e-4 s = 1000 contact times
    sim.run(100);
    excursion = std::fmax(excursion, std::fabs(sim.particles().x[0] - x0));
  }
  // Only the elastic deflection of the tangential springs, m g sin(th) / (2 k_s) ~ 1e-12 m; sliding
  // at the dynamic coefficient would be under way (mu_d < tan th < mu_s).
  INFO("largest excursion " << excursion << " m");
  CHECK(excursion < 1e-10);
}

TEST_CASE("a dimer slides above atan(mu_s) with a = g (sin th - mu_d cos th)", "[friction]") {
  const double theta = std::atan(1.5 * mu_s);
  Simulation sim = dimer_on_tilted_table(theta);
  sim.run(20000);
  const double v1 = sim.particles().vx[0], t1 = sim.time();
  sim.run(50000);
  const double a = (sim.particles().vx[0] - v1) / (sim.time() - t1);
  const double expected = g * (std::sin(theta) - mu_d * std::cos(theta));
  CHECK(a == Approx(expected).epsilon(0.01));
}

TEST_CASE("a sphere launched sliding without spin ends rolling at 5/7 v0", "[friction]") {
  const double v0 = 0.01;
  Simulation sim = on_plane(ClusterTemplate::single(), v0);
  // Sliding lasts 2 v0 / (7 mu_d g) = 7.1e-6 s; run 3e-5 s, then average over 4 us (the undamped
  // tangential spring keeps exchanging a little momentum between translation and spin).
  sim.run(15000);
  double v = 0.0, spin = 0.0;
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    v += sim.particles().vx[0] / 2000.0;
    spin += sim.particles().omega[0] / 2000.0;
  }
  CHECK(v == Approx(5.0 / 7.0 * v0).epsilon(2e-3));
  CHECK(-spin * r == Approx(v).epsilon(2e-3));  // rolling without slip: v = -omega R
}
