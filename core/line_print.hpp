#pragma once
// One line print of one ensemble member: the print scenario run to its end, with the inflow fed and
// the coverage on the drum recorded downstream of the nip.
#include <cstdint>
#include <functional>

#include "core/analysis/coverage.hpp"
#include "core/config.hpp"
#include "core/print_scenario.hpp"

namespace tonerdem {

struct LinePrintResult {
  analysis::CoverageCurve coverage;  ///< over drum positions p = v_d t - x [m]
  std::uint64_t steps = 0;
  double particle_steps = 0.0, wall_seconds = 0.0;
  std::size_t bodies_end = 0, footprints = 0;
  std::uint64_t inflow_particles = 0;
};

/// Optional observers of a print: progress(fraction) now and then; snapshot(store) once, at the
/// first step at or after snapshot_time.
struct LinePrintHooks {
  std::function<void(double)> progress;
  double snapshot_time = 0.0;
  std::function<void(const ParticleStore&)> snapshot;
};

/// Runs member `member` (its own inflow stream).
LinePrintResult run_line_print(const Config& c, std::uint64_t member,
                               const LinePrintHooks& hooks = {});

}  // namespace tonerdem
