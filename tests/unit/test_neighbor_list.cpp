// The cell/Verlet list against the O(N^2) reference on random configurations.
#include <catch2/catch.hpp>

#include "core/contact_laws.hpp"
#include "core/particle_store.hpp"
#include "core/rng.hpp"
#include "kernels/neighbor_list.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

using testing::random_spheres;

TEST_CASE("cell list equals brute force", "[neighbor]") {
  const bool periodic = GENERATE(false, true);
  const bool clusters = GENERATE(false, true);
  const double lx = GENERATE(20e-6, 150e-6), ly = 90e-6;  // 20 um: fewer than 3 cells across
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const ParticleStore p = random_spheres(300, lx, ly, seed, clusters);
    kernels::PeriodicBox box;
    if (periodic) box = {0.0, 0.0, lx, ly};
    std::vector<kernels::SpherePair> fast, slow;
    kernels::NeighborScratch scratch;
    kernels::find_pairs(p.spheres(), box, 1e-6, scratch, fast);
    kernels::find_pairs_brute_force(p.spheres(), box, 1e-6, slow);
    REQUIRE(fast.size() == slow.size());
    REQUIRE(!fast.empty());
    for (std::size_t k = 0; k < fast.size(); ++k) {
      REQUIRE(fast[k].key == slow[k].key);
      REQUIRE(fast[k].a == slow[k].a);
      REQUIRE(fast[k].b == slow[k].b);
    }
  }
}

TEST_CASE("incidence lists are ordered by partner ID", "[neighbor]") {
  const ParticleStore p = random_spheres(400, 100e-6, 100e-6, 11, true);
  std::vector<kernels::SpherePair> pairs;
  kernels::NeighborScratch scratch;
  kernels::find_pairs(p.spheres(), {0.0, 0.0, 100e-6, 100e-6}, 1e-6, scratch, pairs);
  std::vector<std::uint32_t> offsets, entries;
  kernels::build_incidence(pairs, p.sphere_total(), offsets, entries);
  REQUIRE(entries.size() == 2 * pairs.size());
  for (std::size_t i = 0; i < p.sphere_total(); ++i)
    for (std::uint32_t e = offsets[i] + 1; e < offsets[i + 1]; ++e) {
      const auto partner = [&](std::uint32_t en) {
        const auto& pr = pairs[en >> 1];
        return p.sphere_id[(en & 1u) ? pr.a : pr.b];
      };
      REQUIRE(partner(entries[e - 1]) < partner(entries[e]));
    }
}
