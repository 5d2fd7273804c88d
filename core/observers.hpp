#pragma once
// Observers: read the Simulation after a step and record into the run's HDF5 file.
//   DiagnosticsRecorder  -> /timeseries (time, energy, contacts, overlap)
//   SnapshotRecorder     -> /snapshots/NNNNNN (sphere positions, velocities, radius, IDs, the
//                           charge of the sphere's particle [C]) and
//                           the XDMF sidecar that lets ParaView open them
#include <string>
#include <vector>

#include "core/io/hdf5_file.hpp"
#include "core/io/xdmf.hpp"
#include "core/simulation.hpp"

namespace tonerdem {

class DiagnosticsRecorder {
 public:
  explicit DiagnosticsRecorder(io::Hdf5File& file);
  void record(const Simulation& sim);

 private:
  io::TimeSeriesWriter series_;
};

class SnapshotRecorder {
 public:
  explicit SnapshotRecorder(io::Hdf5File& file) : file_(file) {}
  void record(const Simulation& sim);
  std::size_t count() const { return snapshots_.size(); }
  /// Writes the XDMF sidecar `xmf_path` referencing the HDF5 file by its bare name.
  void write_xdmf(const std::string& xmf_path, const std::string& h5_name) const;

 private:
  io::Hdf5File& file_;
  std::vector<io::XdmfSnapshot> snapshots_;
};

}  // namespace tonerdem
