// libFuzzer target: CSV text -> load_field_map_csv. Every input must either load a usable map or
// throw InputError; anything else (another exception, a crash, undefined behaviour) is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/errors.hpp"
#include "core/field_map_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tonerdem::fuzz::temp_path(".csv");
  tonerdem::fuzz::write_file(path, data, size);
  try {
    tonerdem::fuzz::check_loaded(tonerdem::load_field_map_csv(path));
  } catch (const tonerdem::InputError&) {
  }
  std::filesystem::remove(path);
  return 0;
}
