// `tonerdem print --checkpoint / --restart`: prints killed (SIGKILL) or stopped (SIGTERM) for real
// and continued from their checkpoints end bitwise in the uninterrupted print's state; damaged
// checkpoints and conflicting options are refused with exit status 2.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "support/child_process.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

namespace fs = std::filesystem;
using tonerdem::testing::ChildProcess;
using tonerdem::testing::cli;
using tonerdem::testing::TempDir;
using tonerdem::testing::wait_for;

namespace {

/// The "state_digest" of a print's --json line ("" if absent).
std::string digest_of(const std::string& json) {
  const std::string key = "\"state_digest\": \"";
  const auto at = json.find(key);
  return at == std::string::npos ? "" : json.substr(at + key.size(), 16);
}

std::vector<std::string> print_argv(const std::vector<std::string>& args) {
  std::vector<std::string> argv{TONERDEM_CLI, "print", "--quiet", "--json"};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

}  // namespace

TEST_CASE("a print killed or stopped and restarted ends in the uninterrupted state",
          "[cli][checkpoint]") {
  TempDir d;
  const std::string cfg = d.file("tiny.toml", tonerdem::testing::kTinyPrintToml);
  const auto whole = cli("print --quiet --json --config " + cfg + " --member 2");
  REQUIRE(whole.status == 0);
  const std::string reference = digest_of(whole.output);
  REQUIRE(reference.size() == 16);
  CHECK(whole.output.find("too short to share") == std::string::npos);  // one thread: no warning
  const std::string ckpt = d.file("print.ckpt.h5");
  const std::vector<std::string> run{"--config",     cfg,  "--member",           "2",
                                     "--checkpoint", ckpt, "--checkpoint-steps", "20000"};

  SECTION("SIGKILL once a checkpoint exists") {
    {
      ChildProcess child(print_argv(run), d.file("killed.log"));
      REQUIRE(wait_for(child, [&] { return fs::exists(ckpt); }));
      child.signal(SIGKILL);
      const int status = child.wait();
      REQUIRE(WIFSIGNALED(status));
    }
    const auto restarted = cli("print --quiet --json --restart " + ckpt);
    INFO(restarted.output);
    REQUIRE(restarted.status == 0);
    CHECK(digest_of(restarted.output) == reference);
    CHECK_FALSE(fs::exists(ckpt));  // removed once the print finished
  }
  SECTION("SIGTERM: the checkpoint is written after the current step, exit status 143") {
    {
      ChildProcess child(print_argv(run), d.file("stopped.log"));
      // Once it has written a checkpoint its handlers are in place; the signal then makes it
      // write another after the step it is in.
      REQUIRE(wait_for(child, [&] { return fs::exists(ckpt); }));
      child.signal(SIGTERM);
      const int status = child.wait();
      INFO(child.output());
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
      CHECK(child.output().find("--restart " + ckpt) != std::string::npos);
    }
    REQUIRE(fs::exists(ckpt));
    const auto restarted = cli("print --quiet --json --restart " + ckpt + " --threads 2");
    INFO(restarted.output);
    REQUIRE(restarted.status == 0);
    CHECK(digest_of(restarted.output) == reference);
    // A few dozen particles on two threads: the print says it will likely be slower.
    CHECK(restarted.output.find("too short to share") != std::string::npos);
  }
}

TEST_CASE("print --restart refuses damaged checkpoints and conflicting options",
          "[cli][checkpoint]") {
  TempDir d;
  const std::string cfg = d.file("tiny.toml", tonerdem::testing::kTinyPrintToml);
  const std::string ckpt = d.file("print.ckpt.h5");
  {
    ChildProcess child(
        print_argv({"--config", cfg, "--checkpoint", ckpt, "--checkpoint-steps", "20000"}),
        d.file("run.log"));
    REQUIRE(wait_for(child, [&] { return fs::exists(ckpt); }));
  }  // killed
  SECTION("with --config, --preset or --member") {
    for (const std::string& extra :
         {"--config " + cfg, std::string("--preset quick"), std::string("--member 1")}) {
      const auto r = cli("print --restart " + ckpt + " " + extra);
      CHECK(r.status == 2);
      CHECK(r.output.find("cannot be given with --restart") != std::string::npos);
    }
  }
  SECTION("truncated") {
    fs::resize_file(ckpt, fs::file_size(ckpt) / 2);
    const auto r = cli("print --restart " + ckpt);
    CHECK(r.status == 2);
    CHECK(r.output.find(ckpt) != std::string::npos);
  }
  SECTION("a config file instead of a checkpoint") {
    const auto r = cli("print --restart " + cfg);
    CHECK(r.status == 2);
    CHECK(r.output.find("tiny.toml") != std::string::npos);
  }
}
