// A particle store that omits the field-state columns (runs without field physics): the dynamics
// are those of a store that carries them, bit for bit, and field physics refuses it.
#include <catch2/catch.hpp>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/field_setup.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

namespace {

/// The cluster gas with an outflow window, so that bodies are removed (permute_bodies) on the way.
Simulation gas_with_outflow(FieldColumns columns) {
  testing::GasOptions o;
  o.field_columns = columns;
  testing::GasState g = testing::cluster_gas_state(o);
  g.setup.keep_x = std::make_pair(10e-6, 90e-6);
  return Simulation(std::move(g.particles), std::move(g.setup));
}

}  // namespace

TEST_CASE("a store without field columns moves exactly as one with them", "[field-columns]") {
  Simulation carried = gas_with_outflow(FieldColumns::carried);
  Simulation omitted = gas_with_outflow(FieldColumns::omitted);
  const std::uint64_t removed_at_start = carried.removed_count();
  for (int n = 0; n < 5000; ++n) {
    carried.step();
    omitted.step();
  }
  const ParticleStore& a = carried.particles();
  const ParticleStore& b = omitted.particles();
  REQUIRE(carried.removed_count() > removed_at_start);  // the outflow permuted them on the way
  REQUIRE(a.body_count() == b.body_count());
  CHECK(a.body_id == b.body_id);
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.theta == b.theta);
  CHECK(a.vx == b.vx);
  CHECK(a.omega == b.omega);
  CHECK(a.charge.size() == a.body_count());
  CHECK(a.path_resistance.size() == a.body_count());
  CHECK(b.charge.empty());
  CHECK(b.mag_x.empty());
  CHECK(b.path_resistance.empty());
  CHECK(b.drum_exposed.empty());
}

TEST_CASE("field physics refuses a store without field columns", "[field-columns]") {
  testing::GasOptions o;
  o.field_columns = FieldColumns::omitted;
  testing::GasState g = testing::cluster_gas_state(o);
  const Config c;
  g.setup.fields = make_field_setup(c, nip_geometry(c));
  CHECK_THROWS_AS(Simulation(std::move(g.particles), std::move(g.setup)), InputError);
}
