#include "core/collision_experiment.hpp"

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/simulation.hpp"

namespace tonerdem {
namespace {

constexpr double kMaxStepsPerContact = 1e7;

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string(what) + " must be positive and finite");
}

}  // namespace

CollisionResult run_collision(const CollisionRequest& q) {
  require_positive(q.radius, "radius");
  require_positive(q.density, "density");
  require_positive(q.speed, "speed");
  require_positive(q.contact_time, "contact time");
  if (!(q.restitution > 0.0 && q.restitution <= 1.0))
    throw InputError("restitution must be in (0, 1]");
  // The undamped spring's largest overlap, speed / omega with omega = pi / t_n, bounds the damped.
  if (!(q.speed * q.contact_time / std::numbers::pi < q.radius))
    throw InputError("speed x contact time / pi (the largest overlap) must be below the radius");
  if (q.dt && !(q.contact_time / *q.dt <= kMaxStepsPerContact))
    throw InputError("the time step must be at least contact time / 1e7 (1e7 steps a collision)");

  const double m = 4.0 / 3.0 * std::numbers::pi * std::pow(q.radius, 3) * q.density;
  const double m_eff = q.wall ? m : 0.5 * m;
  ContactConfig cc;
  cc.restitution = q.restitution;
  cc.contact_time = q.contact_time;
  cc.mu_static = cc.mu_dynamic = 0.0;
  cc.adhesion = AdhesionKind::none;  // the spring-dashpot alone

  SimulationSetup setup;
  setup.integrator = to_kernel(q.integrator);
  setup.laws.set(toner, q.wall ? wall : toner, cc, m_eff, m_eff,
                 q.wall ? "sphere-wall" : "sphere-sphere");
  const double limit = setup.laws.stability_limit(setup.integrator);
  const double dt_default =
      q.contact_time / (q.integrator == IntegratorKind::newmark_explicit ? 5000.0 : 500.0);
  setup.dt = q.dt ? *q.dt : std::min(dt_default, 0.5 * limit);
  setup.skin = 0.5 * q.radius;

  // Start a few steps before contact: gap g0 closed at the approach speed.
  const double g0 = 10.0 * q.speed * setup.dt;
  ParticleStore p;
  const ClusterTemplate one = ClusterTemplate::single();
  if (q.wall) {
    setup.walls.push_back({0.0, 0.0, 0.0, 1.0, 0.0, 0.0, wall});
    p.add_body(one, q.radius, q.density, toner, 0.0, q.radius + g0, 0.0);
    p.vy[0] = -q.speed;
  } else {
    p.add_body(one, q.radius, q.density, toner, -q.radius - 0.5 * g0, 0.0, 0.0);
    p.add_body(one, q.radius, q.density, toner, q.radius + 0.5 * g0, 0.0, 0.0);
    p.vx[0] = 0.5 * q.speed;
    p.vx[1] = -0.5 * q.speed;
  }
  Simulation sim(std::move(p), std::move(setup));
  const kernels::ContactLaw& law = sim.setup().laws.law(toner, q.wall ? wall : toner);

  // Gap, separation rate and unclipped normal force k xi - gamma v_n of the current state.
  struct Probe {
    double gap, v_n, force;
  };
  const auto probe = [&]() {
    const ParticleStore& s = sim.particles();
    const double gap = q.wall ? s.y[0] - q.radius : s.x[1] - s.x[0] - 2.0 * q.radius;
    const double v_n = q.wall ? s.vy[0] : s.vx[1] - s.vx[0];
    return Probe{gap, v_n, -law.k * gap - law.gamma * v_n};
  };

  CollisionResult r;
  r.k = law.k;
  r.gamma = law.gamma;
  r.dt = sim.setup().dt;
  r.dt_limit = limit;
  r.m_eff = m_eff;
  const double dt = r.dt;
  double t_start = -1.0, t_end = -1.0;
  Probe prev = probe();
  const long max_steps = static_cast<long>(100.0 * q.contact_time / dt) + 1000;
  for (long k = 0; k < max_steps; ++k) {
    sim.step();
    const Probe now = probe();
    const double t = sim.time();
    if (t_start < 0.0 && now.gap < 0.0)
      t_start = t - dt * now.gap / (now.gap - prev.gap);  // free flight: exact
    if (t_start >= 0.0 && t_end < 0.0 && prev.force > 0.0 && now.force <= 0.0)
      t_end = t - dt * now.force / (now.force - prev.force);
    prev = now;
    if (t_end >= 0.0 && now.gap > 0.0) break;
    r.steps = k + 1;
  }
  if (t_end < 0.0) throw std::runtime_error("collision did not end within the step budget");
  r.t_n_measured = t_end - t_start;
  r.e_n_measured = std::fabs(prev.v_n) / q.speed;
  return r;
}

}  // namespace tonerdem
