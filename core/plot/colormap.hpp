#pragma once
// Colour maps of the plots: viridis (sequential, perceptually uniform, readable in grey and by
// colour-blind readers) and a blue-white-red diverging map (white at 0.5, for signed fields).
#include <string_view>

#include "core/plot/canvas.hpp"

namespace tonerdem::plot {

enum class ColorMap { viridis, diverging };

/// "viridis", or "diverging" (also "bwr"); tonerdem::InputError for any other name.
ColorMap color_map_named(std::string_view name);

/// The colour at t in [0, 1] (clamped; NaN gives mid grey), linear between the map's stops.
Rgb map_color(ColorMap map, double t);

}  // namespace tonerdem::plot
