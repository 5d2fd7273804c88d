#include "core/figures.hpp"

#include <cmath>

#include "core/plot/charts.hpp"

namespace tonerdem {
namespace {

/// Where a fitted edge crosses the fraction q of its amplitude [um] (symmetric sigmoids).
double crossing_um(const analysis::EdgeFit& e, double q) {
  const double half_width = 0.5 * e.curve.width_10_90();
  const bool rising = e.curve.direction == analysis::EdgeDirection::rising;
  const double offset = (q > 0.5 ? half_width : -half_width) * (rising ? 1.0 : -1.0);
  return (e.curve.centre + offset) * 1e6;
}

}  // namespace

void write_coverage_png(const std::string& png, const std::vector<analysis::CoverageCurve>& members,
                        const analysis::CoverageCurve& average, const analysis::LineFit& fit) {
  plot::CoverageFigure f;
  f.title = "Averaged coverage of " + std::to_string(members.size()) + " line prints";
  const std::size_t n = average.value.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = average.centre(i);
    f.x_um.push_back(x * 1e6);
    f.coverage.push_back(100.0 * average.value[i]);
    // Each fit scaled so its amplitude is 100% (the papers' convention for edge sharpness).
    f.front_fit.push_back(100.0 * fit.front.curve(x) / fit.front.curve.amplitude);
    f.back_fit.push_back(100.0 * fit.back.curve(x) / fit.back.curve.amplitude);
  }
  for (const analysis::CoverageCurve& m : members) {
    std::vector<double> v;
    for (double c : m.value) v.push_back(100.0 * c);
    f.members.push_back(std::move(v));
  }
  f.front_x10 = crossing_um(fit.front, 0.1);
  f.front_x90 = crossing_um(fit.front, 0.9);
  f.back_x90 = crossing_um(fit.back, 0.9);
  f.back_x10 = crossing_um(fit.back, 0.1);
  f.front_sharpness = fit.front.sharpness_um();
  f.back_sharpness = fit.back.sharpness_um();
  plot::plot_coverage(png, f);
}

void write_nip_snapshot_png(const std::string& png, const ParticleStore& p, const Config& c,
                            const std::string& title) {
  plot::ParticleFigure f;
  f.title = title;
  for (std::size_t s = 0; s < p.sphere_total(); ++s) {
    f.x.push_back(p.sx[s]);
    f.y.push_back(p.sy[s]);
    f.radius.push_back(p.radius[s]);
    f.value.push_back(p.charge[p.owner[s]] * 1e15);
  }
  f.colormap = "diverging";
  f.value_label = "charge (fC)";
  const RollersConfig& r = c.rollers;
  f.drum = {0.0, r.gap + r.drum_radius, r.drum_radius};
  f.imaging_roller = {0.0, -r.imaging_radius, r.imaging_radius};
  const double half =
      std::fmin(0.5 * c.domain.width, 5.0 * r.gap);  // the nip, not the whole window
  f.x_min = -half;
  f.x_max = half;
  f.y_min = -0.2 * r.gap;
  f.y_max = 1.1 * r.gap;
  f.width = 1600;
  plot::plot_particles(png, f);
}

}  // namespace tonerdem
