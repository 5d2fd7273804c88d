// `tonerdem analyze` on hand-made ensemble files: an edge that runs past the curve's end is
// reported (a warning and the JSON fractions), a curve clear at both ends is not; a slice from
// member 0 is the ensemble of its members.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config_toml.hpp"
#include "core/ensemble_file.hpp"
#include "support/cli_run.hpp"
#include "support/synthetic_lines.hpp"
#include "support/temp_dir.hpp"

using tonerdem::testing::cli;
using tonerdem::testing::CliResult;
using tonerdem::testing::json_line;
using tonerdem::testing::TempDir;

namespace {

/// Members [first, last) of an ensemble of 6, member k a line with logistic edges at 20 + k % 3
/// and `back` + k % 2 bins (1 um bins, 80 of them).
std::string line_ensemble(TempDir& d, const std::string& name, double back, std::size_t first = 0,
                          std::size_t last = 6) {
  tonerdem::Config c;
  c.print.members = 6;
  std::vector<tonerdem::LinePrintResult> members(last - first);
  for (std::size_t k = first; k < last; ++k)
    members[k - first].coverage = tonerdem::testing::logistic_line(
        20.0 + static_cast<double>(k % 3), back + static_cast<double>(k % 2), 80);
  const std::string file = d.file(name);
  tonerdem::write_ensemble_file(file, {tonerdem::to_toml(c), first, last, 6}, members, 1, 1,
                                nullptr);
  return file;
}

}  // namespace

TEST_CASE("analyze warns when the average coverage has not fallen back at the curve's end",
          "[cli]") {
  TempDir d;
  // The back edge at bin 50: the last 20 um (bins 60-79) hold almost no toner.
  const CliResult clear = cli("analyze --json " + line_ensemble(d, "clear.h5", 50.0));
  INFO(clear.output);
  REQUIRE(clear.status == 0);
  CHECK(clear.output.find("warning") == std::string::npos);
  CHECK(json_line(clear.output)["coverage_end_fraction"].get<double>() < 0.01);
  // The back edge at bin 72: the last 20 um are still half covered.
  const CliResult cut = cli("analyze --json " + line_ensemble(d, "cut.h5", 72.0));
  INFO(cut.output);
  REQUIRE(cut.status == 0);
  CHECK(cut.output.find("the back edge may be cut off (raise print.curve_margin_max)") !=
        std::string::npos);
  const double end = json_line(cut.output)["coverage_end_fraction"].get<double>();
  CHECK(end > 0.5);
  CHECK(end < 1.0);
  CHECK(json_line(cut.output)["coverage_start_fraction"].get<double>() < 0.05);  // the front's tail
}

TEST_CASE("analyze takes a slice from member 0 as the ensemble of its members, refuses others",
          "[cli]") {
  TempDir d;
  const std::string whole = line_ensemble(d, "whole.h5", 50.0);
  const CliResult head = cli("analyze --json " + line_ensemble(d, "head.h5", 50.0, 0, 4));
  const CliResult first4 = cli("analyze --json --first 4 " + whole);
  INFO(head.output + first4.output);
  REQUIRE(head.status == 0);
  REQUIRE(first4.status == 0);
  CHECK(json_line(head.output)["members"].get<int>() == 4);
  CHECK(head.output == first4.output);  // the same fits and intervals, to the last digit
  const CliResult text = cli("analyze " + d.file("head.h5"));
  CHECK(text.output.find("members 0:4 of 6: the ensemble of its 4 members") != std::string::npos);
  const CliResult tail = cli("analyze " + line_ensemble(d, "tail.h5", 50.0, 4, 6));
  CHECK(tail.status == 2);
  CHECK(tail.output.find("merge the slices first") != std::string::npos);
}
