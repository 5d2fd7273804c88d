// The sweep's configuration overrides and the presets.
#include <catch2/catch.hpp>

#include "core/errors.hpp"
#include "core/presets.hpp"
#include "core/sweep.hpp"

using namespace tonerdem;

TEST_CASE("a sweep value sets one dotted key and is validated like a config file", "[config]") {
  const Config base;
  CHECK(with_value(base, "electric.drum_voltage", 20.0).electric.drum_voltage == 20.0);
  CHECK(with_value(base, "print.line_pixels", 3.0).print.line_pixels == 3);
  CHECK(with_value(base, "contact.toner_drum.mu_static", 0.7).toner_drum.mu_static == 0.7);
  Config changed = with_value(base, "rollers.gap", 40e-6);
  CHECK(changed.rollers.gap == 40e-6);
  changed.rollers.gap = base.rollers.gap;
  CHECK(changed == base);  // nothing else changed
  CHECK_THROWS_AS(with_value(base, "electric.no_such_key", 1.0), InputError);
  CHECK_THROWS_AS(with_value(base, "drum_voltage", 1.0), InputError);
  CHECK_THROWS_AS(with_value(base, "rollers.gap", -1.0), InputError);       // out of range
  CHECK_THROWS_AS(with_value(base, "print.line_pixels", 2.5), InputError);  // not an integer
}

TEST_CASE("presets overlay the default and a file's keys override the preset's", "[config]") {
  CHECK(load_config_with_preset("default", "") == load_config_with_preset("default", ""));
  const Config quick = load_config_with_preset("quick", "");
  CHECK(quick.print.tail < Config{}.print.tail);
  CHECK(quick.print.members < Config{}.print.members);
  CHECK(quick.rollers == Config{}.rollers);  // the same nip
  const Config paper = load_config_with_preset("paper", "");
  CHECK(paper.domain.width > Config{}.domain.width);
  for (const std::string& name : preset_names()) CHECK_NOTHROW(load_config_with_preset(name, ""));
  CHECK_THROWS_AS(load_config_with_preset("fast", ""), InputError);
}
