#include "core/line_print.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/config_toml.hpp"
#include "core/numerical_health.hpp"
#include "core/simulation.hpp"
#include "core/state_archive.hpp"

namespace tonerdem {
namespace {

constexpr const char* kCheckpointKind = "line print";

Simulation build_simulation(const Config& c, const PrintPlan& plan, PrintSupply& supply) {
  validate_config(c, "the print's configuration");
  Scenario sc = build_print_scenario(c, plan, supply);
  return Simulation(std::move(sc.particles), std::move(sc.setup));
}

}  // namespace

LinePrint::LinePrint(const Config& c, std::uint64_t member)
    : c_(c),
      member_(member),
      plan_(plan_print(c)),
      supply_(c, member),
      sim_(build_simulation(c_, plan_, supply_)),
      recorder_(c_, plan_),
      steps_(static_cast<std::uint64_t>(std::ceil(plan_.duration / c.simulation.dt))) {
  initial_bodies_ = supply_.drum.particles_added() + supply_.roller.particles_added();
  recorder_.observe(sim_.particles(), sim_.time());
}

LinePrint LinePrint::from_checkpoint(const std::string& path) {
  CheckpointReader in(path, kCheckpointKind);
  LinePrint print(load_config(in.info().config_toml, path + ":/config"), in.info().member);
  print.visit_state(in);
  in.verify(state_digest(print));
  print.origin_ = in.info();
  return print;
}

void LinePrint::advance() {
  sim_.step();
  for (LayerInflow* layer : {&supply_.drum, &supply_.roller})
    while (layer->slabs_added() < layer->slabs_due(sim_.time()))
      sim_.insert([&](ParticleStore& p) { layer->add_slab(p); });
  recorder_.observe(sim_.particles(), sim_.time());
  particle_steps_ += static_cast<double>(sim_.body_count());
}

void LinePrint::write_checkpoint(const std::string& path, double wall_seconds) const {
  CheckpointWriter out(path);
  const_cast<LinePrint&>(*this).visit_state(out);  // the writer only reads
  out.commit({kCheckpointKind, to_toml(c_), member_, wall_seconds, {}}, state_digest(*this));
}

LinePrintResult LinePrint::result() const {
  LinePrintResult r;
  r.steps = sim_.step_count();
  r.particle_steps = particle_steps_;
  r.bodies_end = sim_.body_count();
  r.footprints = recorder_.footprints().size();
  r.inflow_particles = supply_.drum.particles_added() + supply_.roller.particles_added();
  r.bodies_initial = initial_bodies_;
  r.inflow_added = inflow_added();
  r.bodies_removed = sim_.removed_count();
  std::vector<std::uint32_t> ids = sim_.particles().body_id;
  std::sort(ids.begin(), ids.end());
  r.ids_unique = std::adjacent_find(ids.begin(), ids.end()) == ids.end();
  r.coverage = analysis::coverage_from_intervals(recorder_.footprints(), plan_.curve_x0,
                                                 c_.print.coverage_bin, plan_.curve_bins);
  r.state_digest = state_digest(*this);
  return r;
}

/// Steps between readings of the clock for the checkpoint interval (a reading costs ~20 ns, a
/// step microseconds; 100 steps are well under a millisecond of a print).
constexpr std::uint64_t kClockCheckSteps = 100;

LinePrintResult run_line_print(LinePrint& print, const LinePrintHooks& hooks,
                               const CheckpointPolicy& checkpoints) {
  const Simulation& sim = print.simulation();
  HealthMonitor health(print.config().health, sim);  // NumericalFault on a blow-up
  const bool observing = hooks.observe && hooks.observe_every > 0;
  if (observing && sim.step_count() == 0) hooks.observe(sim);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const double start_particle_steps = print.particle_steps();
  double last_checkpoint_s = 0.0;
  const auto save = [&] {  // only a state that passes the health checks is saved
    if (print.config().health.check_interval > 0) health.check(sim);
    print.write_checkpoint(checkpoints.path, print.earlier_wall_seconds() + elapsed());
    last_checkpoint_s = elapsed();
  };
  // A restored print took its snapshot before the checkpoint if it was due by then.
  bool snapped = sim.step_count() > 0 && sim.time() >= hooks.snapshot_time;
  const std::uint64_t first = sim.step_count();
  while (!print.finished()) {
    if (checkpoints.stop_requested && checkpoints.stop_requested()) {
      if (!checkpoints.path.empty()) save();
      throw PrintStopped("stopped at step " + std::to_string(sim.step_count()) + " of " +
                             std::to_string(print.total_steps()),
                         sim.step_count());
    }
    print.advance();
    health.after_step(sim);
    const std::uint64_t k = sim.step_count();
    if (observing && k % hooks.observe_every == 0) hooks.observe(sim);
    if (hooks.progress && k % 20000 == 0)
      hooks.progress(
          {static_cast<double>(k - first) / static_cast<double>(print.total_steps() - first),
           elapsed(), print.particle_steps() - start_particle_steps, sim.body_count(), k,
           print.inflow_added(), sim.removed_count()});
    if (hooks.snapshot && !snapped && sim.time() >= hooks.snapshot_time) {
      hooks.snapshot(sim.particles());
      snapped = true;
    }
    if (!checkpoints.path.empty() && !print.finished() &&
        ((checkpoints.every_steps > 0 && k % checkpoints.every_steps == 0) ||
         (checkpoints.every_seconds > 0.0 && k % kClockCheckSteps == 0 &&
          elapsed() - last_checkpoint_s >= checkpoints.every_seconds)))
      save();
  }
  LinePrintResult r = print.result();
  r.wall_seconds = print.earlier_wall_seconds() + elapsed();
  return r;
}

LinePrintResult run_line_print(const Config& c, std::uint64_t member, const LinePrintHooks& hooks) {
  LinePrint print(c, member);
  return run_line_print(print, hooks);
}

}  // namespace tonerdem
