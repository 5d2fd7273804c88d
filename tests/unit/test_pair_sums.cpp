// The two ways of summing pair loads per sphere: the gather over incidence lists and the scatter
// over the key-sorted pair list (each thread adding to its own spheres). Same order of additions,
// so the same bits, at any thread count.
#include <omp.h>

#include <catch2/catch.hpp>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/contact_store.hpp"
#include "core/particle_store.hpp"
#include "kernels/contact_forces.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

TEST_CASE("scattering pair loads gives the gather's sums bit for bit", "[kernels]") {
  ParticleStore p = testing::random_moving_spheres(400, 120e-6, 120e-6, 5, true);  // overlapping
  const kernels::PeriodicBox box{0.0, 0.0, 120e-6, 120e-6};
  ContactStore contacts = testing::listed_contacts(p, box);
  const ContactLaws laws = testing::frictional_toner_laws();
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
