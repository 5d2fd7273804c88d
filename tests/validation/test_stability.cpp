// Integrator stability on the damped oscillator: the closed-form limits against the amplification
// matrix's spectral radius, and direct integration just below and above the limit.
#include <catch2/catch.hpp>
#include <cmath>

#include "kernels/integrators.hpp"
#include "kernels/stability.hpp"

using namespace tonerdem::kernels;

namespace {

/// Integrates m x'' = -k x - gamma x' with the engine's integrator kernels; returns max |x| / x0.
double integrate_oscillator(Integrator integ, double k, double gamma, double m, double dt,
                            long steps) {
  double x = 1e-9, y = 0, th = 0, vx = 0, vy = 0, om = 0, fx = 0, fy = 0, tq = 0;
  const double mass = m, inv_m = 1.0 / m, inv_i = 1.0;
  const std::uint32_t first = 0, count = 1;
  BodyView b{1, &x, &y, &th, &vx, &vy, &om, &fx, &fy, &tq, &mass, &inv_m, &inv_i, &first, &count};
  const PeriodicBox open;
  double vmid = vx, peak = 0.0;
  fx = -k * x - gamma * vx;
  for (long n = 0; n < steps; ++n) {
    if (integ == Integrator::velocity_verlet) {
      verlet_kick_drift(b, dt, open);
      vmid = vx;
      fx = -k * x - gamma * vmid;  // damping on the half-step velocity, as in the engine
      verlet_kick(b, dt);
    } else {
      fx = -k * x - gamma * vx;
      newmark_advance(b, dt, open);
    }
    peak = std::fmax(peak, std::fabs(x) / 1e-9);
    if (!std::isfinite(peak) || peak > 1e6) return peak;
  }
  return peak;
}

}  // namespace

TEST_CASE("closed-form stability limits agree with the amplification matrix", "[stability]") {
  const double m = 2e-13;
  for (auto integ : {Integrator::velocity_verlet, Integrator::newmark_explicit})
    for (double gamma : {1e-7, 1e-6, 3e-6, 1e-5}) {
      const double k = 200.0, h = stability_limit(integ, k, gamma, m);
      REQUIRE(h > 0.0);
      CHECK(amplification_radius(integ, k, gamma, m, 0.999 * h) < 1.0);
      CHECK(amplification_radius(integ, k, gamma, m, 1.001 * h) > 1.0);
    }
}

TEST_CASE("Newmark explicit: stable iff 0 < k* < gamma* < 2", "[stability]") {
  const double m = 1.0, k = 1.0;
  // Undamped: no stable time step at all (|lambda| >= 1 for every dt).
  CHECK(stability_limit(Integrator::newmark_explicit, k, 0.0, m) == 0.0);
  for (double dt : {1e-4, 1e-2, 0.5})
    CHECK(amplification_radius(Integrator::newmark_explicit, k, 0.0, m, dt) > 1.0);
  // Strict bounds: on gamma* = k* the radius is exactly 1 (the paper's eq. 3.14 admits it).
  const double gamma = 0.1, h = 2.0 * gamma / k;  // k* = gamma* at dt = 2 gamma / k
  CHECK(amplification_radius(Integrator::newmark_explicit, k, gamma, m, h) ==
        Approx(1.0).epsilon(1e-12));
}

TEST_CASE("Newmark explicit is bounded just below its limit and diverges just above",
          "[stability]") {
  const double m = 2e-13, k = 218.6;
  for (double gamma : {2.9e-7, 2.9e-6}) {  // the limit is 2 gamma / k, then 2 m / gamma
    const double h = stability_limit(Integrator::newmark_explicit, k, gamma, m);
    CHECK(integrate_oscillator(Integrator::newmark_explicit, k, gamma, m, 0.98 * h, 200000) < 10.0);
    CHECK(integrate_oscillator(Integrator::newmark_explicit, k, gamma, m, 1.02 * h, 200000) > 1e3);
  }
}

TEST_CASE("velocity Verlet is bounded just below its limit and diverges just above",
          "[stability]") {
  const double m = 2e-13, k = 218.6, gamma = 2.9e-6;
  const double h = stability_limit(Integrator::velocity_verlet, k, gamma, m);
  CHECK(integrate_oscillator(Integrator::velocity_verlet, k, gamma, m, 0.98 * h, 100000) < 10.0);
  CHECK(integrate_oscillator(Integrator::velocity_verlet, k, gamma, m, 1.02 * h, 100000) > 1e3);
}
