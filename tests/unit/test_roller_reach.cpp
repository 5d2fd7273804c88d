// The boundary kernel skips the square root for spheres far from a smooth roller. The shortcut must
// decide as the exact test does, at any distance: checked against a roller whose surface profile
// is all zeros (the same surface, which always takes the exact path), bit for bit, for spheres
// placed around the edge of the reach, with and without adhesion.
#include <array>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/particle_store.hpp"
#include "core/rng.hpp"
#include "kernels/integrators.hpp"

using namespace tonerdem;

namespace {

struct Outcome {
  std::vector<double> fx, fy, torque, eta, overlap;
  std::vector<std::uint8_t> touching;
};

std::vector<std::uint64_t> bits(const std::vector<double>& v) {
  std::vector<std::uint64_t> b;
  for (const double x : v) b.push_back(std::bit_cast<std::uint64_t>(x));
  return b;
}

bool same_bits(const Outcome& a, const Outcome& b) {
  return bits(a.fx) == bits(b.fx) && bits(a.fy) == bits(b.fy) && bits(a.torque) == bits(b.torque) &&
         bits(a.eta) == bits(b.eta) && bits(a.overlap) == bits(b.overlap) &&
         a.touching == b.touching;
}

/// The boundary loads on p's spheres from one roller, from a given history and touching state.
Outcome roller_loads(ParticleStore p, const kernels::Roller& roller, const ContactLaws& laws) {
  const std::size_t n = p.sphere_total();
  Outcome o;
  o.eta.assign(n, 0.0);
  o.touching.assign(n, 0);
  o.overlap.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {  // some history, as from earlier steps
    o.eta[i] = i % 3 == 0 ? 1e-9 * static_cast<double>(i % 7) : 0.0;
    o.touching[i] = i % 3 == 0;
  }
  kernels::SphereForces f = p.sphere_forces();
  for (std::size_t i = 0; i < n; ++i) f.fx[i] = f.fy[i] = f.torque[i] = 0.0;
  kernels::add_boundary_forces_range(p.spheres(), nullptr, 0, &roller, 1, laws.view(), 2e-9,
                                     {o.eta.data(), o.touching.data(), o.overlap.data()}, f, 0, n);
  o.fx.assign(f.fx, f.fx + n);
  o.fy.assign(f.fy, f.fy + n);
  o.torque.assign(f.torque, f.torque + n);
  return o;
}

/// Spheres around a roller of radius 1 mm at the origin, at centre distances R + radius + reach
/// + delta: from 10 um out to 1 um in, the exact test's edge (delta 0) and the shortcut's margin
/// either side.
ParticleStore spheres_around_edge(double roller_radius, double reach) {
  ParticleStore p;
  // The shortcut needs d^2 > (1 + 1e-6) far^2, i.e. delta > ~5.02e-10 m here.
  const std::array<double, 16> delta{-1e-6, -1e-8,    -1e-9,    -3e-12,  0.0,  3e-12, 1e-9, 4.9e-10,
                                     5e-10, 5.02e-10, 5.03e-10, 5.1e-10, 1e-8, 1e-6,  1e-5, 2e-6};
  int k = 0;
  for (const double d : delta) {
    for (int j = 0; j < 12; ++j, ++k) {
      CounterRng r(5, static_cast<std::uint64_t>(k), RngPurpose::placement);
      const double radius = r.uniform(2e-6, 5e-6), phi = r.uniform(0.0, 6.283);
      const double dist = roller_radius + radius + reach + d;
      p.add_body(ClusterTemplate::single(), radius, 1700.0, toner, dist * std::cos(phi),
                 dist * std::sin(phi), 0.0);
    }
  }
  for (std::size_t b = 0; b < p.body_count(); ++b) {
    CounterRng r(5, b, RngPurpose::velocity);
    p.vx[b] = r.normal();
    p.vy[b] = r.normal();
    p.omega[b] = 1e5 * r.normal();
  }
  kernels::sync_spheres(p.bodies(), p.kinematics());
  return p;
}

}  // namespace

TEST_CASE("spheres far from a smooth roller skip the square root with the exact test's outcome",
          "[contacts][boundary]") {
  for (const double pull_off : {0.0, 4e-9}) {
    CAPTURE(pull_off);
    kernels::ContactLaw law{
        .k = 600.0, .gamma = 1e-5, .k_s = 170.0, .gamma_s = 5e-6, .mu_s = 0.3, .mu_d = 0.25};
    if (pull_off > 0.0) {
      law.adhesion = kernels::AdhesionModel::surface;
      law.hamaker = 1e-19;
      law.z0 = 4e-10;
      law.pull_off = pull_off;
    }
    ContactLaws laws;
    laws.set_law(toner, imaging_roller, law, 1e-13, "toner-roller");
    const double roller_radius = 1e-3;
    const ParticleStore p = spheres_around_edge(roller_radius, law.reach());
    kernels::Roller smooth{
        .cx = 0.0, .cy = 0.0, .radius = roller_radius, .omega = 30.0, .material = imaging_roller};
    const std::vector<double> flat(8, 0.0);  // radius + 0 is the radius: the same surface
    kernels::Roller profiled = smooth;
    profiled.profile = flat.data();
    profiled.profile_n = static_cast<int>(flat.size());
    const Outcome shortcut = roller_loads(p, smooth, laws), exact = roller_loads(p, profiled, laws);
    int touching = 0;
    for (const std::uint8_t t : exact.touching) touching += t;
    REQUIRE(touching > 12);                                       // inside the reach
    REQUIRE(touching < static_cast<int>(p.sphere_total()) - 12);  // and beyond it
    CHECK(same_bits(shortcut, exact));
  }
}
