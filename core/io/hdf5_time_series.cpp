// TimeSeriesWriter: buffered rows appended to chunked, unlimited 1-D datasets (one per column).
#include <set>
#include <stdexcept>
#include <utility>

#include "core/io/hdf5_file.hpp"
#include "core/io/hdf5_internal.hpp"

namespace tonerdem::io {
namespace detail {

struct SeriesState {
  std::shared_ptr<FileState> file;
  std::string group;
  std::vector<std::string> columns;
  std::size_t chunk_rows = 0;
  std::size_t written = 0;                   // rows already in the file
  std::vector<std::vector<double>> pending;  // per column, rows not yet written

  void flush() {
    const std::size_t n = pending.empty() ? 0 : pending.front().size();
    if (n == 0) return;
    if (!file || file->id < 0) {
      throw std::runtime_error("HDF5: time series '" + group + "' outlived its file");
    }
    const FileState& f = *file;
    const hsize_t start = written;
    const hsize_t count = n;
    const hsize_t total = written + n;
    Handle mem(check_id(H5Screate_simple(1, &count, nullptr), "create dataspace for", group, f),
               H5Sclose);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string p = group == "/" ? "/" + columns[c] : group + "/" + columns[c];
      Handle ds(check_id(H5Dopen2(f.id, p.c_str(), H5P_DEFAULT), "open dataset", p, f), H5Dclose);
      check(H5Dset_extent(ds.get(), &total), "extend", p, f);
      Handle space(check_id(H5Dget_space(ds.get()), "get dataspace of", p, f), H5Sclose);
      check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
            "select rows of", p, f);
      check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT,
                     pending[c].data()),
            "append to", p, f);
    }
    written += n;
    for (auto& column : pending) column.clear();
  }

  void detach() {
    if (!file) return;
    auto& list = file->series;
    std::erase(list, this);
  }
};

void FileState::flush_series() {
  for (SeriesState* s : series) s->flush();
}

}  // namespace detail

using namespace detail;

TimeSeriesWriter::TimeSeriesWriter(Hdf5File& file, const std::string& group_path,
                                   std::vector<std::string> columns, std::size_t chunk_rows) {
  if (!file.writable()) throw std::runtime_error("HDF5: time series needs a file open to write");
  if (columns.empty() || chunk_rows == 0) {
    throw std::invalid_argument("HDF5: time series '" + group_path +
                                "' needs at least one column and chunk_rows > 0");
  }
  std::set<std::string> seen;
  std::string joined;
  for (const auto& c : columns) {
    if (c.empty() || c.find_first_of("/,") != std::string::npos || !seen.insert(c).second) {
      throw std::invalid_argument("HDF5: time series '" + group_path + "': bad column name '" + c +
                                  "' (empty, duplicate, or contains '/' or ',')");
    }
    joined += (joined.empty() ? "" : ",") + c;
  }
  auto s = std::make_unique<SeriesState>();
  s->file = file.state_;
  s->group = normalize(group_path);
  s->columns = std::move(columns);
  s->chunk_rows = chunk_rows;
  s->pending.resize(s->columns.size());
  for (auto& column : s->pending) column.reserve(chunk_rows);

  const FileState& f = *s->file;
  file.ensure_group(s->group);
  file.set_attribute(s->group, "columns", joined);
  const hsize_t zero = 0;
  const hsize_t unlimited = H5S_UNLIMITED;
  const hsize_t chunk = chunk_rows;
  Handle space(
      check_id(H5Screate_simple(1, &zero, &unlimited), "create dataspace for", s->group, f),
      H5Sclose);
  Handle dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), "create dataset plist for", s->group, f),
              H5Pclose);
  check(H5Pset_chunk(dcpl.get(), 1, &chunk), "set chunking for", s->group, f);
  for (const auto& c : s->columns) {
    const std::string p = s->group == "/" ? "/" + c : s->group + "/" + c;
    if (object_exists(f.id, p)) {
      throw std::runtime_error("HDF5: dataset '" + p + "' already exists in '" + f.path + "'");
    }
    Handle ds(check_id(H5Dcreate2(f.id, p.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                  dcpl.get(), H5P_DEFAULT),
                       "create dataset", p, f),
              H5Dclose);
  }
  s->file->series.push_back(s.get());
  state_ = std::move(s);
}

TimeSeriesWriter::TimeSeriesWriter(TimeSeriesWriter&&) noexcept = default;

TimeSeriesWriter& TimeSeriesWriter::operator=(TimeSeriesWriter&& other) noexcept {
  if (this != &other) {
    TimeSeriesWriter old(std::move(*this));  // flushes and detaches the current series
    state_ = std::move(other.state_);
  }
  return *this;
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (!state_) return;
  try {
    if (state_->file && state_->file->id >= 0) state_->flush();
  } catch (...) {  // reported by flush()/commit() when called explicitly
  }
  state_->detach();
}

void TimeSeriesWriter::append(std::span<const double> row) {
  if (!state_) throw std::runtime_error("HDF5: append on a moved-from TimeSeriesWriter");
  SeriesState& s = *state_;
  if (row.size() != s.columns.size()) {
    throw std::invalid_argument("HDF5: time series '" + s.group + "' has " +
                                std::to_string(s.columns.size()) + " columns, got a row of " +
                                std::to_string(row.size()));
  }
  if (!s.file || s.file->id < 0) {
    throw std::runtime_error("HDF5: append to time series '" + s.group +
                             "' after its file was committed or closed");
  }
  for (std::size_t c = 0; c < row.size(); ++c) s.pending[c].push_back(row[c]);
  if (s.pending.front().size() >= s.chunk_rows) s.flush();
}

void TimeSeriesWriter::flush() {
  if (state_) state_->flush();
}

std::size_t TimeSeriesWriter::rows() const {
  return state_ ? state_->written + state_->pending.front().size() : 0;
}

const std::vector<std::string>& TimeSeriesWriter::columns() const {
  static const std::vector<std::string> none;
  return state_ ? state_->columns : none;
}

}  // namespace tonerdem::io
