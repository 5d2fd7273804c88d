#pragma once
// One line print of one ensemble member: the print scenario run to its end, with the inflow fed and
// the coverage on the drum recorded downstream of the nip.
#include <cstdint>
#include <functional>

#include "core/analysis/coverage.hpp"
#include "core/config.hpp"
#include "core/print_scenario.hpp"
#include "core/simulation.hpp"

namespace tonerdem {

struct LinePrintResult {
  analysis::CoverageCurve coverage;  ///< over drum positions p = v_d t - x [m]
  std::uint64_t steps = 0;
  double particle_steps = 0.0, wall_seconds = 0.0;
  std::size_t bodies_end = 0, footprints = 0;
  std::uint64_t inflow_particles = 0;
};

/// Where a running print stands (for a progress display).
struct PrintProgress {
  double fraction = 0.0, elapsed_s = 0.0, particle_steps = 0.0;
  std::size_t bodies = 0;
};

/// Optional observers of a print: progress(state) now and then; snapshot(store) once, at the
/// first step at or after snapshot_time; observe(sim) after the initial state and every
/// observe_every steps (trajectories).
struct LinePrintHooks {
  std::function<void(const PrintProgress&)> progress;
  double snapshot_time = 0.0;
  std::function<void(const ParticleStore&)> snapshot;
  std::uint64_t observe_every = 0;
  std::function<void(const Simulation&)> observe;
};

/// Runs member `member` (its own inflow stream).
LinePrintResult run_line_print(const Config& c, std::uint64_t member,
                               const LinePrintHooks& hooks = {});

}  // namespace tonerdem
