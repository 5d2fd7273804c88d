#pragma once
// A small RAII layer over the HDF5 C API for tonerdem's result files (<hdf5.h> stays out of here).
//
// Durability: Hdf5File::create(final) writes to `final + ".partial"`; only commit() flushes,
// closes, fsyncs and renames it atomically to `final`. An Hdf5File destroyed without commit()
// (e.g. an exception during a run) closes the file but leaves it under the ".partial" name, so a
// file under the final name is always complete.
//
// Paths inside the file are slash paths ("/timeseries", "/snapshots/000012"); a missing leading
// slash is added. Groups are created on demand by every writer.
//
// Errors: a failed HDF5 call throws std::runtime_error naming the operation, the object and the
// file. Reading a file that is missing, not HDF5, truncated or corrupt, or that lacks a requested
// object or attribute (or holds it with the wrong type or kind) throws tonerdem::InputError: every
// failure on a file opened by open_read() is one. HDF5's own error-stack printing is silenced.
// Not thread-safe: use one Hdf5File (and its writers) from one thread.
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace tonerdem::io {

namespace detail {
struct FileState;
struct SeriesState;
}  // namespace detail

class Hdf5File {
 public:
  /// Creates (truncates) `final_path + ".partial"` for writing; InputError if it cannot be made.
  static Hdf5File create(const std::string& final_path);
  /// Opens an existing file read-only; InputError if missing, not HDF5 or truncated.
  static Hdf5File open_read(const std::string& path);

  Hdf5File(Hdf5File&&) noexcept;
  Hdf5File& operator=(Hdf5File&&) noexcept;
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  /// Flushes open TimeSeriesWriters and closes; an uncommitted file keeps its ".partial" name.
  ~Hdf5File();

  /// Flushes all TimeSeriesWriters of this file, closes, fsyncs, and renames the partial file to
  /// the final path (replacing an existing one). The object is closed afterwards.
  void commit();

  [[nodiscard]] bool is_open() const;
  [[nodiscard]] bool writable() const;
  /// The final path (create) or the opened path (open_read).
  [[nodiscard]] const std::string& path() const;

  // --- structure ---
  [[nodiscard]] bool exists(const std::string& object_path) const;
  /// Creates the group and any missing parents; no-op if it exists already.
  void ensure_group(const std::string& group_path);

  // --- attributes (on a group, a dataset or "/"); an existing attribute is replaced ---
  void set_attribute(const std::string& object_path, const std::string& name,
                     const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
  template <std::integral T>
  requires(!std::same_as<T, bool> &&
           !std::same_as<T, std::int64_t>) void set_attribute(const std::string& object_path,
                                                              const std::string& name, T value) {
    set_attribute(object_path, name, static_cast<std::int64_t>(value));
  }
  [[nodiscard]] bool has_attribute(const std::string& object_path, const std::string& name) const;
  [[nodiscard]] std::string get_attribute_string(const std::string& object_path,
                                                 const std::string& name) const;
  /// Any numeric attribute, converted to double.
  [[nodiscard]] double get_attribute_double(const std::string& object_path,
                                            const std::string& name) const;
  /// Integer attributes only.
  [[nodiscard]] std::int64_t get_attribute_int64(const std::string& object_path,
                                                 const std::string& name) const;

  // --- datasets (contiguous; writing to an existing path throws) ---
  void write(const std::string& dataset_path, std::span<const double> values);
  void write(const std::string& dataset_path, std::span<const std::int64_t> values);
  void write(const std::string& dataset_path, std::span<const std::uint32_t> values);
  /// A rows x cols dataset from row-major data (values.size() must equal rows * cols).
  void write_matrix(const std::string& dataset_path, std::span<const double> row_major,
                    std::size_t rows, std::size_t cols);
  /// All elements of any numeric dataset, row-major, converted to double.
  [[nodiscard]] std::vector<double> read_doubles(const std::string& dataset_path) const;
  /// All elements of an integer dataset, row-major.
  [[nodiscard]] std::vector<std::int64_t> read_int64(const std::string& dataset_path) const;
  [[nodiscard]] std::vector<std::uint64_t> dims(const std::string& dataset_path) const;

  /// The raw hid_t (for HDF5 calls this layer lacks); -1 when closed.
  [[nodiscard]] std::int64_t native_handle() const;

 private:
  explicit Hdf5File(std::shared_ptr<detail::FileState> state);
  friend class TimeSeriesWriter;
  std::shared_ptr<detail::FileState> state_;
};

/// An appendable table: one chunked, unlimited 1-D double dataset per column under `group_path`
/// (plus a "columns" string attribute, comma-separated). Rows are buffered and written in blocks
/// of `chunk_rows`; the rest is written by flush(), by the file's commit(), or on destruction
/// (where errors are swallowed: call flush() or commit() to see them).
class TimeSeriesWriter {
 public:
  TimeSeriesWriter(Hdf5File& file, const std::string& group_path, std::vector<std::string> columns,
                   std::size_t chunk_rows = 1024);
  TimeSeriesWriter(TimeSeriesWriter&&) noexcept;
  TimeSeriesWriter& operator=(TimeSeriesWriter&&) noexcept;
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;
  ~TimeSeriesWriter();

  /// One value per column, in column order; throws std::invalid_argument on a size mismatch and
  /// std::runtime_error once the file is committed or closed.
  void append(std::span<const double> row);
  void flush();
  /// Rows appended so far (written or buffered).
  [[nodiscard]] std::size_t rows() const;
  [[nodiscard]] const std::vector<std::string>& columns() const;

 private:
  std::unique_ptr<detail::SeriesState> state_;
};

/// fsyncs `from`, renames it to `to` (atomic within one file system), then fsyncs the directory.
/// Throws std::runtime_error on failure.
void durable_rename(const std::string& from, const std::string& to);

}  // namespace tonerdem::io
