#pragma once
// Normal spring-dashpot constants from a measured restitution e_n and contact duration t_n, for the
// contact end the engine's force law produces: the contact ends when F_n = k xi + gamma dxi/dt
// returns to 0 (no attractive dashpot force), i.e. before the overlap xi returns to 0.
// Derivation and checks: docs/PHYSICS.md §2.2 (the paper's eq. 3.16 is wrong, see DESIGN.md).
namespace tonerdem::kernels {

struct NormalConstants {
  double k = 0.0;      ///< stiffness [N/m]
  double gamma = 0.0;  ///< damping coefficient [kg/s]
};

struct CollisionOutcome {
  double restitution = 0.0;   ///< e_n = separation speed / approach speed
  double contact_time = 0.0;  ///< time during which F_n > 0 [s]
};

/// Inverse problem: k, gamma giving e_n in (0, 1] and t_n > 0 for reduced mass m_eff > 0.
NormalConstants calibrate_normal(double restitution, double contact_time, double m_eff);

/// Forward problem: e_n and t_n of a binary collision with constants k, gamma, reduced mass m_eff.
CollisionOutcome predict_collision(double k, double gamma, double m_eff);

}  // namespace tonerdem::kernels
