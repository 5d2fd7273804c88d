// tonerdem print: one line print (one ensemble member); prints the coverage summary.
#include <omp.h>

#include <cstdio>
#include <memory>

#include "apps/commands.hpp"
#include "apps/json.hpp"
#include "core/config_toml.hpp"
#include "core/figures.hpp"
#include "core/line_print.hpp"

namespace tonerdem::cli {
namespace {

struct PrintOptions {
  std::string config, snapshot;
  std::uint64_t member = 0;
  int threads = 1;
  bool json = false, quiet = false;
};

void run_print(const PrintOptions& o) {
  const Config c = load_config_or_default(o.config);
  omp_set_num_threads(o.threads);
  const PrintPlan plan = plan_print(c);
  LinePrintHooks hooks;
  hooks.progress = [&](double f) {
    if (!o.quiet) std::fprintf(stderr, "\r[print] %5.1f%%", 100.0 * f);
  };
  if (!o.snapshot.empty()) {
    hooks.snapshot_time = 0.5 * (plan.track_on + plan.track_off);  // in the middle of the line
    hooks.snapshot = [&](const ParticleStore& p) {
      write_nip_snapshot_png(
          o.snapshot, p, c,
          "The nip in the middle of the line print, member " + std::to_string(o.member));
    };
  }
  const LinePrintResult r = run_line_print(c, o.member, hooks);
  if (!o.quiet) std::fprintf(stderr, "\n");
  double covered = 0.0;
  for (double v : r.coverage.value) covered += v;
  const double covered_um = covered * c.print.coverage_bin * 1e6;
  if (o.json) {
    JsonObject j;
    j.add("member", static_cast<long>(o.member)).add("steps", static_cast<long>(r.steps));
    j.add("line_length_um", plan.line_length * 1e6).add("covered_um", covered_um);
    j.add("footprints", static_cast<long>(r.footprints)).add("wall_s", r.wall_seconds);
    j.add("particle_steps_per_s", r.particle_steps / r.wall_seconds);
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("line print, member %llu: %llu steps in %.1f s (%.3g particle-steps/s)\n",
                static_cast<unsigned long long>(o.member), static_cast<unsigned long long>(r.steps),
                r.wall_seconds, r.particle_steps / r.wall_seconds);
    std::printf("line %.1f um; covered %.1f um of the drum (%zu particles recorded on the drum)\n",
                plan.line_length * 1e6, covered_um, r.footprints);
  }
}

}  // namespace

void register_print(CLI::App& app) {
  auto o = std::make_shared<PrintOptions>();
  CLI::App* c = app.add_subcommand("print", "One line print (one ensemble member)");
  c->add_option("--config", o->config, "TOML configuration (default: the embedded one)");
  c->add_option("--member", o->member, "ensemble member index (its own random inflow)");
  c->add_option("--threads", o->threads, "OpenMP threads")->check(CLI::PositiveNumber);
  c->add_option("--snapshot", o->snapshot,
                "PNG of the nip, particles coloured by charge, mid-line");
  c->add_flag("--json", o->json, "print one JSON object");
  c->add_flag("--quiet", o->quiet, "no progress line");
  c->callback([o] { run_print(*o); });
}

}  // namespace tonerdem::cli
