// tonerdem collide: a binary head-on collision through the full engine, measured e_n and t_n.
#include <cstdio>
#include <memory>

#include "apps/commands.hpp"
#include "apps/json.hpp"
#include "core/collision_experiment.hpp"

namespace tonerdem::cli {

void register_collide(CLI::App& app) {
  auto q = std::make_shared<CollisionRequest>();
  auto integrator = std::make_shared<std::string>("verlet");
  auto dt = std::make_shared<double>(0.0);
  auto json = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("collide", "Head-on collision of two spheres (or sphere-wall)");
  c->add_option("--en", q->restitution, "requested coefficient of normal restitution (0, 1]")
      ->required();
  c->add_option("--tn", q->contact_time, "requested contact duration [s]")->required();
  c->add_option("--radius", q->radius, "sphere radius [m]")->required();
  c->add_option("--density", q->density, "density [kg/m^3]")->required();
  c->add_option("--speed", q->speed, "approach speed [m/s]")->required();
  c->add_flag("--wall", q->wall, "sphere against a fixed plane wall");
  c->add_option("--integrator", *integrator, "verlet | newmark")
      ->check(CLI::IsMember({"verlet", "newmark"}));
  c->add_option("--dt", *dt, "time step [s] (default: t_n/500 Verlet, t_n/5000 Newmark)");
  c->add_flag("--json", *json, "print one JSON object");
  c->callback([=] {
    q->integrator = *integrator == "newmark" ? IntegratorKind::newmark_explicit
                                             : IntegratorKind::velocity_verlet;
    if (c->count("--dt")) q->dt = *dt;
    const CollisionResult r = run_collision(*q);
    if (*json) {
      JsonObject o;
      o.add("e_n_requested", q->restitution).add("e_n_measured", r.e_n_measured);
      o.add("t_n_requested", q->contact_time).add("t_n_measured", r.t_n_measured);
      o.add("k", r.k).add("gamma", r.gamma).add("m_eff", r.m_eff);
      o.add("dt", r.dt).add("dt_limit", r.dt_limit).add("steps", r.steps);
      o.add("integrator", *integrator);
      std::printf("%s\n", o.str().c_str());
    } else {
      std::printf("e_n: requested %.6g measured %.6g (rel. error %.2e)\n", q->restitution,
                  r.e_n_measured, r.e_n_measured / q->restitution - 1.0);
      std::printf("t_n: requested %.6g s measured %.6g s (rel. error %.2e)\n", q->contact_time,
                  r.t_n_measured, r.t_n_measured / q->contact_time - 1.0);
      std::printf("k = %.6g N/m, gamma = %.6g kg/s, dt = %.3g s (stability limit %.3g s)\n", r.k,
                  r.gamma, r.dt, r.dt_limit);
    }
  });
}

}  // namespace tonerdem::cli
