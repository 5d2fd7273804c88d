// The loaders' limits on hostile files (docs/robustness.md): field values and spacings that would
// overflow the interpolant, and HDF5 objects of the wrong kind in a file opened for reading.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/field_map_io.hpp"
#include "core/io/hdf5_file.hpp"
#include "support/temp_dir.hpp"

using Catch::Contains;
using tonerdem::InputError;
using tonerdem::testing::TempDir;

namespace {

/// A 4 x 4 CSV map with spacing h and Bx = b at node (2, 1) (line 7), 0.1 T elsewhere.
std::string csv_map(double h, double b) {
  std::string rows;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      char line[128];
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,0.1\n", i * h, j * h,
                    i == 2 && j == 1 ? b : 0.1);
      rows += line;
    }
  }
  return rows;
}

void write_h5_map(const std::string& path, double h, double b) {
  tonerdem::io::Hdf5File f = tonerdem::io::Hdf5File::create(path);
  std::vector<double> bx(16, 0.1);
  bx[6] = b;
  f.write_matrix("/Bx", bx, 4, 4);
  f.write_matrix("/By", std::vector<double>(16, 0.1), 4, 4);
  for (const char* a : {"x0", "y0"}) f.set_attribute("/", a, 0.0);
  for (const char* a : {"hx", "hy"}) f.set_attribute("/", a, h);
  f.commit();
}

}  // namespace

TEST_CASE("field maps: |B| above 1e3 T and spacings below 1e-9 m are refused", "[fieldmap]") {
  TempDir d;
  CHECK_NOTHROW(tonerdem::load_field_map_csv(d.file("ok.csv", csv_map(1e-4, 999.0))));
  CHECK_THROWS_WITH(
      tonerdem::load_field_map_csv(d.file("b.csv", csv_map(1e-4, -2e3))),
      Contains("b.csv") && Contains("line 7, column 3 (Bx)") && Contains("beyond +-1e3 T"));
  CHECK_THROWS_WITH(tonerdem::load_field_map_csv(d.file("h.csv", csv_map(1e-10, 0.1))),
                    Contains("h.csv") && Contains("the x spacing 1e-10 m is below 1e-9 m"));
  write_h5_map(d.file("ok.h5"), 1e-4, -999.0);
  CHECK_NOTHROW(tonerdem::load_field_map_hdf5(d.file("ok.h5")));
  write_h5_map(d.file("b.h5"), 1e-4, 1.7e308);
  CHECK_THROWS_WITH(tonerdem::load_field_map_hdf5(d.file("b.h5")),
                    Contains("/Bx[1][2]") && Contains("beyond +-1e3 T"));
  write_h5_map(d.file("h.h5"), 1e-12, 0.1);
  CHECK_THROWS_WITH(tonerdem::load_field_map_hdf5(d.file("h.h5")),
                    Contains("hx = 1e-12 must be a positive spacing of at least 1e-9 m"));
}

TEST_CASE("reading: a failed HDF5 call on a file opened for reading is an InputError", "[io]") {
  TempDir d;
  {
    tonerdem::io::Hdf5File f = tonerdem::io::Hdf5File::create(d.file("g.h5"));
    f.ensure_group("/Bx");  // a group where a dataset belongs
    f.commit();
  }
  const tonerdem::io::Hdf5File f = tonerdem::io::Hdf5File::open_read(d.file("g.h5"));
  CHECK_THROWS_AS(f.read_doubles("/Bx"), InputError);
  CHECK_THROWS_WITH(f.dims("/Bx"), Contains("cannot open dataset '/Bx'") && Contains("g.h5"));
  CHECK_THROWS_WITH(tonerdem::load_field_map_hdf5(d.file("g.h5")),
                    Contains("g.h5") && Contains("'/Bx'") && Contains("not a dataset"));
}
