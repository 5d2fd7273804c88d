// tonerdem: the command line. Subcommands register themselves (apps/commands.hpp).
#include <unistd.h>

#include <cstdio>
#include <exception>

#include "apps/commands.hpp"
#include "apps/interrupt.hpp"
#include "core/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tonerdem: DEM engine for toner in the development nip of a Direct Imaging printer"};
  app.require_subcommand(1);
  tonerdem::cli::register_config(app);
  tonerdem::cli::register_run(app);
  tonerdem::cli::register_collide(app);
  tonerdem::cli::register_bench(app);
  tonerdem::cli::register_forces(app);
  tonerdem::cli::register_print(app);
  tonerdem::cli::register_ensemble(app);
  tonerdem::cli::register_merge(app);
  tonerdem::cli::register_sweep(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a subcommand's own exit status (bench compare)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const tonerdem::InputError& e) {
    std::fprintf(stderr, "tonerdem: error: %s\n", e.what());
    return 2;
  } catch (const tonerdem::NumericalFault& e) {  // a blow-up (docs/robustness.md)
    // Past a progress line on a terminal.
    if (::isatty(STDERR_FILENO)) std::fputc('\n', stderr);
    std::fprintf(stderr, "tonerdem: numerical fault: %s\n", e.what());
    return tonerdem::kNumericalFaultExitStatus;
  } catch (const tonerdem::cli::Interrupted& e) {
    std::fprintf(stderr, "tonerdem: interrupted: %s\n", e.what());
    return e.exit_status();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tonerdem: fatal: %s\n", e.what());
    return 1;
  }
  return 0;
}
