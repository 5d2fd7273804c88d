#include "core/ensemble.hpp"

#include <omp.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <numeric>

#include "core/errors.hpp"

namespace tonerdem {

analysis::BootstrapResult analyse_members(const std::vector<analysis::CoverageCurve>& members,
                                          std::uint64_t seed, std::size_t resamples) {
  analysis::BootstrapOptions b;
  b.seed = seed;
  b.resamples = resamples;
  return analysis::bootstrap_sharpness(members, b);
}

std::vector<MemberResult> run_members(const Config& c, std::span<const std::size_t> todo,
                                      const MemberRunOptions& o) {
  if (o.workers < 1) throw InputError("workers must be >= 1");
  std::vector<MemberResult> done;
  std::mutex lock;
  tbb::task_arena arena(o.workers);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
      if (o.stop && o.stop()) return;
      omp_set_num_threads(1);  // members are the parallel unit
      MemberResult m{todo[i], run_line_print(c, todo[i])};
      const std::lock_guard<std::mutex> guard(lock);
      if (o.on_done) o.on_done(m);
      if (o.progress) o.progress->member_done(m.result.particle_steps);
      done.push_back(std::move(m));
    });
  });
  std::sort(done.begin(), done.end(),
            [](const MemberResult& a, const MemberResult& b) { return a.index < b.index; });
  return done;
}

EnsembleResult aggregate_ensemble(const Config& c, std::vector<LinePrintResult> members,
                                  std::size_t bootstrap_resamples) {
  if (members.size() < 2) throw InputError("an ensemble needs at least 2 members");
  EnsembleResult r;
  r.members = std::move(members);
  std::vector<analysis::CoverageCurve> curves;
  for (const LinePrintResult& m : r.members) {
    curves.push_back(m.coverage);
    r.particle_steps += m.particle_steps;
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
