#pragma once
// Option checks with messages that name the bound (CLI11's PositiveNumber and NonNegativeNumber
// print the full range of a double, 309 digits).
#include <CLI/CLI.hpp>
#include <string>

namespace tonerdem::cli {

/// An integer count of at least `lo` (threads, workers).
inline CLI::Validator at_least(long lo) {
  const std::string bound = std::to_string(lo);
  return CLI::Validator(
      [lo, bound](std::string& text) -> std::string {
        long v = 0;
        if (!CLI::detail::lexical_cast(text, v) || v < lo)
          return "must be an integer >= " + bound + ", not " + text;
        return {};
      },
      "INT>=" + bound);
}

/// A number >= 0 (times).
inline CLI::Validator non_negative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !(v >= 0.0))
          return "must be a number >= 0, not " + text;
        return {};
      },
      "NUM>=0");
}

}  // namespace tonerdem::cli
