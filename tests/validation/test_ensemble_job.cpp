// The ensemble as a job: stopped part-way and resumed, or run in slices, it gives the file of an
// uninterrupted run (the members are deterministic in (config, k), the aggregation in member
// order).
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/ensemble_job.hpp"
#include "core/errors.hpp"
#include "core/member_store.hpp"
#include "support/ensemble_compare.hpp"
#include "support/ensemble_request.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

using namespace tonerdem;
namespace fs = std::filesystem;
using tonerdem::testing::TempDir;

namespace {}  // namespace

TEST_CASE("an ensemble stopped after one member and resumed equals an uninterrupted run",
          "[ensemble]") {
  TempDir d;
  const Config c = testing::short_ensemble();
  SingleProcess one;
  const std::string ref = d.file("ref.h5"), out = d.file("out.h5");
  const EnsembleOutcome whole = run_ensemble_job(testing::fresh_request(ref, c), one);
  REQUIRE(whole.complete);
  CHECK(whole.computed == 3);
  CHECK(!fs::exists(MemberStore::directory(ref)));

  EnsembleRequest rq = testing::fresh_request(out, c);
  int asked = 0;
  rq.stop = [&asked] { return asked++ >= 1; };  // one worker: member 0 runs, then the stop
  const EnsembleOutcome stopped = run_ensemble_job(rq, one);
  CHECK(!stopped.complete);
  CHECK(stopped.finished == 1);
  CHECK(!fs::exists(out));
  CHECK(fs::exists(MemberStore::directory(out) + "/member_000000.h5"));

  Config other = c;
  other.simulation.seed += 1;
  EnsembleRequest wrong;
  wrong.output = out;
  wrong.resume = true;
  wrong.config = other;
  CHECK_THROWS_AS(run_ensemble_job(wrong, one), InputError);

  EnsembleRequest resume;
  resume.output = out;
  resume.resume = true;
  resume.config = c;
  resume.workers = 2;
  resume.progress = false;
  resume.bootstrap_resamples = 50;
  const EnsembleOutcome done = run_ensemble_job(resume, one);
  REQUIRE(done.complete);
  CHECK(done.computed == 2);
  CHECK(done.finished == 3);
  CHECK(!fs::exists(MemberStore::directory(out)));
  tonerdem::testing::check_same_ensemble(ref, out);
  REQUIRE(done.aggregate);
  CHECK(done.aggregate->average.value == whole.aggregate->average.value);
  CHECK(done.aggregate->analysis_error == whole.aggregate->analysis_error);

  // Resuming a complete file computes nothing and reports the same aggregate.
  const EnsembleOutcome again = run_ensemble_job(resume, one);
  CHECK(again.complete);
  CHECK(again.computed == 0);
  CHECK(again.aggregate->average.value == whole.aggregate->average.value);
}

TEST_CASE("a bad print setting or member range fails before any file is made", "[ensemble]") {
  TempDir d;
  const std::string out = d.file("bad.h5");
  SingleProcess one;
  Config c = testing::short_ensemble();
  c.rollers.drum_surface_speed = 0.0;  // nothing is printed on a drum at rest
  CHECK_THROWS_AS(run_ensemble_job(testing::fresh_request(out, c), one), InputError);
  EnsembleRequest range = testing::fresh_request(out, testing::short_ensemble());
  range.first = 2;
  range.last = 5;
  CHECK_THROWS_AS(run_ensemble_job(range, one), InputError);
  CHECK(!fs::exists(out));
  CHECK(!fs::exists(MemberStore::directory(out)));
}
