#pragma once
// Contact law: linear spring-dashpot normal force, Cundall-Strack tangential spring and Hamaker
// adhesion (docs/PHYSICS.md §2).
//
//   F_rep = max(0, k xi + gamma dxi/dt)         (paper eq. 3.5; no attractive dashpot force)
//   F_adh = A R* / (12 d^2),  R* = R_a R_b / (R_a + R_b)  (eq. 4.1; R* = R for a wall)
//           d = max(gap, z0) (surface model) or d = centre distance (the paper's reading)
//           while gap = -xi < z_c (the pull-off distance); 0 beyond
//   F_n = F_rep - F_adh along n (force on b, repulsive positive)
//   F_s = -k_s eta - gamma_s v_s,  eta = int v_s dt since first contact        (eq. 3.19-3.20)
//   |F_s| <= mu_s N with N = F_rep + F_adh (adhesion loads the contact like an external force);
//   when exceeded F_s = mu_d N (sliding) and eta = mu_s N / k_s
//   M = l F_s, l = R - xi/2 the distance to the contact point (middle of the overlap; eq. 3.21)
//
// Geometry: n is the unit normal from side a to side b, s = (-n_y, n_x). dv is the velocity of b's
// centre minus a's centre velocity (or the boundary's surface velocity), and the tangential slip is
// v_s = dv.s - (omega_a l_a + omega_b l_b) with the lever arms l to the contact point.
#include <cmath>
#include <cstdint>

namespace tonerdem::kernels {

enum class AdhesionModel : std::uint8_t {
  none,             ///< no adhesion
  surface,          ///< Hamaker with the surface separation, d = max(gap, z0)
  centre_distance,  ///< eq. 4.1 as the paper uses it: d = distance between the centres
};

/// Constants of one material pair, precomputed at set-up.
struct ContactLaw {
  double k = 0.0;        ///< normal stiffness [N/m]
  double gamma = 0.0;    ///< normal damping [kg/s]
  double k_s = 0.0;      ///< tangential stiffness [N/m]
  double gamma_s = 0.0;  ///< tangential damping [kg/s]
  double mu_s = 0.0;     ///< static friction coefficient [-]
  double mu_d = 0.0;     ///< kinetic friction coefficient [-]
  AdhesionModel adhesion = AdhesionModel::none;
  double hamaker = 0.0;   ///< Hamaker constant A [J]
  double z0 = 0.0;        ///< minimum separation of the surface model [m]
  double pull_off = 0.0;  ///< gap z_c beyond which an adhesive contact ends [m]

  /// Largest gap at which the pair still interacts (0 without adhesion).
  double reach() const { return adhesion == AdhesionModel::none ? 0.0 : pull_off; }
};

/// Hamaker adhesion magnitude for overlap xi (gap = -xi), centre distance r, reduced radius R*.
inline double adhesion_force(const ContactLaw& law, double xi, double r, double r_star) {
  if (law.adhesion == AdhesionModel::none || -xi >= law.pull_off) return 0.0;
  double d = r;
  if (law.adhesion == AdhesionModel::surface) d = -xi > law.z0 ? -xi : law.z0;
  return law.hamaker * r_star / (12.0 * d * d);
}

/// Force on side b along n and s (side a receives the opposite).
struct ContactForce {
  double f_n = 0.0;  ///< net normal force F_rep - F_adh (repulsive positive) [N]
  double f_s = 0.0;  ///< tangential force on b along s [N]
};

/// Evaluates the contact law and advances the tangential spring eta (in/out) by one step dt.
/// xi is the overlap (negative: a gap within the adhesion reach), r the centre distance, r_star the
/// reduced radius, v_n = dv.n the separation rate, v_s the tangential slip.
inline ContactForce contact_force(const ContactLaw& law, double xi, double r, double r_star,
                                  double v_n, double v_s, double dt, double& eta) {
  const double f_el = xi > 0.0 ? law.k * xi - law.gamma * v_n : 0.0;
  const double f_rep = f_el > 0.0 ? f_el : 0.0;
  const double f_adh = adhesion_force(law, xi, r, r_star);
  const double load = f_rep + f_adh;
  eta += v_s * dt;
  double trial = -law.k_s * eta - law.gamma_s * v_s;
  const double cap = law.mu_s * load;
  if (std::fabs(trial) > cap) {
    const double dir = trial > 0.0 ? 1.0 : -1.0;
    trial = dir * law.mu_d * load;
    eta = law.k_s > 0.0 ? -dir * cap / law.k_s : 0.0;
  }
  return {f_rep - f_adh, trial};
}

}  // namespace tonerdem::kernels
