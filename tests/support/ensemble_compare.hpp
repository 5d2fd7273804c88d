#pragma once
// Two ensemble files hold the same results: configuration, members (all but their wall times),
// aggregate curve and fits, bit for bit.
#include <bit>
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/hdf5_file.hpp"

namespace tonerdem::testing {

/// Bitwise equality of doubles: NaN (a failed member's row, a failed fit) equals the same NaN.
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

inline void check_same_ensemble(const std::string& a, const std::string& b) {
  const io::Hdf5File fa = io::Hdf5File::open_read(a), fb = io::Hdf5File::open_read(b);
  CHECK(fa.get_attribute_string("/config", "toml") == fb.get_attribute_string("/config", "toml"));
  for (const char* d : {"/members/coverage", "/members/particle_steps", "/members/steps",
                        "/members/bodies_end", "/members/footprints", "/members/inflow_particles",
                        "/aggregate/coverage", "/aggregate/position_um"}) {
    INFO(d);
    REQUIRE(fa.exists(d));
    REQUIRE(fb.exists(d));
    CHECK(same_bits(fa.read_doubles(d), fb.read_doubles(d)));
  }
  for (const char* g : {"/fit/front", "/fit/back"}) {
    INFO(g);
    REQUIRE(fa.exists(g) == fb.exists(g));
    if (!fa.exists(g)) continue;
    for (const char* key :
         {"sharpness_um", "ci95_lower_um", "ci95_upper_um", "amplitude", "centre_m", "scale_m"})
      CHECK(same_bits(fa.get_attribute_double(g, key), fb.get_attribute_double(g, key)));
  }
  REQUIRE(fa.has_attribute("/fit", "error") == fb.has_attribute("/fit", "error"));
  if (fa.has_attribute("/fit", "error"))
    CHECK(fa.get_attribute_string("/fit", "error") == fb.get_attribute_string("/fit", "error"));
}

}  // namespace tonerdem::testing
