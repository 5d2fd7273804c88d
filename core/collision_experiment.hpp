#pragma once
// A binary head-on collision run through the full engine (store, neighbour list, contact kernel,
// integrator): two identical spheres, or one sphere against a fixed plane wall. Measures the
// restitution and the duration of the contact force, to check the calibration of k and gamma.
#include <optional>

#include "core/config.hpp"

namespace tonerdem {

struct CollisionRequest {
  double restitution = 0.5;    ///< requested e_n
  double contact_time = 1e-7;  ///< requested t_n [s]
  double radius = 4e-6;        ///< [m]
  double density = 1700.0;     ///< [kg/m^3]
  double speed = 0.1;          ///< approach speed (relative normal velocity) [m/s]
  bool wall = false;           ///< sphere on a fixed plane wall instead of two spheres
  IntegratorKind integrator = IntegratorKind::velocity_verlet;
  std::optional<double> dt;  ///< default: t_n/500 (Verlet), t_n/5000 (Newmark), at most limit/2
};

struct CollisionResult {
  double e_n_measured = 0.0;  ///< separation over approach normal speed, after separation
  double t_n_measured = 0.0;  ///< time during which F_n > 0 [s] (zero crossings interpolated)
  double k = 0.0, gamma = 0.0, dt = 0.0, dt_limit = 0.0, m_eff = 0.0;
  long steps = 0;
};

/// Throws InputError for a dt at or above the stability limit or non-physical inputs.
CollisionResult run_collision(const CollisionRequest& request);

}  // namespace tonerdem
