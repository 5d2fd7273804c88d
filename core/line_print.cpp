#include "core/line_print.hpp"

#include <chrono>
#include <cmath>

#include "core/simulation.hpp"

namespace tonerdem {

LinePrintResult run_line_print(const Config& c, std::uint64_t member, const LinePrintHooks& hooks) {
  const PrintPlan plan = plan_print(c);
  PrintSupply supply(c, member);
  Scenario sc = build_print_scenario(c, plan, supply);
  Simulation sim(std::move(sc.particles), std::move(sc.setup));
  CoverageRecorder recorder(c, plan);
  recorder.observe(sim.particles(), sim.time());
  const bool observing = hooks.observe && hooks.observe_every > 0;
  if (observing) hooks.observe(sim);

  LinePrintResult r;
  const auto steps = static_cast<std::uint64_t>(std::ceil(plan.duration / c.simulation.dt));
  const auto t0 = std::chrono::steady_clock::now();
  bool snapped = false;
  for (std::uint64_t k = 1; k <= steps; ++k) {
    sim.step();
    for (LayerInflow* layer : {&supply.drum, &supply.roller})
      while (layer->slabs_added() < layer->slabs_due(sim.time()))
        sim.insert([&](ParticleStore& p) { layer->add_slab(p); });
    recorder.observe(sim.particles(), sim.time());
    r.particle_steps += static_cast<double>(sim.particles().body_count());
    if (observing && k % hooks.observe_every == 0) hooks.observe(sim);
    if (hooks.progress && k % 20000 == 0)
      hooks.progress({static_cast<double>(k) / static_cast<double>(steps),
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                      r.particle_steps, sim.particles().body_count()});
    if (hooks.snapshot && !snapped && sim.time() >= hooks.snapshot_time) {
      hooks.snapshot(sim.particles());
      snapped = true;
    }
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = steps;
  r.bodies_end = sim.particles().body_count();
  r.footprints = recorder.footprints().size();
  r.inflow_particles = supply.drum.particles_added() + supply.roller.particles_added();
  r.coverage = analysis::coverage_from_intervals(recorder.footprints(), plan.curve_x0,
                                                 c.print.coverage_bin, plan.curve_bins);
  return r;
}

}  // namespace tonerdem
