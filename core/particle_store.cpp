#include "core/particle_store.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

namespace tonerdem {

BodyIndex ParticleStore::add_body(const ClusterTemplate& t, double r, double rho, std::uint8_t mat,
                                  double px, double py, double angle) {
  const RigidBodyMass m = cluster_mass(t, r, rho);
  const auto b = static_cast<std::uint32_t>(body_count());
  x.push_back(px);
  y.push_back(py);
  theta.push_back(angle);
  for (auto* c : {&vx, &vy, &omega, &fx, &fy, &torque}) c->push_back(0.0);
  mass.push_back(m.mass);
  inv_mass.push_back(1.0 / m.mass);
  inv_inertia.push_back(1.0 / m.inertia);
  volume.push_back(m.mass / rho);
  if (carries_field_columns()) {
    for (auto* c : {&charge, &mag_x, &mag_y, &dipole_bx, &dipole_by, &dipole_fx, &dipole_fy})
      c->push_back(0.0);
    path_resistance.push_back(std::numeric_limits<double>::infinity());
    drum_exposed.push_back(0);
  }
  first_sphere.push_back(static_cast<std::uint32_t>(sphere_total()));
  sphere_count.push_back(static_cast<std::uint32_t>(t.size()));
  body_id.push_back(next_body_id_++);
  const double c = std::cos(angle), s = std::sin(angle);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double ox = t.offset_x[k] * r, oy = t.offset_y[k] * r;
    offset_x.push_back(ox);
    offset_y.push_back(oy);
    rel_x.push_back(c * ox - s * oy);
    rel_y.push_back(s * ox + c * oy);
    sx.push_back(px + c * ox - s * oy);
    sy.push_back(py + s * ox + c * oy);
    for (auto* col : {&svx, &svy, &somega, &sfx, &sfy, &storque}) col->push_back(0.0);
    radius.push_back(r);
    sphere_id.push_back(next_sphere_id_++);
    owner.push_back(b);
    material.push_back(mat);
  }
  return BodyIndex{b};
}

std::vector<std::uint32_t> ParticleStore::permute_bodies(const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> sphere_order;
  sphere_order.reserve(sphere_total());
  for (std::uint32_t b : order)
    for (std::uint32_t k = 0; k < sphere_count[b]; ++k) sphere_order.push_back(first_sphere[b] + k);
  const auto gather = [](auto& col, const std::vector<std::uint32_t>& idx) {
    std::remove_reference_t<decltype(col)> out(idx.size());  // no copy of the old column
    for (std::size_t i = 0; i < idx.size(); ++i) out[i] = col[idx[i]];
    col.swap(out);
  };
  for_each_body_column([&](const char*, auto& col) { gather(col, order); });
  if (carries_field_columns())
    for_each_field_column([&](const char*, auto& col) { gather(col, order); });
  for_each_sphere_column([&](const char*, auto& col) { gather(col, sphere_order); });
  std::uint32_t next = 0;
  for (std::size_t b = 0; b < order.size(); ++b) {
    first_sphere[b] = next;
    for (std::uint32_t k = 0; k < sphere_count[b]; ++k)
      owner[next + k] = static_cast<std::uint32_t>(b);
    next += sphere_count[b];
  }
  return sphere_order;
}

kernels::BodyView ParticleStore::bodies() {
  return {
      body_count(), x.data(),        y.data(),           theta.data(),        vx.data(),
      vy.data(),    omega.data(),    fx.data(),          fy.data(),           torque.data(),
      mass.data(),  inv_mass.data(), inv_inertia.data(), first_sphere.data(), sphere_count.data()};
}

kernels::SphereView ParticleStore::spheres() const {
  return {sphere_total(), sx.data(),     sy.data(),        svx.data(),   svy.data(),
          somega.data(),  radius.data(), sphere_id.data(), owner.data(), material.data()};
}

kernels::SphereKinematics ParticleStore::kinematics() {
  return {offset_x.data(), offset_y.data(), rel_x.data(), rel_y.data(), sx.data(),
          sy.data(),       svx.data(),      svy.data(),   somega.data()};
}

kernels::SphereForces ParticleStore::sphere_forces() {
  return {sfx.data(), sfy.data(), storque.data()};
}

}  // namespace tonerdem
