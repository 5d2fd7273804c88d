// Checkpoints of a line print: a print restored from a checkpoint continues bitwise as the
// uninterrupted one (at any step and thread count); damaged, truncated and foreign files are
// refused with an InputError.
#include <hdf5.h>
#include <omp.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "core/line_print.hpp"
#include "core/state_archive.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_print.hpp"

using namespace tonerdem;
namespace fs = std::filesystem;

namespace {

using testing::tiny_print;

void advance_to(LinePrint& p, std::uint64_t step) {
  while (p.simulation().step_count() < step) p.advance();
}

LinePrintResult finish(LinePrint& p) {
  while (!p.finished()) p.advance();
  return p.result();
}

}  // namespace

TEST_CASE("a print restored from a checkpoint continues bitwise as the uninterrupted one",
          "[checkpoint][print]") {
  testing::TempDir dir;
  const Config c = tiny_print();
  LinePrint reference(c, 3);
  const std::uint64_t total = reference.total_steps();
  // Before and during the line, at steps that are not multiples of the dipole or path intervals.
  const std::vector<std::uint64_t> at{total / 3 + 7, 2 * total / 3 + 1};
  std::vector<std::string> files;
  std::vector<std::uint64_t> digest_at;
  for (std::uint64_t step : at) {
    advance_to(reference, step);
    files.push_back((dir.path / ("print" + std::to_string(step) + ".h5")).string());
    reference.write_checkpoint(files.back(), 12.5);
    CHECK_FALSE(fs::exists(files.back() + ".partial"));
    digest_at.push_back(state_digest(reference));
  }
  const LinePrintResult uninterrupted = finish(reference);
  REQUIRE(uninterrupted.footprints > 0);  // the comparison covers recorded toner

  for (std::size_t k = 0; k < at.size(); ++k) {
    LinePrint restored = LinePrint::from_checkpoint(files[k]);
    CHECK(restored.simulation().step_count() == at[k]);
    CHECK(restored.member() == 3);
    CHECK(restored.earlier_wall_seconds() == 12.5);
    CHECK(state_digest(restored) == digest_at[k]);
    const int threads = static_cast<int>(k) + 1;  // continued at 1 and at 2 threads
    omp_set_num_threads(threads);
    const LinePrintResult continued = finish(restored);
    omp_set_num_threads(1);
    INFO("restored at step " << at[k] << ", continued on " << threads << " threads");
    CHECK(continued.state_digest == uninterrupted.state_digest);
    CHECK(continued.footprints == uninterrupted.footprints);
    CHECK(continued.particle_steps == uninterrupted.particle_steps);
    CHECK(continued.coverage.value == uninterrupted.coverage.value);
  }
}

TEST_CASE("a checkpoint rewritten in place replaces the previous one whole", "[checkpoint]") {
  testing::TempDir dir;
  const std::string file = (dir.path / "print.ckpt.h5").string();
  LinePrint p(tiny_print(), 0);
  advance_to(p, 200);
  p.write_checkpoint(file, 1.0);
  advance_to(p, 400);
  p.write_checkpoint(file, 2.0);
  const LinePrint back = LinePrint::from_checkpoint(file);
  CHECK(back.simulation().step_count() == 400);
  CHECK(state_digest(back) == state_digest(p));
}

TEST_CASE("damaged, truncated and foreign checkpoint files are refused", "[checkpoint]") {
  testing::TempDir dir;
  const std::string good = (dir.path / "good.h5").string();
  LinePrint p(tiny_print(), 0);
  advance_to(p, 300);
  p.write_checkpoint(good, 1.0);
  const auto refused = [](const std::string& path, const std::string& says) {
    try {
      (void)LinePrint::from_checkpoint(path);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(says) != std::string::npos);
      return true;
    }
    return false;
  };

  SECTION("missing") { CHECK(refused((dir.path / "none.h5").string(), "none.h5")); }
  SECTION("truncated at several lengths") {
    const auto size = fs::file_size(good);
    for (double fraction : {0.0, 0.1, 0.5, 0.9, 0.999}) {
      const std::string cut = (dir.path / "cut.h5").string();
      fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
      fs::resize_file(cut, static_cast<std::uintmax_t>(fraction * static_cast<double>(size)));
      CHECK(refused(cut, "cut.h5"));
    }
  }
  SECTION("not HDF5") {
    const std::string text = (dir.path / "text.h5").string();
    std::ofstream(text) << "[domain]\nwidth = 1e-3\n";
    CHECK(refused(text, "text.h5"));
  }
  SECTION("an HDF5 file of another kind") {
    const std::string other = (dir.path / "other.h5").string();
    io::Hdf5File f = io::Hdf5File::create(other);
    f.set_attribute("/provenance", "scenario", std::string("settling"));
    f.commit();
    CHECK(refused(other, "not a tonerdem checkpoint"));
  }
  SECTION("a checkpoint of another kind") {
    const std::string other = (dir.path / "kind.h5").string();
    CheckpointWriter w(other);
    w("step", std::uint64_t{5});
    w.commit({"settling run", "", 0, 0.0, {}}, 0);
    CHECK(refused(other, "holds a settling run"));
  }
  SECTION("one value altered") {
    const hid_t f = H5Fopen(good.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    const hid_t d = H5Dopen2(f, "/state/simulation/particles/bodies/vx", H5P_DEFAULT);
    REQUIRE(d >= 0);
    const hid_t space = H5Dget_space(d);
    std::vector<double> vx(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Sclose(space);
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, vx.data());
    vx[vx.size() / 2] = std::nextafter(vx[vx.size() / 2], 1.0);  // one bit
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, vx.data());
    H5Dclose(d);
    H5Fclose(f);
    CHECK(refused(good, "damaged"));
  }
  SECTION("a dataset missing") {
    const hid_t f = H5Fopen(good.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    REQUIRE(H5Ldelete(f, "/state/simulation/contacts/pair_eta", H5P_DEFAULT) >= 0);
    H5Fclose(f);
    CHECK(refused(good, "pair_eta"));
  }
}
