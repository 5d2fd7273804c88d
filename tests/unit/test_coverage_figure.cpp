// The coverage picture draws the fits over the data, unscaled, with the 10%/90% marks on them.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/analysis/coverage.hpp"
#include "core/figures.hpp"

using namespace tonerdem;

namespace {

/// A line of plateau 0.7 on a baseline of 0.05 with erf edges (sigma 8 um at 150 um, 4 um at
/// 350 um), on 1 um bins.
analysis::CoverageCurve line_curve() {
  analysis::CoverageCurve c;
  c.x0 = 0.0;
  c.bin_width = 1e-6;
  for (int i = 0; i < 500; ++i) {
    const double x = c.centre(static_cast<std::size_t>(i));
    const double up = 0.5 * std::erfc(-(x - 150e-6) / (8e-6 * std::sqrt(2.0)));
    const double down = 0.5 * std::erfc((x - 350e-6) / (4e-6 * std::sqrt(2.0)));
    c.value.push_back(0.05 + 0.7 * up * down);
  }
  return c;
}

}  // namespace

TEST_CASE("the coverage figure draws each fit in the data's units with its marks on it",
          "[plot][analysis]") {
  const analysis::CoverageCurve curve = line_curve();
  analysis::FitOptions options;
  options.fit_baseline = true;
  const analysis::LineFit fit = analysis::fit_line(curve, analysis::SigmoidModel::erf, options);
  REQUIRE(fit.converged());
  const plot::CoverageFigure f = coverage_figure({curve, curve}, curve, fit);
  REQUIRE(f.front_fit.size() == curve.value.size());
  // The fits follow the data (a 0.70 plateau stays at 75% with the baseline), not scaled to 100%.
  double worst = 0.0;
  for (std::size_t i = 0; i < curve.value.size(); ++i) {
    const double drawn = curve.centre(i) < 250e-6 ? f.front_fit[i] : f.back_fit[i];
    worst = std::fmax(worst, std::fabs(drawn - 100.0 * curve.value[i]));
  }
  CHECK(worst < 0.05);  // percentage points
  // The marks sit at 10% and 90% of the plateau above the baseline, where the fit passes.
  CHECK(f.front_y10 == Approx(100.0 * (0.05 + 0.07)).margin(0.05));
  CHECK(f.front_y90 == Approx(100.0 * (0.05 + 0.63)).margin(0.05));
  CHECK(f.back_y10 == Approx(f.front_y10).margin(0.05));
  const auto at = [&](const std::vector<double>& drawn, double x_um) {
    const double u = x_um - f.x_um.front();  // 1 um bins: linear between samples
    const auto k = static_cast<std::size_t>(u);
    return drawn[k] + (u - static_cast<double>(k)) * (drawn[k + 1] - drawn[k]);
  };
  // Linear interpolation between 1 um samples errs by up to h^2/8 max|c''| = 0.13 points at the
  // back edge (70% A phi'(1)/sigma^2 / 8, sigma = 4 um).
  CHECK(at(f.front_fit, f.front_x10) == Approx(f.front_y10).margin(0.15));
  CHECK(at(f.front_fit, f.front_x90) == Approx(f.front_y90).margin(0.15));
  CHECK(at(f.back_fit, f.back_x10) == Approx(f.back_y10).margin(0.15));
  CHECK(at(f.back_fit, f.back_x90) == Approx(f.back_y90).margin(0.15));
  // The widths are the analytic ones: 2.563 sigma.
  CHECK(f.front_sharpness == Approx(2.5631031 * 8.0).epsilon(1e-3));
  CHECK(f.back_sharpness == Approx(2.5631031 * 4.0).epsilon(1e-3));
}
