#pragma once
// The induced moment of a toner particle and the magnet force on it (paper §5, eq. 5.19-5.22).
// Curves, defaults and their derivation: docs/physics-magnetic.md §3-4.
//
// The particle's moment is m = M(H) V_p B/|B| with H = |B|/mu0 (the applied field in air, B the
// magnet field plus the dipole fields of the other particles, eq. 5.17), V_p the particle volume.
// M(H) is an anhysteretic curve (the toner's coercivity, 5-9 kA/m, is small against the nip
// fields of ~100 kA/m) with initial slope chi and saturation M_s, either
//   linear_saturating:   M = min(chi H, M_s)
//   langevin:            M = M_s L(3 chi H / M_s),  L(x) = coth x - 1/x      (L(x) ~ x/3)
//   froehlich_kennelly:  M = chi M_s H / (M_s + chi H)
// (Langevin: the anhysteretic curve of non-interacting moments, e.g. Jiles, Introduction to
// Magnetism and Magnetic Materials; Froehlich-Kennelly: the empirical law of Froehlich (1881) and
// Kennelly (1891), a hyperbola in H). chi is the apparent susceptibility of the
// particle in the applied field: its own demagnetization is included (for a sphere of material
// susceptibility chi_t, chi = chi_t / (1 + chi_t / 3)).
#include <array>
#include <cstdint>

#include "kernels/magnetic/dipole.hpp"

namespace tonerdem::kernels::magnetic {

enum class MagnetizationLaw : std::uint8_t { linear_saturating, langevin, froehlich_kennelly };

/// The magnetization curve. Defaults: a toner with 40 wt% magnetite, density 1700 kg/m^3
/// (docs/physics-magnetic.md §4): M_s = 0.40 * 90 A m^2/kg * 1700 kg/m^3 = 61.2 kA/m, and the
/// Clausius-Mossotti susceptibility of a sphere holding the magnetite volume fraction
/// phi = 0.40 * 1700 / 5200 = 0.131 of highly permeable grains, chi = 3 phi = 0.39 -> 0.4.
struct MagnetizationParams {
  MagnetizationLaw law = MagnetizationLaw::langevin;
  double chi = 0.4;            ///< initial susceptibility dM/dH at H = 0 [-], > 0
  double saturation = 6.12e4;  ///< saturation magnetization M_s [A/m], > 0
};

/// Throws std::invalid_argument unless chi and M_s are positive and finite.
void validate_magnetization(const MagnetizationParams& p);

/// Langevin function L(x) = coth x - 1/x, odd. For |x| < 0.6 its Taylor series
/// L(x) = sum_{n=1}^{11} 2^{2n} B_{2n} x^{2n-1} / (2n)! = x/3 - x^3/45 + 2x^5/945 - ...
/// (B_k Bernoulli numbers; truncation below 1e-16 relative), avoiding the cancellation of the
/// closed form (relative error ~ 6 eps / x^2 there); the closed form above (error <= 4e-15).
double langevin(double x);

/// M(H) [A/m] for H >= 0 [A/m].
double magnetization(const MagnetizationParams& p, double h);

/// dM/dH [-] for H >= 0: chi at H = 0, falling to 0 at saturation (for linear_saturating: chi
/// below the knee H = M_s/chi, 0 above). Monotonic curves: never negative.
double magnetization_slope(const MagnetizationParams& p, double h);

/// The secant susceptibility M(H)/H [-], continuous at H = 0 where it equals chi.
double secant_susceptibility(const MagnetizationParams& p, double h);

/// Moment m [A m^2] of a particle of volume V_p [m^3] (the sum of its spheres' volumes) in the
/// field b [T]: m = (M(H)/H) V_p b/mu0 with H = |b|/mu0, i.e. M(H) V_p along b; exactly zero at
/// b = 0 (no division by |b|).
Vec2 magnetic_moment(const MagnetizationParams& p, Vec2 b, double volume);

/// Force [N] of the magnet on a moment m [A m^2] (eq. 5.16/5.19, with grad B constant over the
/// particle, eq. 5.21): F_i = sum_j m_j dB_i/dx_j = (m . grad) B_i. Equals grad(m . B) at fixed m
/// where curl B = 0 (outside the magnets, eq. 5.15). Inline: called for every body every step.
inline std::array<double, 2> magnet_force(Vec2 m, const FieldGradient& grad_b) {
  const Vec2 f = dipole_force(m, grad_b);  // the same (m . grad) B as for the dipole fields
  return {f.x, f.y};
}

}  // namespace tonerdem::kernels::magnetic
