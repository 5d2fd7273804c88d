// Particle accounting of a print: every body placed at t = 0 or brought in by the supply is
// either present or was removed by the outflow, and no body ID is present twice.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "core/inflow.hpp"
#include "core/line_print.hpp"

using namespace tonerdem;

namespace {

/// A 0.2 mm window with both supply layers, filled from the start, so that toner leaves it within
/// the first steps.
Config small_steady_print() {
  Config c;
  c.domain.width = 0.2e-3;
  c.print.fill_window = true;
  c.rollers.gap = 60e-6;                                                 // room for both layers
  c.rollers.drum_surface_speed = c.rollers.imaging_surface_speed = 1.0;  // 67,000 steps
  c.print.roller_inflow_thickness = 20e-6;
  c.print.line_pixels = 1;
  c.print.line_start = 0.0;
  c.print.record_x = 0.02e-3;
  c.print.tail = 0.05e-3;
  return c;
}

bool ids_unique(const ParticleStore& p) {
  std::vector<std::uint32_t> ids = p.body_id;
  std::sort(ids.begin(), ids.end());
  return std::adjacent_find(ids.begin(), ids.end()) == ids.end();
}

}  // namespace

TEST_CASE("a print's bodies: initial + inflow - outflow == present and IDs unique",
          "[print][accounting]") {
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(1);  // a few dozen particles: threads would only wait for each other
  LinePrint print(small_steady_print(), 3);
  const Simulation& sim = print.simulation();
  REQUIRE(print.bodies_initial() == sim.particles().body_count());
  REQUIRE(print.inflow_added() == 0);
  std::uint64_t checks = 0;
  while (!print.finished()) {
    print.advance();
    if (sim.step_count() % 4000 == 0) {
      CHECK(print.bodies_initial() + print.inflow_added() - sim.removed_count() ==
            sim.particles().body_count());
      CHECK(ids_unique(sim.particles()));
      ++checks;
    }
  }
  omp_set_num_threads(saved_threads);
  CHECK(checks > 5);
  const LinePrintResult r = print.result();
  CHECK(r.inflow_added > 10);    // the supply kept coming
  CHECK(r.bodies_removed > 10);  // and left through the downstream edge
  CHECK(r.bodies_initial + r.inflow_added - r.bodies_removed == r.bodies_end);
  CHECK(r.inflow_particles == r.bodies_initial + r.inflow_added);
  CHECK(r.ids_unique);
}

TEST_CASE("print.fill_window: the layers cover the whole window at t = 0 reproducibly",
          "[print][accounting]") {
  Config c = small_steady_print();
  for (InflowSurface side : {InflowSurface::drum, InflowSurface::imaging_roller}) {
    ParticleStore nip, window, again;
    LayerInflow(c, side, 5).fill_to_nip(nip);
    LayerInflow(c, side, 5).fill_window(window);
    LayerInflow(c, side, 5).fill_window(again);
    CHECK(window.x == again.x);  // the same (seed, member, surface, slab) streams
    CHECK(window.theta == again.theta);
    const auto [lo, hi] = std::minmax_element(window.x.begin(), window.x.end());
    CHECK(*lo < -0.4 * c.domain.width);  // both halves of the window
    CHECK(*hi > 0.4 * c.domain.width);
    // about twice the half window of fill_to_nip (slab-wise deposition packs a little less)
    const double ratio =
        static_cast<double>(window.body_count()) / static_cast<double>(nip.body_count());
    CHECK(ratio > 1.5);
    CHECK(ratio < 3.0);
  }
}
