// Magnetization curves and the magnet force: initial slope chi, saturation M_s, monotonicity, the
// Langevin series against the closed form, the moment along B (zero at B = 0), and (m . grad) B
// = grad(m . B) for the analytic magnet-block field. Run with -s for the measured figures
// (docs/physics-magnetic.md §3).
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "kernels/magnetic/magnet_blocks.hpp"
#include "kernels/magnetic/magnetization.hpp"

using namespace tonerdem::kernels::magnetic;

namespace {

constexpr MagnetizationLaw kLaws[] = {MagnetizationLaw::linear_saturating,
                                      MagnetizationLaw::langevin,
                                      MagnetizationLaw::froehlich_kennelly};

MagnetizationParams params(MagnetizationLaw law) {
  MagnetizationParams p;
  p.law = law;
  return p;
}

/// The Langevin function in long double, closed form (a reference for x >= 0.05, where its
/// cancellation error 6 eps_ld / x^2 is below 3e-16).
long double langevin_ref(long double x) { return 1.0L / std::tanh(x) - 1.0L / x; }

/// The magnetic knife of test_field_map.cpp: three blocks with their top faces at y = 0.
std::vector<MagnetBlock> knife() {
  return {{{0.0, -3e-3}, 1e-3, 3e-3, 0.0, {0.0, 9e5}},
          {{-2.25e-3, -3e-3}, 1.25e-3, 3e-3, 0.0, {7e5, 0.0}},
          {{2.25e-3, -3e-3}, 1.25e-3, 3e-3, 0.0, {-7e5, 0.0}}};
}

}  // namespace

TEST_CASE("all curves start with slope chi and saturate at M_s", "[magnetization]") {
  for (const MagnetizationLaw law : kLaws) {
    const MagnetizationParams p = params(law);
    const double h_knee = p.saturation / p.chi;  // where chi H reaches M_s
    INFO("law " << static_cast<int>(law));
    CHECK(magnetization(p, 0.0) == 0.0);
    CHECK(magnetization_slope(p, 0.0) == Approx(p.chi).epsilon(1e-15));
    CHECK(secant_susceptibility(p, 0.0) == Approx(p.chi).epsilon(1e-15));
    CHECK(magnetization(p, 1e-9 * h_knee) / (1e-9 * h_knee) == Approx(p.chi).epsilon(1e-8));
    CHECK(magnetization(p, 1e9 * h_knee) / p.saturation == Approx(1.0).epsilon(1e-8));
    CHECK(magnetization(p, 1e300) == Approx(p.saturation).epsilon(1e-15));
  }
}

TEST_CASE("the curves are monotonic, bounded by M_s, and their slopes are dM/dH",
          "[magnetization]") {
  for (const MagnetizationLaw law : kLaws) {
    const MagnetizationParams p = params(law);
    double previous = 0.0, max_slope_err = 0.0;
    bool monotonic = true, bounded = true, slope_ok = true;
    for (int k = 0; k <= 2000; ++k) {
      const double h = p.saturation / p.chi * std::pow(10.0, -6.0 + 12.0 * k / 2000.0);
      const double m = magnetization(p, h), slope = magnetization_slope(p, h);
      monotonic = monotonic && m >= previous;
      bounded = bounded && m <= p.saturation && slope >= 0.0 && slope <= p.chi * (1.0 + 1e-15);
      slope_ok = slope_ok && secant_susceptibility(p, h) == Approx(m / h).epsilon(1e-14);
      previous = m;
      const double dh = 1e-6 * h;
      if (law == MagnetizationLaw::linear_saturating &&
          std::abs(p.chi * h / p.saturation - 1) < 1e-5)
        continue;  // the knee of the hard saturation
      const double fd = (magnetization(p, h + dh) - magnetization(p, h - dh)) / (2 * dh);
      max_slope_err = std::max(max_slope_err, std::abs(fd - slope) / p.chi);
    }
    INFO("measured: law " << static_cast<int>(law) << " slope vs FD " << max_slope_err);
    CHECK(monotonic);
    CHECK(bounded);
    CHECK(slope_ok);
    CHECK(max_slope_err < 1e-8);
  }
}

TEST_CASE("the Langevin series is continuous with the closed form", "[magnetization]") {
  // Against the long-double closed form, from the series range far into the closed form's.
  double max_err = 0.0;
  for (double x = 0.05; x < 700.0; x *= 1.01) {
    const double ref = static_cast<double>(langevin_ref(x));
    max_err = std::max(max_err, std::abs(langevin(x) - ref) / ref);
  }
  // At the switch (|x| = 0.6) from both sides: the values differ by the local slope only.
  const double below = std::nextafter(0.6, 0.0), above = 0.6;
  const double jump = std::abs(langevin(above) - langevin(below)) / langevin(above);
  // The slope and the secant M/H through the Langevin curve, across the same switch.
  MagnetizationParams p = params(MagnetizationLaw::langevin);
  const double h_below = below * p.saturation / (3.0 * p.chi),
               h_above = above * p.saturation / (3.0 * p.chi);
  const double slope_jump =
      std::abs(magnetization_slope(p, h_above) - magnetization_slope(p, h_below)) / p.chi;
  const double secant_jump =
      std::abs(secant_susceptibility(p, h_above) - secant_susceptibility(p, h_below)) / p.chi;
  INFO("measured: Langevin vs long double " << max_err << ", jump at 0.6: L " << jump << ", slope "
                                            << slope_jump << ", M/H " << secant_jump);
  CHECK(max_err < 1e-14);
  CHECK(jump < 1e-14);
  CHECK(slope_jump < 1e-14);
  CHECK(secant_jump < 1e-14);
  // Small x: the leading terms, oddness, no NaN at 0.
  CHECK(langevin(0.0) == 0.0);
  CHECK(langevin(1e-10) == Approx(1e-10 / 3.0).epsilon(1e-15));
  CHECK(langevin(0.1) == Approx(0.1 / 3 - 1e-3 / 45 + 2e-5 / 945 - 1e-7 / 4725).epsilon(1e-12));
  CHECK(langevin(-0.3) == -langevin(0.3));
  CHECK(langevin(-3.0) == -langevin(3.0));
  CHECK(langevin(1e6) == Approx(1.0 - 1e-6).epsilon(1e-15));
}

TEST_CASE("the moment is M(H) V along B and zero at B = 0", "[magnetization]") {
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(4e-6, 3);  // an 8 um sphere
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), log_b(-6.0, 1.0);
  for (const MagnetizationLaw law : kLaws) {
    const MagnetizationParams p = params(law);
    double max_dir = 0.0, max_mag = 0.0;
    for (int k = 0; k < 500; ++k) {
      const double b_abs = std::pow(10.0, log_b(rng)), a = angle(rng);
      const Vec2 b{b_abs * std::cos(a), b_abs * std::sin(a)};
      const Vec2 m = magnetic_moment(p, b, volume);
      const double m_abs = std::hypot(m.x, m.y);
      REQUIRE(m.x * b.x + m.y * b.y > 0.0);
      max_dir = std::max(max_dir, std::abs(m.x * b.y - m.y * b.x) / (m_abs * b_abs));
      const double want = magnetization(p, b_abs / kMu0) * volume;
      max_mag = std::max(max_mag, std::abs(m_abs - want) / want);
    }
    INFO("measured: law " << static_cast<int>(law) << " sin(m, B) " << max_dir << ", |m| "
                          << max_mag);
    CHECK(max_dir < 1e-15);
    CHECK(max_mag < 1e-14);
    const Vec2 zero = magnetic_moment(p, {0.0, 0.0}, volume);
    CHECK(zero.x == 0.0);
    CHECK(zero.y == 0.0);
    const Vec2 tiny = magnetic_moment(p, {1e-280, -1e-280}, volume);
    CHECK(std::isfinite(tiny.x));
    CHECK(tiny.x == Approx(p.chi * volume * 1e-280 / kMu0).epsilon(1e-14));
  }
}

TEST_CASE("magnet_force is grad(m . B) at fixed m and M V grad|B| for an induced m",
          "[magnetization]") {
  const auto blocks = knife();
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(4e-6, 3);
  const MagnetizationParams p;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> ux(-5e-3, 5e-3), uy(0.5e-3, 3.5e-3);
  double max_err = 0.0, max_err_induced = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Vec2 x{ux(rng), uy(rng)};
    const MagnetFieldSample s = magnet_field(blocks, x);
    const Vec2 m = magnetic_moment(p, s.b, volume);  // held fixed while differentiating
    const double d = 1e-7;
    const auto m_dot_b = [&](double dx, double dy) {
      const Vec2 b = magnet_field(blocks, {x.x + dx, x.y + dy}).b;
      return m.x * b.x + m.y * b.y;
    };
    const auto abs_b = [&](double dx, double dy) {
      const Vec2 b = magnet_field(blocks, {x.x + dx, x.y + dy}).b;
      return std::hypot(b.x, b.y);
    };
    const std::array<double, 2> f = magnet_force(m, s.grad);
    const FieldGradient& g = s.grad;  // the scale: |m| times the Frobenius norm of grad B
    const double m_abs = std::hypot(m.x, m.y);
    const double scale = m_abs * std::sqrt(g.xx * g.xx + g.xy * g.xy + g.yx * g.yx + g.yy * g.yy);
    const double gx = (m_dot_b(d, 0) - m_dot_b(-d, 0)) / (2 * d);
    const double gy = (m_dot_b(0, d) - m_dot_b(0, -d)) / (2 * d);
    max_err = std::max(max_err, std::hypot(f[0] - gx, f[1] - gy) / scale);
    // m along B: (m . grad) B = |m| grad|B| where curl B = 0.
    const double nx = m_abs * (abs_b(d, 0) - abs_b(-d, 0)) / (2 * d);
    const double ny = m_abs * (abs_b(0, d) - abs_b(0, -d)) / (2 * d);
    max_err_induced = std::max(max_err_induced, std::hypot(f[0] - nx, f[1] - ny) / scale);
  }
  INFO("measured: magnet_force vs FD grad(m.B) " << max_err << ", vs |m| grad|B| "
                                                 << max_err_induced);
  CHECK(max_err < 1e-6);
  CHECK(max_err_induced < 1e-6);
}

TEST_CASE("magnetization parameters are validated", "[magnetization]") {
  CHECK_NOTHROW(validate_magnetization(MagnetizationParams{}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [chi, ms] :
       {std::pair{0.0, 6e4}, std::pair{-1.0, 6e4}, std::pair{nan, 6e4}, std::pair{0.4, 0.0},
        std::pair{0.4, -6e4}, std::pair{0.4, std::numeric_limits<double>::infinity()}}) {
    const MagnetizationParams bad{MagnetizationLaw::langevin, chi, ms};
    CHECK_THROWS_AS(validate_magnetization(bad), std::invalid_argument);
  }
  // The documented default: 40 wt% magnetite (90 A m^2/kg) in a 1700 kg/m^3 toner.
  const MagnetizationParams d;
  CHECK(d.saturation == Approx(0.40 * 90.0 * 1700.0).epsilon(1e-12));
  CHECK(d.chi == Approx(3.0 * 0.40 * 1700.0 / 5200.0).epsilon(0.03));
}
