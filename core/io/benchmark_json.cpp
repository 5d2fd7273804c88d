#include "core/io/benchmark_json.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/analysis/rank_test.hpp"
#include "core/errors.hpp"
#include "tonerdem/provenance.hpp"

namespace tonerdem::io {
namespace {

using Json = nlohmann::ordered_json;

std::string iso_date() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char date[32], zone[8];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", &local);
  std::strftime(zone, sizeof zone, "%z", &local);  // +hhmm, written +hh:mm as GB does
  char out[48];
  std::snprintf(out, sizeof out, "%s%.3s:%.2s", date, zone, zone + 3);
  return out;
}

Json context() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::error_code ec;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  double load[3] = {0.0, 0.0, 0.0};
  getloadavg(load, 3);
#ifdef NDEBUG
  const char* library_build_type = "release";
#else
  const char* library_build_type = "debug";
#endif
  return Json{{"date", iso_date()},
              {"host_name", host},
              {"executable", exe},
              {"num_cpus", sysconf(_SC_NPROCESSORS_ONLN)},
              {"load_avg", {load[0], load[1], load[2]}},
              {"library_build_type", library_build_type},
              {"tonerdem_version", provenance::version},
              {"tonerdem_git_hash", provenance::git_hash},
              {"tonerdem_build_type", provenance::build_type}};
}

Json repetition(const BenchmarkRun& r, std::size_t repetitions, std::size_t index) {
  Json e{{"name", r.name},
         {"run_name", r.name},
         {"run_type", "iteration"},
         {"repetitions", repetitions},
         {"repetition_index", index},
         {"threads", r.threads},
         {"iterations", r.iterations},
         {"real_time", r.real_time},
         {"cpu_time", r.cpu_time},
         {"time_unit", r.time_unit}};
  for (const auto& [key, value] : r.counters) e[key] = value;
  return e;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double a : v) s += a;
  return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double a : v) s += (a - m) * (a - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

/// GB's aggregate of one statistic over the repetitions `group` (all of one name).
Json aggregate(const std::vector<const BenchmarkRun*>& group, const std::string& stat) {
  const auto of = [&](auto field) {
    std::vector<double> v;
    for (const BenchmarkRun* r : group) v.push_back(field(*r));
    if (stat == "mean") return mean(v);
    if (stat == "median") return analysis::median(v);
    if (stat == "stddev") return stddev(v);
    return stddev(v) / mean(v);  // cv
  };
  const BenchmarkRun& first = *group.front();
  Json a{{"name", first.name + "_" + stat},
         {"run_name", first.name},
         {"run_type", "aggregate"},
         {"repetitions", group.size()},
         {"threads", first.threads},
         {"aggregate_name", stat},
         {"aggregate_unit", stat == "cv" ? "percentage" : "time"},
         {"iterations", group.size()},
         {"real_time", of([](const BenchmarkRun& r) { return r.real_time; })},
         {"cpu_time", of([](const BenchmarkRun& r) { return r.cpu_time; })},
         {"time_unit", first.time_unit}};
  for (std::size_t c = 0; c < first.counters.size(); ++c)
    a[first.counters[c].first] = of([c](const BenchmarkRun& r) { return r.counters[c].second; });
  return a;
}

double seconds_per(const std::string& unit) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  throw InputError("unknown time_unit \"" + unit + "\"");
}

/// The counter and value of one repetition entry.
std::pair<std::string, double> throughput(const Json& e) {
  for (const char* key : {"particle_steps_per_s", "items_per_second"})
    if (e.contains(key)) return {key, e.at(key).get<double>()};
  return {"1/real_time",
          1.0 / (e.at("real_time").get<double>() * seconds_per(e.value("time_unit", "ns")))};
}

}  // namespace

std::string benchmark_json(const std::vector<BenchmarkRun>& runs) {
  std::vector<std::vector<const BenchmarkRun*>> groups;
  for (const BenchmarkRun& r : runs) {
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto& grp) { return grp.front()->name == r.name; });
    if (g == groups.end())
      groups.push_back({&r});
    else
      g->push_back(&r);
  }
  Json benchmarks = Json::array();
  for (const auto& group : groups) {
    for (std::size_t i = 0; i < group.size(); ++i)
      benchmarks.push_back(repetition(*group[i], group.size(), i));
    if (group.size() > 1)
      for (const char* stat : {"mean", "median", "stddev", "cv"})
        benchmarks.push_back(aggregate(group, stat));
  }
  return Json{{"context", context()}, {"benchmarks", benchmarks}}.dump(2) + "\n";
}

std::vector<analysis::BenchmarkSamples> read_benchmark_throughput(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  Json doc;
  try {
    doc = Json::parse(in);
  } catch (const Json::exception& e) {
    throw InputError(path + ": not JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("benchmarks") || !doc["benchmarks"].is_array())
    throw InputError(path + ": not Google Benchmark JSON (no \"benchmarks\" array)");
  std::vector<analysis::BenchmarkSamples> out;
  std::size_t index = 0;
  for (const Json& e : doc["benchmarks"]) {
    const std::string where = path + ": benchmarks[" + std::to_string(index++) + "]";
    try {
      if (e.value("run_type", "iteration") != "iteration" || e.value("error_occurred", false))
        continue;
      const std::string name = e.contains("run_name") ? e.at("run_name").get<std::string>()
                                                      : e.at("name").get<std::string>();
      const auto [counter, value] = throughput(e);
      if (!(std::isfinite(value) && value > 0.0))
        throw InputError(counter + " is not a positive number");
      auto s = std::find_if(out.begin(), out.end(), [&](const auto& b) { return b.name == name; });
      if (s == out.end()) s = out.insert(out.end(), {name, counter, {}});
      if (s->counter != counter) throw InputError("mixes " + s->counter + " and " + counter);
      s->values.push_back(value);
    } catch (const Json::exception& ex) {
      throw InputError(where + ": " + ex.what());
    } catch (const InputError& ex) {
      throw InputError(where + ": " + ex.what());
    }
  }
  if (out.empty()) throw InputError(path + ": no benchmark repetitions (only aggregates?)");
  return out;
}

}  // namespace tonerdem::io
