// Sphere-plane electrostatic force: the bispherical series against the method of images, the
// energy route against the capacitance, both limits, and the interpolation table against the
// series. Run with -s to see the measured figures (docs/physics-fields.md §1).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "kernels/electric/sphere_plane.hpp"

using namespace tonerdem::kernels;

namespace {

double rel_diff(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// n log-spaced points from lo to hi inclusive.
double log_point(double lo, double hi, int i, int n) {
  return lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
}

constexpr double kPiEps0 = std::numbers::pi * kEpsilon0;

}  // namespace

TEST_CASE("series and image charges agree for d/R in [1e-3, 1e2]", "[sphere-plane]") {
  const double R = 4e-6, V = 40.0;
  double max_err = 0.0;
  for (int i = 0; i < 81; ++i) {
    const double d = R * log_point(1e-3, 1e2, i, 81);
    max_err = std::max(
        max_err, rel_diff(sphere_plane_force_images(R, d, V), sphere_plane_force_series(R, d, V)));
  }
  INFO("measured: series vs images = " << max_err);
  CHECK(max_err < 1e-10);  // the brief asks for 1e-6; measured ~5e-15
}

TEST_CASE("force depends on d/R and V only as pi eps0 V^2 f(d/R)", "[sphere-plane]") {
  for (double x : {1e-3, 0.37, 12.0}) {
    const double f = sphere_plane_dimensionless_force(x);
    for (double R : {1e-6, 5e-6, 1e-3}) {
      for (double V : {-40.0, 3.0}) {
        CHECK(rel_diff(sphere_plane_force_series(R, x * R, V), kPiEps0 * V * V * f) < 1e-14);
        CHECK(rel_diff(sphere_plane_force_images(R, x * R, V), kPiEps0 * V * V * f) < 1e-12);
      }
    }
  }
}

TEST_CASE("force is the derivative of the capacitance energy at fixed potential",
          "[sphere-plane]") {
  // F = -(V^2/2) dC/dd, central difference of the capacitance series.
  const double R = 1e-5, V = 1.0;
  for (double x : {1e-3, 1e-2, 0.1, 1.0, 10.0}) {
    const double d = x * R, h = 1e-4 * d;
    const double dC =
        (sphere_plane_capacitance(R, d + h) - sphere_plane_capacitance(R, d - h)) / (2.0 * h);
    CHECK(rel_diff(-0.5 * V * V * dC, sphere_plane_force_series(R, d, V)) < 1e-7);
  }
}

TEST_CASE("capacitance approaches the isolated sphere with the first image correction",
          "[sphere-plane]") {
  // Far away: C = 4 pi eps0 R (1 + R/(2h) + O((R/h)^2)), h = R + d (q_0 plus the first image).
  const double R = 1e-5;
  for (double x : {1e1, 1e2, 1e3, 1e4}) {
    const double u = 1.0 / (1.0 + x);
    const double c_ratio = sphere_plane_capacitance(R, x * R) / (4.0 * kPiEps0 * R);
    CHECK(std::abs((c_ratio - 1.0) / (0.5 * u) - 1.0) < u);
  }
}

TEST_CASE("near contact the force approaches pi eps0 V^2 R/d", "[sphere-plane]") {
  // f = 1/x + ln(x)/3 + c0 + O(x ln x): the relative deviation from the limit is negative and
  // below x (ln(1/x)/3 + 1), and g = f - 1/x - ln(x)/3 converges like x ln(1/x).
  double g_prev = 0.0;
  for (int e = 2; e <= 7; ++e) {
    const double x = std::pow(10.0, -e);
    const double f = sphere_plane_dimensionless_force(x);
    const double deviation = f * x - 1.0;
    INFO("measured: near limit, d/R = " << x << ": " << deviation);
    CHECK(deviation < 0.0);
    CHECK(-deviation < x * (std::log(1.0 / x) / 3.0 + 1.0));
    const double g = f - 1.0 / x - std::log(x) / 3.0;
    if (e > 2) CHECK(std::abs(g - g_prev) < 0.1 * 10.0 * x * std::log(1.0 / (10.0 * x)));
    g_prev = g;
  }
}

TEST_CASE("far away the force approaches pi eps0 V^2 R^2/(d+R)^2", "[sphere-plane]") {
  // f = u^2 (1 + u + 3/4 u^2 + ...), u = R/(d+R): charge q_0 plus its first image in the sphere.
  for (double x : {1e1, 1e2, 1e3, 1e4, 1e5, 1e6}) {
    const double u = 1.0 / (1.0 + x);
    const double deviation = sphere_plane_dimensionless_force(x) / (u * u) - 1.0;
    INFO("measured: far limit, d/R = " << x << ": " << deviation);
    CHECK(std::abs(deviation / u - 1.0) < u);
  }
}

namespace {

/// Largest relative error of the table against the series at 3 points inside every interval.
double table_error(const SpherePlaneForceTable& table) {
  const double ln_lo = std::log(table.x_min()), ln_hi = std::log(table.x_max());
  const auto intervals = static_cast<int>(table.size()) - 1;
  double max_err = 0.0;
  for (int i = 0; i < intervals; ++i) {
    for (double frac : {0.25, 0.5, 0.75}) {
      const double x = std::exp(ln_lo + (ln_hi - ln_lo) * (i + frac) / intervals);
      max_err =
          std::max(max_err, rel_diff(table.dimensionless(x), sphere_plane_dimensionless_force(x)));
    }
  }
  return max_err;
}

}  // namespace

TEST_CASE("interpolation table matches the series between its nodes", "[sphere-plane]") {
  const SpherePlaneForceTable table;  // 32 nodes per decade
  const double err32 = table_error(table);
  INFO("measured: table vs series = " << err32 << " (" << table.size() << " nodes)");
  CHECK(err32 < 1e-7);  // the brief's bound is 1e-4; measured ~1e-8
  // Cubic Hermite with exact slopes converges as step^4: x16 per halving of the step.
  const double err8 = table_error(SpherePlaneForceTable(8));
  const double err16 = table_error(SpherePlaneForceTable(16));
  INFO("measured: 8/decade " << err8 << ", 16/decade " << err16);
  CHECK(err8 / err16 > 10.0);
  CHECK(err16 / err32 > 10.0);
  // Nodes themselves and the force in SI units.
  CHECK(rel_diff(table.force(3e-6, 3e-6 * table.x_min(), 40.0),
                 sphere_plane_force_series(3e-6, 3e-6 * table.x_min(), 40.0)) < 1e-14);
  CHECK(rel_diff(table.force(3e-6, 1.5e-6, -7.0), sphere_plane_force_series(3e-6, 1.5e-6, -7.0)) <
        1e-7);
}

TEST_CASE("interpolation table continues with the limits outside its range", "[sphere-plane]") {
  const SpherePlaneForceTable table;
  double below = 0.0, above = 0.0;
  for (int i = 0; i < 25; ++i) {
    const double x_lo = log_point(1e-10, table.x_min(), i, 25);
    below = std::max(below,
                     rel_diff(table.dimensionless(x_lo), sphere_plane_dimensionless_force(x_lo)));
    const double x_hi = log_point(table.x_max(), 1e8, i, 25);
    above = std::max(above,
                     rel_diff(table.dimensionless(x_hi), sphere_plane_dimensionless_force(x_hi)));
  }
  INFO("measured: below range = " << below << ", above = " << above);
  CHECK(below < 1e-8);
  CHECK(above < 1e-13);
}

TEST_CASE("sphere-plane functions reject non-physical geometry", "[sphere-plane]") {
  CHECK_THROWS_AS(sphere_plane_force_series(0.0, 1e-6, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(sphere_plane_force_series(1e-6, -1e-9, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(sphere_plane_force_images(1e-6, 0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(sphere_plane_capacitance(std::nan(""), 1e-6), std::invalid_argument);
  CHECK_THROWS_AS(SpherePlaneForceTable(2), std::invalid_argument);
  CHECK_THROWS_AS(SpherePlaneForceTable(32, 1.0, 0.5), std::invalid_argument);
}
