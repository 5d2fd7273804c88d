// tonerdem ensemble: N line prints concurrently (or a slice of them, or the rest of an interrupted
// run; over the ranks of an MPI job when started by mpirun), the averaged coverage and the edge
// sharpness; tonerdem analyze: the same analysis from an ensemble file.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <regex>
#include <set>
#include <stdexcept>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "apps/ensemble_report.hpp"
#include "apps/interrupt.hpp"
#include "core/config_toml.hpp"
#include "core/ensemble_file.hpp"
#include "core/ensemble_job.hpp"
#include "core/errors.hpp"
#include "core/member_store.hpp"
#include "core/presets.hpp"
#ifdef TONERDEM_MPI
#include "apps/mpi/mpi_process_group.hpp"
#endif

namespace tonerdem::cli {
namespace {

struct EnsembleCliOptions {
  std::string config, preset = "default", output = "tonerdem_ensemble.h5", members, resume;
  int workers = 1;
  double checkpoint_interval_s = 0.0;
  bool json = false, quiet = false;
};

std::unique_ptr<ProcessGroup> process_group() {
#ifdef TONERDEM_MPI
  if (launched_by_mpi()) return std::make_unique<MpiProcessGroup>();
#endif
  return std::make_unique<SingleProcess>();
}

/// --members: "N" (members 0..N-1 of an ensemble of N) or "A:B" (members A..B-1 of the
/// configuration's print.members).
void apply_members(const std::string& arg, EnsembleRequest& rq) {
  Config& c = *rq.config;
  rq.last = static_cast<std::size_t>(c.print.members);
  if (arg.empty()) return;
  std::smatch m;
  if (std::regex_match(arg, m, std::regex(R"(([0-9]{1,9}))"))) {
    rq.last = std::stoul(m[1]);
    c.print.members = static_cast<std::int64_t>(rq.last);
  } else if (std::regex_match(arg, m, std::regex(R"(([0-9]{1,9}):([0-9]{1,9}))"))) {
    rq.first = std::stoul(m[1]);
    rq.last = std::stoul(m[2]);
  } else {
    throw InputError("--members: expected N or A:B, got '" + arg + "'");
  }
}

/// Test hook (tests/cli/test_ensemble_cli.cpp): TONERDEM_TEST_FAULT_MEMBERS="K1,K2,..." makes
/// those members fail with a real NumericalFault, by checking every step against an overlap limit
/// of 1e-9 radii that their first contact exceeds. Nothing when unset.
std::function<void(std::size_t, Config&)> fault_injection() {
  const char* env = std::getenv("TONERDEM_TEST_FAULT_MEMBERS");
  if (env == nullptr || *env == '\0') return {};
  std::set<std::size_t> members;
  const std::string text = env;
  const std::regex item(R"(([0-9]{1,9}))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), item); it != std::sregex_iterator();
       ++it)
    members.insert(std::stoul((*it)[1]));
  return [members](std::size_t k, Config& c) {
    if (!members.contains(k)) return;
    c.health.check_interval = 1;
    c.health.max_overlap_fraction = 1e-9;
  };
}

void summarize(const EnsembleOutcome& out, const EnsembleCliOptions& o, const std::string& path,
               int ranks) {
  const EnsembleSlice& s = out.slice;
  if (s.complete()) {
    const EnsembleResult& r = *out.aggregate;
    if (!r.sharpness) analysis_failed(r.members, path, r.analysis_error);
    const std::string png = report_ensemble(path, r.members, *r.sharpness, o.json);
    if (o.json) return;
    std::printf("%zu members (%zu failed), results: %s, picture: %s\n", s.size(), r.failed.size(),
                path.c_str(), png.c_str());
  } else if (o.json) {
    std::printf(
        "{\"first_member\": %zu, \"last_member\": %zu, \"ensemble_members\": %zu, "
        "\"failed_members\": %zu}\n",
        s.first, s.last, s.total, out.failed);
    return;
  } else {
    std::printf("%s in %s (%zu failed): merge the slices with `tonerdem merge`\n",
                s.describe().c_str(), path.c_str(), out.failed);
  }
  if (out.computed > 0)
    std::printf("%zu computed in %.1f s (%.3g particle-steps/s, %d workers x %d ranks)\n",
                out.computed, out.wall_seconds, out.particle_steps / out.wall_seconds, o.workers,
                ranks);
}

void run(const EnsembleCliOptions& o) {
  EnsembleRequest rq;
  rq.resume = !o.resume.empty();
  rq.output = rq.resume ? o.resume : o.output;
  if (!rq.resume || !o.config.empty()) rq.config = load_config_with_preset(o.preset, o.config);
  if (!rq.resume) apply_members(o.members, rq);
  rq.workers = o.workers;
  rq.progress = !o.quiet && !o.json;
  rq.checkpoint_every_seconds = o.checkpoint_interval_s;
  const bool checkpoints = o.checkpoint_interval_s > 0.0;
  const SignalStop signals(
      checkpoints
          ? "\ntonerdem: stopping: the running members write their checkpoints (signal again to "
            "abandon them)\n"
          : "\ntonerdem: stopping once the running members are saved (signal again to abandon "
            "them)\n",
      checkpoints ? "\ntonerdem: running members abandoned; their last checkpoints are kept\n"
                  : "\ntonerdem: running members abandoned; the finished ones are saved\n");
  rq.stop = [&signals] { return signals.signal() != 0; };
  rq.member_config = fault_injection();
  const std::unique_ptr<ProcessGroup> group = process_group();
  const EnsembleOutcome out = run_ensemble_job(rq, *group);
  if (group->rank() != 0) return;
  if (!out.complete) {
    const int sig = signals.signal() != 0 ? signals.signal() : SIGTERM;
    throw Interrupted(std::to_string(out.finished) + " of " + std::to_string(out.slice.size()) +
                          " members are saved in " + MemberStore::directory(rq.output) +
                          "; continue with: tonerdem ensemble --resume " + rq.output,
                      128 + sig);
  }
  summarize(out, o, rq.output, group->size());
}

}  // namespace

void register_ensemble(CLI::App& app) {
  auto o = std::make_shared<EnsembleCliOptions>();
  CLI::App* c = app.add_subcommand(
      "ensemble", "N stochastic line prints, averaged coverage and edge sharpness");
  c->add_option("--config", o->config,
                "TOML configuration (default: the embedded one; with --resume: must match); its "
                "keys override the preset's");
  c->add_option("--preset", o->preset, "default, quick (the ensemble in ~10 min) or paper")
      ->capture_default_str();
  CLI::Option* members_opt = c->add_option(
      "--members", o->members,
      "N: ensemble size (default: print.members); A:B: members A..B-1 only (a slice)");
  CLI::Option* output_opt = c->add_option("--output", o->output, "HDF5 ensemble file");
  c->add_option("--resume", o->resume, "continue the interrupted ensemble of this file")
      ->excludes(members_opt)
      ->excludes(output_opt);
  c->add_option("--workers", o->workers, "concurrent members (oneTBB)")->check(at_least(1));
  c->add_option("--checkpoint-interval", o->checkpoint_interval_s,
                "wall seconds between checkpoints of each running member, in the member store; "
                "SIGINT/SIGTERM then checkpoint and stop the running members at once (0: none; "
                "a resume continues members from their checkpoints either way)")
      ->check(CLI::Range(0.0, 1e9));
  c->add_flag("--json", o->json, "print a JSON summary");
  c->add_flag("--quiet", o->quiet, "no progress line");
  c->callback([o] { run(*o); });

  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto first = std::make_shared<std::size_t>(0);
  CLI::App* a =
      app.add_subcommand("analyze", "Coverage fits and edge sharpness of an ensemble file");
  a->add_option("file", *file, "ensemble HDF5 file (or a slice from member 0)")->required();
  a->add_flag("--json", *json, "print a JSON summary");
  a->add_option("--first", *first,
                "analyse members 0..N-1 only (an ensemble of N: members do not depend on N)")
      ->check(CLI::Range(std::size_t{2}, std::numeric_limits<std::size_t>::max()));
  a->callback([file, json, first] {
    EnsembleFile f = read_ensemble_file(*file);
    // Members do not depend on the ensemble size: a slice 0:B holds the ensemble of B.
    if (f.slice.first != 0)
      throw InputError(*file + " holds " + f.slice.describe() +
                       ": merge the slices first (tonerdem merge); a slice from member 0 is "
                       "analysed as the ensemble of its members");
    if (!f.slice.complete() && !*json)
      std::printf("%s holds %s: the ensemble of its %zu members\n", file->c_str(),
                  f.slice.describe().c_str(), f.slice.size());
    std::vector<LinePrintResult>& members = f.members;
    if (*first > members.size())
      throw InputError(*file + " holds " + std::to_string(members.size()) + " members, not " +
                       std::to_string(*first));
    if (*first > 0) members.resize(*first);
    const std::vector<analysis::CoverageCurve> curves = finished_curves(members);
    if (curves.size() < 2 && curves.size() < members.size())
      analysis_failed(members, *file,
                      "only " + std::to_string(curves.size()) + " of " +
                          std::to_string(members.size()) + " members finished");
    const Config stored = load_config(f.slice.config_toml, *file);
    const analysis::BootstrapResult s = analyse_members(curves, stored.simulation.seed, 1000);
    const std::string png = report_ensemble(*file, members, s, *json);
    if (!*json) std::printf("picture: %s\n", png.c_str());
  });
}

}  // namespace tonerdem::cli
