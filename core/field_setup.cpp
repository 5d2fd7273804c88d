#include "core/field_setup.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/errors.hpp"
#include "core/field_map_io.hpp"
#include "kernels/magnetic/magnet_blocks.hpp"

namespace tonerdem {
namespace {

namespace mag = kernels::magnetic;

constexpr double kMaxKnifeNodes = 1e7;  // 64 bytes each in the FieldMap

mag::MagnetizationLaw to_kernel(MagnetizationCurve c) {
  switch (c) {
    case MagnetizationCurve::linear_saturating:
      return mag::MagnetizationLaw::linear_saturating;
    case MagnetizationCurve::langevin:
      return mag::MagnetizationLaw::langevin;
    case MagnetizationCurve::froehlich_kennelly:
      return mag::MagnetizationLaw::froehlich_kennelly;
  }
  return mag::MagnetizationLaw::langevin;
}

/// The knife's field tabulated over the window (plus a margin of 4 grid cells) between the
/// roller surface at the window's ends and the drum.
mag::FieldMap tabulate_knife(const MagnetConfig& m, const NipGeometry& g) {
  const mag::MagnetBlock block = knife_block(m);
  const double margin = 4.0 * m.map_spacing;
  const double half = std::max(std::fabs(g.x_min), std::fabs(g.x_max));
  const double sag =
      g.imaging_radius - std::sqrt(g.imaging_radius * g.imaging_radius - half * half);
  const double nx = std::ceil((g.x_max - g.x_min + 2 * margin) / m.map_spacing) + 1;
  const double ny = std::ceil((g.gap + sag + 2 * margin) / m.map_spacing) + 1;
  if (!(nx * ny <= kMaxKnifeNodes)) {
    std::ostringstream s;
    s << "magnet.map_spacing = " << m.map_spacing << " m: tabulating the knife over domain.width "
      << "and rollers.gap would take " << nx * ny << " nodes, at most 1e7 are allowed";
    throw InputError(s.str());
  }
  mag::FieldMapGrid grid;
  grid.x0 = g.x_min - margin;
  grid.y0 = -sag - margin;
  grid.hx = grid.hy = m.map_spacing;
  grid.nx = static_cast<std::size_t>(nx);
  grid.ny = static_cast<std::size_t>(ny);
  return mag::tabulate_field_map(grid, [&](mag::Vec2 p) {
    return mag::magnet_field(std::span<const mag::MagnetBlock>(&block, 1), p).b;
  });
}

mag::FieldMap load_map(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".csv" && ext != ".h5" && ext != ".hdf5")
    throw InputError("magnet.map_file: '" + path + "' must end in .h5, .hdf5 or .csv");
  try {
    return ext == ".csv" ? load_field_map_csv(path) : load_field_map_hdf5(path);
  } catch (const InputError& e) {
    throw InputError(std::string("magnet.map_file: ") + e.what());
  }
}

}  // namespace

NipGeometry nip_geometry(const Config& c) {
  const double half = 0.5 * c.domain.width;
  return {-half, half, c.rollers.imaging_radius, c.rollers.gap, c.rollers.drum_radius, 0};
}

mag::MagnetBlock knife_block(const MagnetConfig& m) {
  mag::MagnetBlock b{};
  b.centre = {m.edge_x - 0.5 * m.block_width, -m.depth - 0.5 * m.block_height};
  b.half_width = 0.5 * m.block_width;
  b.half_height = 0.5 * m.block_height;
  b.angle = 0.0;
  b.magnetization = {0.0, m.remanence / mag::kMu0};  // pointing at the nip
  return b;
}

std::optional<FieldSetup> make_field_setup(const Config& c, const NipGeometry& g) {
  const bool magnet = c.magnet.model != MagnetModel::none;
  if (!magnet && !c.electric.enabled) return std::nullopt;
  FieldSetup f;
  if (c.magnet.model == MagnetModel::knife) f.magnet = tabulate_knife(c.magnet, g);
  if (c.magnet.model == MagnetModel::map) f.magnet = load_map(c.magnet.map_file);
  f.magnetization = {to_kernel(c.magnetization.curve), c.magnetization.susceptibility,
                     c.magnetization.saturation};
  f.dipoles = magnet && c.magnetization.dipole_interactions;
  f.dipole_cutoff = c.magnetization.dipole_cutoff;
  f.dipole_interval = static_cast<std::uint64_t>(c.magnetization.dipole_interval);
  f.electric = c.electric.enabled;
  f.electric_params = c.electric;
  f.drum_cx = 0.0;
  f.drum_cy = g.gap + g.drum_radius;
  f.drum_radius = g.drum_radius;
  f.imaging_roller_boundary = g.imaging_roller_boundary;
  return f;
}

}  // namespace tonerdem
