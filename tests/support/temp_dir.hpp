#pragma once
// A fresh directory under the system temp dir for a test, removed with everything in it.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace tonerdem::testing {

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix = "tonerdem") {
    static int counter = 0;
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
            std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  /// The path of `name` in the directory; with `text`, the file is written first.
  [[nodiscard]] std::string file(const std::string& name, const std::string& text = "") const {
    const std::filesystem::path f = path / name;
    if (!text.empty()) std::ofstream(f, std::ios::binary) << text;
    return f.string();
  }
};

}  // namespace tonerdem::testing
