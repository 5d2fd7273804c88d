#include "core/cluster_template.hpp"

#include <cmath>
#include <numbers>

namespace tonerdem {

ClusterTemplate ClusterTemplate::single() { return {{0.0}, {0.0}}; }

ClusterTemplate ClusterTemplate::dimer(double distance_ratio) {
  return {{-distance_ratio, distance_ratio}, {0.0, 0.0}};  // half of l = 2 r ratio, in units of r
}

ClusterTemplate ClusterTemplate::trimer(double distance_ratio) {
  const double rc = 2.0 * distance_ratio / std::sqrt(3.0);  // circumradius of side 2 ratio
  ClusterTemplate t;
  for (int k = 0; k < 3; ++k) {
    const double phi = std::numbers::pi / 2.0 + k * 2.0 * std::numbers::pi / 3.0;
    t.offset_x.push_back(rc * std::cos(phi));
    t.offset_y.push_back(rc * std::sin(phi));
  }
  return t;
}

ClusterTemplate ClusterTemplate::from_config(ClusterShape shape, double distance_ratio) {
  switch (shape) {
    case ClusterShape::single:
      return single();
    case ClusterShape::dimer:
      return dimer(distance_ratio);
    case ClusterShape::trimer:
      return trimer(distance_ratio);
  }
  return single();
}

RigidBodyMass cluster_mass(const ClusterTemplate& t, double radius, double density) {
  const double m = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
  RigidBodyMass out;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double d2 =
        (t.offset_x[k] * t.offset_x[k] + t.offset_y[k] * t.offset_y[k]) * radius * radius;
    out.mass += m;
    out.inertia += 0.4 * m * radius * radius + m * d2;
  }
  return out;
}

}  // namespace tonerdem
