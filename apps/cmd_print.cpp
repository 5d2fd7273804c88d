// tonerdem print: one line print (one ensemble member); prints the coverage summary. With
// --checkpoint it saves its state now and then and on SIGINT/SIGTERM; --restart continues a saved
// print bitwise as if it had not stopped.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "apps/config_choice.hpp"
#include "apps/interrupt.hpp"
#include "apps/json.hpp"
#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/figures.hpp"
#include "core/line_print.hpp"
#include "core/observers.hpp"
#include "core/resource_usage.hpp"
#include "core/run.hpp"
#include "tonerdem/provenance.hpp"

namespace tonerdem::cli {
namespace {

struct PrintOptions {
  ConfigChoice config;
  std::string snapshot, trajectory;
  std::string checkpoint, restart;
  double checkpoint_interval_s = 600.0;
  std::uint64_t checkpoint_steps = 0;
  std::uint64_t member = 0;
  int threads = 1;
  double snapshot_time = -1.0;             ///< [s]; < 0: mid-line
  std::vector<double> snapshot_window_um;  ///< x range [um]; empty: the nip
  bool json = false, quiet = false;
};

/// The print to run: a fresh one, or the one saved in --restart's checkpoint.
LinePrint start_print(const PrintOptions& o) {
  if (o.restart.empty()) return LinePrint(o.config.load(), o.member);
  LinePrint print = LinePrint::from_checkpoint(o.restart);
  if (print.origin()->git_hash != provenance::git_hash)
    std::fprintf(stderr,
                 "tonerdem: warning: %s was written by tonerdem %s; this is %s: the continuation "
                 "is bitwise the uninterrupted run only for the same code\n",
                 o.restart.c_str(), print.origin()->git_hash.c_str(), provenance::git_hash);
  return print;
}

/// Below this many bodies per thread a step's loops are too short to share: the threads spend
/// the step forking and waiting (hex2d on 2 threads: 0.4-0.8x at 150-300 bodies, ~1x at 600;
/// docs/PERFORMANCE.md §5).
constexpr std::size_t kBodiesPerThread = 500;

void warn_if_too_few_to_share(const LinePrint& print, int threads) {
  const std::size_t bodies = print.simulation().body_count();
  if (threads < 2 || bodies >= kBodiesPerThread * static_cast<std::size_t>(threads)) return;
  std::fprintf(stderr,
               "tonerdem: warning: --threads %d on a print of %zu particles: its loops are too "
               "short to share, and it will likely run slower than on one thread "
               "(docs/PERFORMANCE.md §5); `tonerdem ensemble --workers` runs whole prints side "
               "by side instead\n",
               threads, bodies);
}

void run_print(const PrintOptions& o) {
  omp_set_num_threads(o.threads);
  LinePrint print = start_print(o);
  warn_if_too_few_to_share(print, o.threads);
  const Config& c = print.config();
  const PrintPlan& plan = print.plan();
  const std::uint64_t member = print.member();
  LinePrintHooks hooks;
  ResidentSet last_rss;  // at the last progress report, while the print's state is alive
  hooks.progress = [&](const PrintProgress& s) {
    last_rss = resident_set();
    if (o.quiet) return;
    const ResidentSet& rss = last_rss;
    std::fprintf(stderr,
                 "\r[print] %5.1f%%  step %llu  ETA %.0f s  %.3g particle-steps/s  %zu particles "
                 "(+%llu -%llu)  RSS %.1f MiB, peak %.1f ",
                 100.0 * s.fraction, static_cast<unsigned long long>(s.step),
                 s.elapsed_s * (1.0 - s.fraction) / s.fraction, s.particle_steps / s.elapsed_s,
                 s.bodies, static_cast<unsigned long long>(s.inflow_added),
                 static_cast<unsigned long long>(s.removed), rss.current_mib(), rss.peak_mib());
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
                    static_cast<unsigned long long>(member));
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
    file->set_attribute("/provenance", "member", static_cast<std::int64_t>(member));
    frames.emplace(*file);
    hooks.observe_every = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(c.output.snapshot_interval / c.simulation.dt)));
    hooks.observe = [&](const Simulation& sim) { frames->record(sim); };
  }
  CheckpointPolicy checkpoints;
  checkpoints.path = o.checkpoint.empty() ? o.restart : o.checkpoint;
  checkpoints.every_steps = o.checkpoint_steps;
  checkpoints.every_seconds = o.checkpoint_interval_s;
  std::optional<SignalStop> signals;
  if (!checkpoints.path.empty()) {
    signals.emplace(
        "\ntonerdem: writing the checkpoint after this step (signal again to abandon it)\n",
        "\ntonerdem: abandoned; the last checkpoint is kept\n");
    checkpoints.stop_requested = [&] { return signals->signal() != 0; };
  }
  LinePrintResult r;
  try {
    r = run_line_print(print, hooks, checkpoints);
  } catch (const PrintStopped& e) {
    throw Interrupted(std::string(e.what()) + "; continue with `tonerdem print --restart " +
                          checkpoints.path + "`",
                      128 + signals->signal());
  }
  if (!checkpoints.path.empty()) std::filesystem::remove(checkpoints.path);  // finished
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
  const bool accounting_ok = r.bodies_initial + r.inflow_added - r.bodies_removed == r.bodies_end;
  ResidentSet rss = resident_set();  // the peak is the run's; the current value, the last report's
  if (last_rss.current_bytes > 0) rss.current_bytes = last_rss.current_bytes;
  if (o.json) {
    JsonObject j;
    char digest[17];
    std::snprintf(digest, sizeof digest, "%016llx",
                  static_cast<unsigned long long>(r.state_digest));
    j.add("member", static_cast<long>(member)).add("steps", static_cast<long>(r.steps));
    j.add("state_digest", std::string(digest));
    j.add("line_length_um", plan.line_length * 1e6).add("covered_um", covered_um);
    j.add("footprints", static_cast<long>(r.footprints)).add("wall_s", r.wall_seconds);
    j.add("particle_steps_per_s", r.particle_steps / r.wall_seconds);
    j.add("particle_steps", r.particle_steps);
    j.add("bodies_initial", static_cast<long>(r.bodies_initial));
    j.add("inflow_added", static_cast<long>(r.inflow_added));
    j.add("bodies_removed", static_cast<long>(r.bodies_removed));
    j.add("bodies_end", static_cast<long>(r.bodies_end));
    j.add_bool("accounting_ok", accounting_ok).add_bool("ids_unique", r.ids_unique);
    j.add("rss_mib", rss.current_mib()).add("peak_rss_mib", rss.peak_mib());
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("line print, member %llu: %llu steps in %.1f s (%.3g particle-steps/s)\n",
                static_cast<unsigned long long>(member), static_cast<unsigned long long>(r.steps),
                r.wall_seconds, r.particle_steps / r.wall_seconds);
    std::printf("line %.1f um; covered %.1f um of the drum (%zu particles recorded on the drum)\n",
                plan.line_length * 1e6, covered_um, r.footprints);
    std::printf(
        "particles: %llu at t = 0 + %llu inflow - %llu outflow = %zu present (%s; IDs %s)\n",
        static_cast<unsigned long long>(r.bodies_initial),
        static_cast<unsigned long long>(r.inflow_added),
        static_cast<unsigned long long>(r.bodies_removed), r.bodies_end,
        accounting_ok ? "balanced" : "NOT BALANCED", r.ids_unique ? "unique" : "DUPLICATED");
    std::printf("memory: resident %.1f MiB at the last progress report, peak %.1f MiB\n",
                rss.current_mib(), rss.peak_mib());
  }
}

}  // namespace

void register_print(CLI::App& app) {
  auto o = std::make_shared<PrintOptions>();
  CLI::App* c = app.add_subcommand("print", "One line print (one ensemble member)");
  o->config.add_to(c);
  c->add_option("--member", o->member, "ensemble member index (its own random inflow)");
  c->add_option("--threads", o->threads, "OpenMP threads")->check(at_least(1));
  c->add_option("--snapshot", o->snapshot, "PNG of the nip, particles coloured by charge");
  c->add_option("--snapshot-time", o->snapshot_time, "time of the snapshot [s] (default: mid-line)")
      ->check(non_negative());
  c->add_option("--snapshot-window", o->snapshot_window_um,
                "x range of the snapshot: LO HI [um] (default: the nip, +-5 gaps)")
      ->expected(2);
  c->add_option("--trajectory", o->trajectory,
                "HDF5 file of snapshots every output.snapshot_interval, with an XDMF sidecar "
                "(.xmf) for ParaView");
  c->add_option("--checkpoint", o->checkpoint,
                "checkpoint file, written every --checkpoint-interval and on SIGINT/SIGTERM "
                "(default with --restart: the restart file); removed when the print finishes");
  c->add_option("--checkpoint-interval", o->checkpoint_interval_s,
                "wall seconds between checkpoints (0: none by time)")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
  c->add_option("--checkpoint-steps", o->checkpoint_steps,
                "also checkpoint every N steps (0: not by steps)");
  c->add_option("--restart", o->restart,
                "continue the print saved in this checkpoint (its configuration and member)");
  c->add_flag("--json", o->json, "print one JSON object");
  c->add_flag("--quiet", o->quiet, "no progress line");
  c->callback([o, c] {
    if (!o->restart.empty())
      for (const char* opt : {"--config", "--preset", "--member"})
        if (c->count(opt) > 0)
          throw InputError(std::string(opt) +
                           " cannot be given with --restart: the checkpoint holds the print's "
                           "configuration and member");
    run_print(*o);
  });
}

}  // namespace tonerdem::cli
