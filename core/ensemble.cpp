#include "core/ensemble.hpp"

#include <omp.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <mutex>
#include <numeric>

#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/print_scenario.hpp"
#include "core/tsan.hpp"

namespace tonerdem {

analysis::BootstrapResult analyse_members(const std::vector<analysis::CoverageCurve>& members,
                                          std::uint64_t seed, std::size_t resamples) {
  analysis::BootstrapOptions b;
  b.seed = seed;
  b.resamples = resamples;
  return analysis::bootstrap_sharpness(members, b);
}

LinePrintResult failed_print(const Config& c, const NumericalFault& fault) {
  const PrintPlan plan = plan_print(c);
  LinePrintResult r;
  r.failure = fault.what();
  r.steps = fault.step();
  r.coverage.x0 = plan.curve_x0;
  r.coverage.bin_width = c.print.coverage_bin;
  r.coverage.value.assign(plan.curve_bins, std::numeric_limits<double>::quiet_NaN());
  return r;
}

std::vector<analysis::CoverageCurve> finished_curves(std::span<const LinePrintResult> members) {
  std::vector<analysis::CoverageCurve> curves;
  for (const LinePrintResult& m : members)
    if (!m.failed()) curves.push_back(m.coverage);
  return curves;
}

namespace {

/// Member k of the ensemble of `c`: continued from `checkpoint` when that file exists and holds
/// this member of this configuration, else from the start.
LinePrint start_member(const Config& c, std::size_t k, const std::string& checkpoint) {
  if (checkpoint.empty() || !std::filesystem::exists(checkpoint)) return LinePrint(c, k);
  std::string why;
  try {
    LinePrint print = LinePrint::from_checkpoint(checkpoint);
    if (print.member() == k && to_toml(print.config()) == to_toml(c)) {
      std::fprintf(stderr,
                   "\ntonerdem: member %zu continues from its checkpoint at step %llu of %llu\n", k,
                   static_cast<unsigned long long>(print.simulation().step_count()),
                   static_cast<unsigned long long>(print.total_steps()));
      return print;
    }
    why = "it holds another member or configuration";
  } catch (const InputError& e) {
    why = e.what();
  }
  std::fprintf(stderr, "\ntonerdem: warning: member %zu starts afresh: checkpoint %s unused: %s\n",
               k, checkpoint.c_str(), why.c_str());
  return LinePrint(c, k);
}

}  // namespace

std::vector<MemberResult> run_members(const Config& c, std::span<const std::size_t> todo,
                                      const MemberRunOptions& o) {
  if (o.workers < 1) throw InputError("workers must be >= 1");
  std::vector<MemberResult> done;
  std::mutex lock;
  tbb::task_arena arena(o.workers);
  tsan::LoopEdges edges;  // libtbb's synchronisation, shown to ThreadSanitizer (core/tsan.hpp)
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
      const tsan::LoopEdges::Iteration iteration(edges);
      if (o.stop && o.stop()) return;
      omp_set_num_threads(1);  // members are the parallel unit
      MemberResult m{todo[i], {}};
      const auto t0 = std::chrono::steady_clock::now();
      try {
        Config member = c;
        if (o.member_config) o.member_config(todo[i], member);
        const std::string checkpoint = o.checkpoint_path ? o.checkpoint_path(todo[i]) : "";
        LinePrint print = start_member(member, todo[i], checkpoint);
        CheckpointPolicy policy;
        if (o.checkpoint_every_seconds > 0.0) {
          policy.path = checkpoint;
          policy.every_seconds = o.checkpoint_every_seconds;
          policy.stop_requested = o.stop;
        }
        m.result = run_line_print(print, {}, policy);
        if (!checkpoint.empty()) std::filesystem::remove(checkpoint);
      } catch (const PrintStopped&) {  // checkpointed on request: not done
        return;
      } catch (const NumericalFault& e) {  // recorded; the other members go on
        m.result = failed_print(c, e);
        m.result.wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
      const std::lock_guard<std::mutex> guard(lock);
      if (m.result.failed() && o.progress)
        std::fprintf(stderr, "\ntonerdem: warning: member %zu failed: %s\n", m.index,
                     m.result.failure.c_str());
      if (o.on_done) o.on_done(m);
      if (o.progress) o.progress->member_done(m.result.particle_steps);
      done.push_back(std::move(m));
    });
  });
  edges.joined();
  std::sort(done.begin(), done.end(),
            [](const MemberResult& a, const MemberResult& b) { return a.index < b.index; });
  return done;
}

EnsembleResult aggregate_ensemble(const Config& c, std::vector<LinePrintResult> members,
                                  std::size_t bootstrap_resamples) {
  if (members.size() < 2) throw InputError("an ensemble needs at least 2 members");
  EnsembleResult r;
  r.members = std::move(members);
  for (std::size_t k = 0; k < r.members.size(); ++k) {
    r.particle_steps += r.members[k].particle_steps;
    if (r.members[k].failed()) r.failed.push_back(k);
  }
  const std::vector<analysis::CoverageCurve> curves = finished_curves(r.members);
  if (curves.size() < 2) {
    r.analysis_error = "only " + std::to_string(curves.size()) + " of " +
                       std::to_string(r.members.size()) + " members finished (" +
                       std::to_string(r.failed.size()) +
                       " failed with numerical faults): at least 2 are needed";
    if (!curves.empty()) r.average = analysis::average(curves);
    return r;
  }
  r.average = analysis::average(curves);
  try {
    r.sharpness = analyse_members(curves, c.simulation.seed, bootstrap_resamples);
  } catch (const InputError& e) {
    r.analysis_error = e.what();
  }
  return r;
}

EnsembleResult run_ensemble(const Config& c, const EnsembleOptions& o) {
  if (o.members < 2) throw InputError("an ensemble needs at least 2 members");
  std::vector<std::size_t> todo(o.members);
  std::iota(todo.begin(), todo.end(), std::size_t{0});
  std::optional<EnsembleProgress> progress;
  if (o.progress) progress.emplace(o.members, 0);
  MemberRunOptions ro;
  ro.workers = o.workers;
  ro.progress = progress ? &*progress : nullptr;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<LinePrintResult> members;
  for (MemberResult& m : run_members(c, todo, ro)) members.push_back(std::move(m.result));
  if (progress) progress->finish();
  EnsembleResult r = aggregate_ensemble(c, std::move(members), o.bootstrap_resamples);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace tonerdem
