#pragma once
// The process's memory use, for progress lines and soak runs (docs/robustness.md "Soak"): the
// resident set size now and its peak, from /proc/self/status (Linux; zero where it is missing).
#include <cstdint>
#include <string_view>

namespace tonerdem {

struct ResidentSet {
  std::uint64_t current_bytes = 0;  ///< VmRSS
  std::uint64_t peak_bytes = 0;     ///< VmHWM, the high-water mark
  [[nodiscard]] double current_mib() const {
    return static_cast<double>(current_bytes) / 1048576.0;
  }
  [[nodiscard]] double peak_mib() const { return static_cast<double>(peak_bytes) / 1048576.0; }
};

/// This process's resident set size; both zero where /proc/self/status cannot be read.
ResidentSet resident_set();

/// The VmRSS and VmHWM lines of a /proc/PID/status text (exposed for the tests).
ResidentSet parse_proc_status(std::string_view status);

}  // namespace tonerdem
