#pragma once
// Named configuration presets: TOML overlays on the embedded default (docs/PHYSICS.md §9), under a
// user's file. `quick`: the 50-member ensemble in about 10 minutes on 2 cores; `paper`: the papers'
// scale (about 10,000 particles, 15 ms of process time, 50 prints).
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"

namespace tonerdem {

/// The names of the presets ("default" is the embedded configuration itself).
std::vector<std::string> preset_names();

/// The preset's TOML overlay (empty for "default"); InputError naming the known presets otherwise.
std::string_view preset_toml(std::string_view name);

/// The configuration of preset `preset` with the file at `path` (if not empty) on top: the file's
/// keys win. Errors name the file (or the preset) and the key, as load_config does.
Config load_config_with_preset(std::string_view preset, const std::string& path);

}  // namespace tonerdem
