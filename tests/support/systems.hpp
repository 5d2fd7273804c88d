#pragma once
// Small systems shared by the tests: clustered particles in a box, random placements.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "core/simulation.hpp"
#include "kernels/integrators.hpp"

namespace tonerdem::testing {

struct GasOptions {
  int count = 24;  ///< bodies
  double radius = 4e-6;
  double spacing = 20e-6;  ///< lattice spacing of the initial placement (> cluster size 18 um)
  double speed = 0.5;      ///< velocity scale [m/s]
  double spin = 1e5;       ///< angular velocity scale [rad/s]
  bool periodic = true;
  ContactConfig contact;  ///< toner-toner contact law
  std::uint64_t seed = 7;
  FieldColumns field_columns = FieldColumns::carried;
};

struct GasState {
  ParticleStore particles;
  SimulationSetup setup;
};

/// A mix of single spheres, dimers and trimers on a jittered square lattice with random
/// orientations and velocities (zero total momentum), no gravity.
inline GasState cluster_gas_state(const GasOptions& o, double dt = 2e-9) {
  ParticleStore p(o.field_columns);
  const int side = static_cast<int>(std::ceil(std::sqrt(o.count)));
  const double rho = 1700.0;
  for (int i = 0; i < o.count; ++i) {
    CounterRng rng(o.seed, static_cast<std::uint64_t>(i), RngPurpose::placement);
    const ClusterTemplate t = i % 3 == 0   ? ClusterTemplate::single()
                              : i % 3 == 1 ? ClusterTemplate::dimer(0.8)
                                           : ClusterTemplate::trimer(0.9);
    const double x = (i % side + 0.5) * o.spacing + rng.uniform(-0.04, 0.04) * o.spacing;
    const double y = (i / side + 0.5) * o.spacing + rng.uniform(-0.04, 0.04) * o.spacing;
    p.add_body(t, o.radius * rng.uniform(0.9, 1.1), rho, toner, x, y, rng.uniform(0.0, 6.283));
    p.vx[i] = o.speed * rng.normal();
    p.vy[i] = o.speed * rng.normal();
    p.omega[i] = o.spin * rng.normal();
  }
  double px = 0, py = 0, m = 0;
  for (int i = 0; i < o.count; ++i) {
    px += p.mass[i] * p.vx[i];
    py += p.mass[i] * p.vy[i];
    m += p.mass[i];
  }
  for (int i = 0; i < o.count; ++i) {
    p.vx[i] -= px / m;
    p.vy[i] -= py / m;
  }
  SimulationSetup s;
  const double l = side * o.spacing;
  if (o.periodic) s.box = {0.0, 0.0, l, l};
  const double m_sphere = 4.0 / 3.0 * M_PI * std::pow(0.9 * o.radius, 3) * rho;
  s.laws.set(toner, toner, o.contact, 2.0 * m_sphere, 0.5 * m_sphere, "toner-toner");
  s.dt = dt;
  s.skin = 1e-6;
  return {std::move(p), std::move(s)};
}

inline Simulation make_cluster_gas(const GasOptions& o, double dt = 2e-9) {
  GasState g = cluster_gas_state(o, dt);
  return Simulation(std::move(g.particles), std::move(g.setup));
}

/// n bodies at random in [0, lx) x [0, ly), radii in [2, 5] um, every other one a dimer when
/// `clusters`; overlaps are not avoided.
inline ParticleStore random_spheres(int n, double lx, double ly, std::uint64_t seed,
                                    bool clusters) {
  ParticleStore p;
  for (int i = 0; i < n; ++i) {
    CounterRng r(seed, static_cast<std::uint64_t>(i), RngPurpose::placement);
    const ClusterTemplate t =
        clusters && i % 2 ? ClusterTemplate::dimer(0.7) : ClusterTemplate::single();
    p.add_body(t, r.uniform(2e-6, 5e-6), 1700.0, toner, r.uniform(0.0, lx), r.uniform(0.0, ly),
               r.uniform(0.0, 6.3));
  }
  return p;
}

/// random_spheres with normal random velocities (unit scale) and spins (1e5 rad/s scale), the
/// sphere columns synced: a state for the pair kernels.
inline ParticleStore random_moving_spheres(int n, double lx, double ly, std::uint64_t seed,
                                           bool clusters) {
  ParticleStore p = random_spheres(n, lx, ly, seed, clusters);
  for (std::size_t b = 0; b < p.body_count(); ++b) {
    CounterRng r(seed, b, RngPurpose::velocity);
    p.vx[b] = r.normal();
    p.vy[b] = r.normal();
    p.omega[b] = 1e5 * r.normal();
  }
  kernels::sync_spheres(p.bodies(), p.kinematics());
  return p;
}

/// A contact store holding the pairs of p listed with a 1 um skin, without history.
inline ContactStore listed_contacts(const ParticleStore& p, const kernels::PeriodicBox& box) {
  std::vector<kernels::SpherePair> pairs;
  kernels::NeighborScratch scratch;
  kernels::find_pairs(p.spheres(), box, 1e-6, scratch, pairs);
  ContactStore contacts;
  contacts.adopt_pairs(std::move(pairs), p.sphere_total());
  return contacts;
}

/// A frictional toner-toner law without adhesion, for the kernel tests.
inline ContactLaws frictional_toner_laws() {
  ContactLaws laws;
  laws.set_law(
      toner, toner,
      {.k = 600.0, .gamma = 1e-5, .k_s = 170.0, .gamma_s = 5e-6, .mu_s = 0.3, .mu_d = 0.25}, 1e-13,
      "test");
  return laws;
}

/// The same law with Hamaker adhesion of the surface model and a 0.5 um pull-off distance.
inline kernels::ContactLaw adhesive_toner_law() {
  return {.k = 600.0,
          .gamma = 1e-5,
          .k_s = 170.0,
          .gamma_s = 5e-6,
          .mu_s = 0.3,
          .mu_d = 0.25,
          .adhesion = kernels::AdhesionModel::surface,
          .hamaker = 1e-19,
          .z0 = 4e-10,
          .pull_off = 0.5e-6};
}

/// Total linear momentum and angular momentum about the origin (orbital + spin).
struct Momenta {
  double px = 0, py = 0, lz = 0, scale_p = 0, scale_l = 0;
};
inline Momenta momenta(const ParticleStore& p) {
  Momenta m;
  for (std::size_t i = 0; i < p.body_count(); ++i) {
    const double inertia = 1.0 / p.inv_inertia[i];
    m.px += p.mass[i] * p.vx[i];
    m.py += p.mass[i] * p.vy[i];
    m.lz += p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]) + inertia * p.omega[i];
    m.scale_p += p.mass[i] * std::hypot(p.vx[i], p.vy[i]);
    m.scale_l += p.mass[i] * std::hypot(p.x[i], p.y[i]) * std::hypot(p.vx[i], p.vy[i]) +
                 inertia * std::fabs(p.omega[i]);
  }
  return m;
}

}  // namespace tonerdem::testing
