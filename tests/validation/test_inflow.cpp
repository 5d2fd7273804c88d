// The print's toner supply: layers on the DI-drum and on the imaging roller.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/geometry.hpp"
#include "core/inflow.hpp"
#include "core/line_print.hpp"
#include "core/numerical_health.hpp"
#include "core/presets.hpp"
#include "core/settling_scenario.hpp"
#include "core/simulation.hpp"

using namespace tonerdem;

namespace {

struct Surface {
  double cy, radius, omega;
};

Surface surface_of(const Config& c, InflowSurface s) {
  const RollersConfig& r = c.rollers;
  return s == InflowSurface::drum
             ? Surface{r.gap + r.drum_radius, r.drum_radius, r.drum_surface_speed / r.drum_radius}
             : Surface{-r.imaging_radius, r.imaging_radius,
                       -r.imaging_surface_speed / r.imaging_radius};
}

}  // namespace

TEST_CASE("a supply layer lies within its thickness on its surface and moves with it", "[print]") {
  Config c;
  c.print.inflow_thickness = 20e-6;
  c.print.roller_inflow_thickness = 16e-6;
  c.rollers.gap = 40e-6;  // room for both layers at the nip
  c.rollers.imaging_surface_speed = -0.2;
  for (InflowSurface side : {InflowSurface::drum, InflowSurface::imaging_roller}) {
    const double thickness =
        side == InflowSurface::drum ? c.print.inflow_thickness : c.print.roller_inflow_thickness;
    LayerInflow layer(c, side, 7);
    ParticleStore p;
    layer.fill_to_nip(p);
    REQUIRE(p.body_count() > 10);
    const Surface s = surface_of(c, side);
    double area = 0.0;
    for (std::size_t b = 0; b < p.body_count(); ++b) {
      // the rigid rotation of the surface: v = omega z x (x - c)
      CHECK(p.vx[b] == Approx(-s.omega * (p.y[b] - s.cy)).epsilon(1e-12));
      CHECK(p.vy[b] == Approx(s.omega * p.x[b]).epsilon(1e-12));
      CHECK(p.omega[b] == s.omega);
    }
    for (std::size_t k = 0; k < p.sphere_total(); ++k) {
      const double gap = gap_to_cylinder(p.sx[k], p.sy[k], p.radius[k], 0.0, s.cy, s.radius);
      CHECK(gap >= -1e-9 * p.radius[k]);  // touching (deposited) to round-off
      CHECK(gap + 2.0 * p.radius[k] <= thickness * (1.0 + 1e-9));
      // upstream of the nip: -x for the drum (moving +x), +x for the roller (moving -x)
      CHECK((side == InflowSurface::drum ? -p.sx[k] : p.sx[k]) > -p.radius[k] * 2.0);
      for (std::size_t j = 0; j < k; ++j)
        if (p.owner[j] != p.owner[k])  // spheres of one cluster overlap by design
          CHECK(std::hypot(p.sx[j] - p.sx[k], p.sy[j] - p.sy[k]) >=
                (p.radius[j] + p.radius[k]) * (1.0 - 1e-12));
      area += std::numbers::pi * p.radius[k] * p.radius[k];
    }
    // about the requested area fraction (the radii drawn vs the mean; deposition may leave a
    // few of the requested particles out where the layer is full)
    const double packing =
        side == InflowSurface::drum ? c.print.inflow_packing : c.print.roller_inflow_packing;
    CHECK(area / (0.5 * c.domain.width * thickness) == Approx(packing).epsilon(0.1));
  }
}

TEST_CASE("supply layers stop at the opposite roller where the nip is narrower than they are",
          "[print]") {
  Config c;  // 30 um gap: both layers together are 3x as thick as the nip is wide
  c.print.inflow_thickness = 25e-6;
  c.print.roller_inflow_thickness = 65e-6;
  c.domain.width = 2e-3;  // out to |x| = 1 mm, where the rollers are 113 um apart
  const Surface drum = surface_of(c, InflowSurface::drum),
                roller = surface_of(c, InflowSurface::imaging_roller);
  ParticleStore p;
  LayerInflow(c, InflowSurface::drum, 2).fill_window(p);
  const std::size_t drum_spheres = p.sphere_total();
  LayerInflow(c, InflowSurface::imaging_roller, 2).fill_window(p);
  REQUIRE(drum_spheres > 50);
  REQUIRE(p.sphere_total() > drum_spheres + 50);
  double roller_reach_near = 0.0, roller_reach_far = 0.0;  // layer top above the roller [m]
  for (std::size_t k = 0; k < p.sphere_total(); ++k) {
    // no sphere reaches into either roller
    CHECK(gap_to_cylinder(p.sx[k], p.sy[k], p.radius[k], 0.0, drum.cy, drum.radius) >=
          -1e-9 * p.radius[k]);
    CHECK(gap_to_cylinder(p.sx[k], p.sy[k], p.radius[k], 0.0, roller.cy, roller.radius) >=
          -1e-9 * p.radius[k]);
    if (k < drum_spheres) continue;
    // the roller's layer leaves the drum's layer its thickness: it ends that far from the drum
    const double to_drum =
        gap_to_cylinder(p.sx[k], p.sy[k], p.radius[k], 0.0, drum.cy, drum.radius);
    CHECK(to_drum >= c.print.inflow_thickness * (1.0 - 1e-9));
    const double top =
        gap_to_cylinder(p.sx[k], p.sy[k], p.radius[k], 0.0, roller.cy, roller.radius) +
        2.0 * p.radius[k];
    double& reach = std::fabs(p.sx[k]) < 0.2e-3 ? roller_reach_near : roller_reach_far;
    reach = std::fmax(reach, top);
  }
  // near the nip the room is 30 - 25 um plus the curvature: at most 5.7 um at |x| = 0.2 mm, less
  // than a particle, so no roller toner there; far out the full 65 um
  CHECK(roller_reach_near == 0.0);
  CHECK(roller_reach_far > 0.9 * c.print.roller_inflow_thickness);
  CHECK(roller_reach_far <= c.print.roller_inflow_thickness * (1.0 + 1e-9));
}

TEST_CASE("a supply layer adds a slab each time its surface advanced one slab", "[print]") {
  Config c;
  c.print.roller_inflow_thickness = 16e-6;
  c.rollers.imaging_surface_speed = -0.2;
  LayerInflow roller(c, InflowSurface::imaging_roller, 0);
  CHECK(roller.slabs_due(0.0) == 0);
  const std::uint64_t due = roller.slabs_due(1e-3);  // 200 um of roller surface
  CHECK(due > 3);
  ParticleStore p;
  roller.add_slab(p);
  for (std::size_t k = 0; k < p.sphere_total(); ++k) CHECK(p.sx[k] > 0.0);  // enters at +x
  c.print.roller_inflow_thickness = 0.0;                                    // no roller layer
  LayerInflow none(c, InflowSurface::imaging_roller, 0);
  CHECK_FALSE(none.active());
  CHECK(none.slabs_due(1.0) == 0);
}

TEST_CASE("the nip with fields steps with an empty window", "[print][fields]") {
  Config c;
  Simulation sim(ParticleStore{}, nip_setup(c));
  sim.run(20);
  CHECK(sim.particles().body_count() == 0);
}

TEST_CASE("the paper preset's print starts healthy", "[print][fields]") {
  const Config c = load_config_with_preset("paper", "");
  LinePrint print(c, 0);
  REQUIRE(print.bodies_initial() > 500);
  HealthMonitor health(c.health, print.simulation());  // checks the initial overlaps: no throw
  for (int k = 0; k < 100; ++k) print.advance();
  CHECK_NOTHROW(health.check(print.simulation()));
}
