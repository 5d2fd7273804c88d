#pragma once
// Clustered toner particles: n spheres at fixed centre distances (paper eq. 2.1), integrated as
// one rigid body. A template gives the sphere offsets from the centre of mass in units of the
// sphere radius; all spheres of one particle share one radius.
#include <vector>

#include "core/config.hpp"

namespace tonerdem {

struct ClusterTemplate {
  std::vector<double> offset_x, offset_y;  ///< body-frame offsets / sphere radius [-]

  std::size_t size() const { return offset_x.size(); }
  static ClusterTemplate single();
  /// Two spheres at centre distance l = 2 r * distance_ratio.
  static ClusterTemplate dimer(double distance_ratio);
  /// Three spheres on an equilateral triangle of side l = 2 r * distance_ratio.
  static ClusterTemplate trimer(double distance_ratio);
  static ClusterTemplate from_config(ClusterShape shape, double distance_ratio);
};

/// Mass and moment of inertia about the centre of mass of a template of spheres of radius r and
/// density rho: m = n 4/3 pi r^3 rho, I = sum (2/5 m_i r^2 + m_i |o_i|^2) (overlaps counted twice,
/// as the model's spheres are kinematic, not a volume).
struct RigidBodyMass {
  double mass = 0.0, inertia = 0.0;
};
RigidBodyMass cluster_mass(const ClusterTemplate& t, double radius, double density);

}  // namespace tonerdem
