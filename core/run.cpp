#include "core/run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/config_toml.hpp"
#include "core/numerical_health.hpp"
#include "core/observers.hpp"
#include "core/settling_scenario.hpp"
#include "tonerdem/provenance.hpp"

namespace tonerdem {
namespace {

/// Steps between recordings for an interval in simulated time (at least 1).
std::uint64_t every(double interval, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
}

}  // namespace

void write_provenance(io::Hdf5File& f, const Config& c, int threads, const std::string& scenario) {
  f.set_attribute("/provenance", "version", std::string(provenance::version));
  f.set_attribute("/provenance", "git_hash", std::string(provenance::git_hash));
  f.set_attribute("/provenance", "build_type", std::string(provenance::build_type));
  f.set_attribute("/provenance", "seed", static_cast<std::int64_t>(c.simulation.seed));
  f.set_attribute("/provenance", "threads", static_cast<std::int64_t>(threads));
  f.set_attribute("/provenance", "scenario", scenario);
  f.set_attribute("/config", "toml", to_toml(c));
}

RunSummary run_settling(const Config& c, const RunOptions& o) {
  omp_set_num_threads(o.threads);
  Scenario sc = build_settling_scenario(c);
  RunSummary s;
  s.bodies_start = sc.particles.body_count();
  Simulation sim(std::move(sc.particles), std::move(sc.setup));  // validates dt before any output
  // Throws NumericalFault on a blow-up.
  HealthMonitor health(c.health, sim);

  io::Hdf5File file = io::Hdf5File::create(o.output);
  write_provenance(file, c, o.threads, "settling");
  DiagnosticsRecorder diagnostics(file);
  SnapshotRecorder snapshots(file);

  const double dt = c.simulation.dt;
  const auto steps = static_cast<std::uint64_t>(std::llround(c.simulation.duration / dt));
  const std::uint64_t ts_every = every(c.output.timeseries_interval, dt);
  const std::uint64_t snap_every = every(c.output.snapshot_interval, dt);
  diagnostics.record(sim);
  snapshots.record(sim);

  const auto t0 = std::chrono::steady_clock::now();
  auto last_report = t0;
  double particle_steps = 0.0;
  for (std::uint64_t k = 1; k <= steps; ++k) {
    sim.step();
    health.after_step(sim);
    particle_steps += static_cast<double>(sim.body_count());
    if (k % ts_every == 0) diagnostics.record(sim);
    if (k % snap_every == 0 || k == steps) snapshots.record(sim);
    const auto now = std::chrono::steady_clock::now();
    if (o.progress && (now - last_report > std::chrono::seconds(2) || k == steps)) {
      const double el = std::chrono::duration<double>(now - t0).count();
      std::fprintf(stderr,
                   "\r[run] %5.1f%%  t = %.3g s  ETA %.0f s  %.3g particle-steps/s  %zu particles ",
                   100.0 * static_cast<double>(k) / static_cast<double>(steps), sim.time(),
                   el * static_cast<double>(steps - k) / static_cast<double>(k),
                   particle_steps / el, sim.body_count());
      last_report = now;
    }
  }
  if (o.progress) std::fprintf(stderr, "\n");
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.particle_steps_per_s = particle_steps / s.wall_seconds;
  s.steps = steps;
  s.bodies_end = sim.body_count();
  s.snapshots = snapshots.count();
  s.output = o.output;
  s.xdmf = std::filesystem::path(o.output).replace_extension(".xmf").string();
  file.commit();
  snapshots.write_xdmf(s.xdmf, std::filesystem::path(o.output).filename().string());
  return s;
}

}  // namespace tonerdem
