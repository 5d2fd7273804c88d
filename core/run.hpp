#pragma once
// `tonerdem run`: config -> scenario -> Simulation -> observers -> one HDF5 file (+ XDMF sidecar).
#include <string>

#include "core/config.hpp"
#include "core/io/hdf5_file.hpp"

namespace tonerdem {

struct RunOptions {
  std::string output = "tonerdem_run.h5";
  int threads = 1;
  bool progress = true;  ///< progress line on stderr: percent, ETA, particle-steps/s
};

struct RunSummary {
  std::string output, xdmf;
  std::uint64_t steps = 0;
  std::size_t bodies_start = 0, bodies_end = 0, snapshots = 0;
  double wall_seconds = 0.0, particle_steps_per_s = 0.0;
};

/// Runs the settling demo. The HDF5 file appears under its final name only when the run completes
/// (a failed run leaves `<output>.partial`).
RunSummary run_settling(const Config& config, const RunOptions& options);

/// The /provenance attributes (version, git hash, build type, seed, threads, scenario) and the
/// resolved configuration (/config toml) of a result file.
void write_provenance(io::Hdf5File& file, const Config& config, int threads,
                      const std::string& scenario);

}  // namespace tonerdem
