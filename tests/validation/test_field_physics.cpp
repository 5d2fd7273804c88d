// Field physics in the step pipeline: a particle charging through its contact with the grounded
// roller and jumping to the drum; momentum conservation with dipole interactions.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/field_setup.hpp"
#include "core/simulation.hpp"
#include "kernels/magnetic/field_map.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

namespace {

constexpr double r = 4e-6, rho = 1700.0;

/// One toner sphere resting on the imaging roller (top at y = 0), the DI-drum `gap` above it.
Simulation particle_in_nip(double gap, double overlap) {
  const double r_ir = 10e-3, r_d = 15e-3;
  ContactConfig cc;
  cc.adhesion = AdhesionKind::none;
  const double m = 4.0 / 3.0 * M_PI * r * r * r * rho;
  SimulationSetup s;
  s.laws.set(toner, imaging_roller, cc, m, m, "toner-imaging roller");
  s.laws.set(toner, drum, cc, m, m, "toner-drum");
  s.laws.set(toner, toner, cc, m / 2, m / 2, "toner-toner");
  s.rollers.push_back({0.0, -r_ir, r_ir, 0.0, imaging_roller, {}});
  s.rollers.push_back({0.0, gap + r_d, r_d, 0.0, drum, {}});
  s.dt = 2e-9;
  s.skin = 1e-6;
  FieldSetup f;
  f.electric = true;
  f.drum_cx = 0.0;
  f.drum_cy = gap + r_d;
  f.drum_radius = r_d;
  f.imaging_roller_boundary = 0;
  f.electric_params.path_interval = 10;
  s.fields = f;
  ParticleStore p;
  p.add_body(ClusterTemplate::single(), r, rho, toner, 0.0, r - overlap, 0.0);
  return Simulation(std::move(p), std::move(s));
}

}  // namespace

TEST_CASE("a particle on the grounded roller charges with tau = R_ti C_id, then jumps to the drum",
          "[fields]") {
  Simulation sim = particle_in_nip(10e-6, 1e-9);  // 2 um gap to the drum: within the range
  const ElectricConfig e = sim.setup().fields->electric_params;
  const double tau = e.r_ti * e.c_id, q_inf = -e.c_id * e.drum_voltage;
  // While the contact holds, the charge follows the exact RC response.
  for (int k = 1; k <= 5; ++k) {
    sim.step();
    const double t = sim.time();
    CHECK(sim.particles().charge[0] == Approx(q_inf * -std::expm1(-t / tau)).epsilon(1e-12));
  }
  // The electric force (~1e-7 N, 2e4 times the weight) lifts it off: the path breaks and the
  // charge is frozen until the particle touches the drum.
  double lifted_charge = 0.0;
  bool reached_drum = false;
  for (int k = 0; k < 20000 && !reached_drum; ++k) {
    sim.step();
    const double gap = 10e-6 - (sim.particles().y[0] + r);
    if (gap <= 0.0)
      reached_drum = true;
    else if (sim.particles().y[0] - r > 1e-8 && sim.step_count() % 10 == 1) {
      if (lifted_charge == 0.0) lifted_charge = sim.particles().charge[0];
      CHECK(sim.particles().charge[0] == lifted_charge);  // isolated: frozen exactly
    }
  }
  CHECK(reached_drum);
  CHECK(lifted_charge < 0.5 * q_inf);  // more than half charged, negative (V_d > 0), when it left
  CHECK(lifted_charge > q_inf);
}

TEST_CASE("without a conducting path a particle near the drum is not charged", "[fields]") {
  Simulation sim = particle_in_nip(10e-6, -50e-9);  // 50 nm above the roller: no contact
  sim.run(50);
  CHECK(sim.particles().charge[0] == 0.0);
}

TEST_CASE("dipole interactions conserve linear momentum", "[fields]") {
  const std::uint64_t interval = GENERATE(1, 10);
  testing::GasOptions o;
  o.periodic = false;
  o.contact.adhesion = AdhesionKind::none;
  testing::GasState g = testing::cluster_gas_state(o);
  // A uniform field of 0.1 T magnetizes the toner without pulling on it (grad B = 0).
  kernels::magnetic::FieldMapGrid grid{-1e-3, -1e-3, 1e-4, 1e-4, 40, 40};
  FieldSetup f;
  f.magnet = kernels::magnetic::tabulate_field_map(grid, [](kernels::magnetic::Vec2) {
    return kernels::magnetic::Vec2{0.0, 0.1};
  });
  f.dipoles = true;
  f.dipole_cutoff = 1e-3;  // all pairs
  f.dipole_interval = interval;
  g.setup.fields = f;
  Simulation sim(std::move(g.particles), std::move(g.setup));
  const auto m0 = testing::momenta(sim.particles());
  sim.run(5000);
  const auto m1 = testing::momenta(sim.particles());
  double fmax = 0.0;
  for (std::size_t i = 0; i < sim.particles().body_count(); ++i)
    fmax = std::fmax(fmax, std::hypot(sim.particles().dipole_fx[i], sim.particles().dipole_fy[i]));
  INFO("largest dipole force " << fmax << " N");
  CHECK(fmax > 1e-12);
  CHECK(std::fabs(m1.px - m0.px) < 1e-12 * m0.scale_p);
  CHECK(std::fabs(m1.py - m0.py) < 1e-12 * m0.scale_p);
}

TEST_CASE("a toner particle moving through the magnet's field conserves E = KE + U(|B|)",
          "[fields]") {
  // With m = M(|B|) V B/|B| the force (m . grad) B = M V grad|B| is conservative with
  // U = -V int_0^|B| M(b/mu0) db (curl B = 0): the potential of the magnetization curve.
  namespace mag = kernels::magnetic;
  Config c;
  c.magnet.edge_x = 0.0;
  FieldSetup f;
  const NipGeometry g{-3e-4, 3e-4, c.rollers.imaging_radius, c.rollers.gap, c.rollers.drum_radius,
                      0};
  f.magnet = make_field_setup(c, g)->magnet;
  f.magnetization = {mag::MagnetizationLaw::langevin, 0.4, 6.12e4};
  f.dipole_interval = 1;
  SimulationSetup s;
  ContactConfig cc;
  s.laws.set(toner, toner, cc, 1e-13, 1e-13, "toner-toner");
  s.dt = 2e-9;
  s.skin = 1e-6;
  s.fields = f;
  ParticleStore p;
  p.add_body(ClusterTemplate::single(), r, rho, toner, -2.5e-4, 26e-6, 0.0);
  p.vx[0] = 2.0;  // crosses the knife's edge in ~0.1 ms, pulled down towards the magnet
  p.vy[0] = 0.05;
  const double volume = p.volume[0], mass = p.mass[0];
  Simulation sim(std::move(p), std::move(s));
  const auto potential = [&](double x, double y) {
    const double b = std::hypot(f.magnet->sample(x, y).b.x, f.magnet->sample(x, y).b.y);
    double u = 0.0;  // Simpson's rule, 200 intervals
    for (int k = 0; k <= 200; ++k) {
      const double w = (k == 0 || k == 200) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      u += w * mag::magnetization(f.magnetization, b * k / 200.0 / mag::kMu0);
    }
    return -volume * u * b / 600.0;
  };
  const auto energy = [&] {
    const ParticleStore& q = sim.particles();
    return 0.5 * mass * (q.vx[0] * q.vx[0] + q.vy[0] * q.vy[0]) + potential(q.x[0], q.y[0]);
  };
  const double e0 = energy(), u0 = potential(sim.particles().x[0], sim.particles().y[0]);
  double worst = 0.0, du = 0.0;
  for (int k = 0; k < 150; ++k) {
    sim.run(1000);
    if (sim.particles().y[0] < 2 * r || std::fabs(sim.particles().x[0]) > 2.9e-4) break;
    worst = std::fmax(worst, std::fabs(energy() - e0));
    du = std::fmax(du, std::fabs(potential(sim.particles().x[0], sim.particles().y[0]) - u0));
  }
  INFO("potential energy change " << du << " J, worst energy error " << worst << " J");
  CHECK(du > 0.1 * std::fabs(u0));  // the field did work on the particle
  CHECK(worst < 1e-4 * du);
}
