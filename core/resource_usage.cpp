#include "core/resource_usage.hpp"

#include <charconv>
#include <fstream>
#include <iterator>
#include <string>

namespace tonerdem {
namespace {

/// The value of a "Key:   1234 kB" line in bytes, 0 if absent or malformed.
std::uint64_t kib_field(std::string_view text, std::string_view key) {
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    if (line.size() <= key.size() || line.substr(0, key.size()) != key || line[key.size()] != ':')
      continue;
    line.remove_prefix(key.size() + 1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    std::uint64_t kib = 0;
    const auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), kib);
    if (ec != std::errc{}) return 0;
    return kib * 1024;  // the kernel writes "kB" for KiB
  }
  return 0;
}

}  // namespace

ResidentSet parse_proc_status(std::string_view status) {
  return {kib_field(status, "VmRSS"), kib_field(status, "VmHWM")};
}

ResidentSet resident_set() {
  std::ifstream in("/proc/self/status");
  if (!in) return {};
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_proc_status(text);
}

}  // namespace tonerdem
