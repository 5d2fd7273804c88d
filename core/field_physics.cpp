#include "core/field_physics.hpp"

#include "core/geometry.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tonerdem {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
namespace mag = kernels::magnetic;

}  // namespace

double drum_attraction(const ElectricConfig& e, const kernels::SpherePlaneForceTable& table,
                       double r, double g, double dv) {
  if (!(g < e.range) || dv == 0.0) return 0.0;
  if (g <= 0.0)
    return e.bulk_force_factor * e.layer_permittivity * kernels::kEpsilon0 * e.footprint * r * r *
           dv * dv / (e.layer_thickness * e.layer_thickness);
  return table.force(r, g + e.layer_thickness / e.layer_permittivity, dv);
}

FieldPhysics::FieldPhysics(FieldSetup setup) : setup_(std::move(setup)) {
  if (setup_.magnet) mag::validate_magnetization(setup_.magnetization);
}

void FieldPhysics::add_loads(ParticleStore& p, const ContactStore& contacts,
                             const kernels::PeriodicBox& box, double t, double dt,
                             std::uint64_t step) {
  if (setup_.magnet) add_magnetic(p, box, step);
  if (setup_.electric) add_electric(p, contacts, box, t, dt, step);
}

void FieldPhysics::add_magnetic(ParticleStore& p, const kernels::PeriodicBox& box,
                                std::uint64_t step) {
  const std::size_t n = p.body_count();
  const mag::FieldMap& field = *setup_.magnet;
  // The moments m = M(|B|) V B/|B|, B = B_m + B_a (the others' field of the last update), and the
  // dipole field and force of the others (eq. 5.23-5.24) are refreshed every dipole_interval
  // steps and held in between: they change with the particles' motion relative to the field's
  // length scales (docs/physics-dipoles.md). The magnet's force (eq. 5.19, 5.21) uses the current
  // gradient every step.
  const bool refresh = step % setup_.dipole_interval == 0;
  kernels::parallel_chunks(n, [&](std::size_t begin, std::size_t end) {
    constexpr std::size_t block = 64;  // the field at a block of bodies at once (sample_each)
    mag::FieldSample at[block];
    for (std::size_t first = begin; first < end; first += block) {
      const std::size_t count = std::min(block, end - first);
      field.sample_each(count, p.x.data() + first, p.y.data() + first, at);
      for (std::size_t i = first; i < first + count; ++i) {
        const mag::FieldSample& s = at[i - first];
        if (refresh) {
          const mag::Vec2 b{s.b.x + p.dipole_bx[i], s.b.y + p.dipole_by[i]};
          const mag::Vec2 m = mag::magnetic_moment(setup_.magnetization, b, p.volume[i]);
          p.mag_x[i] = m.x;
          p.mag_y[i] = m.y;
        }
        const std::array<double, 2> f = mag::magnet_force({p.mag_x[i], p.mag_y[i]}, s.grad);
        p.fx[i] += f[0];
        p.fy[i] += f[1];
      }
    }
  });
  if (!setup_.dipoles) return;
  if (refresh)
    dipole_sum_.compute(n, p.body_id.data(), p.x.data(), p.y.data(), p.mag_x.data(), p.mag_y.data(),
                        box, setup_.dipole_cutoff, p.dipole_bx.data(), p.dipole_by.data(),
                        p.dipole_fx.data(), p.dipole_fy.data());
  kernels::parallel_for(n, [&](std::size_t i) {
    p.fx[i] += p.dipole_fx[i];
    p.fy[i] += p.dipole_fy[i];
  });
}

void FieldPhysics::update_paths(ParticleStore& p, const ContactStore& contacts,
                                const kernels::PeriodicBox& box) {
  const ElectricConfig& e = setup_.electric_params;
  edges_.clear();
  ground_.clear();
  // Conducting contacts are overlapping ones (an adhesive contact within its pull-off gap is
  // active mechanically but not a conductor).
  const auto& pairs = contacts.pairs();
  const auto& touching = contacts.pair_touching();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!touching[k]) continue;
    const std::uint32_t a = pairs[k].a, b = pairs[k].b;
    const double dx = box.dx(p.sx[b] - p.sx[a]), dy = box.dy(p.sy[b] - p.sy[a]);
    const double reach = p.radius[a] + p.radius[b];
    if (dx * dx + dy * dy < reach * reach) edges_.push_back({p.owner[a], p.owner[b], e.r_tt});
  }
  if (setup_.imaging_roller_boundary >= 0) {
    const std::uint8_t* on_roller = contacts.boundary_touching(setup_.imaging_roller_boundary);
    const std::vector<double>& overlap = contacts.boundary_overlap();
    for (std::size_t s = 0; s < p.sphere_total(); ++s)
      if (on_roller[s] && overlap[s] > 0.0) ground_.push_back({p.owner[s], e.r_ti});
  }
  kernels::least_resistance_to_ground(p.body_count(), p.body_id.data(), edges_, ground_,
                                      path_scratch_, paths_);
  p.path_resistance.assign(paths_.resistance.begin(), paths_.resistance.end());
}

void FieldPhysics::add_electric(ParticleStore& p, const ContactStore& contacts,
                                const kernels::PeriodicBox& box, double t, double dt,
                                std::uint64_t step) {
  const ElectricConfig& e = setup_.electric_params;
  const std::size_t n = p.body_count();
  if (n == 0) return;
  for (auto* v : {&gap_, &tangential_, &radius_, &capacitance_, &leak_, &delta_v_}) v->resize(n);
  nearest_.resize(n);
  // Each body's sphere nearest the drum surface: its gap, radius and tangential coordinate.
  kernels::parallel_for(n, [&](std::size_t i) {
    double best = inf;
    std::uint32_t near = p.first_sphere[i];
    for (std::uint32_t s = p.first_sphere[i]; s < p.first_sphere[i] + p.sphere_count[i]; ++s) {
      const double g = gap_to_cylinder(p.sx[s], p.sy[s], p.radius[s], setup_.drum_cx,
                                       setup_.drum_cy, setup_.drum_radius);
      if (g < best) {
        best = g;
        near = s;
      }
    }
    gap_[i] = best;
    nearest_[i] = near;
    radius_[i] = p.radius[near];
    tangential_[i] = p.sx[near];
  });
  // The conducting paths, and the screening (which particles face the drum), which changes on
  // the time scale of the paths. Both are serial and independent: on two threads they run at once.
  const bool path_step = step % static_cast<std::uint64_t>(e.path_interval) == 0;
  const bool screen_now = path_step || p.drum_exposed.size() != n;
  p.drum_exposed.resize(n);
  const auto screen = [&] {
    const double bin = 0.5 * *std::min_element(radius_.begin(), radius_.end());
    const double origin = *std::min_element(tangential_.begin(), tangential_.end());
    kernels::mark_exposed(n, tangential_.data(), gap_.data(), radius_.data(), p.body_id.data(),
                          {origin, bin, 0.0}, e.range, screening_, p.drum_exposed.data());
  };
  if (path_step)
    kernels::concurrently([&] { update_paths(p, contacts, box); }, screen);
  else if (screen_now)
    screen();
  kernels::parallel_for(n, [&](std::size_t i) {
    const bool touching = gap_[i] <= 0.0, exposed = p.drum_exposed[i] && gap_[i] < e.range;
    capacitance_[i] = exposed ? (touching ? e.c_ul : e.c_id) : 0.0;
    leak_[i] = touching && exposed ? e.r_ul : inf;
  });
  kernels::update_charges(n, p.path_resistance.data(), capacitance_.data(), leak_.data(),
                          drum_voltage(t), dt, p.charge.data(), delta_v_.data());
  // Force towards the drum: bulk form on touching particles, sphere-plane form within range.
  kernels::parallel_for(n, [&](std::size_t i) {
    if (capacitance_[i] == 0.0 || delta_v_[i] == 0.0) return;
    const double f = drum_attraction(e, sphere_plane_, radius_[i], gap_[i], delta_v_[i]);
    const std::uint32_t s = nearest_[i];
    const double ux = setup_.drum_cx - p.sx[s], uy = setup_.drum_cy - p.sy[s];
    const double inv = 1.0 / std::sqrt(ux * ux + uy * uy);
    const double fx = f * ux * inv, fy = f * uy * inv;
    p.fx[i] += fx;
    p.fy[i] += fy;
    p.torque[i] += (p.sx[s] - p.x[i]) * fy - (p.sy[s] - p.y[i]) * fx;  // applied at the sphere
  });
}

}  // namespace tonerdem
