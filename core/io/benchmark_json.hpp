#pragma once
// Google Benchmark's JSON format (--benchmark_format=json): `tonerdem bench --json` writes it, and
// `tonerdem bench compare` reads it from tonerdem or from tonerdem_bench_micro.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/analysis/throughput_compare.hpp"

namespace tonerdem::io {

/// One repetition of one benchmark.
struct BenchmarkRun {
  std::string name;  ///< GB run_name, e.g. "hex2d/variant:dense/N:10000/threads:1"
  int threads = 1;
  std::int64_t iterations = 0;  ///< timed steps
  double real_time = 0.0;       ///< wall time per iteration [time_unit]
  double cpu_time = 0.0;        ///< process CPU time per iteration [time_unit]
  std::string time_unit = "us";
  std::vector<std::pair<std::string, double>> counters;  ///< e.g. particle_steps_per_s
};

/// The JSON text: "context" (date, host_name, executable, num_cpus, load_avg,
/// library_build_type, tonerdem_version, tonerdem_git_hash, tonerdem_build_type) and
/// "benchmarks": per benchmark (in order of first appearance) its repetitions as
/// run_type "iteration" (repetitions and repetition_index counted per name), then, when it has
/// more than one, the aggregates mean, median, stddev and cv of the times and counters, as GB's
/// --benchmark_repetitions writes them. Repetitions of one name carry the same counters in one
/// order.
std::string benchmark_json(const std::vector<BenchmarkRun>& runs);

/// The per-repetition throughput of every benchmark in a GB JSON file, by run_name (else name),
/// in order of first appearance; aggregates and runs with error_occurred are skipped. The counter
/// is particle_steps_per_s, else items_per_second, else 1/real_time [1/s]. InputError when the
/// file cannot be read, is not JSON, has no "benchmarks" array, holds no repetition, or holds an
/// entry without name, a time or counter that is not a positive number, or mixed counters for
/// one benchmark.
std::vector<analysis::BenchmarkSamples> read_benchmark_throughput(const std::string& path);

}  // namespace tonerdem::io
