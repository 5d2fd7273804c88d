#pragma once
// The ensemble of line prints: N members with independent random inflows (member k's streams are
// keyed by k), executed concurrently on a oneTBB task arena, each member single-threaded; the
// aggregate coverage curve, its sigmoid fits and bootstrap confidence intervals. Results do not
// depend on the number of workers: every member is a deterministic function of (config, k), and the
// aggregation runs in member order.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/bootstrap.hpp"
#include "core/config.hpp"
#include "core/line_print.hpp"

namespace tonerdem {

struct EnsembleOptions {
  std::size_t members = 50;
  int workers = 1;
  bool progress = true;  ///< members done, ETA and particle-steps/s on stderr
  std::size_t bootstrap_resamples = 1000;
};

struct EnsembleResult {
  std::vector<LinePrintResult> members;
  analysis::CoverageCurve average;
  /// Estimate (fit of the average) and 95% intervals; empty when the fits failed (the reason in
  /// analysis_error): the members' curves are kept either way.
  std::optional<analysis::BootstrapResult> sharpness;
  std::string analysis_error;
  double wall_seconds = 0.0, particle_steps = 0.0;
};

/// Runs the members and analyses them; a failing analysis (no line printed, too few members for a
/// fit) leaves `sharpness` empty rather than throwing.
EnsembleResult run_ensemble(const Config& c, const EnsembleOptions& o);

/// Edge sharpness and its intervals from members' curves (what `analyze` recomputes from a file).
analysis::BootstrapResult analyse_members(const std::vector<analysis::CoverageCurve>& members,
                                          std::uint64_t seed, std::size_t resamples);

/// Writes the ensemble file (layout: docs/OUTPUT.md) atomically.
void write_ensemble_file(const std::string& path, const Config& c, const EnsembleOptions& o,
                         const EnsembleResult& r);

/// The resolved configuration (TOML) stored in a result file.
std::string read_config_text(const std::string& path);

/// Reads the members' coverage curves of an ensemble file (InputError for a foreign layout).
std::vector<analysis::CoverageCurve> read_ensemble_members(const std::string& path);

}  // namespace tonerdem
