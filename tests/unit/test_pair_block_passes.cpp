// The two passes of a block of the pair list: the widest versions this CPU runs (AVX-512 where it
// has it) against the scalar baseline, bit for bit. The distances: in a periodic box (pairs across
// its edges) and an open one, with and without an adhesion reach. The contact law: every branch
// (contact and adhesive gap, beyond the pull-off, sticking and sliding, each adhesion model, no
// tangential spring). Both for blocks whose length is not a multiple of the vector width.
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "kernels/pair_block_passes.hpp"
#include "support/systems.hpp"

using namespace tonerdem;

namespace {

/// Spheres with random radii and velocities, and a block of `count` pairs of them whose overlaps
/// range from a gap of 1.2 pull-off distances to an overlap of 2% of the radius.
struct RandomBlock {
  std::vector<double> x, y, vx, vy, omega, radius;
  std::size_t listed = 0;  ///< entries of the pair list the block indexes
  kernels::TouchingBlock t;
  std::vector<double> eta;

  RandomBlock(std::uint32_t count, double pull_off, std::uint64_t seed) {
    CounterRng rng(seed, 0, RngPurpose::placement);
    const std::size_t n = 40;
    for (std::size_t i = 0; i < n; ++i) {
      radius.push_back(rng.uniform(4e-6, 6e-6));
      vx.push_back(rng.uniform(-0.03, 0.03));
      vy.push_back(rng.uniform(-0.03, 0.03));
      omega.push_back(rng.uniform(-1e4, 1e4));
      x.push_back(0.0);
      y.push_back(0.0);
    }
    // Every second entry of the list touches, so the indices k have gaps.
    listed = 2 * std::size_t{count} + 1;
    eta.assign(listed, 0.0);
    t.n = count;
    for (std::uint32_t j = 0; j < count; ++j) {
      const std::uint32_t k = 2 * j + 1;
      const auto a = static_cast<std::uint32_t>(rng.uniform(0.0, n - 1.0));
      const auto b = static_cast<std::uint32_t>(rng.uniform(a + 1.0, static_cast<double>(n)));
      const double xi = rng.uniform(-1.2 * pull_off, 0.02 * radius[a]);
      const double r = radius[a] + radius[b] - xi, phi = rng.uniform(0.0, 6.283185307179586);
      t.k[j] = k;
      t.a[j] = a;
      t.b[j] = b;
      t.dx[j] = r * std::cos(phi);
      t.dy[j] = r * std::sin(phi);
      t.r[j] = std::sqrt(t.dx[j] * t.dx[j] + t.dy[j] * t.dy[j]);
      t.inv_r[j] = 1.0 / t.r[j];
      eta[k] = j % 5 == 0 ? 0.0 : rng.uniform(-2e-8, 2e-8);
    }
  }

  /// The tangential slip of pair j (contact_law.hpp), for telling sliding pairs from sticking.
  double slip(std::uint32_t j) const {
    const std::uint32_t a = t.a[j], b = t.b[j];
    const double nx = t.dx[j] * t.inv_r[j], ny = t.dy[j] * t.inv_r[j];
    const double xi = radius[a] + radius[b] - t.r[j];
    const double dvx = vx[b] - vx[a], dvy = vy[b] - vy[a];
    return -dvx * ny + dvy * nx -
           (omega[a] * (radius[a] - 0.5 * xi) + omega[b] * (radius[b] - 0.5 * xi));
  }

  kernels::SphereView view() const {
    return {.n = x.size(),
            .x = x.data(),
            .y = y.data(),
            .vx = vx.data(),
            .vy = vy.data(),
            .omega = omega.data(),
            .radius = radius.data()};
  }
};

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

/// Spheres placed at random in a 60 um x 45 um box and the pairs of them closer than 3 um beyond
/// contact (minimum image when periodic), in increasing (a, b).
struct RandomList {
  std::vector<double> x, y, radius;
  std::vector<kernels::SpherePair> pairs;
  kernels::PeriodicBox box;

  RandomList(bool periodic, std::uint64_t seed) {
    const double lx = 60e-6, ly = 45e-6;
    box = {0.0, 0.0, periodic ? lx : 0.0, periodic ? ly : 0.0};
    CounterRng rng(seed, 0, RngPurpose::placement);
    for (int i = 0; i < 120; ++i) {
      x.push_back(rng.uniform(0.0, lx));
      y.push_back(rng.uniform(0.0, ly));
      radius.push_back(rng.uniform(4e-6, 6e-6));
    }
    for (std::uint32_t a = 0; a < x.size(); ++a)
      for (std::uint32_t b = a + 1; b < x.size(); ++b) {
        const double d = std::hypot(box.dx(x[b] - x[a]), box.dy(y[b] - y[a]));
        if (d < radius[a] + radius[b] + 3e-6) pairs.push_back({a, b, (std::uint64_t{a} << 32) | b});
      }
  }

  kernels::SphereView view() const {
    return {.n = x.size(), .x = x.data(), .y = y.data(), .radius = radius.data()};
  }
};

}  // namespace

TEST_CASE("the widest distance pass finds the baseline's touching pairs", "[kernels]") {
  const bool periodic = GENERATE(true, false);
  const bool adhesive = GENERATE(true, false);
  CAPTURE(periodic, adhesive);
  kernels::ContactLaw law = testing::adhesive_toner_law();
  if (!adhesive) law.adhesion = kernels::AdhesionModel::none;
  const RandomList list(periodic, 5);
  REQUIRE(list.pairs.size() > 600);
  // Blocks of 256 pairs, of 253 (not a multiple of 8), of 5 (no whole vector), starting anywhere.
  const std::size_t ranges[][2] = {{0, 256}, {256, 509}, {509, 514}, {600, 600}};
  std::size_t within = 0, across = 0;
  for (const auto& range : ranges) {
    const std::size_t k0 = range[0], k1 = range[1], n = list.pairs.size();
    std::vector<std::uint8_t> touch_base(n, 7), touch_wide(n, 7);
    std::vector<double> eta_base(n, 1e-9), eta_wide(n, 1e-9);
    kernels::TouchingBlock base, wide;
    kernels::pair_block_passes_baseline().find_touching(law, list.view(), list.box,
                                                        list.pairs.data(), k0, k1,
                                                        touch_base.data(), eta_base.data(), base);
    kernels::pair_block_passes_for_this_cpu().find_touching(
        law, list.view(), list.box, list.pairs.data(), k0, k1, touch_wide.data(), eta_wide.data(),
        wide);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < n; ++k)
      differ += touch_base[k] != touch_wide[k] || bits(eta_base[k]) != bits(eta_wide[k]);
    REQUIRE(base.n == wide.n);
    for (std::uint32_t j = 0; j < base.n; ++j) {
      differ += base.k[j] != wide.k[j] || base.a[j] != wide.a[j] || base.b[j] != wide.b[j] ||
                bits(base.dx[j]) != bits(wide.dx[j]) || bits(base.dy[j]) != bits(wide.dy[j]) ||
                bits(base.r[j]) != bits(wide.r[j]);
      across += std::fabs(list.x[base.b[j]] - list.x[base.a[j]]) > 30e-6;
    }
    CHECK(differ == 0);
    within += base.n;
    if (k1 - k0 > 200) CHECK(base.n < k1 - k0);  // pairs out of reach in the long blocks
  }
  CHECK(within > 20);
  if (periodic) CHECK(across > 0);  // pairs within reach across the box's edges
}

TEST_CASE("the widest contact-law pass gives the baseline's bits", "[kernels]") {
  kernels::ContactLaw law = testing::adhesive_toner_law();
  law.pull_off = 0.2e-6;
  const auto model = GENERATE(kernels::AdhesionModel::none, kernels::AdhesionModel::surface,
                              kernels::AdhesionModel::centre_distance);
  const bool spring = GENERATE(true, false);
  const std::uint32_t count = GENERATE(256u, 253u, 5u, 0u);
  law.adhesion = model;
  if (!spring) law.k_s = 0.0;
  CAPTURE(static_cast<int>(model), spring, count);

  const double dt = 2e-9;
  const RandomBlock block(count, law.pull_off, 17 + count);
  std::vector<double> eta_base = block.eta, eta_wide = block.eta;
  std::vector<kernels::PairResult> base(block.listed), wide(block.listed);
  kernels::pair_block_passes_baseline().evaluate(law, block.view(), dt, block.t, eta_base.data(),
                                                 base.data());
  kernels::pair_block_passes_for_this_cpu().evaluate(law, block.view(), dt, block.t,
                                                     eta_wide.data(), wide.data());

  std::size_t differ = 0, slid = 0, stuck = 0, gaps = 0;
  for (std::uint32_t j = 0; j < count; ++j) {
    const std::uint32_t k = block.t.k[j];
    const kernels::PairResult &rb = base[k], &rw = wide[k];
    differ += bits(eta_base[k]) != bits(eta_wide[k]) || bits(rb.fx) != bits(rw.fx) ||
              bits(rb.fy) != bits(rw.fy) || bits(rb.torque_a) != bits(rw.torque_a) ||
              bits(rb.torque_b) != bits(rw.torque_b);
    // A sticking contact advances its spring by v_s dt; a sliding one resets it to the cap.
    const bool sticks = eta_base[k] == block.eta[k] + block.slip(j) * dt;
    stuck += sticks;
    slid += !sticks;
    gaps += block.t.r[j] > block.radius[block.t.a[j]] + block.radius[block.t.b[j]];
  }
  CHECK(differ == 0);
  if (count >= 253) {  // the test reaches both branches of the cap, and gaps
    CHECK(slid > 10);
    CHECK(stuck > 10);
    CHECK(gaps > 10);
  }
  // The untouched list entries (even k) keep their zero history and results.
  for (std::size_t k = 0; k < block.listed; k += 2) {
    CHECK(bits(eta_wide[k]) == 0);
    CHECK(bits(wide[k].fx) == 0);
  }
}
