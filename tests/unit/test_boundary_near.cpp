// The boundary kernel evaluates only the spheres that may reach a boundary before the next rebuild
// (kernels::mark_near_boundaries). A sphere marked far must get what the exact test gives it, bit
// for bit, after any motion shorter than the margin: checked on spheres around a profiled roller,
// a smooth roller and a wall in a box periodic in x (spheres wrap across its edges), with roller
// angles other than at the marking and forces holding -0.0. A margin shorter than the motion is
// caught (the control).
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/particle_store.hpp"
#include "core/rng.hpp"
#include "kernels/integrators.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

namespace {

constexpr double kWidth = 400e-6, kMargin = 2e-6;
constexpr int kBoundaries = 3;  // the wall, then the two rollers

struct Boundaries {
  std::vector<double> profile;
  kernels::PlaneWall plane{
      .px = 0.0, .py = -25e-6, .nx = 0.0, .ny = 1.0, .material = Material::wall};
  kernels::Roller rollers[2];
  ContactLaws laws;
  kernels::PeriodicBox box{-0.5 * kWidth, 0.0, kWidth, 0.0};

  Boundaries() {
    for (int k = 0; k < 64; ++k) {
      CounterRng r(3, static_cast<std::uint64_t>(k), RngPurpose::placement);
      profile.push_back(r.uniform(-2e-6, 3e-6));
    }
    rollers[0] = {.cx = 0.0,
                  .cy = -1e-3,
                  .radius = 1e-3,
                  .omega = 30.0,
                  .angle = 0.0,
                  .profile = profile.data(),
                  .profile_n = 64,
                  .material = imaging_roller};
    rollers[1] = {.cx = 0.0, .cy = 100e-6 + 1e-3, .radius = 1e-3, .omega = -20.0, .material = drum};
    kernels::ContactLaw law = testing::adhesive_toner_law();
    law.pull_off = 4e-9;
    for (const Material m : {imaging_roller, drum, Material::wall})
      laws.set_law(toner, m, law, 1e-13, "b");
  }
};

struct History {
  std::vector<double> eta, overlap;
  std::vector<std::uint8_t> touching;
  explicit History(std::size_t n) : eta(kBoundaries * n), overlap(n), touching(kBoundaries * n) {
    for (std::size_t h = 0; h < eta.size(); ++h) {  // some history, as from earlier steps
      eta[h] = h % 3 == 0 ? 1e-9 * static_cast<double>(h % 7) : 0.0;
      touching[h] = h % 3 == 0;
    }
  }
  kernels::BoundaryState state() { return {eta.data(), touching.data(), overlap.data()}; }
};

std::vector<std::uint64_t> bits(const double* v, std::size_t n) {
  std::vector<std::uint64_t> b;
  for (std::size_t i = 0; i < n; ++i) b.push_back(std::bit_cast<std::uint64_t>(v[i]));
  return b;
}

struct Loads {
  std::vector<std::uint64_t> fx, fy, torque, eta, overlap;
  std::vector<std::uint8_t> touching;
  bool operator==(const Loads&) const = default;
};

/// The boundary loads on p's spheres, from forces of -0.0 and small values, with the marks or
/// without (every sphere tested exactly).
Loads loads(ParticleStore& p, const Boundaries& w, History h, const std::uint8_t* near) {
  const std::size_t n = p.sphere_total();
  kernels::SphereForces f = p.sphere_forces();
  for (std::size_t i = 0; i < n; ++i)
    f.fx[i] = f.fy[i] = f.torque[i] = i % 2 == 0 ? -0.0 : 1e-12 * static_cast<double>(i);
  kernels::BoundaryState st = h.state();
  st.near = near;
  kernels::add_boundary_forces_range(p.spheres(), &w.plane, 1, w.rollers, 2, w.laws.view(), 2e-9,
                                     st, f, 0, n);
  return {bits(f.fx, n),
          bits(f.fy, n),
          bits(f.torque, n),
          bits(h.eta.data(), h.eta.size()),
          bits(h.overlap.data(), n),
          h.touching};
}

}  // namespace

TEST_CASE(
    "spheres marked far from the boundaries get the exact test's loads after any motion "
    "within the margin",
    "[contacts][boundary]") {
  Boundaries w;
  ParticleStore p;
  for (std::uint64_t k = 0; k < 800; ++k) {
    CounterRng r(11, k, RngPurpose::placement);
    const double radius = r.uniform(2e-6, 5e-6);
    p.add_body(ClusterTemplate::single(), radius, 1700.0, toner,
               r.uniform(-0.5 * kWidth, 0.5 * kWidth), r.uniform(-20e-6, 120e-6), 0.0);
    CounterRng v(11, k, RngPurpose::velocity);
    p.vx[k] = v.normal();
    p.vy[k] = v.normal();
    p.omega[k] = 1e5 * v.normal();
  }
  kernels::sync_spheres(p.bodies(), p.kinematics());
  const std::size_t n = p.sphere_total();
  const std::vector<double> x0(p.sx.begin(), p.sx.end()), y0(p.sy.begin(), p.sy.end());

  for (const auto& [margin, step, control] :
       {std::tuple{kMargin, 0.99 * kMargin, false}, std::tuple{0.1 * kMargin, kMargin, true}}) {
    History marked(n);
    std::vector<std::uint8_t> near(n);
    kernels::mark_near_boundaries(p.spheres(), x0.data(), y0.data(), w.box, &w.plane, 1, w.rollers,
                                  2, w.laws.view(), margin, marked.state(), near.data());
    int far = 0;
    for (const std::uint8_t c : near) far += c == 0;
    REQUIRE(far > 100);
    REQUIRE(far < static_cast<int>(n) - 100);
    bool all_equal = true;
    int touching = 0;
    for (std::uint64_t trial = 0; trial < 6; ++trial) {
      for (std::size_t i = 0; i < n; ++i) {  // a move of length `step`, wrapped into the box
        CounterRng r(12 + trial, i, RngPurpose::velocity);
        const double phi = r.uniform(0.0, 6.283);
        p.sx[i] = kernels::PeriodicBox::wrap(x0[i] + step * std::cos(phi), w.box.origin_x, kWidth);
        p.sy[i] = y0[i] + step * std::sin(phi);
      }
      w.rollers[0].angle = 0.7 * static_cast<double>(trial);
      const Loads exact = loads(p, w, History(n), nullptr);
      for (const std::uint8_t t : exact.touching) touching += t;
      all_equal = all_equal && loads(p, w, marked, near.data()) == exact;
    }
    CAPTURE(margin, step, far, touching);
    REQUIRE(touching > 100);
    CHECK(all_equal != control);
  }
}
