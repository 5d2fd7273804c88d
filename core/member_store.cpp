#include "core/member_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <utility>

#include "core/errors.hpp"
#include "core/io/hdf5_file.hpp"
#include "tonerdem/provenance.hpp"

namespace fs = std::filesystem;

namespace tonerdem {

namespace {

constexpr const char* kHeader = "ensemble.h5";

/// FNV-1a (64 bit) of the configuration text, as 16 hex digits.
std::string fingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

/// The lock on `dir`, held until the descriptor is closed (also when the process is killed).
int lock_directory(const std::string& dir) {
  const std::string path = dir + "/lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("cannot create the lock file " + path);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw InputError(dir + " is in use by another tonerdem process");
  }
  return fd;
}

/// Removes every entry of `dir` whose name satisfies `pred`.
template <class Pred>
void remove_entries(const std::string& dir, Pred pred) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (pred(e.path().filename().string())) fs::remove_all(e.path());
}

bool is_partial(const std::string& name) { return name.size() > 8 && name.ends_with(".partial"); }

std::int64_t as_int(std::size_t v) { return static_cast<std::int64_t>(v); }

}  // namespace

MemberStore::MemberStore(std::string dir, EnsembleSlice s, int lock_fd)
    : dir_(std::move(dir)),
      slice_(std::move(s)),
      fingerprint_(fingerprint(slice_.config_toml)),
      lock_fd_(lock_fd) {}

MemberStore::MemberStore(MemberStore&& o) noexcept
    : dir_(std::move(o.dir_)),
      slice_(std::move(o.slice_)),
      fingerprint_(std::move(o.fingerprint_)),
      lock_fd_(std::exchange(o.lock_fd_, -1)) {}

MemberStore::~MemberStore() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

std::string MemberStore::directory(const std::string& output) { return output + ".members"; }

bool MemberStore::exists(const std::string& output) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(directory(output)) / kHeader, ec);
}

MemberStore MemberStore::create(const std::string& output, const EnsembleSlice& s) {
  const std::string dir = directory(output);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create " + dir + ": " + ec.message());
  MemberStore store(dir, s, lock_directory(dir));
  if (exists(output))
    throw InputError(dir + " holds an unfinished ensemble: continue it with `tonerdem ensemble " +
                     "--resume " + output + "`, or delete the directory to start over");
  // A run killed before its header was committed leaves nothing worth keeping.
  remove_entries(dir, [](const std::string& name) { return name != "lock"; });
  io::Hdf5File h = io::Hdf5File::create(dir + "/" + kHeader);
  h.set_attribute("/", "config_toml", s.config_toml);
  h.set_attribute("/", "first_member", as_int(s.first));
  h.set_attribute("/", "last_member", as_int(s.last));
  h.set_attribute("/", "ensemble_members", as_int(s.total));
  h.set_attribute("/", "git_hash", std::string(provenance::git_hash));
  h.commit();
  return store;
}

MemberStore MemberStore::open(const std::string& output) {
  const std::string dir = directory(output);
  if (!exists(output)) {
    throw InputError("nothing to resume: " + dir + "/" + kHeader +
                     " does not exist (run the ensemble without --resume)");
  }
  const int fd = lock_directory(dir);
  EnsembleSlice s;
  std::string started_by;
  try {
    const io::Hdf5File h = io::Hdf5File::open_read(dir + "/" + kHeader);
    s.config_toml = h.get_attribute_string("/", "config_toml");
    s.first = static_cast<std::size_t>(h.get_attribute_int64("/", "first_member"));
    s.last = static_cast<std::size_t>(h.get_attribute_int64("/", "last_member"));
    s.total = static_cast<std::size_t>(h.get_attribute_int64("/", "ensemble_members"));
    started_by = h.get_attribute_string("/", "git_hash");
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (started_by != provenance::git_hash)
    std::fprintf(stderr,
                 "tonerdem: warning: the ensemble was started by build %s, this is %s: if the "
                 "physics changed, its members mix both\n",
                 started_by.c_str(), provenance::git_hash);
  MemberStore store(dir, std::move(s), fd);
  remove_entries(dir, is_partial);
  return store;
}

MemberStore MemberStore::attach(const std::string& output, const EnsembleSlice& s) {
  const std::string dir = directory(output);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create " + dir + ": " + ec.message());
  return MemberStore(dir, s, -1);
}

std::string MemberStore::member_path(std::size_t k) const {
  char name[40];
  std::snprintf(name, sizeof name, "/member_%06zu.h5", k);
  return dir_ + name;
}

std::string MemberStore::checkpoint_path(std::size_t k) const {
  char name[40];
  std::snprintf(name, sizeof name, "/checkpoint_%06zu.h5", k);
  return dir_ + name;
}

void MemberStore::commit(const MemberResult& m) const {
  const LinePrintResult& r = m.result;
  io::Hdf5File f = io::Hdf5File::create(member_path(m.index));
  f.set_attribute("/", "member", as_int(m.index));
  f.set_attribute("/", "config_fingerprint", fingerprint_);
  f.set_attribute("/", "steps", static_cast<std::int64_t>(r.steps));
  f.set_attribute("/", "particle_steps", r.particle_steps);
  f.set_attribute("/", "wall_seconds", r.wall_seconds);
  f.set_attribute("/", "bodies_end", as_int(r.bodies_end));
  f.set_attribute("/", "footprints", as_int(r.footprints));
  f.set_attribute("/", "inflow_particles", static_cast<std::int64_t>(r.inflow_particles));
  if (r.failed()) f.set_attribute("/", "failure", r.failure);  // a NumericalFault: not rerun
  f.write("/coverage", r.coverage.value);
  f.set_attribute("/coverage", "x0_m", r.coverage.x0);
  f.set_attribute("/coverage", "bin_width_m", r.coverage.bin_width);
  f.commit();
}

std::vector<MemberResult> MemberStore::load_finished() const {
  static const std::regex name_re(R"(member_([0-9]+)\.h5)");
  std::vector<MemberResult> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    std::smatch match;
    if (!std::regex_match(name, match, name_re)) continue;
    const std::size_t k = std::stoull(match[1]);
    try {
      const io::Hdf5File f = io::Hdf5File::open_read(e.path().string());
      if (f.get_attribute_string("/", "config_fingerprint") != fingerprint_)
        throw InputError("it belongs to another configuration");
      if (f.get_attribute_int64("/", "member") != as_int(k) || k < slice_.first || k >= slice_.last)
        throw InputError("its member index is not that of its name or out of the range");
      MemberResult m;
      m.index = k;
      LinePrintResult& r = m.result;
      r.steps = static_cast<std::uint64_t>(f.get_attribute_int64("/", "steps"));
      r.particle_steps = f.get_attribute_double("/", "particle_steps");
      r.wall_seconds = f.get_attribute_double("/", "wall_seconds");
      r.bodies_end = static_cast<std::size_t>(f.get_attribute_int64("/", "bodies_end"));
      r.footprints = static_cast<std::size_t>(f.get_attribute_int64("/", "footprints"));
      r.inflow_particles =
          static_cast<std::uint64_t>(f.get_attribute_int64("/", "inflow_particles"));
      if (f.has_attribute("/", "failure")) r.failure = f.get_attribute_string("/", "failure");
      r.coverage.value = f.read_doubles("/coverage");
      r.coverage.x0 = f.get_attribute_double("/coverage", "x0_m");
      r.coverage.bin_width = f.get_attribute_double("/coverage", "bin_width_m");
      out.push_back(std::move(m));
    } catch (const InputError& err) {
      std::fprintf(stderr, "tonerdem: warning: %s is recomputed: %s\n", e.path().c_str(),
                   err.what());
      fs::remove(e.path());
    }
  }
  std::sort(out.begin(), out.end(),
            [](const MemberResult& a, const MemberResult& b) { return a.index < b.index; });
  return out;
}

void MemberStore::remove() {
  fs::remove(fs::path(dir_) / kHeader);  // first: a removal cut short leaves no store behind
  if (lock_fd_ >= 0) ::close(std::exchange(lock_fd_, -1));
  fs::remove_all(dir_);
}

void MemberStore::discard_leftovers(const std::string& output) {
  const std::string dir = directory(output);
  std::error_code ec;
  if (exists(output) || !fs::is_directory(dir, ec)) return;
  const int fd = lock_directory(dir);
  fs::remove_all(dir, ec);
  ::close(fd);
}

}  // namespace tonerdem
