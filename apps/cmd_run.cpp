// tonerdem run: the main job on a config file or the embedded default configuration.
#include <cstdio>
#include <memory>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "core/config_toml.hpp"
#include "core/run.hpp"

namespace tonerdem::cli {

void register_run(CLI::App& app) {
  auto config_path = std::make_shared<std::string>();
  auto o = std::make_shared<RunOptions>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* c =
      app.add_subcommand("run", "Run the demo scenario (toner settling between the rollers)");
  c->add_option("--config", *config_path,
                "TOML configuration (default: the embedded one, see `tonerdem config`)");
  c->add_option("--output", o->output,
                "HDF5 output file (an XDMF sidecar .xmf is written beside it)");
  c->add_option("--threads", o->threads, "OpenMP threads")->check(at_least(1));
  c->add_flag("--quiet", *quiet, "no progress line");
  c->callback([=] {
    const Config cfg = load_config_or_default(*config_path);
    o->progress = !*quiet;
    const RunSummary s = run_settling(cfg, *o);
    std::printf("ran %llu steps in %.2f s (%.3g particle-steps/s, %d threads)\n",
                static_cast<unsigned long long>(s.steps), s.wall_seconds, s.particle_steps_per_s,
                o->threads);
    std::printf("particles: %zu placed, %zu in the nip window at the end\n", s.bodies_start,
                s.bodies_end);
    std::printf("output: %s (%zu snapshots; open %s in ParaView)\n", s.output.c_str(), s.snapshots,
                s.xdmf.c_str());
  });
}

}  // namespace tonerdem::cli
