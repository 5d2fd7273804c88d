#pragma once
// Checkpoint files: the complete state of a run (core/state_archive.hpp) in one HDF5 file, with
// the resolved configuration and a digest of the state (layout: docs/OUTPUT.md, "Checkpoints").
//   /checkpoint   @format "tonerdem checkpoint", @version, @kind, @member, @state_digest,
//                 @wall_seconds, @git_hash, @tonerdem_version
//   /config       @toml
//   /state/...    one dataset per vector, one attribute (on its group) per scalar
// Written atomically: to FILE.partial, then flushed, fsynced and renamed (io::Hdf5File::commit),
// so FILE is always a whole checkpoint, the previous one until the new one is complete. Reading
// a missing, truncated, foreign or altered file is an InputError naming the file and the part that
// is wrong: the digest of the restored state must equal the stored one.
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "core/io/hdf5_file.hpp"

namespace tonerdem {

struct CheckpointInfo {
  std::string kind;         ///< what was saved, e.g. "line print"
  std::string config_toml;  ///< the resolved configuration (core/config_toml.hpp, to_toml)
  std::uint64_t member = 0;
  double wall_seconds = 0.0;  ///< wall time of the run up to the checkpoint
  std::string git_hash;       ///< of the binary that wrote it (filled in by commit)
};

/// Where an archive stands in /state: group() nests names, fields() numbers struct columns.
class StatePath {
 public:
  template <class F>
  void group(const std::string& name, F&& visit) {
    const std::size_t mark = prefix_.size();
    prefix_ += "/" + name;
    visit();
    prefix_.resize(mark);
  }

 protected:
  std::string path_of(const std::string& name) const { return prefix_ + "/" + name; }
  std::string prefix_ = "/state";
  int field_index_ = 0;  ///< struct columns are named by position, in the order of fields()
};

/// The archive that writes a state into a new checkpoint file.
class CheckpointWriter : public StatePath {
 public:
  explicit CheckpointWriter(const std::string& path);

  void operator()(const std::string& name, const std::vector<double>& v);
  void operator()(const std::string& name, const std::vector<std::uint64_t>& v);
  void operator()(const std::string& name, const std::vector<std::uint32_t>& v);
  void operator()(const std::string& name, const std::vector<std::uint8_t>& v);
  void operator()(const std::string& name, double value);
  template <class T>
  requires std::is_integral_v<T>
  void operator()(const std::string& name, T value) {
    scalar(name, static_cast<std::uint64_t>(value));
  }
  template <class S, class... M>
  void fields(const std::string& name, const std::vector<S>& rows, M S::*... members) {
    group(name, [&] {
      field_index_ = 0;
      (column_of(rows, members), ...);
    });
  }
  /// Writes the header and commits the file under its final name.
  void commit(CheckpointInfo info, std::uint64_t state_digest);

 private:
  template <class S, class M>
  void column_of(const std::vector<S>& rows, M S::*member) {
    std::vector<M> column(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) column[i] = rows[i].*member;
    (*this)(std::to_string(field_index_++), column);
  }
  void scalar(const std::string& name, std::uint64_t value);

  io::Hdf5File file_;
};

/// The archive that reads a state back from a checkpoint file.
class CheckpointReader : public StatePath {
 public:
  /// Opens `path` and checks that it is a checkpoint of this format version and of `kind`.
  CheckpointReader(const std::string& path, const std::string& kind);
  [[nodiscard]] const CheckpointInfo& info() const { return info_; }

  void operator()(const std::string& name, std::vector<double>& v);
  void operator()(const std::string& name, std::vector<std::uint64_t>& v);
  void operator()(const std::string& name, std::vector<std::uint32_t>& v);
  void operator()(const std::string& name, std::vector<std::uint8_t>& v);
  void operator()(const std::string& name, double& value);
  template <class T>
  requires std::is_integral_v<T>
  void operator()(const std::string& name, T& value) {
    value = static_cast<T>(scalar(name, static_cast<std::uint64_t>(std::numeric_limits<T>::max())));
  }
  template <class S, class... M>
  void fields(const std::string& name, std::vector<S>& rows, M S::*... members) {
    group(name, [&] {
      field_index_ = 0;
      (column_into(rows, members), ...);
    });
  }
  /// InputError unless the restored state's digest equals the stored one.
  void verify(std::uint64_t state_digest) const;

 private:
  template <class S, class M>
  void column_into(std::vector<S>& rows, M S::*member) {
    std::vector<M> column;
    (*this)(std::to_string(field_index_++), column);
    rows.resize(column.size());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].*member = column[i];
  }
  std::vector<std::int64_t> integers(const std::string& name, std::uint64_t max) const;
  std::uint64_t scalar(const std::string& name, std::uint64_t max) const;

  io::Hdf5File file_;
  CheckpointInfo info_;
  std::uint64_t stored_digest_ = 0;
};

}  // namespace tonerdem
