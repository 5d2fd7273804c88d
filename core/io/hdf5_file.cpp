#include "core/io/hdf5_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/errors.hpp"
#include "core/io/hdf5_internal.hpp"

static_assert(std::is_same_v<hid_t, std::int64_t>, "Hdf5File::native_handle assumes 64-bit hid_t");

namespace tonerdem::io {
namespace detail {

void silence_hdf5_errors() {
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}

namespace {
herr_t innermost_error(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
  return 0;
}
}  // namespace

std::string hdf5_detail() {
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost_error, &desc);
  H5Eclear2(H5E_DEFAULT);
  return desc.empty() ? std::string("unknown HDF5 error") : desc;
}

std::string normalize(const std::string& path) {
  std::string out = "/";
  for (char c : path) {
    if (c == '/' && out.back() == '/') continue;
    out += c;
  }
  if (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

void check(herr_t rc, const char* op, const std::string& object, const FileState& f) {
  if (rc >= 0) return;
  const std::string what =
      "HDF5: cannot " + std::string(op) + " '" + object + "' in '" + f.path + "': " + hdf5_detail();
  // A file opened for reading is the user's input: a corrupt or foreign one is theirs to fix.
  if (f.partial_path.empty()) throw InputError(what);
  throw std::runtime_error(what);
}

hid_t check_id(hid_t id, const char* op, const std::string& object, const FileState& f) {
  if (id < 0) check(-1, op, object, f);
  return id;
}

Handle link_create_plist(const FileState& f) {
  Handle lcpl(check_id(H5Pcreate(H5P_LINK_CREATE), "create link plist for", "/", f), H5Pclose);
  check(H5Pset_create_intermediate_group(lcpl.get(), 1), "set intermediate groups for", "/", f);
  return lcpl;
}

bool object_exists(hid_t file, const std::string& path) {
  if (path == "/") return true;
  for (std::size_t pos = path.find('/', 1);; pos = path.find('/', pos + 1)) {
    const htri_t r = H5Lexists(file, path.substr(0, pos).c_str(), H5P_DEFAULT);
    if (r <= 0) {
      if (r < 0) H5Eclear2(H5E_DEFAULT);
      return false;
    }
    if (pos == std::string::npos) return true;
  }
}

Handle open_object(const FileState& f, const std::string& p) {
  if (!object_exists(f.id, p)) {
    throw InputError("HDF5 file '" + f.path + "' has no object '" + p + "'");
  }
  return Handle(check_id(H5Oopen(f.id, p.c_str(), H5P_DEFAULT), "open object", p, f), H5Oclose);
}

FileState& require_open(const std::shared_ptr<FileState>& state) {
  if (!state || state->id < 0) throw std::runtime_error("HDF5: operation on a closed file");
  silence_hdf5_errors();
  return *state;
}

FileState& require_writable(const std::shared_ptr<FileState>& state) {
  FileState& f = require_open(state);
  if (f.partial_path.empty()) throw std::runtime_error("HDF5: '" + f.path + "' is open read-only");
  return f;
}

}  // namespace detail

using namespace detail;

namespace {

Handle file_access_plist(const FileState& f) {
  Handle fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), "create access plist for", "/", f), H5Pclose);
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "set close degree for", "/", f);
  return fapl;
}

void sync_fd_of(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot fsync '" + path + "': " + std::strerror(err));
  }
  ::close(fd);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void durable_rename(const std::string& from, const std::string& to) {
  sync_fd_of(from, O_RDONLY);
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) throw std::runtime_error("cannot rename '" + from + "' to '" + to + "': " + ec.message());
  std::filesystem::path dir = std::filesystem::path(to).parent_path();
  sync_fd_of(dir.empty() ? std::string(".") : dir.string(), O_RDONLY | O_DIRECTORY);
}

Hdf5File::Hdf5File(std::shared_ptr<FileState> state) : state_(std::move(state)) {}
Hdf5File::Hdf5File(Hdf5File&&) noexcept = default;

Hdf5File& Hdf5File::operator=(Hdf5File&& other) noexcept {
  if (this != &other) {
    Hdf5File old(std::move(*this));  // closes the current file, if any
    state_ = std::move(other.state_);
  }
  return *this;
}

Hdf5File::~Hdf5File() {
  if (!state_ || state_->id < 0) return;
  try {
    state_->flush_series();
  } catch (...) {  // the file stays ".partial"; nothing to report from a destructor
  }
  H5Fclose(state_->id);
  state_->id = H5I_INVALID_HID;
}

Hdf5File Hdf5File::create(const std::string& final_path) {
  silence_hdf5_errors();
  auto state = std::make_shared<detail::FileState>();
  state->path = final_path;
  state->partial_path = final_path + ".partial";
  Handle fapl = file_access_plist(*state);
  state->id = H5Fcreate(state->partial_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (state->id < 0) {
    throw InputError("cannot create HDF5 file '" + state->partial_path + "': " + hdf5_detail());
  }
  return Hdf5File(std::move(state));
}

Hdf5File Hdf5File::open_read(const std::string& path) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError("HDF5 file '" + path + "' does not exist or is not a regular file");
  }
  const htri_t is_h5 = H5Fis_hdf5(path.c_str());
  if (is_h5 <= 0) {
    const std::string why = is_h5 < 0 ? hdf5_detail() : std::string("no HDF5 signature");
    throw InputError("'" + path + "' is not an HDF5 file (" + why + ")");
  }
  auto state = std::make_shared<detail::FileState>();
  state->path = path;
  Handle fapl = file_access_plist(*state);
  state->id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
  if (state->id < 0) {
    throw InputError("cannot open HDF5 file '" + path +
                     "' (truncated or corrupt?): " + hdf5_detail());
  }
  return Hdf5File(std::move(state));
}

void Hdf5File::commit() {
  if (!is_open()) throw std::runtime_error("HDF5: commit() on a closed file");
  if (!writable()) throw std::runtime_error("HDF5: commit() on read-only '" + state_->path + "'");
  FileState& f = *state_;
  f.flush_series();
  check(H5Fflush(f.id, H5F_SCOPE_GLOBAL), "flush", "/", f);
  const herr_t rc = H5Fclose(f.id);
  f.id = H5I_INVALID_HID;
  check(rc, "close", "/", f);
  durable_rename(f.partial_path, f.path);
}

bool Hdf5File::is_open() const { return state_ && state_->id >= 0; }
bool Hdf5File::writable() const { return is_open() && !state_->partial_path.empty(); }
std::int64_t Hdf5File::native_handle() const { return is_open() ? state_->id : -1; }

const std::string& Hdf5File::path() const {
  static const std::string none;
  return state_ ? state_->path : none;
}

bool Hdf5File::exists(const std::string& object_path) const {
  return object_exists(require_open(state_).id, normalize(object_path));
}

void Hdf5File::ensure_group(const std::string& group_path) {
  const FileState& f = require_writable(state_);
  const std::string p = normalize(group_path);
  if (object_exists(f.id, p)) {
    const hid_t g = H5Gopen2(f.id, p.c_str(), H5P_DEFAULT);
    if (g >= 0) {
      H5Gclose(g);
      return;
    }
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error("HDF5: '" + p + "' in '" + f.path + "' exists but is not a group");
  }
  Handle lcpl = link_create_plist(f);
  Handle g(check_id(H5Gcreate2(f.id, p.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                    "create group", p, f),
           H5Gclose);
}

}  // namespace tonerdem::io
