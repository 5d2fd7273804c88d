// libFuzzer target: HDF5 field maps -> load_field_map_hdf5. The input describes a file that
// Hdf5File writes: which of /Bx, /By exist, their rank, shape, element type and values (NaN, inf,
// huge), and the type and value of each root attribute x0, y0, hx, hy. Every file must either load
// a usable map or throw InputError. (Byte-level corruption of the files reaches bugs inside
// libhdf5 itself rather than the loader: docs/robustness.md.)
#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/field_map_io.hpp"
#include "core/io/hdf5_file.hpp"
#include "fuzz_support.hpp"

namespace {

using tonerdem::io::Hdf5File;

double value(FuzzedDataProvider& in) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static constexpr double special[] = {
      0.0, 1e-4, -1e-4, 0.3, 1e3, 1e300, -1e300, 5e-324, std::numeric_limits<double>::quiet_NaN(),
      inf, -inf};
  return in.ConsumeBool() ? in.PickValueInArray(special) : in.ConsumeFloatingPoint<double>();
}

void add_dataset(Hdf5File& f, const char* name, FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 1: {  // ny x nx doubles, the layout's shape
      const auto rows = in.ConsumeIntegralInRange<std::size_t>(0, 9);
      const auto cols = in.ConsumeIntegralInRange<std::size_t>(0, 9);
      std::vector<double> v(rows * cols);
      for (double& x : v) x = value(in);
      f.write_matrix(name, v, rows, cols);
      return;
    }
    case 2: {  // rank 1
      std::vector<double> v(in.ConsumeIntegralInRange<std::size_t>(0, 40));
      for (double& x : v) x = value(in);
      f.write(name, v);
      return;
    }
    case 3: {  // integers
      std::vector<std::int64_t> v(in.ConsumeIntegralInRange<std::size_t>(0, 40));
      for (std::int64_t& x : v) x = in.ConsumeIntegral<std::int64_t>();
      f.write(name, v);
      return;
    }
    default:  // absent
      return;
  }
}

void add_attribute(Hdf5File& f, const char* name, FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 1:
      return f.set_attribute("/", name, value(in));
    case 2:
      return f.set_attribute("/", name, in.ConsumeIntegral<std::int64_t>());
    case 3:
      return f.set_attribute("/", name, in.ConsumeRandomLengthString(16));
    default:  // absent
      return;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tonerdem::fuzz::temp_path(".h5");
  FuzzedDataProvider in(data, size);
  {
    Hdf5File f = Hdf5File::create(path);
    add_dataset(f, "/Bx", in);
    add_dataset(f, "/By", in);
    for (const char* a : {"x0", "y0", "hx", "hy"}) add_attribute(f, a, in);
    f.commit();
  }
  try {
    tonerdem::fuzz::check_loaded(tonerdem::load_field_map_hdf5(path));
  } catch (const tonerdem::InputError&) {
  }
  std::filesystem::remove(path);
  return 0;
}
