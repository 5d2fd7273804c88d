// The contract of `tonerdem bench --json`, `bench suite` and `bench compare`: Google Benchmark
// JSON written and read back, the verdicts and exit statuses (0 same, 1 regression, 2 bad input).
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/benchmark_json.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace {

using Result = tonerdem::testing::CliResult;
using tonerdem::testing::cli;

using TempDir = tonerdem::testing::TempDir;

/// GB JSON as tonerdem_bench_micro writes it: one repetition per value of items_per_second.
std::string gb_json(const std::string& name, const std::vector<double>& items_per_second) {
  nlohmann::json benchmarks = nlohmann::json::array();
  for (std::size_t i = 0; i < items_per_second.size(); ++i)
    benchmarks.push_back({{"name", name},
                          {"run_name", name},
                          {"run_type", "iteration"},
                          {"repetitions", items_per_second.size()},
                          {"repetition_index", i},
                          {"threads", 1},
                          {"iterations", 100},
                          {"real_time", 1e4 / items_per_second[i]},
                          {"cpu_time", 1e4 / items_per_second[i]},
                          {"time_unit", "s"},
                          {"items_per_second", items_per_second[i]}});
  return nlohmann::json{{"context", {{"num_cpus", 2}}}, {"benchmarks", benchmarks}}.dump();
}

std::vector<double> scaled(double f) {
  std::vector<double> v{1.00e7, 1.01e7, 0.99e7, 1.02e7, 0.98e7};
  for (double& a : v) a *= f;
  return v;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("bench compare: exit 0 when the same, 1 on a significant drop beyond the threshold",
          "[cli]") {
  TempDir d;
  const std::string base = d.file("base.json", gb_json("BM_step/N:10000", scaled(1.0)));
  const auto compare = [&](double f, const std::string& extra = "") {
    const std::string next = d.file("new.json", gb_json("BM_step/N:10000", scaled(f)));
    return cli("bench compare " + base + " " + next + " --threshold 5" + extra);
  };
  const Result same = compare(1.0);
  INFO(same.output);
  CHECK(same.status == 0);
  CHECK(same.output.find("unchanged") != std::string::npos);
  const Result drop20 = compare(0.8);
  INFO(drop20.output);
  CHECK(drop20.status == 1);
  CHECK(drop20.output.find("REGRESSION") != std::string::npos);
  CHECK(drop20.output.find("-20.0%") != std::string::npos);
  CHECK(compare(0.98).status == 0);  // within the threshold
  CHECK(compare(1.2).output.find("faster") != std::string::npos);
  const Result json = compare(0.8, " --json");
  CHECK(json.status == 1);
  const nlohmann::json j = nlohmann::json::parse(json.output);
  CHECK(j["regressions"] == 1);
  CHECK(j["benchmarks"][0]["ratio"].get<double>() == Approx(0.8));
  CHECK(j["benchmarks"][0]["p_value"].get<double>() == Approx(2.0 / 252.0));
}

TEST_CASE("bench compare: bad input ends with exit status 2 and a message naming it", "[cli]") {
  TempDir d;
  const std::string good = d.file("good.json", gb_json("BM_a", scaled(1.0)));
  const auto [text, expected] = GENERATE(table<std::string, std::string>({
      {"{\"benchmarks\": [", "not JSON"},
      {"{\"context\": {}}", "not Google Benchmark JSON"},
      {"{\"benchmarks\": [{\"name\": \"x\", \"run_type\": \"aggregate\"}]}", "no benchmark"},
      {"{\"benchmarks\": [{\"name\": \"x\", \"items_per_second\": -1}]}", "positive"},
      {gb_json("BM_other", scaled(1.0)), "no benchmark in common"},
  }));
  const Result r = cli("bench compare " + good + " " + d.file("bad.json", text));
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find(expected) != std::string::npos);
  CHECK(cli("bench compare " + good + " " + d.file("missing.json")).status == 2);
}

TEST_CASE("bench hex2d --json writes GB JSON that bench compare reads back", "[cli]") {
  TempDir d;
  const std::string out = d.file("hex2d.json");
  const Result r = cli("bench hex2d --n 400 --steps 20 --warmup 5 --repetitions 3 --json " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const nlohmann::json j = read_json(out);
  CHECK(j["context"]["library_build_type"].is_string());
  CHECK(j["context"]["tonerdem_git_hash"].is_string());
  const nlohmann::json& b = j["benchmarks"];
  REQUIRE(b.size() == 3 + 4);  // 3 repetitions, then mean, median, stddev, cv
  for (int i = 0; i < 3; ++i) {
    CHECK(b[i]["run_name"] == "hex2d/variant:dense/N:400/threads:1");
    CHECK(b[i]["run_type"] == "iteration");
    CHECK(b[i]["repetition_index"] == i);
    CHECK(b[i]["iterations"] == 20);
    CHECK(b[i]["particle_steps_per_s"].get<double>() > 0.0);
  }
  CHECK(b[4]["aggregate_name"] == "median");
  const auto samples = tonerdem::io::read_benchmark_throughput(out);
  REQUIRE(samples.size() == 1);
  CHECK(samples[0].counter == "particle_steps_per_s");
  CHECK(samples[0].values.size() == 3);
  CHECK(samples[0].values[1] == b[1]["particle_steps_per_s"].get<double>());
  const Result self = cli("bench compare " + out + " " + out);
  CHECK(self.status == 0);
  CHECK(self.output.find("hex2d/variant:dense/N:400/threads:1") != std::string::npos);
}

TEST_CASE("bench toner-layer --json alone writes the JSON to stdout", "[cli]") {
  const std::string cmd = std::string(TONERDEM_CLI) +
                          " bench toner-layer --n 400 --steps 5 --warmup 1 --json 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  REQUIRE(pclose(p) == 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  REQUIRE(j["benchmarks"].size() == 1);  // one repetition: no aggregates
  CHECK(j["benchmarks"][0]["name"] == "toner-layer/physics:full/N:400/threads:1");
}

TEST_CASE("bench suite runs the selected scenarios and writes one GB JSON file", "[cli]") {
  TempDir d;
  const std::string out = d.file("suite.json");
  const Result r = cli("bench suite --quick --repetitions 2 --filter variant:sparse --json " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const nlohmann::json j = read_json(out);
  REQUIRE(j["benchmarks"].size() == 2 + 4);
  CHECK(j["benchmarks"][0]["run_name"] == "hex2d/variant:sparse/N:10000/threads:1");
  CHECK(j["benchmarks"][1]["repetition_index"] == 1);
  CHECK(cli("bench suite --quick --filter no-such-scenario").status == 2);
}
