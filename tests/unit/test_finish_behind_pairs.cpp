// kernels::compute_pair_forces_then: the spheres finished behind the pair loop. Each sphere is
// finished once, after all its pairs and before any other pair reads it, on any thread count.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "core/contact_laws.hpp"
#include "core/contact_store.hpp"
#include "core/particle_store.hpp"
#include "kernels/contact_forces.hpp"
#include "kernels/integrators.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

namespace {

struct Loads {
  std::vector<double> fx, fy, torque;
  explicit Loads(std::size_t n) : fx(n, 7.0), fy(n, 7.0), torque(n, 7.0) {}
  kernels::SphereForces view() { return {fx.data(), fy.data(), torque.data()}; }
};

}  // namespace

TEST_CASE("spheres finished behind the pair loop see their final pair loads, once each",
          "[kernels]") {
  // Random placement in a periodic box: a sphere's pairs lie anywhere in the list, so on several
  // threads many spheres have pairs in more than one thread's share.
  ParticleStore p = testing::random_moving_spheres(3000, 300e-6, 300e-6, 11, true);
  const kernels::PeriodicBox box{0.0, 0.0, 300e-6, 300e-6};
  const ContactLaws laws = testing::frictional_toner_laws();
  const std::size_t n = p.sphere_total();

  // The reference: the whole loop, then the gather.
  ContactStore reference = testing::listed_contacts(p, box);
  kernels::PairState ref = reference.pair_state();
  kernels::compute_pair_forces(p.spheres(), box, laws.view(), 2e-9, ref);
  // Over 16 blocks (what the loop runs between finishes) in each share of 4 threads: every share
  // finishes spheres more than once.
  REQUIRE(kernels::pair_block_count(ref.n) > 4 * 16);
  Loads expected(n);
  kernels::gather_pair_forces(n, reference.incidence_offsets(), reference.incidence_entries(), ref,
                              expected.view());

  const int threads = GENERATE(1, 2, 3, 4);
  CAPTURE(threads);
  ParticleStore q = p;
  ContactStore contacts = testing::listed_contacts(q, box);
  kernels::PairState st = contacts.pair_state();
  const std::uint32_t *offsets = contacts.incidence_offsets(),
                      *entries = contacts.incidence_entries();
  Loads got(n);
  std::vector<int> finished(n, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Sums the sphere's loads, then spoils its state: a pair read after it would give NaN loads.
  const auto finish = [&](std::size_t begin, std::size_t end) {
    kernels::gather_pair_forces_range(offsets, entries, st, got.view(), begin, end);
    for (std::size_t i = begin; i < end; ++i) {
      ++finished[i];
      q.sx[i] = q.sy[i] = q.svx[i] = q.svy[i] = q.somega[i] = nan;
    }
  };
  const int previous = omp_get_max_threads();
  omp_set_num_threads(threads);
  kernels::compute_pair_forces_then(q.spheres(), box, laws.view(), 2e-9, st,
                                    kernels::shared_material(q.spheres()), offsets, entries,
                                    finish);
  omp_set_num_threads(previous);

  CHECK(std::count(finished.begin(), finished.end(), 1) == static_cast<std::ptrdiff_t>(n));
  CHECK(got.fx == expected.fx);
  CHECK(got.fy == expected.fy);
  CHECK(got.torque == expected.torque);
  CHECK(contacts.pair_eta() == reference.pair_eta());
  CHECK(contacts.pair_touching() == reference.pair_touching());
}

TEST_CASE("with no pairs listed every sphere is finished", "[kernels]") {
  ParticleStore p = testing::random_spheres(5, 1e-3, 1e-3, 3, false);
  kernels::sync_spheres(p.bodies(), p.kinematics());
  ContactStore contacts;
  contacts.adopt_pairs({}, p.sphere_total());
  ContactLaws laws;
  kernels::PairState st = contacts.pair_state();
  std::vector<int> finished(p.sphere_total(), 0);
  kernels::compute_pair_forces_then(p.spheres(), {}, laws.view(), 2e-9, st, std::nullopt,
                                    contacts.incidence_offsets(), contacts.incidence_entries(),
                                    [&](std::size_t begin, std::size_t end) {
                                      for (std::size_t i = begin; i < end; ++i) ++finished[i];
                                    });
  CHECK(finished == std::vector<int>(p.sphere_total(), 1));
}
