#include "core/force_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.hpp"
#include "core/field_setup.hpp"
#include "core/geometry.hpp"
#include "kernels/electric/sphere_plane.hpp"
#include "kernels/magnetic/magnetization.hpp"

namespace tonerdem {
namespace mag = kernels::magnetic;

ForceMap make_force_map(const Config& c, const std::optional<FieldSetup>& fields,
                        const ForceMapSize& size) {
  if (size.nx < 2 || size.ny < 2) throw InputError("the force map needs at least 2 x 2 nodes");
  const NipGeometry g = nip_geometry(c);
  const double r = c.toner.radius_mean;
  const double ri = g.imaging_radius, rd = g.drum_radius, drum_cy = g.gap + rd;
  // The gap is highest at the window's end furthest from the nip: the lowest centre on the roller
  // and the highest under the drum are there.
  const double far = std::max(std::fabs(g.x_min), std::fabs(g.x_max));
  const double y_lo = -ri + std::sqrt((ri + r) * (ri + r) - far * far);
  const double y_hi = drum_cy - std::sqrt((rd + r) * (rd + r) - far * far);
  if (!(y_hi > y_lo))
    throw InputError("force map: a particle of radius toner.radius_mean does not fit the gap");

  ForceMap m;
  m.nx = size.nx;
  m.ny = size.ny;
  m.x0 = g.x_min;
  m.dx = (g.x_max - g.x_min) / static_cast<double>(size.nx - 1);
  m.y0 = y_lo;
  m.dy = (y_hi - y_lo) / static_cast<double>(size.ny - 1);
  m.radius = r;
  m.voltage = c.electric.drum_voltage;
  const std::size_t n = size.nx * size.ny;
  m.on.assign(n, 0.0);
  m.off.assign(n, 0.0);
  m.drum_gap.assign(n, 0.0);

  const kernels::SpherePlaneForceTable table;
  const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t j = 0; j < m.ny; ++j) {
    for (std::size_t i = 0; i < m.nx; ++i) {
      const std::size_t k = j * m.nx + i;
      const double x = m.x(i), y = m.y(j);
      const double gap = gap_to_cylinder(x, y, r, 0.0, drum_cy, rd);
      if (gap < 0.0 || gap_to_cylinder(x, y, r, 0.0, -ri, ri) < 0.0) {
        m.on[k] = m.off[k] = m.drum_gap[k] = nan;
        continue;
      }
      m.drum_gap[k] = gap;
      if (!fields) continue;
      const double dist = std::hypot(x, drum_cy - y);
      const double ux = -x / dist, uy = (drum_cy - y) / dist;  // towards the drum's axis
      double magnet = 0.0;
      if (fields->magnet) {
        const mag::FieldSample s = fields->magnet->sample(x, y);
        const mag::Vec2 moment = mag::magnetic_moment(fields->magnetization, s.b, volume);
        const std::array<double, 2> f = mag::magnet_force(moment, s.grad);
        magnet = f[0] * ux + f[1] * uy;
      }
      const double electric =
          fields->electric ? drum_attraction(fields->electric_params, table, r, gap, m.voltage)
                           : 0.0;
      m.on[k] = magnet + electric;
      m.off[k] = magnet;  // 0 V: no potential difference, no electric force
    }
  }
  return m;
}

ForceMapSummary summarize(const std::vector<double>& values) {
  ForceMapSummary s{-std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(), 0.0};
  std::size_t inside = 0, wins = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    s.max_force = std::max(s.max_force, v);
    s.min_force = std::min(s.min_force, v);
    ++inside;
    if (v > 0.0) ++wins;
  }
  if (inside == 0) return {};
  s.drum_wins_fraction = static_cast<double>(wins) / static_cast<double>(inside);
  return s;
}

}  // namespace tonerdem
