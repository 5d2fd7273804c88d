#pragma once
// XDMF 3 sidecar for particle snapshots stored in an HDF5 file, so ParaView (Xdmf3 reader) opens
// them as a time series of 3-D point clouds.
//
// Expected layout of each snapshot group in the HDF5 file:
//   <group>/position        count x 3 doubles (x, y, z; z = 0 for the 2-D model)
//   <group>/<scalar field>  count values (type given by scalar_types, default Float64)
//   <group>/<vector field>  count x 3 doubles
#include <cstddef>
#include <string>
#include <vector>

namespace tonerdem::io {

enum class XdmfNumber { Float64, Int64, UInt32 };

struct XdmfSnapshot {
  double time = 0.0;                       ///< simulation time [s]
  std::string group;                       ///< e.g. "/snapshots/000012"
  std::size_t count = 0;                   ///< number of particles
  std::vector<std::string> scalar_fields;  ///< dataset names in `group`
  std::vector<std::string> vector_fields;  ///< dataset names in `group` (count x 3)
  /// Element type of each scalar field, parallel to scalar_fields; empty means all Float64.
  std::vector<XdmfNumber> scalar_types;
};

/// Writes `xmf_path` (via `xmf_path + ".partial"` and an atomic rename): a Temporal Collection of
/// Uniform Polyvertex grids, one per snapshot, whose DataItems reference
/// `h5_file_name:/group/dataset`. `h5_file_name` is resolved by readers relative to the .xmf file,
/// so normally pass the bare file name. Throws std::invalid_argument on a bad snapshot (non-finite
/// time, empty or slash-containing field name, scalar_types size mismatch) and
/// std::runtime_error on an I/O failure.
void write_particle_xdmf(const std::string& xmf_path, const std::string& h5_file_name,
                         const std::vector<XdmfSnapshot>& snapshots);

}  // namespace tonerdem::io
