// tonerdem print: one line print (one ensemble member); prints the coverage summary.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "apps/commands.hpp"
#include "apps/config_choice.hpp"
#include "apps/json.hpp"
#include "core/config_toml.hpp"
#include "core/figures.hpp"
#include "core/line_print.hpp"
#include "core/observers.hpp"
#include "core/run.hpp"

namespace tonerdem::cli {
namespace {

struct PrintOptions {
  ConfigChoice config;
  std::string snapshot, trajectory;
  std::uint64_t member = 0;
  int threads = 1;
  double snapshot_time = -1.0;             ///< [s]; < 0: mid-line
  std::vector<double> snapshot_window_um;  ///< x range [um]; empty: the nip
  bool json = false, quiet = false;
};

void run_print(const PrintOptions& o) {
  const Config c = o.config.load();
  omp_set_num_threads(o.threads);
  const PrintPlan plan = plan_print(c);
  LinePrintHooks hooks;
  hooks.progress = [&](const PrintProgress& s) {
    if (o.quiet) return;
    std::fprintf(stderr, "\r[print] %5.1f%%  ETA %.0f s  %.3g particle-steps/s  %zu particles ",
                 100.0 * s.fraction, s.elapsed_s * (1.0 - s.fraction) / s.fraction,
                 s.particle_steps / s.elapsed_s, s.bodies);
  };

  if (!o.snapshot.empty()) {
    hooks.snapshot_time =
        o.snapshot_time >= 0.0 ? o.snapshot_time : 0.5 * (plan.track_on + plan.track_off);
    SnapshotView view;
    if (o.snapshot_window_um.size() == 2)
      view = {o.snapshot_window_um[0] * 1e-6, o.snapshot_window_um[1] * 1e-6};
    hooks.snapshot = [&, view](const ParticleStore& p) {
      char title[160];
      std::snprintf(title, sizeof title, "The nip at t = %.4g ms (line %.4g-%.4g ms), member %llu",
                    hooks.snapshot_time * 1e3, plan.track_on * 1e3, plan.track_off * 1e3,
                    static_cast<unsigned long long>(o.member));
      write_nip_snapshot_png(o.snapshot, p, c, title, view);
    };
  }
  // Trajectories: an HDF5 file of snapshots every output.snapshot_interval with its XDMF sidecar,
  // committed (renamed from its .partial) only when the print finished.
  std::optional<io::Hdf5File> file;
  std::optional<SnapshotRecorder> frames;
  if (!o.trajectory.empty()) {
    file.emplace(io::Hdf5File::create(o.trajectory));
    write_provenance(*file, c, o.threads, "line print");
    file->set_attribute("/provenance", "member", static_cast<std::int64_t>(o.member));
    frames.emplace(*file);
    hooks.observe_every = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(c.output.snapshot_interval / c.simulation.dt)));
    hooks.observe = [&](const Simulation& sim) { frames->record(sim); };
  }
  const LinePrintResult r = run_line_print(c, o.member, hooks);
  if (file) {
    file->commit();
    const std::filesystem::path h5(o.trajectory);
    frames->write_xdmf(std::filesystem::path(h5).replace_extension(".xmf").string(),
                       h5.filename().string());
  }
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
  o->config.add_to(c);
  c->add_option("--member", o->member, "ensemble member index (its own random inflow)");
  c->add_option("--threads", o->threads, "OpenMP threads")->check(CLI::PositiveNumber);
  c->add_option("--snapshot", o->snapshot, "PNG of the nip, particles coloured by charge");
  c->add_option("--snapshot-time", o->snapshot_time, "time of the snapshot [s] (default: mid-line)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--snapshot-window", o->snapshot_window_um,
                "x range of the snapshot: LO HI [um] (default: the nip, +-5 gaps)")
      ->expected(2);
  c->add_option("--trajectory", o->trajectory,
                "HDF5 file of snapshots every output.snapshot_interval, with an XDMF sidecar "
                "(.xmf) for ParaView");
  c->add_flag("--json", o->json, "print one JSON object");
  c->add_flag("--quiet", o->quiet, "no progress line");
  c->callback([o] { run_print(*o); });
}

}  // namespace tonerdem::cli
