#pragma once
// Point magnetic dipoles of the toner particles (paper eq. 5.23-5.24): 3-D dipole physics for
// moments and positions in the plane z = 0 of the 2-D model. Derivations and checks:
// docs/physics-fields.md §2.
#include <cmath>
#include <numbers>

namespace tonerdem::kernels::magnetic {

/// Vacuum permeability [H/m], the classical SI value 4 pi 1e-7 exactly. CODATA 2018 (after the
/// 2019 SI redefinition) gives 1.25663706212e-6, larger by 5.4e-10 relative: far below every
/// other uncertainty of the model.
inline constexpr double kMu0 = 4.0e-7 * std::numbers::pi;

/// In-plane vector (x, y); the z component is zero.
struct Vec2 {
  double x = 0.0, y = 0.0;
};

/// 3-D vector, for the field off the plane (checks of div B and curl B).
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

/// Gradient dB_i/dx_j of a field at a point of the plane z = 0, named ij (xy = dBx/dy). For
/// in-plane sources (dipoles with m_z = 0, z-invariant magnets) B_z and its in-plane derivatives
/// vanish in the plane and dB_x/dz = dB_y/dz = 0 by the mirror symmetry z -> -z, so xx, xy, yx, yy
/// and zz are the only non-zero components; div B = xx + yy + zz = 0. zz is not zero for a point
/// dipole (the in-plane divergence xx + yy of its field is -zz), and zero for the 2-D magnets.
struct FieldGradient {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0, zz = 0.0;  ///< [T/m]
};

// Definitions are inline: the dipole sums evaluate them ~10^8 times per second.

inline constexpr double kDipolePrefactor =
    1e-7;  ///< mu0 / (4 pi) [H/m], exact with the classical mu0

/// Field [T] of dipole m [A m^2] at offset r = x - x_j [m], in 3-D (eq. 5.23):
///   B = mu0/(4 pi) (3 r (m.r)/|r|^5 - m/|r|^3).
inline Vec3 dipole_field_3d(const Vec3& m, const Vec3& r) {
  const double r2 = r.x * r.x + r.y * r.y + r.z * r.z;
  const double inv_r3 = 1.0 / (r2 * std::sqrt(r2));
  const double c = 3.0 * (m.x * r.x + m.y * r.y + m.z * r.z) / r2;
  return {kDipolePrefactor * inv_r3 * (c * r.x - m.x), kDipolePrefactor * inv_r3 * (c * r.y - m.y),
          kDipolePrefactor * inv_r3 * (c * r.z - m.z)};
}

/// The same field at an offset in the plane (B_z = 0 there for in-plane m).
inline Vec2 dipole_field(Vec2 m, Vec2 r) {
  const Vec3 b = dipole_field_3d({m.x, m.y, 0.0}, {r.x, r.y, 0.0});
  return {b.x, b.y};
}

/// Gradient of the dipole field at an in-plane offset r != 0 (differentiating eq. 5.23):
///   dB_i/dr_k = 3 mu0/(4 pi |r|^5) (delta_ik (m.r) + r_i m_k + m_i r_k - 5 r_i r_k (m.r)/|r|^2),
/// symmetric (curl B = 0) and traceless (div B = 0); zz = 3 mu0 (m.r) / (4 pi |r|^5).
inline FieldGradient dipole_field_gradient(Vec2 m, Vec2 r) {
  const double r2 = r.x * r.x + r.y * r.y;
  const double k = 3.0 * kDipolePrefactor / (r2 * r2 * std::sqrt(r2));  // 3 mu0 / (4 pi |r|^5)
  const double mr = m.x * r.x + m.y * r.y;
  const double w = 5.0 * mr / r2;
  return {k * (mr + 2.0 * r.x * m.x - w * r.x * r.x), k * (r.x * m.y + m.x * r.y - w * r.x * r.y),
          k * (r.y * m.x + m.y * r.x - w * r.y * r.x), k * (mr + 2.0 * r.y * m.y - w * r.y * r.y),
          k * mr};
}

/// Force (m . grad) B [N] on a dipole m [A m^2] in a field with gradient g (eq. 5.16, 5.19):
///   F_i = m_x dB_i/dx + m_y dB_i/dy.
inline Vec2 dipole_force(Vec2 m, const FieldGradient& g) {
  return {m.x * g.xx + m.y * g.xy, m.x * g.yx + m.y * g.yy};
}

/// Force [N] on dipole m_i from dipole m_j, r = x_i - x_j != 0 (eq. 5.24 in closed form):
///   F = 3 mu0/(4 pi |r|^5) ((m_i.r) m_j + (m_j.r) m_i + (m_i.m_j) r - 5 (m_i.r)(m_j.r) r/|r|^2).
/// Odd in r and symmetric in (m_i, m_j), so F_ji = -F_ij (Newton's third law, central only for
/// special orientations: the pair also exerts torques m x B, not included here).
inline Vec2 dipole_pair_force(Vec2 m_i, Vec2 m_j, Vec2 r) {
  const double r2 = r.x * r.x + r.y * r.y;
  const double k = 3.0 * kDipolePrefactor / (r2 * r2 * std::sqrt(r2));
  const double mi_r = m_i.x * r.x + m_i.y * r.y;
  const double mj_r = m_j.x * r.x + m_j.y * r.y;
  const double c = m_i.x * m_j.x + m_i.y * m_j.y - 5.0 * mi_r * mj_r / r2;
  return {k * (mi_r * m_j.x + mj_r * m_i.x + c * r.x), k * (mi_r * m_j.y + mj_r * m_i.y + c * r.y)};
}

}  // namespace tonerdem::kernels::magnetic
