#pragma once
// Small geometric helpers shared by the scenario, field and recording code.
#include <cmath>

namespace tonerdem {

/// Surface gap between a sphere (centre x, y, radius r) and a cylinder it lies outside of
/// (centre cx, cy, radius R); negative when they overlap.
inline double gap_to_cylinder(double x, double y, double r, double cx, double cy, double R) {
  const double dx = x - cx, dy = y - cy;
  return std::sqrt(dx * dx + dy * dy) - R - r;
}

}  // namespace tonerdem
