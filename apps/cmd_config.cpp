// `tonerdem config`: prints the complete default configuration (commented TOML) to stdout, the
// starting point of a run's config file.
#include <iostream>

#include "apps/commands.hpp"
#include "core/config_toml.hpp"

namespace tonerdem::cli {

void register_config(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "config", "Print the default configuration (TOML, every key with unit and range) to stdout");
  cmd->callback([] { std::cout << default_config_toml() << std::flush; });
}

}  // namespace tonerdem::cli
