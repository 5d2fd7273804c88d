// `tonerdem print` and `tonerdem sweep` on a tiny print: trajectories, snapshots, presets, a sweep.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/hdf5_file.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

namespace fs = std::filesystem;

namespace {

using Result = tonerdem::testing::CliResult;
using tonerdem::testing::cli;

/// A print of one pixel in a narrow window: a few dozen particles, ~1 s.
std::string tiny_config(const fs::path& dir) {
  const fs::path f = dir / "tiny.toml";
  std::ofstream(f) << tonerdem::testing::kTinyPrintToml << "[output]\nsnapshot_interval = 5e-5\n";
  return f.string();
}

}  // namespace

TEST_CASE("print --trajectory writes snapshots with charges and an XDMF sidecar", "[cli][print]") {
  tonerdem::testing::TempDir dir;
  const fs::path h5 = dir.path / "traj.h5";
  const Result r = cli("print --quiet --config " + tiny_config(dir.path) + " --trajectory " +
                       h5.string() + " --snapshot " + (dir.path / "nip.png").string() +
                       " --snapshot-time 1e-4 --snapshot-window -100 100");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(dir.path / "nip.png"));
  CHECK_FALSE(fs::exists(h5.string() + ".partial"));
  const auto f = tonerdem::io::Hdf5File::open_read(h5.string());
  const std::vector<double> radius = f.read_doubles("/snapshots/000000/radius");
  const std::vector<double> charge = f.read_doubles("/snapshots/000003/charge");
  CHECK_FALSE(radius.empty());
  CHECK_FALSE(charge.empty());
  std::ifstream xmf(dir.path / "traj.xmf");
  const std::string text{std::istreambuf_iterator<char>(xmf), std::istreambuf_iterator<char>()};
  CHECK(text.find("charge") != std::string::npos);
  CHECK(text.find("traj.h5:/snapshots/000003/position") != std::string::npos);
}

TEST_CASE("presets: unknown names exit 2; config --preset prints a loadable configuration",
          "[cli][config]") {
  const Result bad = cli("print --preset nonsense");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("quick") != std::string::npos);  // names the known presets
  tonerdem::testing::TempDir dir;
  const fs::path toml = dir.path / "paper.toml";
  REQUIRE(cli("config --preset paper > " + toml.string()).status == 0);
  const Result shown = cli("config --preset paper");
  CHECK(shown.output.find("width = 0.006") != std::string::npos);
}

TEST_CASE("sweep: one ensemble per value, a table and a plot; bad keys exit 2", "[cli][print]") {
  tonerdem::testing::TempDir dir;
  const std::string cfg = tiny_config(dir.path);
  const fs::path out = dir.path / "sweep";
  const Result r =
      cli("sweep --quiet --config " + cfg +
          " --param electric.drum_voltage --values 20,40 --members 2 --output-dir " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(out / "sweep.csv"));
  CHECK(fs::exists(out / "sweep.png"));
  CHECK(fs::exists(out / "value_0.h5"));
  CHECK(fs::exists(out / "value_1.h5"));
  std::ifstream csv(out / "sweep.csv");
  std::string header, row1, row2;
  std::getline(csv, header);
  std::getline(csv, row1);
  std::getline(csv, row2);
  CHECK(header.rfind("electric.drum_voltage,edge_front_um", 0) == 0);
  CHECK(header.find(",members,failed_members,error") != std::string::npos);
  CHECK(row1.rfind("20,", 0) == 0);
  CHECK(row2.rfind("40,", 0) == 0);
  const Result bad =
      cli("sweep --quiet --config " + cfg +
          " --param electric.no_such_key --values 1 --members 2 --output-dir " + out.string());
  CHECK(bad.status == 2);
  CHECK(bad.output.find("no_such_key") != std::string::npos);
}
