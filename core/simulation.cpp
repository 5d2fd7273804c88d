#include "core/simulation.hpp"

#include <algorithm>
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
  point_bodies_ = all_point_bodies();
  sync_spheres();
  rebuild();
  compute_loads(0.0, 0.0);  // a(0); no history increment for the initial evaluation
  choose_pair_sums();       // from the first list's touching pairs (rebuild had none to count)
}

void Simulation::step() {
  auto b = p_.bodies();
  const bool verlet = setup_.integrator == kernels::Integrator::velocity_verlet;
  if (verlet) kernels::verlet_kick_drift(b, setup_.dt, setup_.box);
  sync_spheres();
  if (needs_rebuild()) rebuild();
  // Loads at the new positions (Verlet, t_{n+1}) or at the current state (Newmark, t_n).
  const double t_loads = verlet ? time() + setup_.dt : time();
  for (kernels::Roller& r : rollers_) r.angle = r.omega * t_loads;
  compute_loads(t_loads, setup_.dt);
  b = p_.bodies();
  if (verlet)
    kernels::verlet_kick(b, setup_.dt);
  else
    kernels::newmark_advance(b, setup_.dt, setup_.box);
  ++step_;
}

void Simulation::after_insertion() {
  contacts_.append_spheres(p_.sphere_total());
  point_bodies_ = all_point_bodies();
  sync_spheres();
  rebuild();
}

void Simulation::sync_spheres() {
  if (point_bodies_)
    kernels::sync_point_spheres(p_.bodies(), p_.kinematics());
  else
    kernels::sync_spheres(p_.bodies(), p_.kinematics());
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
  // A pair within reach now was within skin at the last build if neither sphere moved more than
  // (skin - reach)/2 since.
  const double half = 0.5 * (setup_.skin - setup_.laws.max_reach());
  const double limit = half * half;
  const std::size_t n = p_.sphere_total();
  return kernels::parallel_any(n, [&](std::size_t i) {
    const double dx = setup_.box.dx(p_.sx[i] - x_at_build_[i]);
    const double dy = setup_.box.dy(p_.sy[i] - y_at_build_[i]);
    return dx * dx + dy * dy > limit;
  });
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
  kernels::find_pairs(p_.spheres(), setup_.box, setup_.skin, scratch_, pairs);
  contacts_.adopt_pairs(std::move(pairs), p_.sphere_total());
  x_at_build_ = p_.sx;
  y_at_build_ = p_.sy;
  material_ = kernels::shared_material(p_.spheres());
  ++rebuilds_;
}

void Simulation::choose_pair_sums() {
  // Both ways of summing the pair loads add in the same order (bitwise equal).
  scatter_sums_ = kernels::scatter_is_cheaper(contacts_.touching_pairs(), contacts_.pair_count());
}

void Simulation::compute_loads(double t_loads, double history_dt) {
  const kernels::SphereView s = p_.spheres();
  const kernels::ContactLawTable laws = setup_.laws.view();
  kernels::PairState ps = contacts_.pair_state();
  if (!scatter_sums_) ps.within = ps.within_count = nullptr;  // only the scatter reads them
  kernels::compute_pair_forces(s, setup_.box, laws, history_dt, ps, material_);
  const kernels::SphereForces f = p_.sphere_forces();
  if (scatter_sums_)
    kernels::scatter_pair_forces(s.n, ps, f);
  else
    kernels::gather_pair_forces(s.n, contacts_.incidence_offsets(), contacts_.incidence_entries(),
                                ps, f);
  if (!setup_.walls.empty() || !rollers_.empty())
    kernels::add_boundary_forces(s, setup_.walls.data(), static_cast<int>(setup_.walls.size()),
                                 rollers_.data(), static_cast<int>(rollers_.size()), laws,
                                 history_dt, contacts_.boundary_state(), f);
  if (point_bodies_)
    kernels::reduce_point_loads(p_.bodies(), f, setup_.gx, setup_.gy);
  else
    kernels::reduce_body_loads(p_.bodies(), p_.kinematics(), f, setup_.gx, setup_.gy);
  if (fields_) fields_->add_loads(p_, contacts_, setup_.box, t_loads, history_dt, step_);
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
      p_.spheres(), setup_.box, setup_.laws.view(), setup_.walls, rollers_);
  d.elastic_energy = ce.elastic;
  d.max_overlap = ce.max_overlap;
  d.pair_contacts = contacts_.touching_pairs();
  d.boundary_contacts = contacts_.touching_boundaries();
  return d;
}

}  // namespace tonerdem
