#pragma once
// The ensemble of line prints: N members with independent random inflows (member k's streams are
// keyed by k), executed concurrently on a oneTBB task arena, each member single-threaded; the
// aggregate coverage curve, its sigmoid fits and bootstrap confidence intervals. Results do not
// depend on the number of workers, on the order in which members finish, or on which run or
// process computed them: every member is a deterministic function of (config, k), and the
// aggregation runs in member order.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/bootstrap.hpp"
#include "core/config.hpp"
#include "core/ensemble_progress.hpp"
#include "core/errors.hpp"
#include "core/line_print.hpp"

namespace tonerdem {

struct EnsembleOptions {
  std::size_t members = 50;
  int workers = 1;
  bool progress = true;  ///< members done, ETA and particle-steps/s on stderr
  std::size_t bootstrap_resamples = 1000;
};

/// One member that ran: its index k (which selects its random streams) and its result, finished or
/// failed (result.failure: stopped by a NumericalFault).
struct MemberResult {
  std::size_t index = 0;
  LinePrintResult result;
};

struct EnsembleResult {
  std::vector<LinePrintResult> members;  ///< members 0..N-1 in order, failed ones included
  std::vector<std::size_t> failed;       ///< the indices of the failed members, ascending
  /// Of the finished members only (empty when none finished).
  analysis::CoverageCurve average;
  /// Estimate (fit of the average) and 95% intervals; empty when the fits failed (the reason in
  /// analysis_error): the members' curves are kept either way.
  std::optional<analysis::BootstrapResult> sharpness;
  std::string analysis_error;
  double wall_seconds = 0.0, particle_steps = 0.0;
};

struct MemberRunOptions {
  int workers = 1;
  /// Called once per finished member, one call at a time, in completion order (e.g. to commit it).
  std::function<void(const MemberResult&)> on_done;
  /// Asked before a member starts; once true, no further member starts (running ones finish).
  std::function<bool()> stop;
  EnsembleProgress* progress = nullptr;  ///< told of every finished member when set
  /// Test hook: adjusts member k's configuration before it runs (e.g. to make it fail).
  std::function<void(std::size_t, Config&)> member_config;
  /// Member checkpoints (core/checkpoint.hpp): member k continues from checkpoint_path(k) when
  /// that file exists (else it starts afresh) and, with checkpoint_every_seconds > 0, writes it
  /// every so many wall seconds and, once `stop` turns true, writes it and stops (it is then not
  /// among the members returned). The file is removed when the member finished.
  std::function<std::string(std::size_t)> checkpoint_path;
  double checkpoint_every_seconds = 0.0;
};

/// Runs the members `todo` on a oneTBB arena of `workers` threads; returns those that ran (all of
/// them unless `stop` intervened), ordered by index. A member stopped by a NumericalFault is
/// returned as failed (failed_print) and the others go on; any other exception ends the run.
std::vector<MemberResult> run_members(const Config& c, std::span<const std::size_t> todo,
                                      const MemberRunOptions& o);

/// The record of member `member` of the ensemble of `c` stopped by `fault`: the diagnostic, the
/// step of the fault, NaN coverage on the plan's bins.
LinePrintResult failed_print(const Config& c, const NumericalFault& fault);

/// The coverage curves of the members that finished (failed ones left out), in order.
std::vector<analysis::CoverageCurve> finished_curves(std::span<const LinePrintResult> members);

/// The aggregate of a complete ensemble (members 0..N-1 in order, N >= 2): the average curve and
/// the fits of the finished members (failed ones are listed in `failed` and left out); a failing
/// analysis (no line printed, fewer than 2 finished) leaves `sharpness` empty rather than
/// throwing.
EnsembleResult aggregate_ensemble(const Config& c, std::vector<LinePrintResult> members,
                                  std::size_t bootstrap_resamples);

/// Runs all members in memory and aggregates them.
EnsembleResult run_ensemble(const Config& c, const EnsembleOptions& o);

/// Edge sharpness and its intervals from members' curves (what `analyze` recomputes from a file).
analysis::BootstrapResult analyse_members(const std::vector<analysis::CoverageCurve>& members,
                                          std::uint64_t seed, std::size_t resamples);

}  // namespace tonerdem
