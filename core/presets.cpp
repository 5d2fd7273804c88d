#include "core/presets.hpp"

#include <array>
#include <utility>

#include "core/config_toml.hpp"
#include "core/errors.hpp"

namespace tonerdem {
namespace {

// Each overlay changes only what the preset is about; docs/PHYSICS.md §9 gives the reasons.
constexpr std::array<std::pair<std::string_view, std::string_view>, 3> kPresets{{
    {"default", ""},
    {"quick",
     // The default nip and line with a shorter tail after the line, and 20 prints instead of 50
     // (a print takes ~1 min on one core).
     "[print]\n"
     "tail = 0.02e-3\n"
     "members = 20\n"},
    {"paper",
     // The papers' process scale: ~15 ms of process time, 50 prints, larger rollers and a 6 mm
     // window, a 55 um toner layer on the DI-drum (on the roller it settles to ~45 um, so the gap
     // is 50 um: at 60 um a print lifted 8 particles), a 32-pixel line recorded 2.5 mm downstream
     // of the nip. Not their ~10,000 particles (~750 at t = 0, ~1,750 at the end): a magnetic
     // brush on the imaging roller thick enough for that jams the nip (docs/robustness.md), so
     // the roller carries no layer, as in the default.
     "[rollers]\n"
     "imaging_radius = 0.02\n"
     "drum_radius = 0.03\n"
     "gap = 50e-6\n"
     "[domain]\n"
     "width = 6e-3\n"
     "[print]\n"
     "inflow_thickness = 55e-6\n"
     "inflow_packing = 0.6\n"
     "line_pixels = 32\n"
     "line_start = 1.5e-3\n"
     "record_x = 2.5e-3\n"},
}};

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : kPresets) names.emplace_back(name);
  return names;
}

std::string_view preset_toml(std::string_view name) {
  for (const auto& [known, text] : kPresets)
    if (known == name) return text;
  std::string list;
  for (const auto& [known, text] : kPresets)
    list += (list.empty() ? "" : ", ") + std::string(known);
  throw InputError("unknown preset '" + std::string(name) + "'; the presets are " + list);
}

Config load_config_with_preset(std::string_view preset, const std::string& path) {
  const Config base =
      load_config(preset_toml(preset), "<preset " + std::string(preset) + ">", Config{});
  return path.empty() ? base : load_config_file(path, base);
}

}  // namespace tonerdem
