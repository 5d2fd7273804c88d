#pragma once
// Builds the field-physics set-up of a scenario from the configuration: the magnet's field map
// (the knife tabulated from its analytic block, or a user's map file), the magnetization curve,
// and the electric and charge parameters.
#include <optional>

#include "core/config.hpp"
#include "core/field_physics.hpp"
#include "kernels/magnetic/magnet_blocks.hpp"

namespace tonerdem {

/// Nip geometry the fields need. Coordinates: the nip frame (imaging roller top at y = 0, the
/// DI-drum above it, x along the surfaces).
struct NipGeometry {
  double x_min = 0.0, x_max = 0.0;  ///< the window
  double imaging_radius = 0.0, gap = 0.0, drum_radius = 0.0;
  int imaging_roller_boundary = -1;  ///< index of the imaging roller among the boundaries
};

/// The nip geometry of the configuration: window, radii, gap; the imaging roller is boundary 0.
NipGeometry nip_geometry(const Config& c);

/// The magnet block of the "knife" model: radially magnetized towards the nip, its cut-off edge at
/// x = edge_x, its outer face `depth` below the roller surface.
kernels::magnetic::MagnetBlock knife_block(const MagnetConfig& m);

/// Empty when no field force is switched on. Throws InputError for an unreadable field map.
std::optional<FieldSetup> make_field_setup(const Config& c, const NipGeometry& g);

}  // namespace tonerdem
