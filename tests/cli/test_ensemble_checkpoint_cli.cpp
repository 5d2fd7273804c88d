// `tonerdem ensemble --checkpoint-interval`: the running members checkpoint into the member store;
// stopped by SIGTERM they checkpoint and stop at once, killed by SIGKILL they keep their last
// checkpoint, and a resume continues them from it to the file of an uninterrupted run.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "support/child_process.hpp"
#include "support/cli_run.hpp"
#include "support/ensemble_compare.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

namespace fs = std::filesystem;
using tonerdem::testing::ChildProcess;
using tonerdem::testing::cli;
using tonerdem::testing::TempDir;
using tonerdem::testing::wait_for;

namespace {

/// A committed member checkpoint in the store of `out` (not a .partial one being written).
bool has_checkpoint(const std::string& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out + ".members", ec)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("checkpoint_") && name.ends_with(".h5")) return true;
  }
  return false;
}

/// The uninterrupted 3-member ensemble of the tiny print, run once for all the signals below
/// (GENERATE reruns the test case from its top).
struct Reference {
  TempDir dir;
  std::string config = dir.file("tiny.toml", tonerdem::testing::kTinyPrintToml);
  std::string file = dir.file("ref.h5");
  int status = cli("ensemble --quiet --config " + config + " --members 3 --output " + file).status;
};
const Reference& reference() {
  static const Reference r;
  return r;
}

}  // namespace

TEST_CASE("an ensemble's running members resume from their checkpoints", "[cli][checkpoint]") {
  const Reference& reference_run = reference();
  REQUIRE(reference_run.status <= 1);
  TempDir d;
  const std::string& cfg = reference_run.config;
  const std::string& ref = reference_run.file;
  const std::string out = d.file("out.h5");
  const int sig = GENERATE(SIGTERM, SIGKILL);
  {
    ChildProcess child({TONERDEM_CLI, "ensemble", "--quiet", "--config", cfg, "--members", "3",
                        "--output", out, "--checkpoint-interval", "0.02"},
                       d.file("run.log"));
    REQUIRE(wait_for(child, [&] { return has_checkpoint(out); }));
    child.signal(sig);
    const int status = child.wait();
    INFO(child.output());
    if (sig == SIGTERM) {
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
    } else {
      CHECK(WIFSIGNALED(status));
    }
  }
  REQUIRE(has_checkpoint(out));
  const auto resumed = cli("ensemble --quiet --resume " + out);
  INFO(resumed.output);
  REQUIRE(resumed.status <= 1);  // 1: the tiny print's edges may not fit
  CHECK(resumed.output.find("continues from its checkpoint") != std::string::npos);
  CHECK(resumed.output.find("starts afresh") == std::string::npos);
  CHECK_FALSE(fs::exists(out + ".members"));  // the store is gone with its checkpoints
  tonerdem::testing::check_same_ensemble(ref, out);
}
