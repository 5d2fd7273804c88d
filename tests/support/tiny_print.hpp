#pragma once
// The short line prints the print, checkpoint, fault and ensemble tests share: as TOML (for the
// command line) and as a Config.
#include <string>

#include "core/config.hpp"
#include "core/config_toml.hpp"

namespace tonerdem::testing {

/// One 42 um pixel (600 dpi) in a 0.2 mm window: a few dozen particles, ~3e5 steps (about a
/// second in Release).
inline const std::string kTinyPrintToml =
    "[domain]\nwidth = 0.2e-3\n[print]\nline_pixels = 1\nline_start = 0.08e-3\n"
    "tail = 0.01e-3\nrecord_x = 0.08e-3\n";

/// One 21 um pixel (1200 dpi), the line switched on earlier: about half a second per member.
inline const std::string kShortPrintToml =
    "[domain]\nwidth = 0.2e-3\n[print]\nresolution_dpi = 1200.0\nline_pixels = 1\n"
    "line_start = 0.04e-3\ntail = 0.01e-3\nrecord_x = 0.04e-3\n";

inline Config tiny_print() { return load_config(kTinyPrintToml, "the tiny print"); }

/// The short print as a 3-member ensemble.
inline Config short_ensemble() {
  return load_config(kShortPrintToml + "members = 3\n", "the short ensemble");
}

}  // namespace tonerdem::testing
