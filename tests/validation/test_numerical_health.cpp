// Blow-up detection (core/numerical_health.hpp): real blow-ups caught with the body and the likely
// cause named, healthy runs far from the thresholds, the [health] keys validated.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/line_print.hpp"
#include "core/numerical_health.hpp"
#include "core/run.hpp"
#include "kernels/stability.hpp"
#include "support/systems.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

using namespace tonerdem;

namespace {

constexpr double kRho = 1700.0, kRadius = 4e-6;
constexpr auto npos = std::string::npos;

double sphere_mass() { return 4.0 / 3.0 * M_PI * std::pow(kRadius, 3) * kRho; }

/// Three single spheres, no walls: bodies 1 and 2 head-on at `speed` each (2 um apart), body 0 at
/// rest far away. The toner-toner law is calibrated for the pair and told a smallest reduced mass
/// of m_min_factor times the true one (the input of the construction's time-step check).
Simulation head_on(double speed, double dt, double m_min_factor = 1.0) {
  ParticleStore p;
  const ClusterTemplate one = ClusterTemplate::single();
  p.add_body(one, kRadius, kRho, toner, 0.0, 100e-6, 0.0);  // ID 0, a bystander
  p.add_body(one, kRadius, kRho, toner, -5e-6, 0.0, 0.0);   // ID 1
  p.add_body(one, kRadius, kRho, toner, 5e-6, 0.0, 0.0);    // ID 2
  p.vx[1] = speed;
  p.vx[2] = -speed;
  SimulationSetup s;
  const double m = sphere_mass();
  s.laws.set(toner, toner, ContactConfig{}, 0.5 * m, m_min_factor * 0.5 * m, "toner-toner");
  s.dt = dt;
  s.skin = 1e-6;
  return Simulation(std::move(p), std::move(s));
}

/// The true velocity Verlet limit of the head-on pair (reduced mass m/2), normal and tangential.
double true_limit() {
  const Simulation sim = head_on(0.0, 1e-12);
  const kernels::ContactLaw& l = sim.setup().laws.law(toner, toner);
  const double m = 0.5 * sphere_mass();
  using kernels::Integrator;
  return std::min(
      kernels::stability_limit(Integrator::velocity_verlet, l.k, l.gamma, m),
      kernels::stability_limit(Integrator::velocity_verlet, l.k_s, l.gamma_s, 2.0 / 7.0 * m));
}

HealthConfig every_step() {
  HealthConfig h;
  h.check_interval = 1;
  return h;
}

/// Steps `sim` under a monitor for up to `steps` steps; the fault, if one was found.
std::optional<NumericalFault> run_checked(Simulation& sim, const HealthConfig& h,
                                          std::uint64_t steps) {
  try {
    HealthMonitor monitor(h, sim);
    for (std::uint64_t k = 0; k < steps; ++k) {
      sim.step();
      monitor.after_step(sim);
    }
  } catch (const NumericalFault& f) {
    return f;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("a time step far above the true stability limit (the check fooled) is a time-step fault",
          "[health]") {
  // A gas of clusters whose contact law was told a reduced mass 100 times too large: the
  // construction's check admits 4 times the true limit, and every collision pumps energy in.
  testing::GasOptions o;
  testing::GasState g = testing::cluster_gas_state(o);
  const double m = 4.0 / 3.0 * M_PI * std::pow(0.9 * o.radius, 3) * 1700.0;  // smallest sphere
  g.setup.laws = ContactLaws{};
  g.setup.laws.set(toner, toner, o.contact, 2.0 * m, 100.0 * 0.5 * m, "toner-toner");
  const kernels::ContactLaw& l = g.setup.laws.law(toner, toner);
  using kernels::Integrator;
  const double limit = std::min(
      kernels::stability_limit(Integrator::velocity_verlet, l.k, l.gamma, 0.5 * m),
      kernels::stability_limit(Integrator::velocity_verlet, l.k_s, l.gamma_s, 2.0 / 7.0 * 0.5 * m));
  g.setup.dt = 4.0 * limit;
  Simulation sim(std::move(g.particles), std::move(g.setup));  // no InputError: the check is fooled
  const std::optional<NumericalFault> f = run_checked(sim, every_step(), 20000);
  REQUIRE(f);
  const std::string msg = f->what();
  INFO(msg);
  CHECK(f->body_id() >= 0);
  CHECK(f->body_id() < o.count);
  CHECK(f->step() > 0);
  CHECK(f->step() == sim.step_count());
  CHECK(f->time() == sim.time());
  CHECK(msg.find("at step " + std::to_string(f->step()) + ", t = ") == 0);
  CHECK(msg.find("body " + std::to_string(f->body_id()) + " ") != npos);
  CHECK(msg.find("likely cause: the time step") != npos);
  CHECK(msg.find("toner-toner contact") != npos);
  CHECK(msg.find("reduce simulation.dt") != npos);
}

TEST_CASE("a contact too soft for an impact is a stiffness fault naming both bodies", "[health]") {
  // 300 m/s closing speed: the undamped peak overlap v t_n / pi ~ 10 um exceeds the radius.
  Simulation sim = head_on(150.0, 2e-9);
  REQUIRE(2e-9 < 0.2 * true_limit());  // the time step is sound
  const std::optional<NumericalFault> f = run_checked(sim, every_step(), 1000);
  REQUIRE(f);
  const std::string m = f->what();
  INFO(m);
  CHECK(f->body_id() == 1);
  CHECK(m.find("body 1 overlaps body 2 by ") != npos);
  CHECK(m.find("above health.max_overlap_fraction = 0.5") != npos);
  CHECK(m.find("likely cause: the stiffness") != npos);
  CHECK(m.find("[contact.toner_toner]") != npos);
  CHECK(m.find("likely cause: the time step") == npos);
}

TEST_CASE("an injected NaN velocity is found at once and its body named", "[health]") {
  testing::GasOptions o;
  Simulation sim = testing::make_cluster_gas(o);
  HealthMonitor monitor(every_step(), sim);
  for (int k = 0; k < 20; ++k) {
    sim.step();
    monitor.after_step(sim);
  }
  const std::uint32_t id = 7;
  std::size_t index = 0;
  while (sim.particles().body_id[index] != id) ++index;
  sim.insert([&](ParticleStore& p) { p.vy[index] = std::numeric_limits<double>::quiet_NaN(); });
  try {
    monitor.check(sim);
    FAIL("no fault");
  } catch (const NumericalFault& f) {
    const std::string m = f.what();
    INFO(m);
    CHECK(f.body_id() == id);
    CHECK(f.step() == 20);
    CHECK(m.find("body 7 has a non-finite velocity (vx = ") != npos);
    CHECK(m.find("vy = nan") != npos);
    CHECK(m.find("likely cause: ") != npos);
  }
  HealthConfig off;
  off.check_interval = 0;
  HealthMonitor none(off, sim);  // no checks at all
  none.after_step(sim);
  CHECK(none.checks() == 0);
}

TEST_CASE("healthy runs stay far below the thresholds", "[health]") {
  SECTION("a cluster gas, checked every step") {
    testing::GasOptions o;
    Simulation sim = testing::make_cluster_gas(o);
    const HealthConfig h = every_step();
    HealthMonitor monitor(h, sim);
    for (int k = 0; k < 5000; ++k) {
      sim.step();
      monitor.after_step(sim);
    }
    CHECK(monitor.checks() == 5001);
    CHECK(monitor.largest_overlap_fraction() > 0.0);  // there were collisions
    CHECK(monitor.largest_overlap_fraction() < 0.1 * h.max_overlap_fraction);
    CHECK(monitor.largest_energy_rise() < 1.0);
  }
  SECTION("a short line print, checked every step") {
    const Config c = testing::tiny_print();
    LinePrint print(c, 0);
    HealthMonitor monitor(every_step(), print.simulation());
    while (!print.finished()) {
      print.advance();
      monitor.after_step(print.simulation());
    }
    INFO("overlap " << monitor.largest_overlap_fraction() << ", energy rise "
                    << monitor.largest_energy_rise());
    CHECK(monitor.largest_overlap_fraction() < 0.1 * c.health.max_overlap_fraction);
    CHECK(monitor.largest_energy_rise() < 0.1 * c.health.energy_jump_factor);
  }
  SECTION("the settling run with the default configuration") {
    Config c;
    c.simulation.duration = 3e-5;
    testing::TempDir d;
    RunOptions o;
    o.output = d.file("settle.h5");
    o.progress = false;
    const RunSummary s = run_settling(c, o);
    CHECK(s.steps == 15000);
    CHECK(std::filesystem::exists(o.output));
  }
}

TEST_CASE("the [health] keys: defaults, ranges, round trip", "[health][config]") {
  const Config d = load_config(default_config_toml(), "default");
  CHECK(d.health == HealthConfig{});
  CHECK(d.health.check_interval == 100);
  CHECK(d.health.max_overlap_fraction == 0.5);
  CHECK(d.health.energy_jump_factor == 100.0);
  CHECK(d.health.energy_floor_speed == 1.0);
  const Config c = load_config(
      "[health]\ncheck_interval = 0\nmax_overlap_fraction = 0.25\nenergy_jump_factor = 1e4\n"
      "energy_floor_speed = 0.5\n",
      "t");
  CHECK(c.health.check_interval == 0);
  CHECK(c.health.max_overlap_fraction == 0.25);
  CHECK(load_config(to_toml(c), "round trip") == c);
  const auto refused = [](const std::string& text) {
    try {
      load_config("[health]\n" + text + "\n", "h.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(refused("check_interval = -1").find("health.check_interval: must be >= 0, got -1") != npos);
  CHECK(refused("check_interval = 1.5").find("expected an integer") != npos);
  CHECK(refused("max_overlap_fraction = 0").find("health.max_overlap_fraction: must be > 0") !=
        npos);
  CHECK(refused("energy_jump_factor = 1").find("health.energy_jump_factor: must be > 1") != npos);
  CHECK(refused("energy_floor_speed = nan").find("must be a finite number") != npos);
  CHECK(refused("energy_floor_speed = -1").find("health.energy_floor_speed: must be > 0") != npos);
  CHECK(refused("interval = 3").find("unknown key 'health.interval'") != npos);
}
