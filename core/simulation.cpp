#include "core/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/errors.hpp"
#include "kernels/contact_forces.hpp"
#include "kernels/integrators.hpp"
#include "kernels/parallel.hpp"
#include "kernels/reduce.hpp"

namespace tonerdem {

Simulation::Simulation(ParticleStore particles, SimulationSetup setup)
    : p_(std::move(particles)),
      setup_(std::move(setup)),
      contacts_(static_cast<int>(setup_.walls.size() + setup_.rollers.size())) {
  if (!(setup_.dt > 0.0)) throw InputError("time step must be positive");
  if (!(setup_.skin > setup_.laws.max_reach()))
    throw InputError("neighbour skin must be larger than the adhesion pull-off distance");
  setup_.laws.check_time_step(setup_.dt, setup_.integrator);
  if (setup_.fields && !p_.carries_field_columns())
    throw InputError("field physics needs a particle store that carries the field columns");
  for (const RollerSpec& r : setup_.rollers)
    rollers_.push_back({r.cx, r.cy, r.radius, r.omega, 0.0, r.profile.data(),
                        static_cast<int>(r.profile.size()), r.material});
  if (setup_.fields) fields_.emplace(*setup_.fields);
  contacts_.resize_spheres(p_.sphere_total());
  set_point_bodies();
  sync_spheres();
  rebuild();
  compute_loads(0.0, 0.0, Advance::none, false);  // a(0); no history increment at the first loads
  choose_pair_sums();  // from the first list's touching pairs (rebuild had none to count)
}

void Simulation::step() { advance(false); }

void Simulation::run(std::uint64_t steps) {
  for (std::uint64_t k = 0; k < steps; ++k) advance(k + 1 < steps);
}

void Simulation::advance(bool next_first_stage) {
  const bool verlet = setup_.integrator == kernels::Integrator::velocity_verlet;
  // The first stage ran at the end of the previous step when run() asked it to (next_moved_).
  const bool moved = next_moved_ ? *next_moved_ : move_and_sync(verlet);
  next_moved_.reset();
  if (moved || needs_rebuild()) rebuild();
  // Loads at the new positions (Verlet, t_{n+1}) or at the current state (Newmark, t_n).
  const double t_loads = verlet ? time() + setup_.dt : time();
  for (kernels::Roller& r : rollers_) r.angle = r.omega * t_loads;
  compute_loads(t_loads, setup_.dt, verlet ? Advance::verlet_kick : Advance::newmark,
                next_first_stage);
  ++step_;
}

bool Simulation::move_and_sync(bool verlet_first_half) {
  // One region: each thread's bodies take Verlet's first half, then their spheres are synced and
  // tested against the skin. A stage reads only what the one before wrote for the same bodies.
  if (alias_spheres_) spheres_stale_ = true;
  return kernels::parallel_chunks_any(p_.body_count(), [&](std::size_t begin, std::size_t end) {
    return move_and_sync_range(verlet_first_half, begin, end);
  });
}

bool Simulation::move_and_sync_range(bool verlet_first_half, std::size_t begin, std::size_t end) {
  const kernels::BodyView b = p_.bodies();
  const kernels::SphereKinematics s = p_.kinematics();
  const kernels::PeriodicBox box = setup_.box;
  const double limit = displacement_limit(), limit2 = limit * limit;
  const double *x0 = x_at_build_.data(), *y0 = y_at_build_.data();
  if (verlet_first_half) kernels::verlet_kick_drift_range(b, setup_.dt, box, begin, end);
  if (alias_spheres_) return kernels::moved_beyond(b.x, b.y, x0, y0, box, limit2, begin, end);
  if (point_bodies_)
    kernels::sync_point_spheres_range(b, s, begin, end);
  else
    kernels::sync_spheres_range(b, s, begin, end);
  const kernels::IndexRange own = kernels::spheres_of(b, p_.sphere_total(), begin, end);
  return kernels::moved_beyond(s.x, s.y, x0, y0, box, limit2, own.begin, own.end);
}

void Simulation::after_insertion() {
  contacts_.append_spheres(p_.sphere_total());
  set_point_bodies();
  sync_spheres();
  rebuild();
}

void Simulation::sync_spheres() {
  if (point_bodies_)
    kernels::sync_point_spheres(p_.bodies(), p_.kinematics());
  else
    kernels::sync_spheres(p_.bodies(), p_.kinematics());
  spheres_stale_ = false;
}

void Simulation::refresh_spheres() const {
  // Only the sphere columns change, which the steps would otherwise keep as a copy of the bodies.
  if (spheres_stale_) const_cast<Simulation*>(this)->sync_spheres();
}

void Simulation::set_point_bodies() {
  point_bodies_ = all_point_bodies();
  alias_spheres_ = point_bodies_ && !fields_;
  // With the spheres in ID order the key-sorted pair list is sorted by storage index too.
  finish_behind_pairs_ = point_bodies_ && std::is_sorted(p_.sphere_id.begin(), p_.sphere_id.end());
}

kernels::SphereView Simulation::sphere_view() const {
  kernels::SphereView v = p_.spheres();
  if (alias_spheres_) {
    v.x = p_.x.data();
    v.y = p_.y.data();
    v.vx = p_.vx.data();
    v.vy = p_.vy.data();
    v.omega = p_.omega.data();
  }
  return v;
}

bool Simulation::all_point_bodies() const {
  if (p_.sphere_total() != p_.body_count()) return false;  // each body has one sphere, in order
  for (std::size_t i = 0; i < p_.sphere_total(); ++i)
    if (p_.offset_x[i] != 0.0 || p_.offset_y[i] != 0.0) return false;
  return true;
}

bool Simulation::needs_rebuild() const {
  if (setup_.rebuild_every > 0 && step_ % static_cast<std::uint64_t>(setup_.rebuild_every) == 0)
    return true;
  if (setup_.keep_x) {
    const auto [lo, hi] = *setup_.keep_x;
    for (double xb : p_.x)
      if (xb < lo || xb > hi) return true;
  }
  return false;
}

double Simulation::displacement_limit() const {
  // A pair within reach now was within skin at the last build if neither sphere moved more than
  // (skin - reach)/2 since.
  return 0.5 * (setup_.skin - setup_.laws.max_reach());
}

void Simulation::remove_outflow() {
  if (!setup_.keep_x) return;
  const auto [lo, hi] = *setup_.keep_x;
  std::vector<std::uint32_t> keep;
  keep.reserve(p_.body_count());
  for (std::uint32_t b = 0; b < p_.body_count(); ++b)
    if (p_.x[b] >= lo && p_.x[b] <= hi) keep.push_back(b);
  if (keep.size() == p_.body_count()) return;
  removed_ += p_.body_count() - keep.size();
  contacts_.remap_spheres(p_.permute_bodies(keep));
}

void Simulation::rebuild() {
  remove_outflow();
  choose_pair_sums();  // from the list being replaced, once per rebuild
  std::vector<kernels::SpherePair> pairs;
  const kernels::SphereView s = sphere_view();
  kernels::find_pairs(s, setup_.box, setup_.skin, scratch_, pairs);
  contacts_.adopt_pairs(std::move(pairs), p_.sphere_total());
  x_at_build_.assign(s.x, s.x + s.n);
  y_at_build_.assign(s.y, s.y + s.n);
  material_ = kernels::shared_material(p_.spheres());
  mark_near_boundaries();
  ++rebuilds_;
}

void Simulation::mark_near_boundaries() {
  // No sphere moves farther than displacement_limit() < skin before the next rebuild.
  if (setup_.walls.empty() && rollers_.empty()) return;
  near_boundary_.resize(p_.sphere_total());
  kernels::mark_near_boundaries(
      sphere_view(), x_at_build_.data(), y_at_build_.data(), setup_.box, setup_.walls.data(),
      static_cast<int>(setup_.walls.size()), rollers_.data(), static_cast<int>(rollers_.size()),
      setup_.laws.view(), setup_.skin, contacts_.boundary_state(), near_boundary_.data());
}

void Simulation::choose_pair_sums() {
  // Both ways of summing the pair loads add in the same order (bitwise equal).
  scatter_sums_ = kernels::scatter_is_cheaper(contacts_.touching_pairs(), contacts_.pair_count());
}

void Simulation::compute_loads(double t_loads, double history_dt, Advance then,
                               bool next_first_stage) {
  const kernels::SphereView s = sphere_view();
  const kernels::ContactLawTable laws = setup_.laws.view();
  kernels::PairState ps = contacts_.pair_state();
  if (!scatter_sums_) ps.within = ps.within_count = nullptr;  // only the scatter reads them
  // The stages after the pair loop, for a range of bodies and their spheres: the pair loads'
  // sums, the boundary contacts, the reduction to the bodies and, when no field physics follows,
  // the body's advance (and the next step's first stage). Each reads only what the earlier ones
  // wrote for the same bodies.
  const kernels::BodyView b = p_.bodies();
  const kernels::SphereKinematics k = p_.kinematics();
  const kernels::SphereForces f = p_.sphere_forces();
  kernels::BoundaryState bs = contacts_.boundary_state();
  bs.near = near_boundary_.data();
  const std::uint32_t *offsets = contacts_.incidence_offsets(),
                      *entries = contacts_.incidence_entries();
  const kernels::PlaneWall* walls = setup_.walls.data();
  const kernels::Roller* rollers = rollers_.data();
  const int n_walls = static_cast<int>(setup_.walls.size());
  const int n_rollers = static_cast<int>(rollers_.size());
  const double gx = setup_.gx, gy = setup_.gy;
  const bool scatter = scatter_sums_, points = point_bodies_;
  // The next step's first stage behind this step's last one, body by body (the same arithmetic as
  // in a region of its own); the skin tests of the threads' shares combined.
  std::atomic<bool> moved{false};
  const bool verlet = setup_.integrator == kernels::Integrator::velocity_verlet;
  const auto advance_then_next = [&](Advance what, std::size_t begin, std::size_t end) {
    advance_range(what, begin, end);
    if (next_first_stage && move_and_sync_range(verlet, begin, end))
      moved.store(true, std::memory_order_relaxed);
  };
  const auto finish = [&](std::size_t begin, std::size_t end) {
    const kernels::IndexRange own = kernels::spheres_of(b, s.n, begin, end);
    if (scatter)
      kernels::scatter_pair_forces_range(ps, f, s.n, own.begin, own.end);
    else
      kernels::gather_pair_forces_range(offsets, entries, ps, f, own.begin, own.end);
    if (n_walls + n_rollers > 0)
      kernels::add_boundary_forces_range(s, walls, n_walls, rollers, n_rollers, laws, history_dt,
                                         bs, f, own.begin, own.end);
    if (points)
      kernels::reduce_point_loads_range(b, f, gx, gy, begin, end);
    else
      kernels::reduce_body_loads_range(b, k, f, gx, gy, begin, end);
    if (!fields_) advance_then_next(then, begin, end);  // with fields: after the field loads
  };
  if (finish_behind_pairs_ && !scatter) {
    // Body i is sphere i: each is finished behind the pair loop, as soon as all its pairs are.
    kernels::compute_pair_forces_then(s, setup_.box, laws, history_dt, ps, material_, offsets,
                                      entries, finish);
  } else {
    kernels::compute_pair_forces(s, setup_.box, laws, history_dt, ps, material_);
    kernels::parallel_chunks(b.n, finish);
  }
  if (fields_) {
    fields_->add_loads(p_, contacts_, setup_.box, t_loads, history_dt, step_);
    if (then != Advance::none || next_first_stage)
      kernels::parallel_chunks(
          b.n, [&](std::size_t begin, std::size_t end) { advance_then_next(then, begin, end); });
  }
  if (next_first_stage) {
    next_moved_ = moved.load(std::memory_order_relaxed);
    if (alias_spheres_) spheres_stale_ = true;
  }
}

void Simulation::advance_range(Advance what, std::size_t begin, std::size_t end) {
  switch (what) {
    case Advance::none:
      return;
    case Advance::verlet_kick:
      kernels::verlet_kick_range(p_.bodies(), setup_.dt, begin, end);
      return;
    case Advance::newmark:
      kernels::newmark_advance_range(p_.bodies(), setup_.dt, setup_.box, begin, end);
      return;
  }
}

Diagnostics Simulation::diagnostics() const {
  Diagnostics d;
  d.time = time();
  d.bodies = p_.body_count();
  d.kinetic_energy = kernels::deterministic_sum(p_.body_count(), [this](std::size_t i) {
    const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i];
    return 0.5 * p_.mass[i] * v2 + 0.5 * p_.omega[i] * p_.omega[i] / p_.inv_inertia[i];
  });
  const kernels::ContactEnergy ce = contacts_.contact_energy(
      sphere_view(), setup_.box, setup_.laws.view(), setup_.walls, rollers_);
  d.elastic_energy = ce.elastic;
  d.max_overlap = ce.max_overlap;
  d.pair_contacts = contacts_.touching_pairs();
  d.boundary_contacts = contacts_.touching_boundaries();
  return d;
}

}  // namespace tonerdem
