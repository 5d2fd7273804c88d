// libFuzzer target: TOML text -> load_config (syntax, layout, types, ranges, cross-field checks).
// Every input must either load or throw InputError; a configuration that loads must come back
// unchanged through to_toml (what result files store). Anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/config_toml.hpp"
#include "core/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  tonerdem::Config config;
  try {
    config = tonerdem::load_config(text, "fuzz.toml");
  } catch (const tonerdem::InputError&) {
    return 0;
  }
  if (!(tonerdem::load_config(tonerdem::to_toml(config), "to_toml") == config)) std::abort();
  return 0;
}
