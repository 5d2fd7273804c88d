#pragma once
// Linear spring-dashpot normal force with Cundall-Strack tangential spring (docs/PHYSICS.md §2).
//
//   F_n = max(0, k xi + gamma dxi/dt)          (paper eq. 3.5, no attractive dashpot force)
//   F_s = -k_s eta - gamma_s v_s,  eta = int v_s dt since first contact        (eq. 3.19-3.20)
//   |F_s| <= mu_s F_n; when exceeded, F_s = mu_d F_n (sliding) and eta = mu_s F_n / k_s
//   M = l F_s, l = R - xi/2 the distance to the contact point (middle of the overlap; eq. 3.21)
//
// Geometry: n is the unit normal from side a to side b, s = (-n_y, n_x). dv is the velocity of b's
// centre minus a's centre velocity (or the boundary's surface velocity), and the tangential slip is
// v_s = dv.s - (omega_a l_a + omega_b l_b) with the lever arms l to the contact point.
#include <cmath>

namespace tonerdem::kernels {

/// Constants of one material pair, precomputed at set-up.
struct ContactLaw {
  double k = 0.0;        ///< normal stiffness [N/m]
  double gamma = 0.0;    ///< normal damping [kg/s]
  double k_s = 0.0;      ///< tangential stiffness [N/m]
  double gamma_s = 0.0;  ///< tangential damping [kg/s]
  double mu_s = 0.0;     ///< static friction coefficient [-]
  double mu_d = 0.0;     ///< kinetic friction coefficient [-]
};

/// Force on side b along n and s (side a receives the opposite), normal force magnitude.
struct ContactForce {
  double f_n = 0.0;  ///< normal force magnitude (repulsive >= 0) [N]
  double f_s = 0.0;  ///< tangential force on b along s [N]
};

/// Evaluates the contact law and advances the tangential spring eta (in/out) by one step dt.
/// xi > 0 is the overlap, v_n = dv.n the separation rate, v_s the tangential slip.
inline ContactForce contact_force(const ContactLaw& law, double xi, double v_n, double v_s,
                                  double dt, double& eta) {
  ContactForce f;
  const double f_n = law.k * xi - law.gamma * v_n;
  f.f_n = f_n > 0.0 ? f_n : 0.0;
  eta += v_s * dt;
  double trial = -law.k_s * eta - law.gamma_s * v_s;
  const double cap = law.mu_s * f.f_n;
  if (std::fabs(trial) > cap) {
    const double dir = trial > 0.0 ? 1.0 : -1.0;
    trial = dir * law.mu_d * f.f_n;
    eta = law.k_s > 0.0 ? -dir * cap / law.k_s : 0.0;
  }
  f.f_s = trial;
  return f;
}

}  // namespace tonerdem::kernels
