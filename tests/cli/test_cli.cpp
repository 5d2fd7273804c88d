// The command-line contract (apps/): exit statuses, messages, machine-readable output, files.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "core/config_toml.hpp"
#include "core/io/hdf5_file.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using Result = tonerdem::testing::CliResult;
using tonerdem::testing::cli;

using TempDir = tonerdem::testing::TempDir;

double json_number(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": ([-+0-9.eE]+)");
  std::smatch m;
  REQUIRE(std::regex_search(json, m, re));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("tonerdem config prints the complete default that loads back to the defaults", "[cli]") {
  const Result r = cli("config");
  REQUIRE(r.status == 0);
  const tonerdem::Config c = tonerdem::load_config(r.output, "stdout");
  CHECK(tonerdem::to_toml(c) == tonerdem::to_toml(tonerdem::Config{}));
}

TEST_CASE("bad configuration: exit status 2, one line naming the problem, nothing written",
          "[cli]") {
  TempDir d;
  const std::string out = d.file("out.h5");
  const auto [text, expected] = GENERATE(table<std::string, std::string>({
      {"[toner]\nradius_mean2 = 4e-6\n", "toner.radius_mean2"},
      {"[toner]\ncount = \"many\"\n", "toner.count"},
      {"[toner]\nradius_mean = -4e-6\n", "toner.radius_mean"},
      {"[simulation]\ndt = 1e-7\n", "stability limit"},
      {"[simulation\n", "syntax"},
  }));
  const Result r = cli("run --quiet --config " + d.file("bad.toml", text) + " --output " + out);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find(expected) != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(!fs::exists(out));
  CHECK(!fs::exists(out + ".partial"));
}

TEST_CASE("tonerdem run writes the HDF5 result with provenance, time series, snapshots, XDMF",
          "[cli]") {
  TempDir d;
  const std::string cfg =
      d.file("short.toml",
             "[simulation]\nduration = 2e-6\n[toner]\ncount = 30\n"
             "[output]\nsnapshot_interval = 1e-6\ntimeseries_interval = 1e-7\n");
  const std::string out = d.file("run.h5");
  const Result r = cli("run --quiet --threads 2 --config " + cfg + " --output " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const tonerdem::io::Hdf5File f = tonerdem::io::Hdf5File::open_read(out);
  CHECK(f.get_attribute_int64("/provenance", "threads") == 2);
  CHECK(!f.get_attribute_string("/provenance", "git_hash").empty());
  CHECK(tonerdem::load_config(f.get_attribute_string("/config", "toml"), "file").toner.count == 30);
  CHECK(f.read_doubles("/timeseries/time").size() == 21);  // t = 0 and every 1e-7 s
  CHECK(f.dims("/snapshots/000002/position") == std::vector<std::uint64_t>{60, 3});  // dimers
  std::ifstream xmf(d.path / "run.xmf");
  const std::string x((std::istreambuf_iterator<char>(xmf)), std::istreambuf_iterator<char>());
  CHECK(x.find("run.h5:/snapshots/000002/position") != std::string::npos);
}

TEST_CASE("tonerdem collide: JSON contract and refusal of an unstable time step", "[cli]") {
  const Result ok =
      cli("collide --en 0.5 --tn 1e-7 --radius 4e-6 --density 1700 --speed 0.1 --json");
  REQUIRE(ok.status == 0);
  CHECK(json_number(ok.output, "e_n_measured") == Approx(0.5).epsilon(0.01));
  CHECK(json_number(ok.output, "t_n_measured") == Approx(1e-7).epsilon(0.01));
  for (const char* key : {"k", "gamma", "dt"}) CHECK(json_number(ok.output, key) > 0.0);

  const Result bad =
      cli("collide --en 0.9 --tn 1e-7 --radius 4e-6 --density 1700 --speed 0.1 --wall --integrator "
          "newmark "
          "--dt 1e-8 --json");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("stability limit") != std::string::npos);
}

TEST_CASE("tonerdem bench hex2d prints the one-line contract", "[cli]") {
  const Result r = cli("bench hex2d --variant dense --n 400 --steps 20 --warmup 5 --threads 1");
  REQUIRE(r.status == 0);
  const std::regex line(
      R"(hex2d N=400 threads=1 steps=20 particle_steps_per_s=[0-9.e+]+ contacts_per_particle=([0-9.]+))");
  std::smatch m;
  REQUIRE(std::regex_search(r.output, m, line));
  CHECK(std::stod(m[1]) == Approx(6.0).margin(0.5));  // dense: every lattice neighbour overlaps
}

TEST_CASE("tonerdem forces: sphere-plane and dipole-pair JSON contracts", "[cli]") {
  const Result sp = cli("forces sphere-plane --radius 4e-6 --gap 4e-7 --voltage 40 --json");
  REQUIRE(sp.status == 0);
  const double f = json_number(sp.output, "force_N"), ft = json_number(sp.output, "force_table_N");
  CHECK(ft == Approx(f).epsilon(1e-4));
  // Between the near-contact limit pi eps0 V^2 R / d and the far limit (f is in between for d/R =
  // 0.1).
  const double eps0 = 8.8541878128e-12, near = M_PI * eps0 * 1600 * 4e-6 / 4e-7;
  CHECK(f < near);
  CHECK(f > M_PI * eps0 * 1600 * 16e-12 / (4.4e-6 * 4.4e-6));

  // Head to tail along x, negative components: attraction 6 mu0 m^2 / (4 pi r^4) towards dipole 2.
  const Result dp = cli("forces dipole-pair --m1=-1e-13,0 --m2=-1e-13,0 --r=-1e-5,0 --json");
  REQUIRE(dp.status == 0);
  const double expected = 6e-7 * 1e-26 / 1e-20;
  CHECK(json_number(dp.output, "fx_N") ==
        Approx(expected).epsilon(1e-12));  // dipole 1 at x<0 pulled to +x
  CHECK(std::fabs(json_number(dp.output, "fy_N")) < 1e-12 * expected);

  CHECK(cli("forces sphere-plane --radius -1 --gap 1e-7 --voltage 40 --json").status == 2);
  CHECK(cli("forces dipole-pair --m1=1,2,3 --m2=0,1 --r=1,0 --json").status == 2);
}
