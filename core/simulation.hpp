#pragma once
// The Simulation owns the state and drives the step pipeline:
//   integrate (first half), sync spheres, skin test -> neighbour rebuild if needed -> pair forces
//   -> pair sums, boundary contacts, body loads [, integrate (second half)] -> field loads ->
//   [integrate (second half)].
// The stages grouped by commas share one parallel region (each thread on its own bodies). Within
// run(), each step but the last also takes the next step's first stage (integrate, sync, skin
// test) into its last region, so that a step opens one region fewer.
// Results are bitwise independent of thread count, storage order and rebuild frequency
// (docs/ARCHITECTURE.md, "Determinism").
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/contact_store.hpp"
#include "core/field_physics.hpp"
#include "core/particle_store.hpp"
#include "kernels/neighbor_list.hpp"

namespace tonerdem {

struct RollerSpec {
  double cx = 0.0, cy = 0.0, radius = 0.0;
  double omega = 0.0;  ///< angular velocity [rad/s], counter-clockwise positive
  std::uint8_t material = 0;
  std::vector<double> profile;  ///< radial surface profile over one turn [m] (empty: smooth)
};

struct SimulationSetup {
  kernels::PeriodicBox box;
  std::vector<kernels::PlaneWall> walls;
  std::vector<RollerSpec> rollers;
  ContactLaws laws;
  double gx = 0.0, gy = 0.0;  ///< body acceleration [m/s^2]
  double dt = 0.0;
  kernels::Integrator integrator = kernels::Integrator::velocity_verlet;
  double skin = 0.0;      ///< Verlet skin [m]; rebuild when a sphere moved more than skin/2
  int rebuild_every = 0;  ///< additionally rebuild every N steps (0: displacement rule only)
  /// Bodies whose centre leaves [first, second] in x are removed (outflow); none if empty.
  std::optional<std::pair<double, double>> keep_x;
  /// Magnetic, electric and charge physics on the bodies; none: contacts and body force only.
  std::optional<FieldSetup> fields;
};

struct Diagnostics {
  double time = 0.0;
  double kinetic_energy = 0.0;  ///< translational + rotational [J]
  double elastic_energy = 0.0;  ///< stored in the normal and tangential springs [J]
  std::size_t bodies = 0;
  std::size_t pair_contacts = 0;
  std::size_t boundary_contacts = 0;
  double max_overlap = 0.0;  ///< [m]
};

class Simulation {
 public:
  /// Validates dt against the stability limit (throws InputError) and evaluates initial loads.
  Simulation(ParticleStore particles, SimulationSetup setup);

  /// One step, and the state is that of the step's end.
  void step();
  /// `steps` steps: bitwise the same as `steps` calls of step(), but each step but the last runs
  /// the next one's first stage (Verlet's first half, the sphere sync, the skin test) body by body
  /// behind its own last stage, without a parallel region of its own.
  void run(std::uint64_t steps);
  /// Inserts bodies between steps (inflow): `add(store)` appends bodies to the store; the new
  /// bodies start without contact history and feel loads from the next step on.
  template <class Add>
  void insert(Add&& add) {
    refresh_spheres();  // `add` may read the sphere columns (free space for new bodies)
    add(p_);
    after_insertion();
  }

  /// Changes the body acceleration from the next step on (a tilting table, a field switched on).
  void set_body_acceleration(double gx, double gy) {
    setup_.gx = gx;
    setup_.gy = gy;
  }

  double time() const { return static_cast<double>(step_) * setup_.dt; }
  std::uint64_t step_count() const { return step_; }
  std::uint64_t rebuild_count() const { return rebuilds_; }
  std::size_t body_count() const { return p_.body_count(); }
  /// Bodies removed by the outflow (keep_x) so far, the initial state's included.
  std::uint64_t removed_count() const { return removed_; }
  /// The particles, their sphere columns up to date (see spheres_stale_). Not to be called from
  /// several threads at once: the first call after a step may bring the sphere columns up to date.
  const ParticleStore& particles() const {
    refresh_spheres();
    return p_;
  }
  const ContactStore& contacts() const { return contacts_; }
  const SimulationSetup& setup() const { return setup_; }
  const FieldPhysics* fields() const { return fields_ ? &*fields_ : nullptr; }
  Diagnostics diagnostics() const;

  /// Everything that changes during a run (core/state_archive.hpp). A Simulation built from the
  /// same particles and setup and then given this state continues exactly as the original would.
  template <class Archive>
  void visit_state(Archive& a) {
    refresh_spheres();
    a.group("particles", [&] { p_.visit_state(a); });
    a.group("contacts", [&] { contacts_.visit_state(a); });
    a("x_at_build", x_at_build_);
    a("y_at_build", y_at_build_);
    a("step", step_);
    a("rebuilds", rebuilds_);
    a("removed", removed_);
    a("gx", setup_.gx);
    a("gy", setup_.gy);
    a.fields("roller_angles", rollers_, &kernels::Roller::angle);
    set_point_bodies();  // a restored store may have another shape
    material_ = kernels::shared_material(p_.spheres());
    mark_near_boundaries();  // from the restored build positions
  }

 private:
  void sync_spheres();
  /// Every body one sphere at its centre, sphere i of body i (the point-body kernels apply).
  bool all_point_bodies() const;
  /// Sets point_bodies_, alias_spheres_ and finish_behind_pairs_ from the store's shape and order.
  void set_point_bodies();
  /// The spheres as the kernels see them: with alias_spheres_, the world state of sphere i is
  /// read from the columns of body i (it sits at the body's centre), not from the sphere columns.
  kernels::SphereView sphere_view() const;
  /// Copies the body state into the sphere columns if the steps left them stale.
  void refresh_spheres() const;
  void after_insertion();
  /// Verlet's first half (when asked), the sphere sync (none with alias_spheres_) and the skin
  /// test in one pass: whether a sphere moved more than displacement_limit() since the last build.
  bool move_and_sync(bool verlet_first_half);
  /// move_and_sync for the bodies [begin, end) and their spheres: whether one of them moved too
  /// far.
  bool move_and_sync_range(bool verlet_first_half, std::size_t begin, std::size_t end);
  /// One step; with next_first_stage, the next step's move_and_sync runs inside its last region
  /// (its skin test kept in next_moved_).
  void advance(bool next_first_stage);
  /// The other reasons for a new list: the rebuild interval, a body past the outflow bounds.
  bool needs_rebuild() const;
  double displacement_limit() const;
  void rebuild();
  /// Sets near_boundary_ from the build positions (kernels::mark_near_boundaries).
  void mark_near_boundaries();
  /// Sets scatter_sums_ from the touching pairs of the present list.
  void choose_pair_sums();
  void remove_outflow();
  /// What follows the loads of a step for each body: nothing (the first loads), Verlet's second
  /// half, or the Newmark step.
  enum class Advance { none, verlet_kick, newmark };
  void compute_loads(double t_loads, double history_dt, Advance then, bool next_first_stage);
  void advance_range(Advance what, std::size_t begin, std::size_t end);

  ParticleStore p_;
  SimulationSetup setup_;
  ContactStore contacts_;
  std::vector<kernels::Roller> rollers_;
  std::optional<FieldPhysics> fields_;
  kernels::NeighborScratch scratch_;
  std::vector<double> x_at_build_, y_at_build_;
  std::uint64_t step_ = 0, rebuilds_ = 0, removed_ = 0;
  bool point_bodies_ = false;  ///< all_point_bodies(), kept with the store's shape
  /// Point bodies and no field physics: the steps read the body columns in place of the spheres'
  /// world state and leave the sphere columns stale, so that no step copies them (a streaming
  /// pass over 5 columns, ~7% of a hex2d step at 10^6 particles); refresh_spheres() brings them
  /// back.
  bool alias_spheres_ = false;
  mutable bool spheres_stale_ = false;
  /// Point bodies stored in ID order: each body is finished behind the pair loop
  /// (kernels::compute_pair_forces_then), not in a pass after it.
  bool finish_behind_pairs_ = false;
  /// The skin test of the next step's first stage when that ran at the end of the last step.
  std::optional<bool> next_moved_;
  bool scatter_sums_ = false;             ///< sum pair loads by scatter_pair_forces (few touching)
  std::optional<std::uint8_t> material_;  ///< kernels::shared_material, kept from the last rebuild
  /// Per sphere: whether it may reach a boundary before the next rebuild (set at each rebuild).
  std::vector<std::uint8_t> near_boundary_;
};

}  // namespace tonerdem
