#pragma once
// A force map of the nip (issue 4): the net force towards the DI-drum on a test toner particle, a
// single grounded sphere of radius toner.radius_mean (connected to the imaging roller through a
// toner chain, so its potential is 0 and it sees the full track voltage), at each point of the
// gap, with the field forces exactly as FieldPhysics::add_loads applies them (docs/PHYSICS.md
// §6-7):
//   F = F_e - F_m,   along u = the unit vector from the sphere's centre to the drum's axis,
//   F_e = pi eps0 V^2 f((g + d_l/eps_r)/R) for 0 < g < electric.range (sphere-plane table, the
//         layer as its air-equivalent thickness), f_b eps_r eps0 alpha R^2 V^2/d_l^2 at g = 0
//         (touching: the bulk form), 0 for g >= range (no coupling beyond the range),
//   F_m = -u . (m . grad) B_m,  m = M(|B_m|) V_p B_m/|B_m|  (the magnet's pull towards the roller;
//         no dipole fields: the particle is alone),
// g the surface gap to the drum. F > 0: the drum wins.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/config.hpp"
#include "core/field_physics.hpp"

namespace tonerdem {

/// Grid nodes: nx along the window, ny across the gap (at least 2 each).
struct ForceMapSize {
  std::size_t nx = 401, ny = 321;
};

/// Node (i, j) is the particle centre (x0 + i dx, y0 + j dy) in the nip frame (imaging roller top
/// at y = 0); values index j nx + i. The rectangle spans the window and the gap's whole height;
/// nodes where the sphere overlaps the drum or the roller are NaN.
struct ForceMap {
  std::size_t nx = 0, ny = 0;
  double x0 = 0.0, dx = 0.0, y0 = 0.0, dy = 0.0;  ///< [m]
  double radius = 0.0;                            ///< test particle radius R [m]
  double voltage = 0.0;                           ///< drum voltage of `on` [V]
  std::vector<double> on;                         ///< F [N] with the drum at `voltage`
  std::vector<double> off;                        ///< F [N] with the drum at 0 V
  std::vector<double> drum_gap;                   ///< g [m] (NaN outside the gap)

  double x(std::size_t i) const { return x0 + static_cast<double>(i) * dx; }
  double y(std::size_t j) const { return y0 + static_cast<double>(j) * dy; }
};

/// The map of configuration c with the field set-up make_field_setup(c, nip_geometry(c)) (empty:
/// no field forces, the map is zero). Throws InputError for a size below 2 x 2 or a radius that
/// leaves no room in the gap.
ForceMap make_force_map(const Config& c, const std::optional<FieldSetup>& fields,
                        const ForceMapSize& size = {});

/// Extremes and the share of the gap where the drum wins, over the finite nodes of one map.
struct ForceMapSummary {
  double max_force = 0.0;           ///< largest F (most towards the drum) [N]
  double min_force = 0.0;           ///< smallest F (most towards the roller) [N]
  double drum_wins_fraction = 0.0;  ///< nodes with F > 0 over the nodes in the gap (= area) [-]
};
ForceMapSummary summarize(const std::vector<double>& values);

}  // namespace tonerdem
