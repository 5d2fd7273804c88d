// `tonerdem config`: prints the complete default configuration (commented TOML) to stdout, the
// starting point of a run's config file; with --preset, that preset's complete configuration.
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "core/config_toml.hpp"
#include "core/presets.hpp"

namespace tonerdem::cli {

void register_config(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "config", "Print the default configuration (TOML, every key with unit and range) to stdout");
  auto preset = std::make_shared<std::string>("default");
  cmd->add_option("--preset", *preset, "print this preset's complete configuration instead")
      ->capture_default_str();
  cmd->callback([preset] {
    if (*preset == "default")
      std::cout << default_config_toml() << std::flush;
    else
      std::cout << to_toml(load_config_with_preset(*preset, "")) << std::flush;
  });
}

}  // namespace tonerdem::cli
