#pragma once
// One line print of one ensemble member: the print scenario run to its end, with the inflow fed and
// the coverage on the drum recorded downstream of the nip. A print can be checkpointed at any step
// and continued from the checkpoint, bitwise as if it had not stopped (core/checkpoint.hpp).
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/analysis/coverage.hpp"
#include "core/checkpoint.hpp"
#include "core/config.hpp"
#include "core/print_scenario.hpp"
#include "core/simulation.hpp"

namespace tonerdem {

struct LinePrintResult {
  analysis::CoverageCurve coverage;  ///< over drum positions p = v_d t - x [m]
  std::uint64_t steps = 0;
  double particle_steps = 0.0, wall_seconds = 0.0;
  std::size_t bodies_end = 0, footprints = 0;
  std::uint64_t inflow_particles = 0;  ///< placed by the supply: bodies_initial + inflow_added
  /// Particle accounting: bodies_initial + inflow_added - bodies_removed == bodies_end.
  std::uint64_t bodies_initial = 0;  ///< placed at t = 0
  std::uint64_t inflow_added = 0;    ///< entered with the supply after t = 0
  std::uint64_t bodies_removed = 0;  ///< left the window (outflow)
  bool ids_unique = true;            ///< no body ID twice among the bodies present at the end
  std::uint64_t state_digest = 0;    ///< of the final state (core/state_archive.hpp)
  /// Empty for a finished print. An ensemble member stopped by a NumericalFault keeps its
  /// diagnostic here (core/ensemble.hpp): its coverage is then NaN on the plan's bins, steps the
  /// step of the fault, and the counts 0.
  std::string failure;
  [[nodiscard]] bool failed() const { return !failure.empty(); }
};

/// The state of one print between steps: the Simulation, the supply layers and the recorder.
class LinePrint {
 public:
  /// A fresh print of member `member`.
  LinePrint(const Config& c, std::uint64_t member);
  /// The print saved in a checkpoint file (config and member from the file); InputError if the
  /// file is missing, not a line-print checkpoint or fails its digest.
  static LinePrint from_checkpoint(const std::string& path);

  /// One time step: integrate, feed the supply layers, record coverage.
  void advance();
  [[nodiscard]] bool finished() const { return sim_.step_count() >= steps_; }
  /// Writes the state atomically to `path` (replacing it); wall_seconds is kept as information.
  void write_checkpoint(const std::string& path, double wall_seconds) const;
  /// The coverage curve and counts so far.
  [[nodiscard]] LinePrintResult result() const;

  const Config& config() const { return c_; }
  std::uint64_t member() const { return member_; }
  const PrintPlan& plan() const { return plan_; }
  const Simulation& simulation() const { return sim_; }
  std::uint64_t total_steps() const { return steps_; }
  double particle_steps() const { return particle_steps_; }
  /// Bodies placed at t = 0, and those the supply added since.
  std::uint64_t bodies_initial() const { return initial_bodies_; }
  std::uint64_t inflow_added() const {
    return supply_.drum.particles_added() + supply_.roller.particles_added() - initial_bodies_;
  }
  /// The header of the checkpoint this print was restored from (empty for a fresh print).
  const std::optional<CheckpointInfo>& origin() const { return origin_; }
  /// Wall time spent before the checkpoint this print was restored from (0 for a fresh print).
  double earlier_wall_seconds() const { return origin_ ? origin_->wall_seconds : 0.0; }

  template <class Archive>
  void visit_state(Archive& a) {
    a.group("simulation", [&] { sim_.visit_state(a); });
    a.group("drum_supply", [&] { supply_.drum.visit_state(a); });
    a.group("roller_supply", [&] { supply_.roller.visit_state(a); });
    a.group("recorder", [&] { recorder_.visit_state(a); });
    a("particle_steps", particle_steps_);
  }

 private:
  Config c_;
  std::uint64_t member_;
  PrintPlan plan_;
  PrintSupply supply_;
  Simulation sim_;
  CoverageRecorder recorder_;
  std::uint64_t steps_;
  double particle_steps_ = 0.0;
  std::optional<CheckpointInfo> origin_;
  std::uint64_t initial_bodies_ = 0;  ///< from the configuration (not checkpoint state)
};

/// Where a running print stands (for a progress display).
struct PrintProgress {
  double fraction = 0.0, elapsed_s = 0.0, particle_steps = 0.0;
  std::size_t bodies = 0;
  std::uint64_t step = 0, inflow_added = 0, removed = 0;  ///< since t = 0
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

/// Checkpoints of a running print: to `path` (none if empty) every `every_steps` steps and every
/// `every_seconds` of wall time (0: not by that measure), and when stop_requested() turns true,
/// after which the print stops by throwing PrintStopped.
struct CheckpointPolicy {
  std::string path;
  std::uint64_t every_steps = 0;
  double every_seconds = 0.0;
  std::function<bool()> stop_requested;
};

/// A print stopped on request (a signal) after writing its checkpoint (if it had a path).
class PrintStopped : public std::runtime_error {
 public:
  PrintStopped(const std::string& message, std::uint64_t step)
      : std::runtime_error(message), step_(step) {}
  [[nodiscard]] std::uint64_t step() const { return step_; }

 private:
  std::uint64_t step_;
};

/// Runs `print` to its end. The result's wall_seconds include the time spent before the
/// checkpoint `print` was restored from.
LinePrintResult run_line_print(LinePrint& print, const LinePrintHooks& hooks = {},
                               const CheckpointPolicy& checkpoints = {});
/// Runs member `member` (its own inflow stream) from the start.
LinePrintResult run_line_print(const Config& c, std::uint64_t member,
                               const LinePrintHooks& hooks = {});

}  // namespace tonerdem
