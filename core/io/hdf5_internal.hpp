#pragma once
// Private to core/io: the HDF5 plumbing shared by hdf5_file.cpp, hdf5_data.cpp and
// hdf5_time_series.cpp.
#include <hdf5.h>

#include <memory>
#include <string>
#include <vector>

#include "core/io/hdf5_file.hpp"

namespace tonerdem::io::detail {

/// The state behind an Hdf5File; TimeSeriesWriters share it so they survive a move of the file.
struct FileState {
  hid_t id = H5I_INVALID_HID;
  std::string path;                  ///< final (create) or opened (open_read) path
  std::string partial_path;          ///< empty for read-only files
  std::vector<SeriesState*> series;  ///< live writers, flushed at commit/close
  /// Writes the buffered rows of every live writer (throws on failure).
  void flush_series();
};

/// Owns an HDF5 id and closes it with `closer`.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) {
    other.id_ = H5I_INVALID_HID;
  }
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  [[nodiscard]] hid_t get() const { return id_; }

 private:
  hid_t id_;
  Closer closer_;
};

/// Turns off HDF5's error-stack printing for the calling thread (the build is thread-safe, so the
/// setting is per thread).
void silence_hdf5_errors();
/// The most specific message on the current error stack, which it clears.
std::string hdf5_detail();
/// "a//b/" -> "/a/b"; "" -> "/".
std::string normalize(const std::string& path);
/// Throws "HDF5: cannot <op> '<object>' in '<file>': <detail>" if rc < 0: tonerdem::InputError for
/// a file opened for reading (its content is the user's input), else std::runtime_error.
void check(herr_t rc, const char* op, const std::string& object, const FileState& f);
hid_t check_id(hid_t id, const char* op, const std::string& object, const FileState& f);
/// A link-creation property list that creates missing parent groups.
Handle link_create_plist(const FileState& f);
/// Whether every component of the normalized `path` exists (never throws).
bool object_exists(hid_t file, const std::string& path);
/// Opens an existing object (group or dataset); InputError when it is missing.
Handle open_object(const FileState& f, const std::string& normalized_path);
/// The open state, else std::runtime_error; also silences HDF5 error printing for this thread.
FileState& require_open(const std::shared_ptr<FileState>& state);
/// As require_open, and the file must have been made by create().
FileState& require_writable(const std::shared_ptr<FileState>& state);
inline bool is_numeric(H5T_class_t c) { return c == H5T_INTEGER || c == H5T_FLOAT; }

}  // namespace tonerdem::io::detail
