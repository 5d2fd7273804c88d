#pragma once
// Benchmark scenario: a dense layer of clustered toner on the imaging roller under the DI-drum,
// periodic along the rollers, with the full field physics (magnet knife, dipole sums, charge
// model, electric forces) or contacts alone. The rollers are taken flat over the layer (radius
// 1 km), so the layer is a periodic strip of any length.
#include "core/config.hpp"
#include "core/settling_scenario.hpp"

namespace tonerdem {

/// About n_target particles of the configured toner (dimers by default) in rows of staggered,
/// slightly overlapping particles, 20 rows deep; `fields` switches the field physics on.
Scenario build_toner_layer(const Config& c, long n_target, bool fields);

}  // namespace tonerdem
