// Binary collisions through the full engine against the requested e_n and t_n, and the
// calibration's forward/inverse consistency (docs/VALIDATION.md §1).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/collision_experiment.hpp"
#include "core/errors.hpp"
#include "kernels/contact_calibration.hpp"

using namespace tonerdem;

TEST_CASE("calibration inverts the collision outcome of the force-zero contact end",
          "[collision]") {
  for (double e : {0.01, 0.1, std::exp(-2.0), 0.2, 0.3, 0.5, 0.9, 0.999, 1.0}) {
    const auto c = kernels::calibrate_normal(e, 1e-7, 2e-13);
    const auto o = kernels::predict_collision(c.k, c.gamma, 2e-13);
    CHECK(o.restitution == Approx(e).epsilon(1e-12));
    CHECK(o.contact_time == Approx(1e-7).epsilon(1e-12));
  }
}

TEST_CASE("the force-zero contact ends earlier than the overlap-zero end of eq. 3.16",
          "[collision]") {
  // With the same k and gamma, the classical result (xi back to 0) is t = pi/wd, e = exp(-beta
  // pi/wd).
  const double m = 2e-13, k = 200.0, gamma = 3e-6;
  const double beta = gamma / (2 * m), wd = std::sqrt(k / m - beta * beta);
  const auto o = kernels::predict_collision(k, gamma, m);
  CHECK(o.contact_time < M_PI / wd);
  CHECK(o.restitution > std::exp(-beta * M_PI / wd));
  // Undamped limit: both contact ends coincide.
  const auto u = kernels::predict_collision(k, 0.0, m);
  CHECK(u.contact_time == Approx(M_PI * std::sqrt(m / k)).epsilon(1e-14));
  CHECK(u.restitution == 1.0);
}

TEST_CASE("measured e_n and t_n within 1% of the requested values", "[collision]") {
  const auto integrator =
      GENERATE(IntegratorKind::velocity_verlet, IntegratorKind::newmark_explicit);
  const bool wall = GENERATE(false, true);
  const double e = GENERATE(0.3, 0.5, 0.9);
  CollisionRequest q;
  q.restitution = e;
  q.contact_time = 1e-7;
  q.radius = 4e-6;
  q.density = 1700.0;
  q.speed = 0.1;
  q.wall = wall;
  q.integrator = integrator;
  const CollisionResult r = run_collision(q);
  INFO("integrator " << static_cast<int>(integrator) << " wall " << wall << " e " << e << " dt "
                     << r.dt);
  CHECK(std::fabs(r.e_n_measured / e - 1.0) < 0.01);
  CHECK(std::fabs(r.t_n_measured / q.contact_time - 1.0) < 0.01);
}

// The dashpot force jumps to gamma v0 at impact and is clipped at the end, so the scheme's error in
// e_n is first order in dt (a smooth force would give second order).
TEST_CASE("velocity Verlet converges to the analytic collision at first order", "[collision]") {
  CollisionRequest q;
  q.restitution = 0.5;
  double err_prev = 0.0;
  for (double steps : {50.0, 100.0, 200.0}) {
    q.dt = q.contact_time / steps;
    const double err = std::fabs(run_collision(q).e_n_measured - q.restitution);
    if (err_prev > 0.0) {
      CHECK(err < 0.6 * err_prev);  // halving dt halves the error
      CHECK(err > 0.4 * err_prev);
    }
    err_prev = err;
  }
}

TEST_CASE("a time step above the stability limit is refused, naming the limit", "[collision]") {
  CollisionRequest q;
  q.restitution = 0.9;
  q.integrator = IntegratorKind::newmark_explicit;
  q.dt = q.contact_time / 10.0;  // Newmark at e_n = 0.9 needs dt < ~0.04 t_n
  REQUIRE_THROWS_WITH(run_collision(q), Catch::Contains("Newmark explicit stability limit"));
}
