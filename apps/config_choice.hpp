#pragma once
// The configuration options every scenario subcommand shares: --config FILE over --preset NAME.
#include <CLI/CLI.hpp>
#include <string>

#include "core/config.hpp"
#include "core/presets.hpp"

namespace tonerdem::cli {

struct ConfigChoice {
  std::string file, preset = "default";

  void add_to(CLI::App* cmd) {
    cmd->add_option("--config", file, "TOML configuration; its keys override the preset's");
    cmd->add_option("--preset", preset, "default, quick (the ensemble in ~10 min) or paper")
        ->capture_default_str();
  }
  Config load() const { return load_config_with_preset(preset, file); }
};

}  // namespace tonerdem::cli
