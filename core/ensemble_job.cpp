#include "core/ensemble_job.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/member_store.hpp"
#include "core/print_scenario.hpp"

namespace tonerdem {

namespace {

/// What rank 0 found: the slice, the members already finished, those left to run.
struct Plan {
  EnsembleSlice slice;
  std::vector<MemberResult> finished;
  std::vector<std::size_t> todo;
  bool written = false;  ///< the ensemble file is complete already (a resume after the end)
};

/// The configuration `given` equals `stored` (print.members aside: that is the stored ensemble's).
void check_same_config(const Config& given, const EnsembleSlice& stored, const std::string& where) {
  Config c = given;
  c.print.members = static_cast<std::int64_t>(stored.total);
  if (to_toml(c) != to_toml(load_config(stored.config_toml, where)))
    throw InputError("the configuration differs from the one stored in " + where +
                     " (leave --config out to use the stored one)");
}

Plan prepare(const EnsembleRequest& rq, std::optional<MemberStore>& store) {
  Plan p;
  if (rq.resume && !MemberStore::exists(rq.output) && std::filesystem::exists(rq.output)) {
    MemberStore::discard_leftovers(rq.output);
    EnsembleFile f = read_ensemble_file(rq.output);
    p.slice = f.slice;
    for (std::size_t i = 0; i < f.members.size(); ++i)
      p.finished.push_back({p.slice.first + i, std::move(f.members[i])});
    p.written = true;
  } else if (rq.resume) {
    store.emplace(MemberStore::open(rq.output));
    p.slice = store->slice();
    p.finished = store->load_finished();
  } else {
    if (!rq.config) throw InputError("a fresh ensemble needs a configuration");
    validate_config(*rq.config, "the ensemble's configuration");  // stored, it must load back
    p.slice.config_toml = to_toml(*rq.config);
    p.slice.first = rq.first;
    p.slice.last = rq.last;
    p.slice.total = static_cast<std::size_t>(rq.config->print.members);
    if (p.slice.first >= p.slice.last || p.slice.last > p.slice.total)
      throw InputError("bad member range " + std::to_string(rq.first) + ":" +
                       std::to_string(rq.last) + " of an ensemble of " +
                       std::to_string(p.slice.total));
    if (p.slice.complete() && p.slice.total < 2)
      throw InputError("an ensemble needs at least 2 members");
    plan_print(*rq.config);  // bad print settings fail here, before any file exists
    store.emplace(MemberStore::create(rq.output, p.slice));
  }
  if (rq.resume && rq.config) check_same_config(*rq.config, p.slice, rq.output);
  std::set<std::size_t> have;
  for (const MemberResult& m : p.finished) have.insert(m.index);
  for (std::size_t k = p.slice.first; k < p.slice.last; ++k)
    if (!have.contains(k)) p.todo.push_back(k);
  return p;
}

// The plan as rank 0 broadcasts it: "ok first last total written n k1 .. kn\n<toml>", or
// "error <message>".
std::string encode(const Plan& p) {
  std::ostringstream s;
  s << "ok " << p.slice.first << ' ' << p.slice.last << ' ' << p.slice.total << ' ' << p.written
    << ' ' << p.todo.size();
  for (std::size_t k : p.todo) s << ' ' << k;
  s << '\n' << p.slice.config_toml;
  return s.str();
}

Plan decode(const std::string& text) {
  if (text.starts_with("error ")) throw InputError(text.substr(6));
  std::istringstream s(text);
  std::string ok;
  Plan p;
  std::size_t n = 0;
  s >> ok >> p.slice.first >> p.slice.last >> p.slice.total >> p.written >> n;
  p.todo.resize(n);
  for (std::size_t& k : p.todo) s >> k;
  s.ignore(1);
  p.slice.config_toml.assign(std::istreambuf_iterator<char>(s), {});
  return p;
}

// A member as doubles for the gather (integers are far below 2^53, so exact):
// index, steps, particle_steps, wall_seconds, bodies_end, footprints, inflow, x0, bin_width, bins,
// failure length, values..., the failure's characters (bytes)...
constexpr std::size_t kPackedHeader = 11;
void pack(const MemberResult& m, std::vector<double>& out) {
  const LinePrintResult& r = m.result;
  out.insert(out.end(),
             {static_cast<double>(m.index), static_cast<double>(r.steps), r.particle_steps,
              r.wall_seconds, static_cast<double>(r.bodies_end), static_cast<double>(r.footprints),
              static_cast<double>(r.inflow_particles), r.coverage.x0, r.coverage.bin_width,
              static_cast<double>(r.coverage.value.size()), static_cast<double>(r.failure.size())});
  out.insert(out.end(), r.coverage.value.begin(), r.coverage.value.end());
  for (const char ch : r.failure)
    out.push_back(static_cast<double>(static_cast<unsigned char>(ch)));
}

std::vector<MemberResult> unpack(const std::vector<double>& in) {
  std::vector<MemberResult> out;
  for (std::size_t i = 0; i + kPackedHeader <= in.size();) {
    MemberResult m;
    LinePrintResult& r = m.result;
    m.index = static_cast<std::size_t>(in[i]);
    r.steps = static_cast<std::uint64_t>(in[i + 1]);
    r.particle_steps = in[i + 2];
    r.wall_seconds = in[i + 3];
    r.bodies_end = static_cast<std::size_t>(in[i + 4]);
    r.footprints = static_cast<std::size_t>(in[i + 5]);
    r.inflow_particles = static_cast<std::uint64_t>(in[i + 6]);
    r.coverage.x0 = in[i + 7];
    r.coverage.bin_width = in[i + 8];
    const auto bins = static_cast<std::size_t>(in[i + 9]);
    const auto failure = static_cast<std::size_t>(in[i + 10]);
    i += kPackedHeader;
    r.coverage.value.assign(in.begin() + static_cast<std::ptrdiff_t>(i),
                            in.begin() + static_cast<std::ptrdiff_t>(i + bins));
    i += bins;
    for (std::size_t j = 0; j < failure; ++j)
      r.failure.push_back(static_cast<char>(static_cast<unsigned char>(in[i + j])));
    i += failure;
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

EnsembleOutcome run_ensemble_job(const EnsembleRequest& rq, ProcessGroup& group) {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<MemberStore> store;
  Plan plan;
  if (group.rank() == 0) {
    try {
      plan = prepare(rq, store);
    } catch (const std::exception& e) {
      group.broadcast(std::string("error ") + e.what());
      throw;
    }
    group.broadcast(encode(plan));
  } else {
    plan = decode(group.broadcast(""));
  }
  const Config c = load_config(plan.slice.config_toml, rq.output);

  std::vector<std::size_t> share;
  for (std::size_t i = static_cast<std::size_t>(group.rank()); i < plan.todo.size();
       i += static_cast<std::size_t>(group.size()))
    share.push_back(plan.todo[i]);
  if (!store && !share.empty()) store.emplace(MemberStore::attach(rq.output, plan.slice));
  std::optional<EnsembleProgress> progress;
  if (rq.progress && group.rank() == 0 && !plan.todo.empty()) {
    if (group.size() == 1)
      progress.emplace(plan.slice.size(), plan.finished.size());
    else
      progress.emplace(share.size(), 0, "ensemble, rank 0 of " + std::to_string(group.size()));
  }
  MemberRunOptions ro;
  ro.workers = rq.workers;
  ro.on_done = [&store](const MemberResult& m) { store->commit(m); };
  ro.stop = rq.stop;
  ro.member_config = rq.member_config;
  ro.checkpoint_path = [&store](std::size_t k) { return store->checkpoint_path(k); };
  ro.checkpoint_every_seconds = rq.checkpoint_every_seconds;
  ro.progress = progress ? &*progress : nullptr;
  std::vector<MemberResult> local;
  std::exception_ptr error;
  try {
    local = run_members(c, share, ro);
  } catch (...) {
    error = std::current_exception();
  }
  if (progress) progress->finish();
  const bool failed = group.any(error != nullptr);
  std::vector<double> packed;
  for (const MemberResult& m : local) pack(m, packed);
  const std::vector<MemberResult> computed = unpack(group.gather(packed));
  if (failed && group.rank() == 0 && !rq.resume && computed.empty()) store->remove();  // empty
  if (error) std::rethrow_exception(error);
  EnsembleOutcome out;
  if (group.rank() != 0) return out;
  if (failed)
    throw std::runtime_error("a member failed on another rank; the finished ones are kept in " +
                             MemberStore::directory(rq.output));

  out.slice = plan.slice;
  out.computed = computed.size();
  for (const MemberResult& m : computed) out.particle_steps += m.result.particle_steps;
  std::vector<MemberResult> all = std::move(plan.finished);
  all.insert(all.end(), computed.begin(), computed.end());
  std::sort(all.begin(), all.end(),
            [](const MemberResult& a, const MemberResult& b) { return a.index < b.index; });
  out.finished = all.size();
  for (const MemberResult& m : all) out.failed += m.result.failed() ? 1 : 0;
  out.complete = all.size() == plan.slice.size();
  if (!out.complete) {
    // Keep the other ranks' members also where their file systems are not this one's.
    if (group.size() > 1)
      for (const MemberResult& m : computed) store->commit(m);
  } else {
    std::vector<LinePrintResult> members;
    for (MemberResult& m : all) members.push_back(std::move(m.result));
    if (plan.slice.complete())
      out.aggregate = aggregate_ensemble(c, members, rq.bootstrap_resamples);
    if (!plan.written) {
      write_ensemble_file(rq.output, plan.slice, members, rq.workers, group.size(),
                          out.aggregate ? &*out.aggregate : nullptr);
      store->remove();
    }
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace tonerdem
