// mpirun tonerdem ensemble (built with MPI only): the members shared over 2 ranks, a fresh run and
// the resume of an interrupted one, give the file of one process.
#ifdef TONERDEM_MPIEXEC
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "core/io/hdf5_file.hpp"
#include "support/child_process.hpp"
#include "support/cli_run.hpp"
#include "support/ensemble_compare.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

namespace fs = std::filesystem;
using tonerdem::testing::ChildProcess;
using tonerdem::testing::TempDir;

namespace {

using Result = tonerdem::testing::CliResult;
using tonerdem::testing::shell;

/// Two ranks on this machine, as root in a container (CI): shared memory and self transports only.
std::string mpirun_2() {
  return std::string("OMPI_MCA_btl_vader_single_copy_mechanism=none ") + TONERDEM_MPIEXEC +
         " --allow-run-as-root --oversubscribe -np 2 --mca btl self,vader " + TONERDEM_CLI;
}

const std::string kTinyPrint = tonerdem::testing::kShortPrintToml + "members = 4\n";

}  // namespace

TEST_CASE("mpirun -np 2 tonerdem ensemble, fresh and resumed, gives the file of one process",
          "[cli][ensemble][mpi]") {
  TempDir d;
  const std::string cfg = d.file("tiny.toml", kTinyPrint);
  const std::string ref = d.file("ref.h5"), mpi = d.file("mpi.h5"), resumed = d.file("res.h5");
  const Result one =
      shell(std::string(TONERDEM_CLI) + " ensemble --quiet --config " + cfg + " --output " + ref);
  INFO(one.output);
  REQUIRE(fs::exists(ref));
  const Result two = shell(mpirun_2() + " ensemble --quiet --config " + cfg + " --output " + mpi);
  INFO(two.output);
  CHECK((two.status == 0) == (one.status == 0));
  REQUIRE(fs::exists(mpi));
  tonerdem::testing::check_same_ensemble(ref, mpi);
  CHECK(tonerdem::io::Hdf5File::open_read(mpi).get_attribute_int64("/provenance", "ranks") == 2);

  {  // one process, killed once a member is saved; the rest on 2 ranks
    ChildProcess child({TONERDEM_CLI, "ensemble", "--quiet", "--config", cfg, "--output", resumed},
                       d.file("kill.log"));
    while (child.running() && !fs::exists(resumed + ".members/member_000000.h5"))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    child.signal(SIGKILL);
    child.wait();
  }
  REQUIRE(!fs::exists(resumed));
  const Result rest = shell(mpirun_2() + " ensemble --quiet --resume " + resumed);
  INFO(rest.output);
  REQUIRE(fs::exists(resumed));
  CHECK(!fs::exists(resumed + ".members"));
  tonerdem::testing::check_same_ensemble(ref, resumed);
}
#endif
