// 2-D permanent magnet blocks: Maxwell's equations outside the magnets, the closed-form gradient
// against finite differences, an independent volume integral of the dipole density, the line-
// dipole far field, symmetries, superposition, interface conditions and demagnetizing factors.
// Run with -s to see the measured figures (docs/physics-fields.md §3).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "kernels/magnetic/magnet_blocks.hpp"

using namespace tonerdem::kernels::magnetic;

namespace {

constexpr double kPi = std::numbers::pi;

double norm(Vec2 v) { return std::hypot(v.x, v.y); }
double diff(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
double norm(const FieldGradient& g) {
  return std::sqrt(g.xx * g.xx + g.xy * g.xy + g.yx * g.yx + g.yy * g.yy);
}

/// A magnetic knife like arrangement: two rotated blocks of a few mm (NdFeB-like, B_r ~ 1.2 T).
std::vector<MagnetBlock> knife() {
  return {{{0.0, -4e-3}, 1.5e-3, 3e-3, 0.3, {2e5, 9e5}},
          {{4e-3, -3.5e-3}, 1e-3, 2e-3, -0.4, {-3e5, -8e5}}};
}

bool inside(const MagnetBlock& b, Vec2 p) {
  const double dx = p.x - b.centre.x, dy = p.y - b.centre.y;
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  return std::abs(c * dx + s * dy) < b.half_width && std::abs(-s * dx + c * dy) < b.half_height;
}

/// Random points in a box around the blocks, keeping off the blocks by a margin.
std::vector<Vec2> outside_points(const std::vector<MagnetBlock>& blocks, int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-6e-3, 1e-2), uy(-1e-2, 4e-3);
  std::vector<Vec2> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Vec2 p{ux(rng), uy(rng)};
    bool near = false;
    for (MagnetBlock b : blocks) {
      b.half_width += 2e-4;
      b.half_height += 2e-4;
      near = near || inside(b, p);
    }
    if (!near) pts.push_back(p);
  }
  return pts;
}

/// Central-difference gradient of B (2nd order).
FieldGradient fd_gradient(const std::vector<MagnetBlock>& blocks, Vec2 p, double h) {
  const Vec2 bxp = magnet_field(blocks, {p.x + h, p.y}).b,
             bxm = magnet_field(blocks, {p.x - h, p.y}).b;
  const Vec2 byp = magnet_field(blocks, {p.x, p.y + h}).b,
             bym = magnet_field(blocks, {p.x, p.y - h}).b;
  return {(bxp.x - bxm.x) / (2 * h), (byp.x - bym.x) / (2 * h), (bxp.y - bxm.y) / (2 * h),
          (byp.y - bym.y) / (2 * h), 0.0};
}

/// B of a 2-D line dipole p [A m] (moment per unit length) at offset r, in real form:
/// H = (2 (p.r) r / r^4 - p / r^2) / (2 pi).
Vec2 line_dipole_b(Vec2 p, Vec2 r) {
  const double r2 = r.x * r.x + r.y * r.y, pr = p.x * r.x + p.y * r.y;
  const double k = kMu0 / (2.0 * kPi * r2);
  return {k * (2.0 * pr * r.x / r2 - p.x), k * (2.0 * pr * r.y / r2 - p.y)};
}

}  // namespace

TEST_CASE("magnet field is divergence- and curl-free outside the magnets", "[magnet]") {
  const auto blocks = knife();
  double max_div = 0.0, max_curl = 0.0;
  for (Vec2 p : outside_points(blocks, 300)) {
    const FieldGradient g = fd_gradient(blocks, p, 1e-8);
    max_div = std::max(max_div, std::abs(g.xx + g.yy) / norm(g));
    max_curl = std::max(max_curl, std::abs(g.yx - g.xy) / norm(g));
  }
  INFO("measured: magnet div = " << max_div << ", curl = " << max_curl);
  CHECK(max_div < 1e-6);
  CHECK(max_curl < 1e-6);
}

TEST_CASE("closed-form magnet gradient equals finite differences of B", "[magnet]") {
  const auto blocks = knife();
  double max_err = 0.0;
  for (Vec2 p : outside_points(blocks, 300)) {
    const FieldGradient g = magnet_field(blocks, p).grad;
    const FieldGradient fd = fd_gradient(blocks, p, 1e-8);
    const FieldGradient d{g.xx - fd.xx, g.xy - fd.xy, g.yx - fd.yx, g.yy - fd.yy, 0.0};
    max_err = std::max(max_err, norm(d) / norm(g));
  }
  INFO("measured: magnet gradient vs FD = " << max_err);
  CHECK(max_err < 1e-6);
}

TEST_CASE("surface-charge field equals the volume integral of the dipole density", "[magnet]") {
  // B(p) = integral over the block of the line-dipole field of M dA: composite Simpson, 2-D.
  const MagnetBlock blk{{1e-3, -2e-3}, 2e-3, 1e-3, 0.5, {4e5, -7e5}};
  const int n = 300;  // even
  const double c = std::cos(blk.angle), s = std::sin(blk.angle);
  double max_err = 0.0;
  for (Vec2 p : std::vector<Vec2>{{1e-3, 1e-3}, {-3e-3, -1e-3}, {7e-3, -4e-3}, {1e-3, -5.5e-3}}) {
    Vec2 sum{0.0, 0.0};
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const double u = -blk.half_width + 2.0 * blk.half_width * i / n;
        const double v = -blk.half_height + 2.0 * blk.half_height * j / n;
        const double w = (i == 0 || i == n ? 1
                          : i % 2          ? 4
                                           : 2) *
                         (j == 0 || j == n ? 1
                          : j % 2          ? 4
                                           : 2);
        const Vec2 src{blk.centre.x + c * u - s * v, blk.centre.y + s * u + c * v};
        const Vec2 b = line_dipole_b(blk.magnetization, {p.x - src.x, p.y - src.y});
        sum = {sum.x + w * b.x, sum.y + w * b.y};
      }
    }
    const double cell = (2.0 * blk.half_width / n) * (2.0 * blk.half_height / n) / 9.0;
    const Vec2 quad{sum.x * cell, sum.y * cell};
    max_err = std::max(max_err, diff(magnet_field({&blk, 1}, p).b, quad) / norm(quad));
  }
  INFO("measured: surface vs volume integral = " << max_err);
  CHECK(max_err < 1e-6);
}

TEST_CASE("far field of a block approaches the 2-D line dipole M * area", "[magnet]") {
  const MagnetBlock blk{{0.0, 0.0}, 1e-3, 0.5e-3, 0.2, {3e5, 8e5}};
  const double area = 4.0 * blk.half_width * blk.half_height;
  const Vec2 moment{blk.magnetization.x * area, blk.magnetization.y * area};
  double prev = 1.0;
  for (double dist : {1e-2, 2e-2, 4e-2, 8e-2, 1.6e-1}) {
    double dev = 0.0;
    for (double phi : {0.1, 1.0, 2.0, 3.5, 5.0}) {
      const Vec2 r{dist * std::cos(phi), dist * std::sin(phi)};
      const Vec2 ref = line_dipole_b(moment, r);
      dev = std::max(dev, diff(magnet_field({&blk, 1}, r).b, ref) / norm(ref));
    }
    INFO("measured: far field at " << dist << " m = " << dev);
    CHECK(dev < 0.3 * prev);  // the octupole correction falls as (size/dist)^2: x4 per doubling
    prev = dev;
  }
  CHECK(prev < 1e-4);
}

TEST_CASE("magnet field symmetries", "[magnet]") {
  const MagnetBlock upright{{0.0, 0.0}, 1e-3, 2e-3, 0.0, {0.0, 1e6}};
  const MagnetBlock tilted{{0.0, 0.0}, 1e-3, 2e-3, 0.0, {3e5, 1e6}};
  const double a = 0.9, c = std::cos(a), s = std::sin(a);
  auto rot = [&](Vec2 v) { return Vec2{c * v.x - s * v.y, s * v.x + c * v.y}; };
  MagnetBlock rotated = tilted;
  rotated.angle = a;
  rotated.magnetization = rot(tilted.magnetization);
  for (Vec2 p : std::vector<Vec2>{{3e-3, 1e-3}, {0.5e-3, 4e-3}, {-2e-3, -3e-3}, {4e-3, -6e-3}}) {
    const Vec2 b = magnet_field({&upright, 1}, p).b;
    const Vec2 bm = magnet_field({&upright, 1}, {-p.x, p.y}).b;
    CHECK(std::abs(bm.x + b.x) < 1e-13 * norm(b));  // mirror x -> -x with M along y
    CHECK(std::abs(bm.y - b.y) < 1e-13 * norm(b));
    const Vec2 bt = magnet_field({&tilted, 1}, p).b;
    CHECK(diff(magnet_field({&tilted, 1}, {-p.x, -p.y}).b, bt) < 1e-13 * norm(bt));  // inversion
    CHECK(diff(magnet_field({&rotated, 1}, rot(p)).b, rot(bt)) < 1e-12 * norm(bt));  // rotation
  }
}

TEST_CASE("two adjacent half blocks make the whole block", "[magnet]") {
  const double a = -0.35, c = std::cos(a), s = std::sin(a);
  const MagnetBlock whole{{1e-3, 1e-3}, 2e-3, 1e-3, a, {-2e5, 6e5}};
  std::vector<MagnetBlock> halves(2, whole);
  halves[0].half_width = halves[1].half_width = 1e-3;
  halves[0].centre = {1e-3 - 1e-3 * c, 1e-3 - 1e-3 * s};
  halves[1].centre = {1e-3 + 1e-3 * c, 1e-3 + 1e-3 * s};
  for (Vec2 p : std::vector<Vec2>{{5e-3, 2e-3}, {-3e-3, 1e-3}, {1e-3, 1.2e-3}, {1.3e-3, 0.6e-3}}) {
    const auto one = magnet_field({&whole, 1}, p), two = magnet_field(halves, p);
    CHECK(diff(one.b, two.b) < 1e-12 * norm(one.b));
    CHECK(std::abs(one.grad.xx - two.grad.xx) + std::abs(one.grad.xy - two.grad.xy) <
          1e-10 * norm(one.grad));
  }
}

TEST_CASE("interface conditions: normal B and tangential H are continuous", "[magnet]") {
  const MagnetBlock blk{{0.0, 0.0}, 2e-3, 1e-3, 0.0, {4e5, 9e5}};
  const double delta = 1e-9;
  for (double u : {-1.5e-3, 0.0, 0.7e-3}) {
    const Vec2 out = magnet_field({&blk, 1}, {u, blk.half_height + delta}).b;  // top face
    const Vec2 in = magnet_field({&blk, 1}, {u, blk.half_height - delta}).b;
    const double bm = kMu0 * norm(blk.magnetization);
    CHECK(std::abs(out.y - in.y) < 1e-5 * bm);                                 // B_n
    CHECK(std::abs(out.x - (in.x - kMu0 * blk.magnetization.x)) < 1e-5 * bm);  // H_t
    // The jump of H_n is the surface charge M.n, the jump of B_t is mu0 M_t.
    CHECK((out.y - (in.y - kMu0 * blk.magnetization.y)) / kMu0 ==
          Approx(blk.magnetization.y).epsilon(1e-5));
  }
}

TEST_CASE("2-D demagnetizing factors sum to 1 inside a block and to 0 outside", "[magnet]") {
  // H = -N M with div H = -div M: for a z-invariant body, N_xx + N_yy = 1 inside, 0 outside.
  // At the centre of an upright block N_yy = (2/pi) atan(hw/hh) (N -> 1 for a wide flat plate).
  for (double aspect : {0.05, 0.5, 1.0, 3.0, 40.0}) {
    const double hh = 1e-3, hw = aspect * hh, ms = 1e6;
    const MagnetBlock mx{{0.0, 0.0}, hw, hh, 0.4, {ms * std::cos(0.4), ms * std::sin(0.4)}};
    const MagnetBlock my{{0.0, 0.0}, hw, hh, 0.4, {-ms * std::sin(0.4), ms * std::cos(0.4)}};
    for (Vec2 p : std::vector<Vec2>{{0.0, 0.0}, {0.3 * hw, -0.2 * hh}, {3.0 * hw, 2.0 * hh}}) {
      const bool in = inside(mx, p);
      // Local-axis components of H = B/mu0 - M (inside) for M along each local axis.
      const Vec2 bx = magnet_field({&mx, 1}, p).b, by = magnet_field({&my, 1}, p).b;
      const double hx_along =
          (bx.x * mx.magnetization.x + bx.y * mx.magnetization.y) / (kMu0 * ms * ms);
      const double hy_along =
          (by.x * my.magnetization.x + by.y * my.magnetization.y) / (kMu0 * ms * ms);
      const double trace = -(hx_along - (in ? 1.0 : 0.0)) - (hy_along - (in ? 1.0 : 0.0));
      CHECK(trace == Approx(in ? 1.0 : 0.0).margin(1e-12));
      if (p.x == 0.0 && p.y == 0.0)
        CHECK(1.0 - hy_along == Approx(2.0 / kPi * std::atan(hw / hh)).epsilon(1e-12));
    }
  }
}
