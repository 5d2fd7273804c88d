#pragma once
// Each subcommand lives in its own apps/cmd_<name>.cpp and adds itself to the CLI11 app here.
// A subcommand reports bad input by throwing tonerdem::InputError (main prints it, exit status 2),
// a stop on a signal by throwing cli::Interrupted (apps/interrupt.hpp: exit status 128 + signal).
#include <CLI/CLI.hpp>

namespace tonerdem::cli {

void register_config(CLI::App& app);
void register_run(CLI::App& app);
void register_collide(CLI::App& app);
void register_bench(CLI::App& app);
void register_bench_compare(CLI::App& bench);  ///< `bench compare`, from register_bench
void register_forces(CLI::App& app);
void register_print(CLI::App& app);
void register_ensemble(CLI::App& app);
void register_merge(CLI::App& app);
void register_sweep(CLI::App& app);

}  // namespace tonerdem::cli
