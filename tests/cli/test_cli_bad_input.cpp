// Hostile and wrong input through every subcommand (docs/robustness.md): exit status 2, one line
// "tonerdem: error: ...", no HDF5 error stack, and no output file, whole or partial.
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "core/field_map_io.hpp"
#include "core/io/hdf5_file.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using tonerdem::testing::TempDir;

namespace {

using Result = tonerdem::testing::CliResult;
using tonerdem::testing::cli;

/// The files in `d` other than `inputs`.
std::vector<std::string> written(const TempDir& d, const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(d.path)) {
    const std::string name = e.path().filename().string();
    if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) out.push_back(name);
  }
  return out;
}

/// Exit status 2 with one line that says `says`, no HDF5 diagnostics, nothing written in `d`.
void require_refused(const Result& r, const std::string& says, const TempDir& d,
                     const std::vector<std::string>& inputs) {
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.rfind("tonerdem: error: ", 0) == 0);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(r.output.find(says) != std::string::npos);
  CHECK(r.output.find("HDF5-DIAG") == std::string::npos);
  CHECK(written(d, inputs).empty());
}

/// A 5 x 4 field map in the HDF5 layout, without /By unless `with_by`.
void write_map_h5(const std::string& path, bool with_by) {
  tonerdem::io::Hdf5File f = tonerdem::io::Hdf5File::create(path);
  const std::vector<double> v(20, 0.1);
  f.write_matrix("/Bx", v, 4, 5);
  if (with_by) f.write_matrix("/By", v, 4, 5);
  for (const char* a : {"x0", "y0"}) f.set_attribute("/", a, -2e-4);
  for (const char* a : {"hx", "hy"}) f.set_attribute("/", a, 1e-4);
  f.commit();
}

}  // namespace

TEST_CASE("run: a bad configuration or field map is refused before any output", "[cli]") {
  const auto [text, says] = GENERATE(table<std::string, std::string>({
      {"[simulation]\ndt = nan\n", "simulation.dt: must be a finite number, got nan"},
      {"[rollers]\ngap = inf\n", "rollers.gap: must be a finite number, got inf"},
      {"[toner]\ncount = 40.5\n", "toner.count: expected an integer, got a float"},
      {"[toner]\nradius_spread = 1.0\n", "toner.radius_spread: must be in [0, 1)"},
      {"[rollers]\ngap = 5e-6\n", "rollers.gap: must be > the largest toner sphere diameter"},
      {"[toner]\nfill_height = 40e-6\n", "toner.fill_height: must be < rollers.gap"},
      {"[print]\nrecord_x = 0.9e-3\n", "print.record_x: must be in (0, domain.width / 2"},
      {"[domain]\nwidth = 0.05\n", "domain.width: must be <= min(rollers.imaging_radius"},
      {"[simulation]\nduration = 1e300\n", "simulation.duration: must be at most 2^53 steps"},
      {"[toner]\ncount = 9223372036854775807\n", "toner.count: must be at most 1e9"},
      {"[magnet]\nmap_spacing = 1e-12\n", "magnet.map_spacing = 1e-12 m"},
      {"[magnet]\nmodel = \"map\"\nmap_file = \"absent.csv\"\n",
       "magnet.map_file: field map 'absent.csv': does not exist"},
      {"[magnet]\nmodel = \"map\"\nmap_file = \"map.txt\"\n", "must end in .h5, .hdf5 or .csv"},
      {"[toner]\ncount = 3\xc2\xb5\n", "TOML syntax error at line 2"},
  }));
  TempDir d;
  const Result r =
      cli("run --quiet --config " + d.file("bad.toml", text) + " --output " + d.file("out.h5"));
  require_refused(r, says, d, {"bad.toml"});
}

TEST_CASE("run: malformed field maps are refused with the file and the problem", "[cli]") {
  TempDir d;
  const std::string good_rows = "0,0,0.1,0.2\n1e-4,0,0.1,0.2\n2e-4,0,0.1,0.2\n3e-4,0,0.1,0.2\n";
  std::string rows;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      rows += std::to_string(i * 1e-4) + "," + std::to_string(j * 1e-4) + ",0.1,0.2\n";
  const auto [name, content, says] = GENERATE_COPY(table<std::string, std::string, std::string>({
      {"columns.csv", "0,0,0.1\n", "expected 4 comma-separated columns"},
      {"nan.csv", rows + "0.0004,0,nan,0.2\n", "is not finite"},
      {"uneven.csv", rows + "0.00045,0.0001,0.1,0.2\n", "irregular grid"},
      {"few.csv", good_rows, "fewer than 4 x 4 nodes"},
      {"huge.csv", rows.substr(0, rows.size() - 8) + "1e9,0.2\n", "beyond +-1e3 T"},
      {"text.h5", "x,y,Bx,By\n", "is not an HDF5 file"},
      {"no_by.h5", "", "has no '/By'"},
  }));
  const std::string map = d.file(name, content);
  if (name == "no_by.h5") write_map_h5(map, false);
  const std::string cfg =
      d.file("map.toml", "[magnet]\nmodel = \"map\"\nmap_file = \"" + map + "\"\n");
  const Result r = cli("run --quiet --config " + cfg + " --output " + d.file("out.h5"));
  require_refused(r, says, d, {"map.toml", name});
  CHECK(r.output.find(name) != std::string::npos);
}

TEST_CASE("run: a missing or unreadable config file is refused", "[cli]") {
  TempDir d;
  const std::string out = " --output " + d.file("out.h5");
  require_refused(cli("run --quiet --config " + d.file("absent.toml") + out),
                  "cannot open the config file", d, {});
  fs::create_directory(d.path / "dir.toml");
  require_refused(cli("run --quiet --config " + d.file("dir.toml") + out), "is a directory", d,
                  {"dir.toml"});
}

TEST_CASE("run: a run cut short leaves no file under the final name", "[cli]") {
  TempDir d;
  const std::string cfg = d.file("long.toml", "[simulation]\nduration = 1.0\n");
  const std::string out = d.file("out.h5");
  cli("run --quiet --config " + cfg + " --output " + out + " & sleep 2; kill -TERM $!; wait");
  CHECK(fs::exists(out + ".partial"));  // it was writing
  CHECK(!fs::exists(out));
  CHECK(!fs::exists(d.file("out.xmf")));
}

TEST_CASE("print and ensemble: a bad configuration is refused before any output", "[cli]") {
  TempDir d;
  const std::string cfg = d.file("bad.toml", "[print]\ninflow_packing = 0\n");
  require_refused(cli("print --quiet --config " + cfg + " --snapshot " + d.file("nip.png")),
                  "print.inflow_packing: must be in (0, 1]", d, {"bad.toml"});
  require_refused(
      cli("ensemble --quiet --config " + cfg + " --members 2 --output " + d.file("e.h5")),
      "print.inflow_packing", d, {"bad.toml"});
}

TEST_CASE("analyze: a file that is not an ensemble file is refused, nothing written", "[cli]") {
  TempDir d;
  const std::string map = d.file("map.h5");
  tonerdem::save_field_map_hdf5(
      tonerdem::kernels::magnetic::FieldMap({0, 0, 1e-4, 1e-4, 4, 4}, std::vector<double>(16, 0.1),
                                            std::vector<double>(16, 0.2)),
      map);
  const std::string text = d.file("text.h5", "x,y,Bx,By\n0,0,1,2\n");
  const std::string empty = d.file("empty.h5", " ");
  {
    tonerdem::io::Hdf5File f = tonerdem::io::Hdf5File::create(d.file("group.h5"));
    f.ensure_group("/members/coverage");  // a group where the dataset belongs
    f.set_attribute("/config", "toml", std::string("[toner]\ncount = 3\n"));
    f.commit();
  }
  const Result run =
      cli("run --quiet --config " + d.file("short.toml", "[simulation]\nduration = 1e-7\n") +
          " --output " + d.file("run.h5"));
  REQUIRE(run.status == 0);
  std::string bytes;
  {
    std::ifstream in(d.file("run.h5"), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string truncated = d.file("truncated.h5", bytes.substr(0, bytes.size() / 2));
  const std::vector<std::string> inputs{"map.h5",     "text.h5", "empty.h5", "group.h5",
                                        "short.toml", "run.h5",  "run.xmf",  "truncated.h5"};
  for (const char* name :
       {"map.h5", "text.h5", "empty.h5", "group.h5", "run.h5", "truncated.h5", "absent.h5"}) {
    INFO(name);
    require_refused(cli("analyze " + d.file(name)), name, d, inputs);
  }
}

TEST_CASE("collide and forces: out-of-scale values are refused", "[cli]") {
  TempDir d;
  const std::string base = "collide --en 0.5 --tn 1e-7 --radius 4e-6 --density 1700 ";
  require_refused(cli(base + "--speed 1e300 --json"), "largest overlap", d, {});
  require_refused(cli(base + "--speed 0.1 --dt 1e-30 --json"), "1e7 steps a collision", d, {});
  require_refused(cli(base + "--speed nan --json"), "speed must be positive and finite", d, {});
  require_refused(cli("forces dipole-pair --m1=1e300,0 --m2=1e300,0 --r=1e-300,0 --json"),
                  "overflows the double range", d, {});
  require_refused(cli("forces sphere-plane --radius 4e-6 --gap 1e-7 --voltage inf --json"),
                  "--voltage must be finite", d, {});
}

TEST_CASE("command-line syntax errors exit with status 2", "[cli]") {
  for (const char* args : {"frobnicate", "config --bogus", "config extra", "run --threads 0",
                           "analyze", "collide --en 0.5", "bench hex2d --variant foo --n 100"}) {
    INFO(args);
    CHECK(cli(args).status == 2);
  }
}

TEST_CASE("a count or time out of range is refused with its bound, in one short line", "[cli]") {
  const std::pair<const char*, const char*> cases[] = {
      {"print --threads 0", "--threads: must be an integer >= 1, not 0"},
      {"run --threads two", "--threads: must be an integer >= 1, not two"},
      {"ensemble --workers 0", "--workers: must be an integer >= 1, not 0"},
      {"sweep --workers -1 --param gap --values 1", "--workers: must be an integer >= 1, not -1"},
      {"print --snapshot-time -1", "--snapshot-time: must be a number >= 0, not -1"},
  };
  for (const auto& [args, says] : cases) {
    const auto r = cli(args);
    INFO(args << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(says) != std::string::npos);
    CHECK(r.output.size() < 200);  // no 309-digit range
  }
  const auto big = cli("bench hex2d --n 1000000000");
  INFO(big.output);
  CHECK(big.status == 2);
  CHECK(big.output.find("above the largest benchmark problem") != std::string::npos);
}
