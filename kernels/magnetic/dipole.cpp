#include "kernels/magnetic/dipole.hpp"

#include <cmath>

namespace tonerdem::kernels::magnetic {
namespace {

constexpr double kMu0Over4Pi = 1e-7;  // mu0 / (4 pi) [H/m], exact with the classical mu0

}  // namespace

Vec3 dipole_field_3d(const Vec3& m, const Vec3& r) {
  const double r2 = r.x * r.x + r.y * r.y + r.z * r.z;
  const double inv_r3 = 1.0 / (r2 * std::sqrt(r2));
  const double c = 3.0 * (m.x * r.x + m.y * r.y + m.z * r.z) / r2;
  return {kMu0Over4Pi * inv_r3 * (c * r.x - m.x), kMu0Over4Pi * inv_r3 * (c * r.y - m.y),
          kMu0Over4Pi * inv_r3 * (c * r.z - m.z)};
}

Vec2 dipole_field(Vec2 m, Vec2 r) {
  const Vec3 b = dipole_field_3d({m.x, m.y, 0.0}, {r.x, r.y, 0.0});
  return {b.x, b.y};
}

FieldGradient dipole_field_gradient(Vec2 m, Vec2 r) {
  const double r2 = r.x * r.x + r.y * r.y;
  const double k = 3.0 * kMu0Over4Pi / (r2 * r2 * std::sqrt(r2));  // 3 mu0 / (4 pi |r|^5)
  const double mr = m.x * r.x + m.y * r.y;
  const double w = 5.0 * mr / r2;
  return {k * (mr + 2.0 * r.x * m.x - w * r.x * r.x), k * (r.x * m.y + m.x * r.y - w * r.x * r.y),
          k * (r.y * m.x + m.y * r.x - w * r.y * r.x), k * (mr + 2.0 * r.y * m.y - w * r.y * r.y),
          k * mr};
}

Vec2 dipole_force(Vec2 m, const FieldGradient& g) {
  return {m.x * g.xx + m.y * g.xy, m.x * g.yx + m.y * g.yy};
}

Vec2 dipole_pair_force(Vec2 m_i, Vec2 m_j, Vec2 r) {
  const double r2 = r.x * r.x + r.y * r.y;
  const double k = 3.0 * kMu0Over4Pi / (r2 * r2 * std::sqrt(r2));
  const double mi_r = m_i.x * r.x + m_i.y * r.y;
  const double mj_r = m_j.x * r.x + m_j.y * r.y;
  const double c = m_i.x * m_j.x + m_i.y * m_j.y - 5.0 * mi_r * mj_r / r2;
  return {k * (mi_r * m_j.x + mj_r * m_i.x + c * r.x), k * (mi_r * m_j.y + mj_r * m_i.y + c * r.y)};
}

}  // namespace tonerdem::kernels::magnetic
