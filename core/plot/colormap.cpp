#include "core/plot/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>

#include "core/errors.hpp"

namespace tonerdem::plot {
namespace {

// viridis (matplotlib, CC0) at 11 equally spaced stops
constexpr std::array<Rgb, 11> viridis = {{{68, 1, 84},
                                          {72, 36, 117},
                                          {65, 68, 135},
                                          {53, 95, 141},
                                          {42, 120, 142},
                                          {33, 145, 140},
                                          {34, 168, 132},
                                          {68, 191, 112},
                                          {122, 209, 81},
                                          {189, 223, 38},
                                          {253, 231, 37}}};

// blue - white - red (ColorBrewer RdBu reversed, with a pure white centre)
constexpr std::array<Rgb, 9> diverging = {{{33, 102, 172},
                                           {67, 147, 195},
                                           {146, 197, 222},
                                           {209, 229, 240},
                                           {255, 255, 255},
                                           {253, 219, 199},
                                           {244, 165, 130},
                                           {214, 96, 77},
                                           {178, 24, 43}}};

Rgb interpolate(std::span<const Rgb> stops, double t) {
  const double s = std::clamp(t, 0.0, 1.0) * static_cast<double>(stops.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(s), stops.size() - 2);
  const double f = s - static_cast<double>(k);
  const auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  const Rgb a = stops[k], b = stops[k + 1];
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace

ColorMap color_map_named(std::string_view name) {
  if (name == "viridis") return ColorMap::viridis;
  if (name == "diverging" || name == "bwr") return ColorMap::diverging;
  throw InputError("unknown colour map '" + std::string(name) + "' (viridis, diverging)");
}

Rgb map_color(ColorMap map, double t) {
  if (std::isnan(t)) return {128, 128, 128};
  return map == ColorMap::viridis ? interpolate(viridis, t) : interpolate(diverging, t);
}

}  // namespace tonerdem::plot
