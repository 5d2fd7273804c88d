// The blocked pair loop (distances, then r and 1/r of the pairs within reach, then the law) against
// the contact law evaluated pair by pair: the same bits, on lists that span many blocks, with one
// material (the hoisted law) and two, at 1 and 2 threads.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/contact_store.hpp"
#include "core/particle_store.hpp"
#include "core/rng.hpp"
#include "kernels/contact_forces.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

namespace {

struct Reference {
  std::vector<double> eta;
  std::vector<std::uint8_t> touching;
  std::vector<kernels::PairResult> result;
};

/// One pair at a time, the geometry written out from the law's conventions (contact_law.hpp).
Reference reference_pairs(const kernels::SphereView& s, const kernels::PeriodicBox& box,
                          const kernels::ContactLawTable& laws, double dt,
                          const std::vector<kernels::SpherePair>& pairs, std::vector<double> eta) {
  Reference ref{std::move(eta), std::vector<std::uint8_t>(pairs.size(), 0),
                std::vector<kernels::PairResult>(pairs.size())};
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs[k].a, b = pairs[k].b;
    const kernels::ContactLaw& law = laws(s.material[a], s.material[b]);
    const double dx = box.dx(s.x[b] - s.x[a]), dy = box.dy(s.y[b] - s.y[a]);
    const double reach = s.radius[a] + s.radius[b] + law.reach();
    if (dx * dx + dy * dy >= reach * reach) {
      ref.eta[k] = 0.0;
      continue;
    }
    const double r = std::sqrt(dx * dx + dy * dy), nx = dx * (1.0 / r), ny = dy * (1.0 / r);
    const double xi = s.radius[a] + s.radius[b] - r;
    const double dvx = s.vx[b] - s.vx[a], dvy = s.vy[b] - s.vy[a];
    const double l_a = s.radius[a] - 0.5 * xi, l_b = s.radius[b] - 0.5 * xi;
    const double v_s = -dvx * ny + dvy * nx - (s.omega[a] * l_a + s.omega[b] * l_b);
    const double r_star = s.radius[a] * s.radius[b] / (s.radius[a] + s.radius[b]);
    const kernels::ContactForce f =
        kernels::contact_force(law, xi, r, r_star, dvx * nx + dvy * ny, v_s, dt, ref.eta[k]);
    ref.touching[k] = 1;
    ref.result[k] = {-(f.f_n * nx - f.f_s * ny), -(f.f_n * ny + f.f_s * nx), -l_a * f.f_s,
                     -l_b * f.f_s};
  }
  return ref;
}

}  // namespace

TEST_CASE("the blocked pair loop gives the pair-by-pair contact law bit for bit", "[kernels]") {
  const bool two_materials = GENERATE(false, true);
  const int threads = GENERATE(1, 2);
  CAPTURE(two_materials, threads);
  ParticleStore p = testing::random_moving_spheres(1500, 240e-6, 240e-6, 11, true);
  if (two_materials)
    for (std::size_t i = 0; i < p.sphere_total(); i += 3) p.material[i] = wall;
  const kernels::PeriodicBox box{0.0, 0.0, 240e-6, 240e-6};
  std::vector<kernels::SpherePair> pairs;
  kernels::NeighborScratch scratch;
  kernels::find_pairs(p.spheres(), box, 1.5e-6, scratch, pairs);
  const std::vector<kernels::SpherePair> listed = pairs;
  ContactStore contacts;
  contacts.adopt_pairs(std::move(pairs), p.sphere_total());
  REQUIRE(contacts.pair_count() > 8 * 256);  // many blocks of the loop

  ContactLaws laws;
  const kernels::ContactLaw adhesive = testing::adhesive_toner_law();
  kernels::ContactLaw stiff = adhesive;
  stiff.k = 2000.0;
  stiff.mu_s = 0.05;  // slides often
  stiff.mu_d = 0.04;
  stiff.adhesion = kernels::AdhesionModel::none;
  laws.set_law(toner, toner, adhesive, 1e-13, "toner-toner");
  laws.set_law(toner, wall, stiff, 1e-13, "toner-wall");
  laws.set_law(wall, wall, stiff, 1e-13, "wall-wall");

  // A history on every pair, so that resets and advances both show.
  kernels::PairState ps = contacts.pair_state();
  std::vector<double> eta0(ps.n);
  for (std::size_t k = 0; k < ps.n; ++k)
    eta0[k] = 1e-9 * CounterRng(3, k, RngPurpose::velocity).normal();
  std::copy(eta0.begin(), eta0.end(), ps.eta);

  const int previous = omp_get_max_threads();
  omp_set_num_threads(threads);
  kernels::compute_pair_forces(p.spheres(), box, laws.view(), 2e-9, ps);
  omp_set_num_threads(previous);
  const Reference ref = reference_pairs(p.spheres(), box, laws.view(), 2e-9, listed, eta0);

  std::size_t touching = 0, adhesive_gaps = 0, mismatches = 0;
  for (std::size_t k = 0; k < ps.n; ++k) {
    touching += ref.touching[k];
    const kernels::SpherePair pk = listed[k];
    const double d = std::hypot(box.dx(p.spheres().x[pk.b] - p.spheres().x[pk.a]),
                                box.dy(p.spheres().y[pk.b] - p.spheres().y[pk.a]));
    adhesive_gaps += ref.touching[k] && d > p.spheres().radius[pk.a] + p.spheres().radius[pk.b];
    const bool same = ps.touching[k] == ref.touching[k] && ps.eta[k] == ref.eta[k] &&
                      (!ref.touching[k] || (ps.result[k].fx == ref.result[k].fx &&
                                            ps.result[k].fy == ref.result[k].fy &&
                                            ps.result[k].torque_a == ref.result[k].torque_a &&
                                            ps.result[k].torque_b == ref.result[k].torque_b));
    mismatches += !same;
  }
  REQUIRE(touching > 200);         // touching pairs ...
  REQUIRE(touching + 200 < ps.n);  // ... and pairs out of reach in the same blocks
  REQUIRE(adhesive_gaps > 0);      // pairs held across a gap by adhesion
  CHECK(mismatches == 0);
}

TEST_CASE("the minimum image is d, d - L or d + L exactly", "[kernels]") {
  const double period = 37e-6, half = 0.5 * period;
  const double cases[] = {0.0,          -0.0,          1e-9,
                          -1e-9,        half,          -half,
                          half + 1e-12, -half - 1e-12, std::nextafter(half, 1.0),
                          1.2 * period, -1.2 * period, 0.3 * period};
  for (const double d : cases) {
    CAPTURE(d);
    const double expected = d > half ? d - period : d < -half ? d + period : d;
    const double got = kernels::PeriodicBox::min_image(d, period);
    CHECK(got == expected);
    CHECK(std::signbit(got) == std::signbit(expected));   // -0.0 stays -0.0
    CHECK(kernels::PeriodicBox::min_image(d, 0.0) == d);  // not periodic
    CHECK(std::signbit(kernels::PeriodicBox::min_image(d, 0.0)) == std::signbit(d));
  }
}

TEST_CASE("the shared material is found, or none when the spheres mix", "[kernels]") {
  ParticleStore p = testing::random_spheres(50, 100e-6, 100e-6, 2, true);
  CHECK(kernels::shared_material(p.spheres()) == std::optional<std::uint8_t>(toner));
  p.material[p.sphere_total() - 1] = wall;
  CHECK_FALSE(kernels::shared_material(p.spheres()).has_value());
  CHECK_FALSE(kernels::shared_material(ParticleStore{}.spheres()).has_value());
}
