// Clustered toner particles as rigid bodies: kept shape, energy and momentum conservation.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "support/systems.hpp"

using namespace tonerdem;
using tonerdem::testing::GasOptions;

TEST_CASE("clustered spheres keep their centre distances to 1e-12 over 1e6 steps", "[cluster]") {
  omp_set_num_threads(1);
  GasOptions o;
  o.count = 6;
  Simulation sim = testing::make_cluster_gas(o);
  const double e0 = sim.diagnostics().kinetic_energy;
  sim.run(1000000);
  const ParticleStore& p = sim.particles();
  double worst = 0.0;
  for (std::size_t b = 0; b < p.body_count(); ++b)
    for (std::uint32_t i = p.first_sphere[b]; i < p.first_sphere[b] + p.sphere_count[b]; ++i)
      for (std::uint32_t j = i + 1; j < p.first_sphere[b] + p.sphere_count[b]; ++j) {
        const double l0 = std::hypot(p.offset_x[i] - p.offset_x[j], p.offset_y[i] - p.offset_y[j]);
        const double l = std::hypot(p.sx[i] - p.sx[j], p.sy[i] - p.sy[j]);
        worst = std::fmax(worst, std::fabs(l / l0 - 1.0));
      }
  CHECK(sim.diagnostics().kinetic_energy < 0.5 * e0);  // many inelastic collisions happened
  CHECK(worst < 1e-12);
}

TEST_CASE("elastic frictionless clusters conserve energy within the integrator error",
          "[cluster]") {
  GasOptions o;
  o.contact.restitution = 1.0;
  o.contact.mu_static = o.contact.mu_dynamic = 0.0;
  double drift_prev = 0.0;
  for (double dt : {4e-9, 2e-9}) {
    Simulation sim = testing::make_cluster_gas(o, dt);
    const auto energy = [&] {
      return sim.diagnostics().kinetic_energy + sim.diagnostics().elastic_energy;
    };
    const double e0 = energy();
    sim.run(static_cast<std::uint64_t>(4e-5 / dt));  // a few collisions per particle
    // Kinetic + elastic energy, sampled every 10 steps, also in the middle of contacts.
    double worst = 0.0;
    for (int k = 0; k < 200; ++k) {
      sim.run(10);
      worst = std::fmax(worst, std::fabs(energy() / e0 - 1.0));
    }
    INFO("dt " << dt << " worst relative energy error " << worst);
    CHECK(worst < 5e-3);
    if (drift_prev > 0.0) CHECK(worst < 0.5 * drift_prev);  // shrinks with dt (2nd order: ~4x)
    drift_prev = worst;
  }
}

TEST_CASE("linear momentum is conserved in a periodic box", "[cluster]") {
  GasOptions o;  // inelastic, with friction
  Simulation sim = testing::make_cluster_gas(o);
  const auto m0 = testing::momenta(sim.particles());
  sim.run(20000);
  const auto m1 = testing::momenta(sim.particles());
  CHECK(sim.contacts().touching_pairs() + sim.rebuild_count() > 0);
  CHECK(std::fabs(m1.px - m0.px) < 1e-12 * m0.scale_p);
  CHECK(std::fabs(m1.py - m0.py) < 1e-12 * m0.scale_p);
}

TEST_CASE("angular momentum (orbital + spin) is conserved in open space", "[cluster]") {
  GasOptions o;
  o.periodic = false;
  testing::GasState g = testing::cluster_gas_state(o);
  // An implosion towards the centre: many frictional, inelastic contacts with spin.
  ParticleStore& p = g.particles;
  double cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < p.body_count(); ++i) {
    cx += p.x[i] / static_cast<double>(p.body_count());
    cy += p.y[i] / static_cast<double>(p.body_count());
  }
  for (std::size_t i = 0; i < p.body_count(); ++i) {
    p.vx[i] = -4e4 * (p.x[i] - cx);
    p.vy[i] = -4e4 * (p.y[i] - cy);
  }
  Simulation sim(std::move(g.particles), std::move(g.setup));
  const auto m0 = testing::momenta(sim.particles());
  std::size_t contacts = 0;
  for (int k = 0; k < 200; ++k) {
    sim.run(100);
    contacts += sim.contacts().touching_pairs();
  }
  const auto m1 = testing::momenta(sim.particles());
  CHECK(contacts > 50);
  CHECK(std::fabs(m1.lz - m0.lz) < 1e-12 * m0.scale_l);
}
