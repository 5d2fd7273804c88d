// Point-dipole field and dipole-dipole force: textbook configurations, Newton's third law, the
// closed-form force and gradient against finite differences of the field, div B = curl B = 0.
// Run with -s to see the measured figures (docs/physics-fields.md §2).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "kernels/magnetic/dipole.hpp"

using namespace tonerdem::kernels::magnetic;

namespace {

constexpr double kMu0Over4Pi = kMu0 / (4.0 * 3.141592653589793);

double norm(Vec2 v) { return std::hypot(v.x, v.y); }
double diff(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Random in-plane vectors of magnitude ~scale (typical toner: m ~ 1e-13 A m^2, r ~ 10 um).
struct RandomVectors {
  std::mt19937_64 rng{20240601};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Vec2 operator()(double scale) { return {scale * u(rng), scale * u(rng)}; }
};

/// dB_i/dx_j of the 3-D field by 4th-order central differences, as a 3x3 array [i][j].
std::array<std::array<double, 3>, 3> fd_gradient_3d(const Vec3& m, const Vec3& r, double h) {
  std::array<std::array<double, 3>, 3> g{};
  for (int j = 0; j < 3; ++j) {
    auto shifted = [&](double s) {
      Vec3 p = r;
      (j == 0 ? p.x : j == 1 ? p.y : p.z) += s;
      const Vec3 b = dipole_field_3d(m, p);
      return std::array<double, 3>{b.x, b.y, b.z};
    };
    const auto p1 = shifted(h), m1 = shifted(-h), p2 = shifted(2 * h), m2 = shifted(-2 * h);
    for (int i = 0; i < 3; ++i) g[i][j] = (8.0 * (p1[i] - m1[i]) - (p2[i] - m2[i])) / (12.0 * h);
  }
  return g;
}

double frobenius(const std::array<std::array<double, 3>, 3>& g) {
  double s = 0.0;
  for (const auto& row : g)
    for (double v : row) s += v * v;
  return std::sqrt(s);
}

}  // namespace

TEST_CASE("head-to-tail dipoles attract with 6 mu0 m^2/(4 pi r^4)", "[dipole]") {
  const double m = 2e-13, r = 8e-6;
  const Vec2 f = dipole_pair_force({m, 0.0}, {m, 0.0}, {r, 0.0});  // i to the right of j
  const double expected = 6.0 * kMu0Over4Pi * m * m / std::pow(r, 4);
  CHECK(f.x == Approx(-expected).epsilon(1e-14));  // towards j
  CHECK(std::abs(f.y) < 1e-15 * expected);
}

TEST_CASE("side-by-side parallel dipoles repel with 3 mu0 m^2/(4 pi r^4)", "[dipole]") {
  const double m = 2e-13, r = 8e-6;
  const Vec2 f = dipole_pair_force({0.0, m}, {0.0, m}, {r, 0.0});
  const double expected = 3.0 * kMu0Over4Pi * m * m / std::pow(r, 4);
  CHECK(f.x == Approx(expected).epsilon(1e-14));  // away from j
  CHECK(std::abs(f.y) < 1e-15 * expected);
}

TEST_CASE("dipole field on the axis and in the equatorial plane", "[dipole]") {
  const double m = 3e-13, r = 5e-6;
  const Vec2 axial = dipole_field({m, 0.0}, {r, 0.0});
  const Vec2 equatorial = dipole_field({m, 0.0}, {0.0, -r});
  CHECK(axial.x == Approx(2.0 * kMu0Over4Pi * m / (r * r * r)).epsilon(1e-14));
  CHECK(equatorial.x == Approx(-kMu0Over4Pi * m / (r * r * r)).epsilon(1e-14));
}

TEST_CASE("dipole pair forces obey Newton's third law", "[dipole]") {
  RandomVectors rnd;
  double max_err = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Vec2 mi = rnd(1e-13), mj = rnd(1e-13), r = rnd(2e-5);
    const Vec2 fij = dipole_pair_force(mi, mj, r);
    const Vec2 fji = dipole_pair_force(mj, mi, {-r.x, -r.y});
    max_err = std::max(max_err, diff(fij, {-fji.x, -fji.y}) / norm(fij));
  }
  INFO("measured: third-law residual = " << max_err);
  CHECK(max_err < 1e-14);
}

TEST_CASE("closed-form pair force equals (m_i . grad) B_j by finite differences", "[dipole]") {
  RandomVectors rnd;
  double max_err = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec2 mi = rnd(1e-13), mj = rnd(1e-13), r = rnd(2e-5);
    const double h = 1e-3 * norm(r);
    // (m_i . grad) B_j at x_i: directional derivative of B_j along m_i, 4th-order stencil.
    auto b_at = [&](double s) {
      const double len = norm(mi);
      return dipole_field(mj, {r.x + s * mi.x / len, r.y + s * mi.y / len});
    };
    const Vec2 p1 = b_at(h), m1 = b_at(-h), p2 = b_at(2 * h), m2 = b_at(-2 * h);
    const double scale = norm(mi) / (12.0 * h);
    const Vec2 fd{scale * (8.0 * (p1.x - m1.x) - (p2.x - m2.x)),
                  scale * (8.0 * (p1.y - m1.y) - (p2.y - m2.y))};
    const Vec2 f = dipole_pair_force(mi, mj, r);
    max_err = std::max(max_err, diff(f, fd) / norm(f));
    CHECK(diff(dipole_force(mi, dipole_field_gradient(mj, r)), f) < 1e-14 * norm(f));
  }
  INFO("measured: pair force vs FD = " << max_err);
  CHECK(max_err < 1e-6);  // the stencil's truncation error ~h^4, measured ~1e-10
}

TEST_CASE("closed-form field gradient equals finite differences of the 3-D field", "[dipole]") {
  RandomVectors rnd;
  double max_err = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec2 m = rnd(1e-13), r = rnd(2e-5);
    const auto fd = fd_gradient_3d({m.x, m.y, 0.0}, {r.x, r.y, 0.0}, 1e-3 * norm(r));
    const FieldGradient g = dipole_field_gradient(m, r);
    const std::array<std::array<double, 3>, 3> closed{
        {{g.xx, g.xy, 0.0}, {g.yx, g.yy, 0.0}, {0.0, 0.0, g.zz}}};
    std::array<std::array<double, 3>, 3> delta{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) delta[i][j] = closed[i][j] - fd[i][j];
    max_err = std::max(max_err, frobenius(delta) / frobenius(fd));
    // In the plane, the in-plane divergence is not zero: it is -dBz/dz.
    CHECK(std::abs(g.xx + g.yy + g.zz) < 1e-14 * frobenius(fd));
  }
  INFO("measured: dipole gradient vs FD = " << max_err);
  CHECK(max_err < 1e-8);
}

TEST_CASE("the dipole field is divergence- and curl-free off the plane too", "[dipole]") {
  RandomVectors rnd;
  std::uniform_real_distribution<double> z(-1.5e-5, 1.5e-5);
  std::uniform_real_distribution<double> mz(-1e-13, 1e-13);
  double max_div = 0.0, max_curl = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec2 m2 = rnd(1e-13), r2 = rnd(2e-5);
    const Vec3 m{m2.x, m2.y, mz(rnd.rng)}, r{r2.x, r2.y, z(rnd.rng)};
    const double len = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    const auto g = fd_gradient_3d(m, r, 1e-3 * len);
    const double scale = frobenius(g);
    max_div = std::max(max_div, std::abs(g[0][0] + g[1][1] + g[2][2]) / scale);
    const double curl = std::sqrt(std::pow(g[2][1] - g[1][2], 2) + std::pow(g[0][2] - g[2][0], 2) +
                                  std::pow(g[1][0] - g[0][1], 2));
    max_curl = std::max(max_curl, curl / scale);
  }
  INFO("measured: dipole div = " << max_div << ", curl = " << max_curl);
  CHECK(max_div < 1e-8);
  CHECK(max_curl < 1e-8);
}

TEST_CASE("in-plane field equals the 3-D field at z = 0 and rotates with the configuration",
          "[dipole]") {
  RandomVectors rnd;
  for (int k = 0; k < 100; ++k) {
    const Vec2 mi = rnd(1e-13), mj = rnd(1e-13), r = rnd(2e-5);
    const Vec3 b3 = dipole_field_3d({mj.x, mj.y, 0.0}, {r.x, r.y, 0.0});
    const Vec2 b2 = dipole_field(mj, r);
    CHECK(b3.z == 0.0);
    CHECK(diff(b2, {b3.x, b3.y}) <= 1e-15 * norm(b2));
    const double c = std::cos(0.7), s = std::sin(0.7);
    auto rot = [&](Vec2 v) { return Vec2{c * v.x - s * v.y, s * v.x + c * v.y}; };
    const Vec2 f_rot = dipole_pair_force(rot(mi), rot(mj), rot(r));
    const Vec2 f = dipole_pair_force(mi, mj, r);
    CHECK(diff(f_rot, rot(f)) < 1e-13 * norm(f));
  }
}
