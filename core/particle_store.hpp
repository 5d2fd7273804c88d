#pragma once
// Structure-of-arrays storage of rigid bodies (toner particles) and their spheres. Spheres of one
// body are contiguous. Kernels receive views (kernels/views.hpp), never this container.
#include <cstdint>
#include <vector>

#include "core/cluster_template.hpp"
#include "kernels/views.hpp"

namespace tonerdem {

enum class BodyIndex : std::uint32_t {};
enum class SphereIndex : std::uint32_t {};

/// Whether a store holds the bodies' field-state columns (charge to drum_exposed below, 65 B per
/// body). A run without field physics omits them: they stay empty.
enum class FieldColumns { carried, omitted };

class ParticleStore {
 public:
  explicit ParticleStore(FieldColumns field_columns = FieldColumns::carried)
      : field_columns_(field_columns) {}

  // Bodies: pose, velocity, loads, inertia (SI units).
  std::vector<double> x, y, theta, vx, vy, omega, fx, fy, torque, mass, inv_mass, inv_inertia;
  std::vector<std::uint32_t> first_sphere, sphere_count, body_id;
  std::vector<double> volume;  ///< sum of the sphere volumes (magnetization) [m^3]
  // Field state of the bodies (core/field_physics.hpp): charge and magnetic moment, and the
  // dipole field and force and the conducting-path resistance held between their updates. Empty
  // when the store omits them (FieldColumns).
  std::vector<double> charge, mag_x, mag_y, dipole_bx, dipole_by, dipole_fx, dipole_fy,
      path_resistance;
  std::vector<std::uint8_t> drum_exposed;  ///< faces the drum (screening), set with the paths
  // Spheres: world state (derived from the body), geometry, loads.
  std::vector<double> sx, sy, svx, svy, somega, radius, offset_x, offset_y, sfx, sfy, storque;
  std::vector<double> rel_x, rel_y;  ///< world-frame offset from the body centre (set with sx, sy)
  std::vector<std::uint32_t> sphere_id, owner;
  std::vector<std::uint8_t> material;

  bool carries_field_columns() const { return field_columns_ == FieldColumns::carried; }
  std::size_t body_count() const { return x.size(); }
  std::size_t sphere_total() const { return sx.size(); }

  /// Adds a body of template t with spheres of radius r, density rho, at pose (px, py, angle) and
  /// rest. IDs are assigned in order of addition. Returns its storage index.
  BodyIndex add_body(const ClusterTemplate& t, double r, double rho, std::uint8_t mat, double px,
                     double py, double angle);

  /// Reorders bodies (and their spheres): new body k is old body order[k]. Returns, for each new
  /// sphere index, its old index (to carry per-sphere data held elsewhere).
  std::vector<std::uint32_t> permute_bodies(const std::vector<std::uint32_t>& order);

  kernels::BodyView bodies();
  kernels::SphereView spheres() const;
  kernels::SphereKinematics kinematics();
  kernels::SphereForces sphere_forces();

  /// The whole store, column by column (core/state_archive.hpp).
  template <class Archive>
  void visit_state(Archive& a) {
    a.group("bodies", [&] {
      for_each_body_column(a);
      for_each_field_column(a);
    });
    a.group("spheres", [&] { for_each_sphere_column(a); });
    a("next_body_id", next_body_id_);
    a("next_sphere_id", next_sphere_id_);
  }

 private:
  /// f(name, column) for every per-body column.
  template <class F>
  void for_each_body_column(F&& f) {
    f("x", x), f("y", y), f("theta", theta), f("vx", vx), f("vy", vy), f("omega", omega);
    f("fx", fx), f("fy", fy), f("torque", torque), f("mass", mass), f("inv_mass", inv_mass);
    f("inv_inertia", inv_inertia), f("volume", volume);
    f("first_sphere", first_sphere), f("sphere_count", sphere_count), f("body_id", body_id);
  }
  /// f(name, column) for every field-state column (empty when omitted).
  template <class F>
  void for_each_field_column(F&& f) {
    f("charge", charge), f("mag_x", mag_x), f("mag_y", mag_y), f("dipole_bx", dipole_bx);
    f("dipole_by", dipole_by), f("dipole_fx", dipole_fx), f("dipole_fy", dipole_fy);
    f("path_resistance", path_resistance), f("drum_exposed", drum_exposed);
  }
  /// f(name, column) for every per-sphere column.
  template <class F>
  void for_each_sphere_column(F&& f) {
    f("x", sx), f("y", sy), f("vx", svx), f("vy", svy), f("omega", somega), f("radius", radius);
    f("offset_x", offset_x), f("offset_y", offset_y), f("fx", sfx), f("fy", sfy);
    f("torque", storque), f("rel_x", rel_x), f("rel_y", rel_y), f("sphere_id", sphere_id);
    f("owner", owner), f("material", material);
  }
  FieldColumns field_columns_;
  std::uint32_t next_body_id_ = 0, next_sphere_id_ = 0;
};

}  // namespace tonerdem
