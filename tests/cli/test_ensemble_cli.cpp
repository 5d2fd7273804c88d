// tonerdem ensemble as a job: killed (SIGKILL) at several moments and resumed, stopped by SIGTERM,
// run in slices and merged; each gives the file of an uninterrupted run.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "support/child_process.hpp"
#include "support/cli_run.hpp"
#include "support/ensemble_compare.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

namespace fs = std::filesystem;
using tonerdem::testing::ChildProcess;
using tonerdem::testing::TempDir;
using tonerdem::testing::wait_for;

namespace {

using Result = tonerdem::testing::CliResult;
using tonerdem::testing::cli;

const std::string kTinyPrint = tonerdem::testing::kShortPrintToml;

/// Committed member files in the store of `out`.
std::size_t saved_members(const std::string& out) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out + ".members", ec)) {
    const std::string name = e.path().filename().string();
    n += name.starts_with("member_") && name.ends_with(".h5");
  }
  return n;
}

/// True while a process holds the lock of the store of `out` (a job is running on it).
bool locked(const std::string& out) {
  const int fd = ::open((out + ".members/lock").c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

/// `tonerdem ensemble --quiet ARGS` as a child process.
std::vector<std::string> ensemble_argv(const std::vector<std::string>& args) {
  std::vector<std::string> argv{TONERDEM_CLI, "ensemble", "--quiet"};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

/// Runs the job until `done` holds, then kills it with SIGKILL; true if it was killed.
bool kill_when(const std::vector<std::string>& args, const std::string& log,
               const std::function<bool()>& done) {
  ChildProcess child(ensemble_argv(args), log);
  if (!wait_for(child, done)) return false;
  child.signal(SIGKILL);
  const int status = child.wait();
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

}  // namespace

TEST_CASE("an ensemble killed at several moments and resumed gives the uninterrupted file",
          "[cli][ensemble]") {
  TempDir d;
  const std::string cfg = d.file("tiny.toml", kTinyPrint);
  const std::string ref = d.file("ref.h5"), out = d.file("out.h5");
  const Result whole = cli("ensemble --quiet --config " + cfg + " --members 5 --output " + ref);
  INFO(whole.output);
  REQUIRE(fs::exists(ref));
  const std::string store = out + ".members";

  // 1: as soon as the store's header is committed, before any member finished.
  REQUIRE(kill_when({"--config", cfg, "--members", "5", "--output", out}, d.file("1.log"),
                    [&] { return fs::exists(store + "/ensemble.h5"); }));
  CHECK(!fs::exists(out));
  // 2 and 3: resumed and killed once 2, then 4 members are saved (the next ones were running).
  REQUIRE(kill_when({"--resume", out}, d.file("2.log"), [&] { return saved_members(out) >= 2; }));
  REQUIRE(kill_when({"--resume", out, "--workers", "2"}, d.file("3.log"),
                    [&] { return saved_members(out) >= 4; }));
  CHECK(!fs::exists(out));
  const Result resumed = cli("ensemble --quiet --resume " + out);
  INFO(resumed.output);
  CHECK(resumed.status == whole.status);
  REQUIRE(fs::exists(out));
  CHECK(!fs::exists(store));
  tonerdem::testing::check_same_ensemble(ref, out);
  const Result a = cli("analyze --json " + ref), b = cli("analyze --json " + out);
  CHECK(a.status == b.status);
  CHECK(a.output == b.output);
}

TEST_CASE(
    "SIGTERM saves the running member and exits 143 with the resume command, a second one at once",
    "[cli][ensemble]") {
  TempDir d;
  const std::string cfg = d.file("tiny.toml", kTinyPrint);
  const std::string out = d.file("out.h5");
  {
    ChildProcess child(ensemble_argv({"--config", cfg, "--members", "3", "--output", out}),
                       d.file("term.log"));
    REQUIRE(wait_for(child, [&] { return saved_members(out) >= 1; }));
    child.signal(SIGTERM);
    const int status = child.wait();
    INFO(child.output());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 143);
    const std::string saved = std::to_string(saved_members(out));
    CHECK(child.output().find(saved + " of 3 members are saved in " + out + ".members") !=
          std::string::npos);
    CHECK(child.output().find("tonerdem ensemble --resume " + out) != std::string::npos);
  }
  {
    ChildProcess child({TONERDEM_CLI, "ensemble", "--resume", out}, d.file("term2.log"));
    // The progress line comes just before the members start; 0.2 s later one runs (~1 s each).
    REQUIRE(
        wait_for(child, [&] { return child.output().find("[ensemble]") != std::string::npos; }));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    child.signal(SIGTERM);
    REQUIRE(wait_for(child, [&] { return child.output().find("stopping") != std::string::npos; }));
    child.signal(SIGTERM);
    const int status = child.wait();
    INFO(child.output());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 143);
    CHECK(child.output().find("abandoned") != std::string::npos);
  }
  const Result done = cli("ensemble --quiet --resume " + out);
  INFO(done.output);
  CHECK(done.status != 2);
  CHECK(fs::exists(out));
  CHECK(!fs::exists(out + ".members"));
}

TEST_CASE("slices of an ensemble merge into the file of a single run, bad sets are refused",
          "[cli][ensemble]") {
  TempDir d;
  const std::string cfg = d.file("tiny.toml", kTinyPrint + std::string("members = 3\n"));
  const std::string ref = d.file("ref.h5");
  const Result whole = cli("ensemble --quiet --config " + cfg + " --output " + ref);
  INFO(whole.output);
  REQUIRE(fs::exists(ref));
  const std::string s1 = d.file("s1.h5"), s2 = d.file("s2.h5"), merged = d.file("all.h5");
  const Result r1 = cli("ensemble --quiet --config " + cfg + " --members 0:1 --output " + s1);
  const Result r2 = cli("ensemble --quiet --config " + cfg + " --members 1:3 --output " + s2);
  INFO(r1.output + r2.output);
  REQUIRE(r1.status == 0);
  REQUIRE(r2.status == 0);
  CHECK(r2.output.find("members 1:3 of 3") != std::string::npos);
  const Result m = cli("merge " + merged + " " + s2 + " " + s1);
  INFO(m.output);
  CHECK(m.status == whole.status);
  tonerdem::testing::check_same_ensemble(ref, merged);

  const Result overlap = cli("merge " + d.file("x.h5") + " " + s1 + " " + s2 + " " + s1);
  CHECK(overlap.status == 2);
  CHECK(overlap.output.find("overlaps") != std::string::npos);
  const Result gap = cli("merge " + d.file("x.h5") + " " + s2);
  CHECK(gap.status == 2);
  CHECK(gap.output.find("members 0:1 are in none of the slices") != std::string::npos);
  CHECK(!fs::exists(d.file("x.h5")));
  const Result slice = cli("analyze " + s2);
  CHECK(slice.status == 2);
  CHECK(slice.output.find("merge the slices first") != std::string::npos);
}

TEST_CASE("ensemble job errors: exit status 2, nothing started", "[cli][ensemble]") {
  TempDir d;
  const std::string cfg = d.file("tiny.toml", kTinyPrint);
  const std::string out = d.file("out.h5");
  const Result nothing = cli("ensemble --quiet --resume " + out);
  CHECK(nothing.status == 2);
  CHECK(nothing.output.find("nothing to resume") != std::string::npos);
  for (const char* range : {"3:2", "2:60", "x", "4:"}) {
    const Result r =
        cli("ensemble --quiet --config " + cfg + " --members " + range + " --output " + out);
    INFO(range << ": " << r.output);
    CHECK(r.status == 2);
  }
  CHECK(!fs::exists(out + ".members"));
  CHECK(cli("ensemble --resume " + out + " --members 4").status == 2);

  // A running job keeps others off its store; once killed, its unfinished ensemble blocks a fresh
  // run and a different configuration.
  {
    ChildProcess child(ensemble_argv({"--config", cfg, "--members", "3", "--output", out}),
                       d.file("k.log"));
    REQUIRE(
        wait_for(child, [&] { return fs::exists(out + ".members/ensemble.h5") && locked(out); }));
    const Result busy = cli("ensemble --quiet --resume " + out);
    CHECK(busy.status == 2);
    CHECK(busy.output.find("in use by another tonerdem process") != std::string::npos);
    child.signal(SIGKILL);
    child.wait();
  }
  const Result blocked = cli("ensemble --quiet --config " + cfg + " --members 3 --output " + out);
  CHECK(blocked.status == 2);
  CHECK(blocked.output.find("--resume " + out) != std::string::npos);
  const std::string other =
      d.file("other.toml", kTinyPrint + std::string("[simulation]\nseed = 7\n"));
  const Result differs = cli("ensemble --quiet --config " + other + " --resume " + out);
  CHECK(differs.status == 2);
  CHECK(differs.output.find("configuration differs") != std::string::npos);
}
