#pragma once
// An ensemble run as a job that survives interruptions: a fresh run or a resumed one, of a whole
// ensemble or a slice of it, on one process or the ranks of an MPI job. Rank 0 owns the files: it
// creates or reopens the member store (core/member_store.hpp), shares the members still to run
// round-robin over the ranks, and, once every member is in, writes the ensemble file (with the
// aggregate when the slice is the whole ensemble) and deletes the store. Every rank commits each of
// its members to the store as it finishes, so a killed job loses only the members then running.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "core/config.hpp"
#include "core/ensemble.hpp"
#include "core/ensemble_file.hpp"
#include "core/process_group.hpp"

namespace tonerdem {

struct EnsembleRequest {
  std::string output;  ///< the ensemble file; its store is output + ".members"
  /// A fresh run: the configuration (its print.members is the ensemble size) and the members
  /// [first, last) to compute. A resume: the stored ones are used, and a configuration given here
  /// must equal them (print.members aside).
  std::optional<Config> config;
  std::size_t first = 0, last = 0;
  bool resume = false;
  int workers = 1;
  bool progress = true;
  std::size_t bootstrap_resamples = 1000;
  /// Asked before each member starts: once true, no further member starts on this rank.
  std::function<bool()> stop;
  /// Test hook (MemberRunOptions::member_config): adjusts member k's configuration before it runs.
  std::function<void(std::size_t, Config&)> member_config;
  /// > 0: the running members checkpoint into the store every so many wall seconds and when
  /// `stop` turns true (then they stop at once instead of finishing). Members with a checkpoint
  /// in the store continue from it either way.
  double checkpoint_every_seconds = 0.0;
};

struct EnsembleOutcome {
  EnsembleSlice slice;
  bool complete = false;     ///< all members finished and the ensemble file is written
  std::size_t finished = 0;  ///< members of the slice saved (in the file or the store)
  std::size_t failed = 0;    ///< of which failed with a NumericalFault (recorded, not recomputed)
  std::size_t computed = 0;  ///< of which this job computed
  double particle_steps = 0.0, wall_seconds = 0.0;  ///< of the members this job computed
  std::optional<EnsembleResult> aggregate;          ///< a complete whole ensemble, rank 0 only
};

/// Runs the job; the outcome is meaningful on rank 0. InputError (on every rank) for a bad request:
/// a bad member range, an unfinished ensemble in the way of a fresh run, nothing to resume, or a
/// configuration that differs from the stored one.
EnsembleOutcome run_ensemble_job(const EnsembleRequest& rq, ProcessGroup& group);

}  // namespace tonerdem
