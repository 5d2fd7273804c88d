#include "core/figures.hpp"

#include <algorithm>
#include <cmath>

namespace tonerdem {
namespace {

/// Where a fitted edge crosses the fraction q of its amplitude [um] (symmetric sigmoids).
double crossing_um(const analysis::EdgeFit& e, double q) {
  const double half_width = 0.5 * e.curve.width_10_90();
  const bool rising = e.curve.direction == analysis::EdgeDirection::rising;
  const double offset = (q > 0.5 ? half_width : -half_width) * (rising ? 1.0 : -1.0);
  return (e.curve.centre + offset) * 1e6;
}

/// The coverage there [%].
double crossing_level(const analysis::EdgeFit& e, double q) {
  return 100.0 * (e.curve.baseline + q * e.curve.amplitude);
}

}  // namespace

plot::CoverageFigure coverage_figure(const std::vector<analysis::CoverageCurve>& members,
                                     const analysis::CoverageCurve& average,
                                     const analysis::LineFit& fit) {
  plot::CoverageFigure f;
  f.title = "Averaged coverage of " + std::to_string(members.size()) + " line prints";
  const std::size_t n = average.value.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = average.centre(i);
    f.x_um.push_back(x * 1e6);
    f.coverage.push_back(100.0 * average.value[i]);
    f.front_fit.push_back(100.0 * fit.front.curve(x));
    f.back_fit.push_back(100.0 * fit.back.curve(x));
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
  f.front_y10 = crossing_level(fit.front, 0.1);
  f.front_y90 = crossing_level(fit.front, 0.9);
  f.back_y10 = crossing_level(fit.back, 0.1);
  f.back_y90 = crossing_level(fit.back, 0.9);
  f.front_sharpness = fit.front.sharpness_um();
  f.back_sharpness = fit.back.sharpness_um();
  return f;
}

void write_coverage_png(const std::string& png, const std::vector<analysis::CoverageCurve>& members,
                        const analysis::CoverageCurve& average, const analysis::LineFit& fit) {
  plot::plot_coverage(png, coverage_figure(members, average, fit));
}

void write_nip_snapshot_png(const std::string& png, const ParticleStore& p, const Config& c,
                            const std::string& title, const SnapshotView& view) {
  plot::ParticleFigure f;
  f.title = title;
  const RollersConfig& r = c.rollers;
  const double half = std::fmin(0.5 * c.domain.width, 5.0 * r.gap);
  f.x_min = view.x_hi > view.x_lo ? view.x_lo : -half;
  f.x_max = view.x_hi > view.x_lo ? view.x_hi : half;
  for (std::size_t s = 0; s < p.sphere_total(); ++s) {
    if (p.sx[s] + p.radius[s] < f.x_min || p.sx[s] - p.radius[s] > f.x_max) continue;
    f.x.push_back(p.sx[s]);
    f.y.push_back(p.sy[s]);
    f.radius.push_back(p.radius[s]);
    f.value.push_back(p.carries_field_columns() ? p.charge[p.owner[s]] * 1e15 : 0.0);
  }
  f.colormap = "diverging";
  f.value_label = "charge (fC)";
  f.drum = {0.0, r.gap + r.drum_radius, r.drum_radius};
  f.imaging_roller = {0.0, -r.imaging_radius, r.imaging_radius};
  // The gap is widest at the end of the range furthest from the nip.
  const double x_far = std::fmax(std::fabs(f.x_min), std::fabs(f.x_max));
  const auto sag = [x_far](double radius) {
    return radius - std::sqrt(radius * radius - x_far * x_far);
  };
  f.y_min = -0.2 * r.gap - sag(r.imaging_radius);
  f.y_max = 1.1 * r.gap + sag(r.drum_radius);
  f.width = 1600;
  plot::plot_particles(png, f);
}

void write_force_map_png(const std::string& png, const ForceMap& m,
                         const std::vector<double>& values, const Config& c,
                         const std::string& title, const SnapshotView& view) {
  constexpr double kUnit = 1e-10;  // [N], of the signed log
  const double half = std::fmin(0.5 * c.domain.width, 5.0 * c.rollers.gap);
  const double x_lo = (view.x_hi > view.x_lo ? view.x_lo : -half) - 1e-6 * m.dx;
  const double x_hi = (view.x_hi > view.x_lo ? view.x_hi : half) + 1e-6 * m.dx;
  // The columns in the view and the rows that hold nodes of the gap there.
  std::size_t i0 = m.nx, i1 = 0, j0 = m.ny, j1 = 0;
  for (std::size_t j = 0; j < m.ny; ++j) {
    for (std::size_t i = 0; i < m.nx; ++i) {
      if (m.x(i) < x_lo || m.x(i) > x_hi || !std::isfinite(values[j * m.nx + i])) continue;
      i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
    }
  }
  plot::FieldFigure f;
  f.title = title;
  f.value_label = "sign(F) log10(1 + |F| / 0.1 nN): 1 = 0.9 nN, 4 = 1 µN";
  f.nx = i1 >= i0 ? i1 - i0 + 1 : 0;  // plot_field refuses fewer than 2 x 2 nodes
  f.ny = j1 >= j0 ? j1 - j0 + 1 : 0;
  for (std::size_t j = j0; j <= j1 && f.nx > 0; ++j) {
    for (std::size_t i = i0; i <= i1; ++i) {
      const double v = values[j * m.nx + i];
      f.values.push_back(std::copysign(std::log10(1.0 + std::fabs(v) / kUnit), v));
    }
  }
  f.x_min = m.x(i0);
  f.x_max = m.x(i1);
  f.y_min = m.y(j0);
  f.y_max = m.y(j1);
  f.zero_contour = true;
  f.width = 1600;
  plot::plot_field(png, f);
}

}  // namespace tonerdem
