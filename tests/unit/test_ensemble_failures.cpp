// Failed ensemble members (NumericalFault) through the file layer without simulations: the member
// store, ensemble and slice files, merge, and the aggregate of the finished members only.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/config_toml.hpp"
#include "core/ensemble_file.hpp"
#include "core/ensemble_merge.hpp"
#include "core/errors.hpp"
#include "core/io/hdf5_file.hpp"
#include "core/member_store.hpp"
#include "support/temp_dir.hpp"

using namespace tonerdem;
namespace fs = std::filesystem;
using tonerdem::testing::TempDir;

namespace {

/// A member with two smooth edges.
LinePrintResult finished(std::size_t k) {
  LinePrintResult r;
  r.coverage.x0 = -20e-6;
  r.coverage.bin_width = 1e-6;
  const double front = 20.0 + static_cast<double>(k % 3), back = 50.0 + static_cast<double>(k % 4);
  for (std::size_t i = 0; i < 80; ++i) {  // smooth edges: the fits converge on any resample
    const double x = static_cast<double>(i);
    r.coverage.value.push_back(1.0 / (1.0 + std::exp(-(x - front) / 1.5)) /
                               (1.0 + std::exp((x - back) / 2.0)));
  }
  r.steps = 1000 + k;
  r.particle_steps = 1e5;
  r.bodies_end = 10 + k;
  return r;
}

/// Member k stopped by a fault at step 17: NaN coverage on the same bins.
LinePrintResult failed(std::size_t k) {
  LinePrintResult r = finished(k);
  r.failure = "at step 17, t = 3.4e-08 s: body " + std::to_string(k) + " has a non-finite load";
  r.steps = 17;
  r.particle_steps = 0.0;
  r.coverage.value.assign(r.coverage.value.size(), std::numeric_limits<double>::quiet_NaN());
  return r;
}

Config members(std::int64_t n) {
  Config c;
  c.print.members = n;
  return c;
}

}  // namespace

TEST_CASE("the aggregate leaves failed members out and says so", "[ensemble][health]") {
  const Config c = members(8);
  std::vector<LinePrintResult> all, kept;
  for (std::size_t k = 0; k < 8; ++k) all.push_back(k == 2 || k == 5 ? failed(k) : finished(k));
  for (const LinePrintResult& m : all)
    if (!m.failed()) kept.push_back(m);
  const EnsembleResult r = aggregate_ensemble(c, all, 50);
  CHECK(r.failed == std::vector<std::size_t>{2, 5});
  CHECK(r.members.size() == 8);
  REQUIRE(r.sharpness);
  CHECK(finished_curves(all).size() == 6);
  // The same as an ensemble of the six finished members alone.
  const EnsembleResult six = aggregate_ensemble(c, kept, 50);
  CHECK(r.average.value == six.average.value);
  CHECK(r.sharpness->estimate.front.sharpness_um() == six.sharpness->estimate.front.sharpness_um());
  CHECK(r.sharpness->front_um.lower == six.sharpness->front_um.lower);
  CHECK(r.sharpness->back_um.upper == six.sharpness->back_um.upper);

  // Fewer than 2 finished: no analysis, but no exception either (the members are kept).
  const EnsembleResult lone = aggregate_ensemble(c, {finished(0), failed(1), failed(2)}, 50);
  CHECK(!lone.sharpness);
  CHECK(lone.analysis_error.find("only 1 of 3 members finished (2 failed") != std::string::npos);
  CHECK(lone.average.value == finished(0).coverage.value);
  const EnsembleResult none = aggregate_ensemble(c, {failed(0), failed(1)}, 50);
  CHECK(!none.sharpness);
  CHECK(none.average.value.empty());
  TempDir d;
  const std::string p = d.file("none.h5");
  write_ensemble_file(p, {to_toml(members(2)), 0, 2, 2}, none.members, 1, 1, &none);
  const EnsembleFile back = read_ensemble_file(p);
  CHECK(back.members[0].failed());
  CHECK(back.members[1].failed());
}

TEST_CASE("failed members survive the store, slice files and merge", "[ensemble][io][health]") {
  TempDir d;
  const Config c = members(6);
  const std::string out = d.file("e.h5");
  const EnsembleSlice whole{to_toml(c), 0, 6, 6};
  {
    const MemberStore store = MemberStore::create(out, whole);
    store.commit({1, failed(1)});
    store.commit({2, finished(2)});
  }
  const MemberStore store = MemberStore::open(out);
  const std::vector<MemberResult> loaded = store.load_finished();
  REQUIRE(loaded.size() == 2);
  CHECK(loaded[0].index == 1);
  CHECK(loaded[0].result.failure == failed(1).failure);
  CHECK(loaded[0].result.steps == 17);
  CHECK(std::isnan(loaded[0].result.coverage.value.front()));
  CHECK(loaded[1].result.failure.empty());

  std::vector<LinePrintResult> all;
  for (std::size_t k = 0; k < 6; ++k) all.push_back(k == 4 ? failed(k) : finished(k));
  const std::string s1 = d.file("s1.h5"), s2 = d.file("s2.h5");
  write_ensemble_file(s1, {to_toml(c), 0, 3, 6}, {all.begin(), all.begin() + 3}, 1, 1, nullptr);
  write_ensemble_file(s2, {to_toml(c), 3, 6, 6}, {all.begin() + 3, all.end()}, 1, 1, nullptr);
  {
    const io::Hdf5File h = io::Hdf5File::open_read(s2);
    CHECK(h.read_int64("/members/failed") == std::vector<std::int64_t>{0, 1, 0});
    CHECK(h.get_attribute_string("/failures/member_000004", "message") == failed(4).failure);
  }
  const EnsembleFile merged = merge_slices({s2, s1});
  REQUIRE(merged.members.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) CHECK(merged.members[k].failure == all[k].failure);
  const EnsembleResult r = aggregate_ensemble(c, merged.members, 50);
  CHECK(r.failed == std::vector<std::size_t>{4});
  const std::string m = d.file("m.h5");
  write_ensemble_file(m, merged.slice, merged.members, 0, 0, &r);
  const EnsembleFile back = read_ensemble_file(m);
  CHECK(back.members[4].failure == failed(4).failure);
  CHECK(back.members[4].steps == 17);
  CHECK(back.members[3].coverage.value == all[3].coverage.value);
}
