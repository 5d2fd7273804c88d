// Hamaker adhesion (paper eq. 4.1): pull-off force, the two distance conventions, history range.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/simulation.hpp"
#include "kernels/contact_forces.hpp"

using namespace tonerdem;

namespace {

constexpr double A = 1e-19, z0 = 0.4e-9, z_c = 100e-9, r = 4e-6, rho = 1700.0;

kernels::ContactLaw adhesive_law(kernels::AdhesionModel model) {
  kernels::ContactLaw law;
  law.k = 267.0;
  law.gamma = 6e-6;
  law.k_s = 2.0 / 7.0 * law.k;
  law.mu_s = 0.5;
  law.mu_d = 0.4;
  law.adhesion = model;
  law.hamaker = A;
  law.z0 = z0;
  law.pull_off = z_c;
  return law;
}

}  // namespace

TEST_CASE("adhesion force: surface and centre-distance forms of eq. 4.1", "[adhesion]") {
  const auto surface = adhesive_law(kernels::AdhesionModel::surface);
  const auto centres = adhesive_law(kernels::AdhesionModel::centre_distance);
  const double r_star = r / 2.0;  // two equal spheres
  // In contact the surface form saturates at z0; beyond it falls as 1/gap^2 up to the pull-off gap.
  CHECK(kernels::adhesion_force(surface, 1e-9, 2 * r, r_star) ==
        Approx(A * r_star / (12 * z0 * z0)));
  CHECK(kernels::adhesion_force(surface, -10e-9, 2 * r, r_star) ==
        Approx(A * r_star / (12 * 1e-16)));
  CHECK(kernels::adhesion_force(surface, -z_c, 2 * r, r_star) == 0.0);
  // The paper's reading (d = centre distance) is weaker by (z0 / 2r)^2 ~ 2.5e-9 at contact.
  const double f_paper = kernels::adhesion_force(centres, 0.0, 2 * r, r_star);
  CHECK(f_paper == Approx(A * r_star / (12 * 4 * r * r)));
  CHECK(f_paper / kernels::adhesion_force(surface, 0.0, 2 * r, r_star) ==
        Approx(z0 * z0 / (4 * r * r)));
}

TEST_CASE("adhesive contacts keep their tangential history up to the pull-off gap", "[adhesion]") {
  const auto law = adhesive_law(kernels::AdhesionModel::surface);
  const kernels::ContactLawTable table{&law, 1};
  for (double gap : {5e-9, 50e-9, 150e-9}) {
    double x[2] = {0.0, 2 * r + gap}, y[2] = {0, 0}, vx[2] = {0, 0}, vy[2] = {0, 1e-3};
    double om[2] = {0, 0}, rad[2] = {r, r};
    std::uint32_t id[2] = {0, 1}, body[2] = {0, 1};
    std::uint8_t mat[2] = {0, 0};
    const kernels::SphereView s{2, x, y, vx, vy, om, rad, id, body, mat};
    kernels::SpherePair pair{0, 1, 1};
    double eta = 0;
    std::uint8_t touching = 0;
    kernels::PairResult result;
    kernels::PairState st{1, &pair, &eta, &touching, &result};
    kernels::compute_pair_forces(s, {}, table, 1e-9, st);
    INFO("gap " << gap);
    CHECK(static_cast<bool>(touching) == (gap < z_c));
    CHECK((eta != 0.0) == (gap < z_c));
    if (gap < z_c)
      CHECK(result.fx == Approx(A * r / 2 / (12 * gap * gap)));  // a pulled towards b (+x)
  }
}

TEST_CASE("a sphere pulled off a wall detaches at F = A R / (12 z0^2)", "[adhesion]") {
  ContactConfig cc;
  cc.restitution = 0.5;
  cc.contact_time = 1e-7;
  cc.adhesion = AdhesionKind::surface;
  cc.hamaker_constant = A;
  cc.adhesion_z0 = z0;
  cc.pull_off_distance = z_c;
  const double m = 4.0 / 3.0 * M_PI * r * r * r * rho;
  SimulationSetup s;
  s.laws.set(toner, wall, cc, m, m, "toner-wall");
  s.walls.push_back({0.0, 0.0, 0.0, 1.0, 0.0, 0.0, wall});
  s.dt = 2e-9;
  s.skin = 1e-6;
  ParticleStore p;
  p.add_body(ClusterTemplate::single(), r, rho, toner, 0.0, r + 10e-9, 0.0);
  Simulation sim(std::move(p), std::move(s));
  sim.run(20000);  // adhesion pulls it into contact; damped to rest
  REQUIRE(sim.particles().y[0] < r);
  const double a_pull_off = A * r / (12 * z0 * z0) / m;
  double a_detach = 0.0;
  for (int k = 1; k <= 12000 && a_detach == 0.0; ++k) {  // ramp to 1.2 a_pull_off over 240 us
    const double a = 1.2 * a_pull_off * k / 12000.0;
    sim.set_body_acceleration(0.0, a);
    sim.run(10);
    if (sim.particles().y[0] - r > z_c) a_detach = a;
  }
  CHECK(a_detach == Approx(a_pull_off).epsilon(0.01));
}
