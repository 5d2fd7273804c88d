#pragma once
// Point magnetic dipoles of the toner particles (paper eq. 5.23-5.24): 3-D dipole physics for
// moments and positions in the plane z = 0 of the 2-D model. Derivations and checks:
// docs/physics-fields.md §2.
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

/// Field [T] of dipole m [A m^2] at offset r = x - x_j [m], in 3-D (eq. 5.23):
///   B = mu0/(4 pi) (3 r (m.r)/|r|^5 - m/|r|^3).
Vec3 dipole_field_3d(const Vec3& m, const Vec3& r);

/// The same field at an offset in the plane (B_z = 0 there for in-plane m).
Vec2 dipole_field(Vec2 m, Vec2 r);

/// Gradient of the dipole field at an in-plane offset r != 0 (differentiating eq. 5.23):
///   dB_i/dr_k = 3 mu0/(4 pi |r|^5) (delta_ik (m.r) + r_i m_k + m_i r_k - 5 r_i r_k (m.r)/|r|^2),
/// symmetric (curl B = 0) and traceless (div B = 0); zz = 3 mu0 (m.r) / (4 pi |r|^5).
FieldGradient dipole_field_gradient(Vec2 m, Vec2 r);

/// Force (m . grad) B [N] on a dipole m [A m^2] in a field with gradient g (eq. 5.16, 5.19):
///   F_i = m_x dB_i/dx + m_y dB_i/dy.
Vec2 dipole_force(Vec2 m, const FieldGradient& g);

/// Force [N] on dipole m_i from dipole m_j, r = x_i - x_j != 0 (eq. 5.24 in closed form):
///   F = 3 mu0/(4 pi |r|^5) ((m_i.r) m_j + (m_j.r) m_i + (m_i.m_j) r - 5 (m_i.r)(m_j.r) r/|r|^2).
/// Odd in r and symmetric in (m_i, m_j), so F_ji = -F_ij (Newton's third law, central only for
/// special orientations: the pair also exerts torques m x B, not included here).
Vec2 dipole_pair_force(Vec2 m_i, Vec2 m_j, Vec2 r);

}  // namespace tonerdem::kernels::magnetic
