// The HDF5 / XDMF output layer: round trips, atomic commit, and robust opening of bad files.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include "support/temp_dir.hpp"

#include "core/errors.hpp"
#include "core/io/hdf5_file.hpp"
#include "core/io/xdmf.hpp"

namespace fs = std::filesystem;
using tonerdem::InputError;
using tonerdem::io::Hdf5File;
using tonerdem::io::TimeSeriesWriter;

namespace {

using TempDir = tonerdem::testing::TempDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Minimal XML well-formedness: every element closes in order, quotes in tags are balanced.
bool xml_well_formed(const std::string& xml) {
  std::vector<std::string> open;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return false;
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty() || std::count(tag.begin(), tag.end(), '"') % 2 != 0) return false;
    if (tag.front() == '?' || tag.front() == '!') continue;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    open.push_back(tag.substr(0, tag.find(' ')));
  }
  return open.empty();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("attributes round-trip on the root, groups and datasets", "[io]") {
  TempDir dir;
  const std::string path = dir.file("attrs.h5");
  {
    Hdf5File f = Hdf5File::create(path);
    f.set_attribute("/", "tool", std::string("tonerdem"));
    f.set_attribute("/", "empty", std::string());
    f.set_attribute("/run/params", "dt", 1.25e-9);
    f.set_attribute("/run/params", "steps", std::int64_t{-9'000'000'000'000});
    f.set_attribute("/run/params", "count", 600);  // int goes to int64
    f.set_attribute("/run/params", "dt", 2.5e-9);  // replaced
    const std::vector<double> v{1.0, 2.0};
    f.write("/run/data", v);
    f.set_attribute("/run/data", "unit", std::string("m/s"));
    CHECK(f.exists("/run/params"));
    CHECK(f.has_attribute("/run/params", "dt"));
    CHECK_FALSE(f.has_attribute("/run/params", "nope"));
    CHECK_FALSE(f.has_attribute("/missing", "dt"));
    f.commit();
    CHECK_FALSE(f.is_open());
  }
  const Hdf5File r = Hdf5File::open_read(path);
  CHECK_FALSE(r.writable());
  CHECK(r.get_attribute_string("/", "tool") == "tonerdem");
  CHECK(r.get_attribute_string("", "empty").empty());
  CHECK(r.get_attribute_double("/run/params", "dt") == 2.5e-9);
  CHECK(r.get_attribute_int64("/run/params/", "steps") == -9'000'000'000'000);
  CHECK(r.get_attribute_int64("run/params", "count") == 600);
  CHECK(r.get_attribute_double("/run/params", "count") == 600.0);  // integers convert
  CHECK(r.get_attribute_string("/run/data", "unit") == "m/s");
  CHECK_THROWS_AS(r.get_attribute_double("/run/params", "nope"), InputError);
  CHECK_THROWS_AS(r.get_attribute_int64("/run/params", "dt"), InputError);
  CHECK_THROWS_AS(r.get_attribute_string("/run/params", "dt"), InputError);
  CHECK_THROWS_AS(r.get_attribute_double("/nowhere", "dt"), InputError);
}

TEST_CASE("datasets round-trip with their shapes", "[io]") {
  TempDir dir;
  const std::string path = dir.file("data.h5");
  const std::vector<double> d{0.0, -1.5, 3.0e300, std::numeric_limits<double>::denorm_min()};
  const std::vector<std::int64_t> i{std::numeric_limits<std::int64_t>::min(), 0,
                                    std::numeric_limits<std::int64_t>::max()};
  const std::vector<std::uint32_t> u{0u, 7u, 4'294'967'295u};
  const std::vector<double> m{1, 2, 3, 4, 5, 6};
  {
    Hdf5File f = Hdf5File::create(path);
    f.write("/snapshots/000012/radius", d);
    f.write("/snapshots/000012/id", i);
    f.write("/snapshots/000012/species", u);
    f.write_matrix("/snapshots/000012/position", m, 2, 3);
    f.write("/empty", std::vector<double>{});
    CHECK_THROWS_AS(f.write_matrix("/bad", m, 4, 2), std::invalid_argument);
    CHECK_THROWS_AS(f.write("/snapshots/000012/radius", d), std::runtime_error);  // exists
    f.commit();
  }
  const Hdf5File r = Hdf5File::open_read(path);
  CHECK(r.exists("/snapshots"));
  CHECK(r.exists("/snapshots/000012/id"));
  CHECK_FALSE(r.exists("/snapshots/000013"));
  CHECK_FALSE(r.exists("/snapshots/000012/id/below_a_dataset"));
  CHECK(r.read_doubles("/snapshots/000012/radius") == d);
  CHECK(r.read_int64("/snapshots/000012/id") == i);
  CHECK(r.read_int64("/snapshots/000012/species") == std::vector<std::int64_t>{0, 7, 4294967295});
  CHECK(r.read_doubles("/snapshots/000012/position") == m);
  CHECK(r.dims("/snapshots/000012/position") == std::vector<std::uint64_t>{2, 3});
  CHECK(r.dims("/snapshots/000012/id") == std::vector<std::uint64_t>{3});
  CHECK(r.read_doubles("/empty").empty());
  CHECK_THROWS_AS(r.read_int64("/snapshots/000012/radius"), InputError);  // not integers
  CHECK_THROWS_AS(r.read_doubles("/nothing"), InputError);
}

TEST_CASE("a time series of 5000 appended rows reads back exactly", "[io]") {
  TempDir dir;
  const std::string path = dir.file("series.h5");
  const std::size_t n = 5000;
  {
    Hdf5File f = Hdf5File::create(path);
    TimeSeriesWriter ts(f, "/timeseries", {"time", "energy", "contacts"});
    CHECK_THROWS_AS(ts.append(std::vector<double>{1.0}), std::invalid_argument);
    CHECK_THROWS_AS(TimeSeriesWriter(f, "/other", {"a", "a"}), std::invalid_argument);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * 1e-9;
      const std::vector<double> row{t, std::sin(t * 1e6) / 3.0, static_cast<double>(k % 17)};
      ts.append(row);
    }
    CHECK(ts.rows() == n);
    Hdf5File moved = std::move(f);  // the writer follows the file
    moved.commit();                 // flushes the last partial chunk
    CHECK_THROWS_AS(ts.append(std::vector<double>{0, 0, 0}), std::runtime_error);
  }
  const Hdf5File r = Hdf5File::open_read(path);
  CHECK(r.get_attribute_string("/timeseries", "columns") == "time,energy,contacts");
  const auto time = r.read_doubles("/timeseries/time");
  const auto energy = r.read_doubles("/timeseries/energy");
  const auto contacts = r.read_doubles("/timeseries/contacts");
  REQUIRE(time.size() == n);
  REQUIRE(energy.size() == n);
  REQUIRE(contacts.size() == n);
  bool exact = true;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * 1e-9;
    exact = exact && time[k] == t && energy[k] == std::sin(t * 1e6) / 3.0 &&
            contacts[k] == static_cast<double>(k % 17);
  }
  CHECK(exact);
}

TEST_CASE("nothing appears under the final name before commit()", "[io]") {
  TempDir dir;
  const std::string path = dir.file("run.h5");
  SECTION("commit renames the partial file") {
    Hdf5File f = Hdf5File::create(path);
    f.write("/x", std::vector<double>{1.0});
    CHECK(fs::exists(path + ".partial"));
    CHECK_FALSE(fs::exists(path));
    f.commit();
    CHECK(fs::exists(path));
    CHECK_FALSE(fs::exists(path + ".partial"));
    CHECK(Hdf5File::open_read(path).read_doubles("/x") == std::vector<double>{1.0});
  }
  SECTION("an abandoned file stays .partial (and is still readable)") {
    {
      Hdf5File f = Hdf5File::create(path);
      TimeSeriesWriter ts(f, "/timeseries", {"t"});
      ts.append(std::vector<double>{42.0});
    }  // as if an exception unwound the run
    CHECK_FALSE(fs::exists(path));
    REQUIRE(fs::exists(path + ".partial"));
    CHECK(Hdf5File::open_read(path + ".partial").read_doubles("/timeseries/t") ==
          std::vector<double>{42.0});
  }
  SECTION("create in a missing directory is an input error") {
    CHECK_THROWS_AS(Hdf5File::create(dir.file("no/such/dir/run.h5")), InputError);
  }
}

TEST_CASE("open_read rejects missing, non-HDF5 and truncated files", "[io]") {
  TempDir dir;
  const std::string missing = dir.file("missing.h5");
  const std::string text = dir.file("notes.h5");
  const std::string good = dir.file("good.h5");
  const std::string cut = dir.file("truncated.h5");
  std::ofstream(text) << "this is not an HDF5 file\n";
  {
    Hdf5File f = Hdf5File::create(good);
    f.write("/big", std::vector<double>(20000, 1.0));
    f.commit();
  }
  const std::string bytes = slurp(good);
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);

  for (const std::string& p : {missing, text, cut}) {
    INFO(p);
    try {
      (void)Hdf5File::open_read(p);
      FAIL("open_read did not throw");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::Contains(p));
    }
  }
  CHECK(Hdf5File::open_read(good).dims("/big") == std::vector<std::uint64_t>{20000});
  CHECK_THROWS_AS(Hdf5File::open_read(dir.path.string()), InputError);  // a directory
}

TEST_CASE("the XDMF sidecar references the snapshot datasets", "[io]") {
  TempDir dir;
  const std::string h5 = dir.file("particles.h5");
  const std::string xmf = dir.file("particles.xmf");
  std::vector<tonerdem::io::XdmfSnapshot> snaps;
  {
    Hdf5File f = Hdf5File::create(h5);
    for (int s = 0; s < 2; ++s) {
      const std::size_t count = 4 + static_cast<std::size_t>(s);
      const std::string group = s == 0 ? "/snapshots/000000" : "/snapshots/000010";
      std::vector<double> xyz(count * 3, 0.0), radius(count, 4e-6);
      std::vector<std::int64_t> id(count, 1);
      for (std::size_t k = 0; k < count; ++k) xyz[3 * k] = static_cast<double>(k) * 1e-5;
      f.write_matrix(group + "/position", xyz, count, 3);
      f.write_matrix(group + "/velocity", xyz, count, 3);
      f.write(group + "/radius", radius);
      f.write(group + "/id", id);
      snaps.push_back({1e-6 * s, group, count, {"radius", "id"}, {"velocity"}, {}});
      snaps.back().scalar_types = {tonerdem::io::XdmfNumber::Float64,
                                   tonerdem::io::XdmfNumber::Int64};
    }
    f.commit();
  }
  tonerdem::io::write_particle_xdmf(xmf, "particles.h5", snaps);
  CHECK_FALSE(fs::exists(xmf + ".partial"));
  const std::string x = slurp(xmf);
  CHECK(xml_well_formed(x));
  CHECK(count_of(x, "CollectionType=\"Temporal\"") == 1);
  CHECK(count_of(x, "TopologyType=\"Polyvertex\"") == 2);
  CHECK(count_of(x, "<Time Value=") == 2);
  CHECK(x.find("Dimensions=\"4 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
               "particles.h5:/snapshots/000000/position</DataItem>") != std::string::npos);
  CHECK(x.find("Dimensions=\"5 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
               "particles.h5:/snapshots/000010/velocity</DataItem>") != std::string::npos);
  CHECK(x.find("Dimensions=\"5\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
               "particles.h5:/snapshots/000010/id</DataItem>") != std::string::npos);
  CHECK(x.find("AttributeType=\"Vector\" Center=\"Node\"") != std::string::npos);
  CHECK(x.find("<Attribute Name=\"radius\" AttributeType=\"Scalar\"") != std::string::npos);

  snaps.front().scalar_types = {tonerdem::io::XdmfNumber::Float64};  // size mismatch
  CHECK_THROWS_AS(tonerdem::io::write_particle_xdmf(xmf, "particles.h5", snaps),
                  std::invalid_argument);

  if (std::system("command -v h5dump >/dev/null 2>&1") == 0) {
    const std::string cmd = "h5dump -H '" + h5 + "' >/dev/null 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
  } else {
    WARN("h5dump not found: skipping the h5dump -H check");
  }
}
