#pragma once
// Shared by the field-map fuzz targets: the input as a file, and the property a loaded map keeps.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "kernels/magnetic/field_map.hpp"

namespace tonerdem::fuzz {

/// A path for the input as a file, one per process and extension (libFuzzer runs inputs in
/// turn); in /dev/shm where there is one, as the HDF5 writer's fsyncs are slow on a disk.
inline std::string temp_path(const std::string& extension) {
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm", ec)
                                        ? std::filesystem::path("/dev/shm")
                                        : std::filesystem::temp_directory_path();
  return (dir / ("tonerdem_fuzz_" + std::to_string(::getpid()) + extension)).string();
}

/// Writes the fuzz input to `path`, replacing what was there.
inline void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

/// A map that loaded must be usable: finite B and grad B at its centre. Aborts (a finding) if not.
inline void check_loaded(const kernels::magnetic::FieldMap& map) {
  const kernels::magnetic::FieldMapGrid& g = map.grid();
  const kernels::magnetic::FieldSample s =
      map.sample(g.x0 + 0.5 * static_cast<double>(g.nx - 1) * g.hx,
                 g.y0 + 0.5 * static_cast<double>(g.ny - 1) * g.hy);
  const double sum = s.b.x + s.b.y + s.grad.xx + s.grad.xy + s.grad.yx + s.grad.yy;
  if (!s.inside || !std::isfinite(sum)) std::abort();
}

}  // namespace tonerdem::fuzz
