// Hdf5File attributes and datasets.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/io/hdf5_file.hpp"
#include "core/io/hdf5_internal.hpp"

namespace tonerdem::io {

using namespace detail;

namespace {

// Writes a scalar attribute, replacing an existing one of the same name.
void put_attribute(Hdf5File& file, const FileState& f, const std::string& object_path,
                   const std::string& name, hid_t file_type, hid_t mem_type, const void* value) {
  const std::string p = normalize(object_path);
  const std::string what = p + "@" + name;
  if (!object_exists(f.id, p)) file.ensure_group(p);
  Handle obj = open_object(f, p);
  const htri_t has = H5Aexists(obj.get(), name.c_str());
  check(has, "query attribute", what, f);
  if (has > 0) check(H5Adelete(obj.get(), name.c_str()), "replace attribute", what, f);
  Handle space(check_id(H5Screate(H5S_SCALAR), "create dataspace for", what, f), H5Sclose);
  Handle attr(check_id(H5Acreate2(obj.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                  H5P_DEFAULT),
                       "create attribute", what, f),
              H5Aclose);
  check(H5Awrite(attr.get(), mem_type, value), "write attribute", what, f);
}

// Opens a scalar attribute; InputError if missing, not scalar, or not of class `want`
// (H5T_NO_CLASS: any numeric class).
Handle open_attribute(const FileState& f, const std::string& object_path, const std::string& name,
                      H5T_class_t want) {
  const std::string p = normalize(object_path);
  const std::string what = p + "@" + name;
  Handle obj = open_object(f, p);
  const htri_t has = H5Aexists(obj.get(), name.c_str());
  check(has, "query attribute", what, f);
  if (has == 0) throw InputError("HDF5 file '" + f.path + "' has no attribute '" + what + "'");
  Handle attr(check_id(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), "open attribute", what, f),
              H5Aclose);
  Handle type(check_id(H5Aget_type(attr.get()), "get type of", what, f), H5Tclose);
  Handle space(check_id(H5Aget_space(attr.get()), "get dataspace of", what, f), H5Sclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  const bool ok = want == H5T_NO_CLASS ? is_numeric(cls) : cls == want;
  if (!ok || H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw InputError("HDF5 attribute '" + what + "' in '" + f.path + "' has the wrong type");
  }
  return attr;
}

}  // namespace

void Hdf5File::set_attribute(const std::string& object_path, const std::string& name,
                             const std::string& value) {
  const FileState& f = require_writable(state_);
  Handle type(check_id(H5Tcopy(H5T_C_S1), "create string type for", name, f), H5Tclose);
  check(H5Tset_size(type.get(), value.size() + 1), "size string type for", name, f);
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "pad string type for", name, f);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set charset for", name, f);
  put_attribute(*this, f, object_path, name, type.get(), type.get(), value.c_str());
}

void Hdf5File::set_attribute(const std::string& object_path, const std::string& name,
                             double value) {
  put_attribute(*this, require_writable(state_), object_path, name, H5T_IEEE_F64LE,
                H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::set_attribute(const std::string& object_path, const std::string& name,
                             std::int64_t value) {
  put_attribute(*this, require_writable(state_), object_path, name, H5T_STD_I64LE, H5T_NATIVE_INT64,
                &value);
}

bool Hdf5File::has_attribute(const std::string& object_path, const std::string& name) const {
  const FileState& f = require_open(state_);
  const std::string p = normalize(object_path);
  if (!object_exists(f.id, p)) return false;
  const htri_t r = H5Aexists_by_name(f.id, p.c_str(), name.c_str(), H5P_DEFAULT);
  check(r, "query attribute", p + "@" + name, f);
  return r > 0;
}

std::string Hdf5File::get_attribute_string(const std::string& object_path,
                                           const std::string& name) const {
  const FileState& f = require_open(state_);
  const std::string what = normalize(object_path) + "@" + name;
  Handle attr = open_attribute(f, object_path, name, H5T_STRING);
  Handle type(check_id(H5Aget_type(attr.get()), "get type of", what, f), H5Tclose);
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem(check_id(H5Tcopy(H5T_C_S1), "create string type for", what, f), H5Tclose);
    check(H5Tset_size(mem.get(), H5T_VARIABLE), "size string type for", what, f);
    char* text = nullptr;
    check(H5Aread(attr.get(), mem.get(), &text), "read attribute", what, f);
    std::string out = text != nullptr ? std::string(text) : std::string();
    H5free_memory(text);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::vector<char> buffer(size + 1, '\0');
  check(H5Aread(attr.get(), type.get(), buffer.data()), "read attribute", what, f);
  return std::string(buffer.begin(), std::find(buffer.begin(), buffer.end(), '\0'));
}

double Hdf5File::get_attribute_double(const std::string& object_path,
                                      const std::string& name) const {
  const FileState& f = require_open(state_);
  Handle attr = open_attribute(f, object_path, name, H5T_NO_CLASS);
  double value = 0.0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value), "read attribute",
        normalize(object_path) + "@" + name, f);
  return value;
}

std::int64_t Hdf5File::get_attribute_int64(const std::string& object_path,
                                           const std::string& name) const {
  const FileState& f = require_open(state_);
  Handle attr = open_attribute(f, object_path, name, H5T_INTEGER);
  std::int64_t value = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_INT64, &value), "read attribute",
        normalize(object_path) + "@" + name, f);
  return value;
}

namespace {

// Creates a contiguous dataset of shape `shape` and writes `data` (may be empty) into it.
void put_dataset(const FileState& f, const std::string& dataset_path,
                 const std::vector<hsize_t>& shape, hid_t file_type, hid_t mem_type,
                 const void* data, std::size_t n) {
  const std::string p = normalize(dataset_path);
  if (p == "/") throw std::invalid_argument("HDF5: '/' is not a valid dataset path");
  if (object_exists(f.id, p)) {
    throw std::runtime_error("HDF5: dataset '" + p + "' already exists in '" + f.path + "'");
  }
  Handle lcpl = link_create_plist(f);
  Handle space(check_id(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                        "create dataspace for", p, f),
               H5Sclose);
  Handle ds(check_id(H5Dcreate2(f.id, p.c_str(), file_type, space.get(), lcpl.get(), H5P_DEFAULT,
                                H5P_DEFAULT),
                     "create dataset", p, f),
            H5Dclose);
  if (n > 0)
    check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write", p, f);
}

// Opens a dataset and checks its element class; returns it with its element count.
Handle open_dataset(const FileState& f, const std::string& p, bool integer_only,
                    std::size_t& count) {
  if (!object_exists(f.id, p)) throw InputError("HDF5 file '" + f.path + "' has no '" + p + "'");
  Handle ds(check_id(H5Dopen2(f.id, p.c_str(), H5P_DEFAULT), "open dataset", p, f), H5Dclose);
  Handle type(check_id(H5Dget_type(ds.get()), "get type of", p, f), H5Tclose);
  Handle space(check_id(H5Dget_space(ds.get()), "get dataspace of", p, f), H5Sclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (integer_only ? cls != H5T_INTEGER : !is_numeric(cls)) {
    throw InputError("HDF5 dataset '" + p + "' in '" + f.path + "' has the wrong element type");
  }
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) check(-1, "count elements of", p, f);
  count = static_cast<std::size_t>(n);
  return ds;
}

template <typename T>
std::vector<T> get_dataset(const FileState& f, const std::string& path, hid_t mem_type,
                           bool integer_only) {
  const std::string p = normalize(path);
  std::size_t n = 0;
  Handle ds = open_dataset(f, p, integer_only, n);
  std::vector<T> out(n);
  if (n > 0) {
    check(H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read", p, f);
  }
  return out;
}

}  // namespace

void Hdf5File::write(const std::string& dataset_path, std::span<const double> values) {
  put_dataset(require_writable(state_), dataset_path, {values.size()}, H5T_IEEE_F64LE,
              H5T_NATIVE_DOUBLE, values.data(), values.size());
}

void Hdf5File::write(const std::string& dataset_path, std::span<const std::int64_t> values) {
  put_dataset(require_writable(state_), dataset_path, {values.size()}, H5T_STD_I64LE,
              H5T_NATIVE_INT64, values.data(), values.size());
}

void Hdf5File::write(const std::string& dataset_path, std::span<const std::uint32_t> values) {
  put_dataset(require_writable(state_), dataset_path, {values.size()}, H5T_STD_U32LE,
              H5T_NATIVE_UINT32, values.data(), values.size());
}

void Hdf5File::write_matrix(const std::string& dataset_path, std::span<const double> row_major,
                            std::size_t rows, std::size_t cols) {
  const FileState& f = require_writable(state_);
  if (row_major.size() != rows * cols) {
    throw std::invalid_argument("HDF5: write_matrix '" + dataset_path +
                                "': " + std::to_string(row_major.size()) + " values for " +
                                std::to_string(rows) + " x " + std::to_string(cols));
  }
  put_dataset(f, dataset_path, {rows, cols}, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, row_major.data(),
              row_major.size());
}

std::vector<double> Hdf5File::read_doubles(const std::string& dataset_path) const {
  return get_dataset<double>(require_open(state_), dataset_path, H5T_NATIVE_DOUBLE, false);
}

std::vector<std::int64_t> Hdf5File::read_int64(const std::string& dataset_path) const {
  return get_dataset<std::int64_t>(require_open(state_), dataset_path, H5T_NATIVE_INT64, true);
}

std::vector<std::uint64_t> Hdf5File::dims(const std::string& dataset_path) const {
  const FileState& f = require_open(state_);
  const std::string p = normalize(dataset_path);
  std::size_t n = 0;
  Handle ds = open_dataset(f, p, false, n);
  Handle space(check_id(H5Dget_space(ds.get()), "get dataspace of", p, f), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) check(-1, "get rank of", p, f);
  std::vector<hsize_t> d(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), d.data(), nullptr), "get dims of", p, f);
  return {d.begin(), d.end()};
}

}  // namespace tonerdem::io
