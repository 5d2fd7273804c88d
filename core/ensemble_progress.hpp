#pragma once
// The progress of a long ensemble: members done / total, the estimated time to go and the
// aggregate particle-steps/s of the members this process ran, one update per finished member. On a
// terminal the line is rewritten in place; in a log file (a batch job) each update is a line.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace tonerdem {

class EnsembleProgress {
 public:
  /// `total` members, of which `done_before` were finished by an earlier run (not in the rates).
  EnsembleProgress(std::size_t total, std::size_t done_before, std::string label = "ensemble",
                   std::FILE* out = stderr);
  /// One more member finished, after `particle_steps`. Not thread-safe: callers serialize.
  void member_done(double particle_steps);
  /// Ends the line (on a terminal).
  void finish();

 private:
  std::size_t total_, done_before_, done_ = 0;
  double particle_steps_ = 0.0;
  std::string label_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

/// "42 s", "3 min 07 s", "2 h 05 min".
std::string format_duration(double seconds);

}  // namespace tonerdem
