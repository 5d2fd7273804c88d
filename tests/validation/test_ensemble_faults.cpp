// Ensemble members that blow up (a NumericalFault): recorded as failed with their diagnostic, the
// other members finish unchanged, the aggregate uses the finished ones, and a resume keeps a failed
// member failed instead of recomputing it.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "core/ensemble_file.hpp"
#include "core/ensemble_job.hpp"
#include "core/io/hdf5_file.hpp"
#include "core/member_store.hpp"
#include "support/ensemble_request.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

using namespace tonerdem;
namespace fs = std::filesystem;
using tonerdem::testing::TempDir;

namespace {

/// Member `k` is checked every step against an overlap of 1e-9 radii: its first contact is a real
/// NumericalFault from the monitor (the physics of the member is unchanged).
std::function<void(std::size_t, Config&)> fail_member(std::size_t k) {
  return [k](std::size_t member, Config& c) {
    if (member != k) return;
    c.health.check_interval = 1;
    c.health.max_overlap_fraction = 1e-9;
  };
}

}  // namespace

TEST_CASE("a member that blows up is recorded as failed and the others finish", "[ensemble]") {
  TempDir d;
  const Config c = testing::short_ensemble();
  SingleProcess one;
  const std::string ref = d.file("ref.h5"), out = d.file("out.h5");
  const EnsembleOutcome whole = run_ensemble_job(testing::fresh_request(ref, c), one);
  REQUIRE(whole.complete);
  CHECK(whole.failed == 0);

  EnsembleRequest rq = testing::fresh_request(out, c);
  rq.member_config = fail_member(1);
  rq.workers = 2;
  const EnsembleOutcome o = run_ensemble_job(rq, one);
  REQUIRE(o.complete);
  CHECK(o.finished == 3);
  CHECK(o.failed == 1);
  CHECK(!fs::exists(MemberStore::directory(out)));
  REQUIRE(o.aggregate);
  const EnsembleResult& r = *o.aggregate;
  CHECK(r.failed == std::vector<std::size_t>{1});
  REQUIRE(r.members.size() == 3);
  const LinePrintResult& bad = r.members[1];
  INFO(bad.failure);
  CHECK(bad.failed());
  CHECK(bad.failure.find("at step ") == 0);
  CHECK(bad.failure.find("overlaps") != std::string::npos);
  CHECK(bad.failure.find("likely cause: ") != std::string::npos);
  CHECK(bad.steps >= 1);
  REQUIRE(!bad.coverage.value.empty());
  CHECK(std::isnan(bad.coverage.value.front()));
  // The finished members are those of the run without a fault, and the average is theirs alone.
  const EnsembleResult& w = *whole.aggregate;
  for (std::size_t k : {0, 2}) {
    CHECK(!r.members[k].failed());
    CHECK(r.members[k].coverage.value == w.members[k].coverage.value);
    CHECK(r.members[k].particle_steps == w.members[k].particle_steps);
  }
  CHECK(r.average.value == analysis::average({r.members[0].coverage, r.members[2].coverage}).value);

  const EnsembleFile f = read_ensemble_file(out);
  REQUIRE(f.members.size() == 3);
  CHECK(f.members[1].failure == bad.failure);
  CHECK(!f.members[0].failed());
  CHECK(!f.members[2].failed());
  CHECK(f.members[0].coverage.value == r.members[0].coverage.value);
  const io::Hdf5File h = io::Hdf5File::open_read(out);
  CHECK(h.read_int64("/members/failed") == std::vector<std::int64_t>{0, 1, 0});
  CHECK(h.get_attribute_int64("/members", "failed_members") == 1);
  CHECK(h.get_attribute_string("/failures/member_000001", "message") == bad.failure);
}

TEST_CASE("a failed member is kept on resume, not recomputed", "[ensemble]") {
  TempDir d;
  const Config c = testing::short_ensemble();
  SingleProcess one;
  const std::string out = d.file("out.h5");
  EnsembleRequest rq = testing::fresh_request(out, c);
  rq.member_config = fail_member(0);
  int asked = 0;
  rq.stop = [&asked] { return asked++ >= 1; };  // one worker: member 0 runs (and fails), then stop
  const EnsembleOutcome stopped = run_ensemble_job(rq, one);
  CHECK(!stopped.complete);
  CHECK(stopped.finished == 1);
  CHECK(stopped.failed == 1);
  const std::string stored = MemberStore::directory(out) + "/member_000000.h5";
  REQUIRE(fs::exists(stored));
  std::string failure;
  {
    const io::Hdf5File m = io::Hdf5File::open_read(stored);
    failure = m.get_attribute_string("/", "failure");
  }
  CHECK(failure.find("at step ") == 0);

  // Without the hook member 0 would finish: the resume must take the stored failure as final.
  EnsembleRequest resume;
  resume.output = out;
  resume.resume = true;
  resume.progress = false;
  resume.bootstrap_resamples = 50;
  const EnsembleOutcome done = run_ensemble_job(resume, one);
  REQUIRE(done.complete);
  CHECK(done.computed == 2);
  CHECK(done.failed == 1);
  REQUIRE(done.aggregate);
  CHECK(done.aggregate->members[0].failure == failure);
  CHECK(done.aggregate->failed == std::vector<std::size_t>{0});
  CHECK(read_ensemble_file(out).members[0].failure == failure);
}
