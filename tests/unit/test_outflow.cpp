// Outflow accounting of the Simulation (bodies leaving keep_x are removed and counted) and the
// resident-set reader of core/resource_usage.
#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "core/resource_usage.hpp"
#include "core/simulation.hpp"

using namespace tonerdem;

namespace {

/// Ten single spheres in a column (20 um apart: no contacts), body i at x = i um moving +x at
/// 10 m/s; bodies leaving [-1 um, 20 um] in x are removed.
Simulation column_of_spheres() {
  ParticleStore p;
  const ClusterTemplate one = ClusterTemplate::single();
  for (int i = 0; i < 10; ++i) {
    p.add_body(one, 4e-6, 1700.0, toner, 1e-6 * i, 20e-6 * i, 0.0);
    p.vx[static_cast<std::size_t>(i)] = 10.0;
  }
  p.add_body(one, 4e-6, 1700.0, toner, 30e-6, 300e-6, 0.0);  // outside from the start
  SimulationSetup s;
  const double m = 4.0 / 3.0 * 3.14159265358979 * 64e-18 * 1700.0;
  s.laws.set(toner, toner, ContactConfig{}, 2.0 * m, 0.5 * m, "toner-toner");
  s.dt = 2e-9;
  s.skin = 1e-6;
  s.keep_x = std::make_pair(-1e-6, 20e-6);
  return Simulation(std::move(p), std::move(s));
}

bool ids_unique(const ParticleStore& p) {
  std::vector<std::uint32_t> ids = p.body_id;
  std::sort(ids.begin(), ids.end());
  return std::adjacent_find(ids.begin(), ids.end()) == ids.end();
}

}  // namespace

TEST_CASE("the Simulation counts the bodies its outflow removes", "[outflow]") {
  Simulation sim = column_of_spheres();
  CHECK(sim.removed_count() == 1);  // the one placed outside, at the initial rebuild
  CHECK(sim.particles().body_count() == 10);
  // Body i leaves at t = (20 - i) um / (10 m/s); after 1.56 us bodies 5..9 have left.
  sim.run(780);
  CHECK(sim.removed_count() == 6);
  REQUIRE(sim.particles().body_count() == 5);
  for (std::size_t b = 0; b < 5; ++b) CHECK(sim.particles().body_id[b] < 5);
  // Insertion and removal together: 11 placed + 3 inserted - removed == present, IDs unique.
  sim.insert([](ParticleStore& p) {
    for (int k = 0; k < 3; ++k)
      p.add_body(ClusterTemplate::single(), 4e-6, 1700.0, toner, 0.0, -30e-6 * (k + 1), 0.0);
  });
  sim.run(2000);  // 4 us more: all but the new ones (at rest) have left
  CHECK(sim.particles().body_count() == 3);
  CHECK(11 + 3 - sim.removed_count() == sim.particles().body_count());
  CHECK(ids_unique(sim.particles()));
  for (std::uint32_t id : sim.particles().body_id) CHECK(id >= 11);  // the inserted ones
}

TEST_CASE("the resident set is read from /proc/self/status", "[outflow]") {
  const ResidentSet r = parse_proc_status(
      "Name:\ttonerdem\nVmPeak:\t  900 kB\nVmHWM:\t    2048 kB\nVmRSS:\t    1024 kB\nThreads: 1\n");
  CHECK(r.current_bytes == 1024u * 1024u);
  CHECK(r.peak_bytes == 2048u * 1024u);
  CHECK(parse_proc_status("VmRSSx: 5 kB\n").current_bytes == 0);  // not the key
  CHECK(parse_proc_status("").peak_bytes == 0);
  const ResidentSet self = resident_set();  // Linux: this process is resident
  CHECK(self.current_bytes > 0);
  CHECK(self.peak_bytes >= self.current_bytes);
}
