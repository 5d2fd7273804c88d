// Hostile and inconsistent configurations (docs/robustness.md): non-finite numbers, geometry that
// does not fit the nip, sizes beyond memory, and text that toml++ 3.3 would mis-parse.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/toml_shield.hpp"

using Catch::Contains;
using tonerdem::InputError;

namespace {

tonerdem::Config load(const std::string& text) { return tonerdem::load_config(text, "bad.toml"); }

}  // namespace

TEST_CASE("non-finite, inconsistent and oversized values name the key and the limit", "[config]") {
  struct Bad {
    std::string text, names, says;
  };
  const std::vector<Bad> cases{
      {"[simulation]\nskin = +nan\n", "simulation.skin", "finite number, got nan"},
      {"[toner]\nradius_mean = -nan\n", "toner.radius_mean", "finite number, got nan"},
      {"[toner]\ndensity = inf\n", "toner.density", "finite number, got inf"},
      {"[print]\nrecord_x = nan\n", "print.record_x", "finite number, got nan"},
      {"[domain]\ngravity = [nan, 0.0]\n", "domain.gravity[0]", "finite number, got nan"},
      {"[toner]\ncount = inf\n", "toner.count", "expected an integer, got a float"},
      {"[electric]\nenabled = nan\n", "electric.enabled", "expected true or false"},
      {"[domain]\nwidth = 0.05\n", "domain.width",
       "must be <= min(rollers.imaging_radius, rollers.drum_radius) = 0.01 m"},
      {"[rollers]\ndrum_radius = 2e-4\n", "domain.width", "= 2e-4 m"},
      {"[rollers]\ngap = 5e-6\n", "rollers.gap", "largest toner sphere diameter"},
      {"[toner]\nradius_mean = 20e-6\n", "rollers.gap", "got 3e-5 m"},
      {"[toner]\nfill_height = 40e-6\n", "toner.fill_height", "< rollers.gap"},
      {"[print]\nrecord_x = 1.0\n", "print.record_x", "must be in (0, domain.width / 2"},
      {"[simulation]\nduration = 1e300\n", "simulation.duration", "at most 2^53 steps"},
      {"[toner]\ncount = 9223372036854775807\n", "toner.count", "must be at most 1e9"},
      {"[print]\nmembers = 10000000\n", "print.members", "must be at most 1e6"},
      {"[magnet]\nmodel = \"map\"\n", "magnet.map_file", "must name a field map"},
  };
  for (const Bad& bad : cases) {
    INFO(bad.text);
    REQUIRE_THROWS_AS(load(bad.text), InputError);
    REQUIRE_THROWS_WITH(load(bad.text),
                        Contains("bad.toml: ") && Contains(bad.names) && Contains(bad.says));
  }
}

TEST_CASE("text toml++ 3.3 would mis-parse is refused or read exactly", "[config]") {
  // Outside strings: refused with the parser's message, in the file's own characters.
  REQUIRE_THROWS_WITH(load("[toner]\ncount = 3\u00b5\n"),
                      Contains("TOML syntax error at line 2") && Contains("\u00b5"));
  REQUIRE_THROWS_WITH(load("[simulation]\nskin = 0e-7'\u00bd\n"), Contains("line 2"));
  REQUIRE_THROWS_WITH(load("[toner\u3001]\n"), Contains("line 1") && Contains("\u3001"));
  // In comments and strings, and after a line-ending backslash: read as written.
  const tonerdem::Config c = load(
      "# 4 \u00b5m at 20 \u00b0C \u00b1 1\n[magnet]  # \u2c5e\nmodel = \"map\"\n"
      "map_file = \"\"\"\\\n  \u00a7\u00b5\ufefe\u3000\u3001.csv\"\"\"\n");
  CHECK(c.magnet.map_file == "\u00a7\u00b5\ufefe\u3000\u3001.csv");
  CHECK(load(tonerdem::to_toml(c)) == c);
  // The placeholders' private-use block is refused, with its position.
  REQUIRE_THROWS_WITH(load("# ok\n[magnet]\nmap_file = \"a\ue123\"\n"),
                      Contains("bad.toml: line 3, column 14: the private-use character U+E123"));
}

TEST_CASE("the shield maps every BMP character back exactly", "[config]") {
  std::string all;
  for (char32_t cp = 0x80; cp <= 0xFFFF; ++cp) {
    if ((cp >= 0xD800 && cp <= 0xDFFF) || (cp >= 0xE000 && cp <= 0xEBCA)) continue;
    if (cp < 0x800) {
      all += static_cast<char>(0xC0 | cp >> 6);
    } else {
      all += static_cast<char>(0xE0 | cp >> 12);
      all += static_cast<char>(0x80 | (cp >> 6 & 0x3F));
    }
    all += static_cast<char>(0x80 | (cp & 0x3F));
  }
  const std::string shielded = tonerdem::shield_toml_text(all, "all");
  CHECK(shielded != all);
  CHECK(tonerdem::unshield_toml_text(shielded) == all);
  const std::string malformed = "\xc3(\xe2\x82\xff\x80";  // copied byte for byte
  CHECK(tonerdem::shield_toml_text(malformed, "m") == malformed);
}

TEST_CASE("to_toml escapes control characters in strings, so they load back", "[config]") {
  tonerdem::Config c;
  c.magnet.map_file = std::string("a\nb\x01\x7f\t\"\\c") + '\0' + "d";
  const std::string text = tonerdem::to_toml(c);
  CHECK(text.find("map_file = \"a\\u000Ab\\u0001\\u007F\\u0009\\\"\\\\c\\u0000d\"") !=
        std::string::npos);
  CHECK(load(text).magnet.map_file == c.magnet.map_file);
}
