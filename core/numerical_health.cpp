#include "core/numerical_health.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/errors.hpp"
#include "kernels/stability.hpp"

namespace tonerdem {

namespace {

/// printf into a std::string.
[[gnu::format(printf, 1, 2)]] std::string format(const char* fmt, ...) {
  std::va_list args;
  va_start(args, fmt);
  std::va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::string s(static_cast<std::size_t>(std::max(n, 0)), '\0');
  std::vsnprintf(s.data(), s.size() + 1, fmt, args);
  va_end(args);
  return s;
}

const char* material_name(std::uint8_t m) {
  switch (m) {
    case toner:
      return "toner";
    case imaging_roller:
      return "imaging roller";
    case drum:
      return "DI-drum";
    case wall:
      return "wall";
    default:
      return "unknown material";
  }
}

/// The configuration table of the contact law of a material pair, if it has one.
const char* contact_table(std::uint8_t a, std::uint8_t b) {
  if (a > b) std::swap(a, b);
  if (a != toner) return nullptr;
  if (b == toner) return "[contact.toner_toner]";
  if (b == imaging_roller) return "[contact.toner_imaging_roller]";
  if (b == drum) return "[contact.toner_drum]";
  return nullptr;
}

/// Mass of sphere s (the density of its body times the sphere's volume), the mass the contact
/// laws' stability check uses.
double sphere_mass(const ParticleStore& p, std::size_t s) {
  const std::uint32_t b = p.owner[s];
  const double rho = p.mass[b] / p.volume[b];
  return rho * 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[s], 3);
}

/// The integrator's stability limit of one contact: its normal and tangential modes (as
/// ContactLaws::check_time_step, with the reduced mass of this contact).
struct ContactLimit {
  double limit = std::numeric_limits<double>::infinity();  ///< [s], exclusive
  std::string what;  ///< "the toner-toner contact (k = ..., gamma = ..., reduced mass ...)"
  std::uint8_t a = 0, b = 0;
};

ContactLimit contact_limit(const Simulation& sim, std::uint8_t a, std::uint8_t b, double m) {
  const kernels::Integrator integ = sim.setup().integrator;
  const kernels::ContactLaw& l = sim.setup().laws.law(a, b);
  ContactLimit c;
  c.a = a;
  c.b = b;
  if (!(l.k > 0.0)) return c;  // no law between these materials
  c.limit = kernels::stability_limit(integ, l.k, l.gamma, m);
  if (integ == kernels::Integrator::velocity_verlet || l.gamma_s > 0.0)
    c.limit = std::min(c.limit, kernels::stability_limit(integ, l.k_s, l.gamma_s, 2.0 / 7.0 * m));
  c.what = format("the %s-%s contact (k = %.3g N/m, gamma = %.3g kg/s, reduced mass %.3g kg)",
                  material_name(a), material_name(b), l.k, l.gamma, m);
  return c;
}

/// The most limiting contact body `i` can be in: with a body of its own material (an equal
/// partner) or with any wall or roller, for its smallest sphere.
ContactLimit body_limit(const Simulation& sim, std::size_t i) {
  const ParticleStore& p = sim.particles();
  const std::size_t first = p.first_sphere[i];
  std::size_t smallest = first;
  for (std::size_t s = first; s < first + p.sphere_count[i]; ++s)
    if (p.radius[s] < p.radius[smallest]) smallest = s;
  const double m = sphere_mass(p, smallest);
  const std::uint8_t mat = p.material[smallest];
  ContactLimit best = contact_limit(sim, mat, mat, 0.5 * m);
  const auto consider = [&](std::uint8_t boundary) {
    ContactLimit c = contact_limit(sim, mat, boundary, m);
    if (c.limit < best.limit) best = std::move(c);
  };
  for (const kernels::PlaneWall& w : sim.setup().walls) consider(w.material);
  for (const RollerSpec& r : sim.setup().rollers) consider(r.material);
  return best;
}

/// "the time step: ..." when dt is at or above the contact's limit, else empty.
std::string time_step_cause(const Simulation& sim, const ContactLimit& c) {
  const double dt = sim.setup().dt;
  if (c.what.empty() || dt < c.limit) return "";
  const kernels::Integrator integ = sim.setup().integrator;
  return format(
      "the time step: simulation.dt = %.3g s is %.3g times the %s stability limit %.3g s of %s "
      "(the contact laws were checked at the start against %.3g s, with the smallest reduced mass "
      "they were given); reduce simulation.dt below %.3g s",
      dt, dt / c.limit, integrator_name(integ), c.limit, c.what.c_str(),
      sim.setup().laws.stability_limit(integ), c.limit);
}

/// "dt = ... s is ... of the stability limit ... s of <contact>"
std::string dt_ratio(const Simulation& sim, const ContactLimit& c) {
  const double dt = sim.setup().dt;
  if (c.what.empty()) return format("simulation.dt = %.3g s", dt);
  return format("simulation.dt = %.3g s is %.2g of the %s stability limit %.3g s of %s", dt,
                dt / c.limit, integrator_name(sim.setup().integrator), c.limit, c.what.c_str());
}

[[noreturn]] void fault(const Simulation& sim, std::uint32_t body_id, const std::string& what,
                        const std::string& cause) {
  throw NumericalFault(format("at step %llu, t = %.6g s: body %u %s; likely cause: %s",
                              static_cast<unsigned long long>(sim.step_count()), sim.time(),
                              body_id, what.c_str(), cause.c_str()),
                       sim.step_count(), sim.time(), static_cast<std::int64_t>(body_id));
}

bool finite(double v) { return std::isfinite(v); }

/// The non-finite state of body i in words ("a non-finite velocity (vx = nan, ...)"), or empty.
std::string non_finite_state(const ParticleStore& p, std::size_t i, bool& state_finite) {
  std::string s;
  const auto group = [&](const char* name, std::initializer_list<std::pair<const char*, double>> v,
                         bool state) {
    bool bad = false;
    for (const auto& [n, x] : v) bad = bad || !finite(x);
    if (!bad) return;
    if (state) state_finite = false;
    s += format("%sa non-finite %s (", s.empty() ? "" : ", ", name);
    bool first = true;
    for (const auto& [n, x] : v) {
      s += format("%s%s = %.3g", first ? "" : ", ", n, x);
      first = false;
    }
    s += ")";
  };
  group("position", {{"x", p.x[i]}, {"y", p.y[i]}, {"theta", p.theta[i]}}, true);
  group("velocity", {{"vx", p.vx[i]}, {"vy", p.vy[i]}, {"omega", p.omega[i]}}, true);
  group("load", {{"fx", p.fx[i]}, {"fy", p.fy[i]}, {"torque", p.torque[i]}}, false);
  if (i < p.charge.size()) group("charge", {{"q", p.charge[i]}}, true);
  return s;
}

void check_finite(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  std::size_t count = 0, worst = 0;
  for (std::size_t i = 0; i < p.body_count(); ++i) {
    bool ok = finite(p.x[i]) && finite(p.y[i]) && finite(p.theta[i]) && finite(p.vx[i]) &&
              finite(p.vy[i]) && finite(p.omega[i]) && finite(p.fx[i]) && finite(p.fy[i]) &&
              finite(p.torque[i]);
    if (i < p.charge.size()) ok = ok && finite(p.charge[i]);
    if (ok) continue;
    if (count == 0 || p.body_id[i] < p.body_id[worst]) worst = i;
    ++count;
  }
  if (count == 0) return;
  bool state_finite = true;
  std::string what = "has " + non_finite_state(p, worst, state_finite);
  if (count > 1)
    what += format(" (%zu bodies have non-finite values; this is the lowest ID)", count);
  const ContactLimit c = body_limit(sim, worst);
  std::string cause = time_step_cause(sim, c);
  if (cause.empty() && state_finite)
    cause = format(
        "a load that overflowed with a finite state: a force law beyond its range (contact "
        "stiffness, magnet, dipole or electric forces); %s",
        dt_ratio(sim, c).c_str());
  else if (cause.empty())
    cause = format(
        "an instability of the loads outside the contact laws (magnet, dipole or electric forces, "
        "their update intervals) or a contact stiffer than calibrated, as no contact limit is "
        "exceeded: %s",
        dt_ratio(sim, c).c_str());
  fault(sim, p.body_id[worst], what, cause);
}

/// Returns the largest overlap / smaller radius (-inf without contacts).
double check_overlap(const Simulation& sim, double max_fraction) {
  const ParticleStore& p = sim.particles();
  const kernels::PeriodicBox& box = sim.setup().box;
  double worst = -std::numeric_limits<double>::infinity();
  std::size_t wa = 0, wb = 0;
  int boundary = -1;  // -1: a pair (wa, wb); else the boundary touching sphere wa
  double overlap = 0.0;
  for (const kernels::SpherePair& pr : sim.contacts().pairs()) {
    if (p.owner[pr.a] == p.owner[pr.b]) continue;
    const double dx = box.dx(p.sx[pr.b] - p.sx[pr.a]), dy = box.dy(p.sy[pr.b] - p.sy[pr.a]);
    const double xi = p.radius[pr.a] + p.radius[pr.b] - std::sqrt(dx * dx + dy * dy);
    const double ratio = xi / std::min(p.radius[pr.a], p.radius[pr.b]);
    if (ratio > worst) {
      worst = ratio;
      wa = pr.a;
      wb = pr.b;
      overlap = xi;
      boundary = -1;
    }
  }
  const std::vector<double>& bo = sim.contacts().boundary_overlap();
  const int n_boundaries = static_cast<int>(sim.setup().walls.size() + sim.setup().rollers.size());
  for (std::size_t s = 0; s < bo.size() && s < p.sphere_total(); ++s) {
    const double ratio = bo[s] / p.radius[s];
    if (!(ratio > worst)) continue;
    int touching = -1;
    for (int w = 0; w < n_boundaries && touching < 0; ++w)
      if (sim.contacts().boundary_touching(w)[s]) touching = w;
    if (touching < 0) continue;
    worst = ratio;
    wa = s;
    overlap = bo[s];
    boundary = touching;
  }
  if (!(worst > max_fraction)) return worst;

  const std::uint32_t ba = p.owner[wa];
  std::string what, cause;
  ContactLimit c;
  double force_scale = 0.0, approach = 0.0;
  if (boundary < 0) {
    const std::uint32_t bb = p.owner[wb];
    const double ma = sphere_mass(p, wa), mb = sphere_mass(p, wb);
    c = contact_limit(sim, p.material[wa], p.material[wb], ma * mb / (ma + mb));
    what = format(
        "overlaps body %u by %.3g m, %.3g of the smaller sphere radius %.3g m (above "
        "health.max_overlap_fraction = %.3g), in their %s-%s contact",
        p.body_id[bb], overlap, worst, std::min(p.radius[wa], p.radius[wb]), max_fraction,
        material_name(p.material[wa]), material_name(p.material[wb]));
    approach = std::hypot(p.svx[wa] - p.svx[wb], p.svy[wa] - p.svy[wb]);
    force_scale = std::max(std::hypot(p.fx[ba], p.fy[ba]), std::hypot(p.fx[bb], p.fy[bb]));
  } else {
    const std::size_t n_walls = sim.setup().walls.size();
    const auto w = static_cast<std::size_t>(boundary);
    const std::uint8_t mat =
        w < n_walls ? sim.setup().walls[w].material : sim.setup().rollers[w - n_walls].material;
    c = contact_limit(sim, p.material[wa], mat, sphere_mass(p, wa));
    what = format(
        "overlaps the %s by %.3g m, %.3g of its sphere radius %.3g m (above "
        "health.max_overlap_fraction = %.3g)",
        material_name(mat), overlap, worst, p.radius[wa], max_fraction);
    approach = std::hypot(p.svx[wa], p.svy[wa]);
    force_scale = std::hypot(p.fx[ba], p.fy[ba]);
  }
  cause = time_step_cause(sim, c);
  if (cause.empty()) {
    const kernels::ContactLaw& l = sim.setup().laws.law(c.a, c.b);
    const char* table = contact_table(c.a, c.b);
    cause = format(
        "the stiffness: the contact is too soft for what presses it: k = %.3g N/m holds "
        "k x overlap = %.3g N here, against a load of %.3g N on the body and an approach speed of "
        "%.3g m/s (%s); stiffen it (a shorter contact_time%s%s, with simulation.dt below its new "
        "limit) or reduce the loads",
        l.k, l.k * overlap, force_scale, approach, dt_ratio(sim, c).c_str(),
        table != nullptr ? " in " : "", table != nullptr ? table : "");
  }
  fault(sim, p.body_id[ba], what, cause);
}

}  // namespace

HealthMonitor::HealthMonitor(const HealthConfig& config, const Simulation& sim)
    : config_(config),
      interval_(static_cast<std::uint64_t>(std::max<std::int64_t>(0, config.check_interval))) {
  if (interval_ > 0) check(sim);
}

void HealthMonitor::check(const Simulation& sim) {
  ++checks_;
  check_finite(sim);
  largest_overlap_ = std::max(largest_overlap_, check_overlap(sim, config_.max_overlap_fraction));

  const ParticleStore& p = sim.particles();
  double energy = 0.0, mass = 0.0, fastest_speed = -1.0;
  std::size_t fastest = 0;
  for (std::size_t i = 0; i < p.body_count(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    energy += 0.5 * p.mass[i] * v2 + 0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
    mass += p.mass[i];
    if (v2 > fastest_speed) {
      fastest_speed = v2;
      fastest = i;
    }
  }
  const double floor = 0.5 * mass * config_.energy_floor_speed * config_.energy_floor_speed;
  if (have_energy_) largest_rise_ = std::max(largest_rise_, energy / std::max(last_energy_, floor));
  if (have_energy_ && energy > config_.energy_jump_factor * std::max(last_energy_, floor)) {
    const std::string what = format(
        "is the fastest body, at %.3g m/s (spin %.3g rad/s), as the kinetic energy rose from "
        "%.3g J at step %llu to %.3g J, %.3g times the larger of that and the floor "
        "M v_f^2 / 2 = %.3g J (health.energy_floor_speed = %.3g m/s), above "
        "health.energy_jump_factor = %.3g",
        std::sqrt(fastest_speed), p.omega[fastest], last_energy_,
        static_cast<unsigned long long>(last_step_), energy, energy / std::max(last_energy_, floor),
        floor, config_.energy_floor_speed, config_.energy_jump_factor);
    const ContactLimit c = body_limit(sim, fastest);
    std::string cause = time_step_cause(sim, c);
    if (cause.empty())
      cause = format(
          "loads outside the contact laws (magnet, dipole or electric forces) or a contact "
          "stiffer than calibrated, as no contact limit is exceeded: %s",
          dt_ratio(sim, c).c_str());
    fault(sim, p.body_id[fastest], what, cause);
  }
  have_energy_ = true;
  last_energy_ = energy;
  last_step_ = sim.step_count();
}

}  // namespace tonerdem
