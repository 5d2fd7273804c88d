// The two ways of summing pair loads per sphere: the gather over incidence lists and the scatter
// over the key-sorted pair list (each thread adding to its own spheres). Same order of additions,
// so the same bits, at any thread count.
#include <omp.h>

#include <catch2/catch.hpp>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/contact_store.hpp"
#include "core/particle_store.hpp"
#include "core/rng.hpp"
#include "kernels/contact_forces.hpp"
#include "kernels/integrators.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

TEST_CASE("scattering pair loads gives the gather's sums bit for bit", "[kernels]") {
  ParticleStore p = testing::random_spheres(400, 120e-6, 120e-6, 5, true);  // many overlapping
  for (std::size_t b = 0; b < p.body_count(); ++b) {
    CounterRng r(5, b, RngPurpose::velocity);
    p.vx[b] = r.normal();
    p.vy[b] = r.normal();
    p.omega[b] = 1e5 * r.normal();
  }
  kernels::sync_spheres(p.bodies(), p.kinematics());
  const kernels::PeriodicBox box{0.0, 0.0, 120e-6, 120e-6};
  std::vector<kernels::SpherePair> pairs;
  kernels::NeighborScratch scratch;
  kernels::find_pairs(p.spheres(), box, 1e-6, scratch, pairs);
  ContactStore contacts;
  contacts.adopt_pairs(std::move(pairs), p.sphere_total());
  ContactLaws laws;
  laws.set_law(
      toner, toner,
      {.k = 600.0, .gamma = 1e-5, .k_s = 170.0, .gamma_s = 5e-6, .mu_s = 0.3, .mu_d = 0.25}, 1e-13,
      "test");
  kernels::PairState ps = contacts.pair_state();
  kernels::compute_pair_forces(p.spheres(), box, laws.view(), 2e-9, ps);
  const std::size_t touching = contacts.touching_pairs();
  REQUIRE(touching > 20);  // both kinds of listed pairs are there
  REQUIRE(touching + 20 < contacts.pair_count());

  const std::size_t n = p.sphere_total();
  std::vector<double> gx(n, 7.0), gy(n, 7.0), gt(n, 7.0);
  kernels::gather_pair_forces(n, contacts.incidence_offsets(), contacts.incidence_entries(), ps,
                              {gx.data(), gy.data(), gt.data()});
  const int threads = GENERATE(1, 2, 3);
  const int previous = omp_get_max_threads();
  omp_set_num_threads(threads);
  std::vector<double> sx(n, 7.0), sy(n, 7.0), st(n, 7.0);
  kernels::scatter_pair_forces(n, ps, {sx.data(), sy.data(), st.data()});
  omp_set_num_threads(previous);
  CAPTURE(threads);
  CHECK(sx == gx);
  CHECK(sy == gy);
  CHECK(st == gt);
}
