#include "core/plot/charts.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/plot/axes.hpp"

namespace tonerdem::plot {
namespace {

constexpr double um = 1e6;  // metres to micrometres
constexpr Rgb palette[] = {{31, 119, 180},  {214, 39, 40}, {44, 160, 44},   {255, 127, 14},
                           {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
constexpr Rgb dark{30, 30, 30};
constexpr Rgb label_grey{95, 95, 95};

int text_scale(int width) { return width < 700 ? 1 : width < 1600 ? 2 : 3; }

void require(bool ok, const std::string& png, const std::string& what) {
  if (!ok) throw InputError("plot '" + png + "': " + what);
}

void require_window(const std::string& png, double x0, double x1, double y0, double y1, int w) {
  require(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(y0) && std::isfinite(y1) &&
              x1 > x0 && y1 > y0,
          png, "the window must have x_max > x_min and y_max > y_min");
  require(w >= 200 && w <= 8000, png, "width must be 200..8000 pixels");
}

/// The range of the finite values seen.
struct Extent {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  [[nodiscard]] bool empty() const { return lo > hi; }
  /// Widened by `frac` of the span on each side (a single value gets a span of its own).
  [[nodiscard]] Range padded(double frac) const {
    if (empty()) return {0.0, 1.0};
    const double span = hi > lo ? hi - lo : std::max(std::abs(lo) * 0.2, 1e-300);
    return {lo - frac * span - (hi > lo ? 0.0 : span / 2),
            hi + frac * span + (hi > lo ? 0.0 : span / 2)};
  }
};

/// The finite points of a curve with x in [from, to], in pixels.
std::vector<Point> curve_px(const Chart& ch, const std::vector<double>& x,
                            const std::vector<double>& y, double from = -INFINITY,
                            double to = INFINITY) {
  std::vector<Point> out;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::isfinite(y[k]) && x[k] >= from && x[k] <= to) out.push_back(ch.to_px(x[k], y[k]));
  return out;
}

/// A disc with a white halo, so that markers stand out from the lines under them.
void marker(Canvas& c, Point p, double r, Rgb color) {
  c.disc(p, r + 1.5, white);
  c.disc(p, r, color);
}

std::string sharpness_text(double v) {
  if (!std::isfinite(v)) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, ", 10-90%%: %.1f µm", v);
  return buf;
}

}  // namespace

void plot_coverage(const std::string& png, const CoverageFigure& f) {
  const std::size_t n = f.x_um.size();
  require(n >= 2 && f.coverage.size() == n, png, "x_um and coverage need the same size (>= 2)");
  for (const auto& m : f.members) require(m.size() == n, png, "each member needs x_um's size");
  for (const auto* fit : {&f.front_fit, &f.back_fit})
    require(fit->empty() || fit->size() == n, png, "a fit needs x_um's size (or none)");
  Extent xs;
  for (double x : f.x_um) xs.add(x);
  require(!xs.empty() && xs.hi > xs.lo, png, "x_um must span a range");
  const int s = text_scale(f.width);
  require(f.width >= 200 && f.height >= 150, png, "the picture must be at least 200 x 150 pixels");
  const Chart ch = Chart::fixed(
      f.width, f.height, {f.title, f.x_label, "coverage (%)", {xs.lo, xs.hi}, {-3.0, 105.0}, s});
  Canvas c(ch.width(), ch.height());
  ch.draw_grid(c);
  ch.clip_to_frame(c);
  for (const auto& m : f.members) c.polyline(curve_px(ch, f.x_um, m), {{90, 90, 90}, 1.0, 0.16});
  const std::vector<Point> average = curve_px(ch, f.x_um, f.coverage);
  const double lw = 1.25 * s;
  c.polyline(average, {dark, lw});
  const Rgb front = palette[0], back = palette[1];
  // each fit on its own side of the line's middle (where both edges are known)
  const double middle = (f.front_x10 + f.front_x90 + f.back_x10 + f.back_x90) / 4;
  const bool split = std::isfinite(middle) && !f.front_fit.empty() && !f.back_fit.empty();
  std::vector<std::vector<Point>> avoid = {
      average, curve_px(ch, f.x_um, f.front_fit, -INFINITY, split ? middle : INFINITY),
      curve_px(ch, f.x_um, f.back_fit, split ? middle : -INFINITY)};
  c.polyline(avoid[1], {front, lw});
  c.polyline(avoid[2], {back, lw});
  const struct {
    double x, level;
    Rgb color;
  } marks[] = {{f.front_x10, f.front_y10, front},
               {f.front_x90, f.front_y90, front},
               {f.back_x10, f.back_y10, back},
               {f.back_x90, f.back_y90, back}};
  // Each fit's 10% and 90% points (of its own plateau above its baseline), dropped to the axis.
  for (const auto& m : marks) {
    if (!std::isfinite(m.x)) continue;
    const Point p = ch.to_px(m.x, m.level);
    c.line({p.x, p.y}, {p.x, ch.to_px(0.0, 0.0).y}, {m.color, 1.0, 0.8, 3.0 * s, 2.0 * s});
    marker(c, p, 2.5 * s, m.color);
    avoid.push_back({p});
  }
  ch.draw_axes(c);
  std::vector<LegendEntry> legend;
  legend.push_back({f.members.empty()
                        ? "average coverage"
                        : "average of " + std::to_string(f.members.size()) + " prints",
                    {dark, lw}});
  if (!f.members.empty()) legend.push_back({"single prints", {{90, 90, 90}, 1.0, 0.4}});
  if (!f.front_fit.empty())
    legend.push_back({"front edge fit" + sharpness_text(f.front_sharpness), {front, lw}});
  if (!f.back_fit.empty())
    legend.push_back({"back edge fit" + sharpness_text(f.back_sharpness), {back, lw}});
  draw_legend(c, ch, legend, avoid);
  c.write_png(png);
}

void plot_particles(const std::string& png, const ParticleFigure& f) {
  const std::size_t n = f.x.size();
  require(f.y.size() == n && f.radius.size() == n && f.value.size() == n, png,
          "x, y, radius and value need the same size");
  require_window(png, f.x_min, f.x_max, f.y_min, f.y_max, f.width);
  const ColorMap map = color_map_named(f.colormap);
  Extent vs;
  for (double v : f.value) vs.add(v);
  Range vr = vs.empty() ? Range{0.0, 1.0} : Range{vs.lo, vs.hi};
  if (map == ColorMap::diverging && !vs.empty()) {
    const double v = std::max(std::abs(vs.lo), std::abs(vs.hi));
    vr = v > 0.0 ? Range{-v, v} : Range{-1.0, 1.0};  // all zero: a unit scale, not a denormal one
  }
  if (std::isfinite(f.value_min)) vr.lo = f.value_min;
  if (std::isfinite(f.value_max)) vr.hi = f.value_max;
  if (!(vr.hi > vr.lo)) vr = Extent{vr.lo, vr.hi}.padded(0.0);

  const int s = text_scale(f.width);
  const double aspect = (f.y_max - f.y_min) / (f.x_max - f.x_min);
  ColorBar bar{map, vr, f.value_label, aspect * (f.width - 150.0 * s) >= 120.0 * s};
  ChartSpec spec{
      f.title, "x (µm)", "y (µm)", {f.x_min * um, f.x_max * um}, {f.y_min * um, f.y_max * um}, s};
  (bar.vertical ? spec.reserve_right : spec.reserve_bottom) = colorbar_reserve(bar, s);
  const Chart ch = Chart::with_aspect(f.width, aspect, spec);
  Canvas c(ch.width(), ch.height());
  ch.clip_to_frame(c);
  const double px_per_m = (ch.frame().x1 - ch.frame().x0) / (f.x_max - f.x_min);
  const auto at = [&](double x, double y) { return ch.to_px(x * um, y * um); };
  const struct {
    const RollerCircle& r;
    const char* name;
  } rollers[] = {{f.drum, "DI-drum"}, {f.imaging_roller, "imaging roller"}};
  for (const auto& [r, name] : rollers) {
    if (r.radius <= 0.0) continue;
    c.disc(at(r.cx, r.cy), r.radius * px_per_m, {226, 226, 226});
    c.ring(at(r.cx, r.cy), r.radius * px_per_m, {{110, 110, 110}, 1.0 * s});
    // the name inside the roller, half-way between its surface and the window's edge
    const double xc = std::clamp(r.cx, f.x_min, f.x_max), dx = xc - r.cx;
    if (std::abs(dx) >= r.radius) continue;
    const bool above = r.cy > (f.y_min + f.y_max) / 2;
    const double surface = r.cy + (above ? -1.0 : 1.0) * std::sqrt(r.radius * r.radius - dx * dx);
    const double room = std::abs(at(xc, surface).y - at(xc, above ? f.y_max : f.y_min).y);
    if (surface < f.y_min || surface > f.y_max || room < 1.6 * Canvas::text_height(s)) continue;
    c.text({at(xc, surface).x, (at(xc, surface).y + at(xc, above ? f.y_max : f.y_min).y) / 2}, name,
           label_grey, s, Align::center, Align::center);
  }
  double mean_radius = 0.0;
  for (double r : f.radius) mean_radius += r / static_cast<double>(n);
  for (std::size_t k = 0; k < n && mean_radius * px_per_m >= 2.0; ++k)       // rims first: touching
    c.disc(at(f.x[k], f.y[k]), f.radius[k] * px_per_m + 0.9, {60, 60, 60});  // particles stay apart
  for (std::size_t k = 0; k < n; ++k) {
    const double t = (f.value[k] - vr.lo) / (vr.hi - vr.lo);
    c.disc(at(f.x[k], f.y[k]), f.radius[k] * px_per_m, map_color(map, t));
  }
  ch.draw_axes(c);
  draw_colorbar(c, ch, bar);
  c.write_png(png);
}

void plot_field(const std::string& png, const FieldFigure& f) {
  require(f.nx >= 2 && f.ny >= 2 && f.values.size() == f.nx * f.ny, png,
          "values need nx * ny entries, nx and ny at least 2");
  require_window(png, f.x_min, f.x_max, f.y_min, f.y_max, f.width);
  double vmax = 0.0;
  for (double v : f.values)
    if (std::isfinite(v)) vmax = std::max(vmax, std::abs(v));
  if (vmax == 0.0) vmax = 1.0;
  const int s = text_scale(f.width);
  const double aspect = (f.y_max - f.y_min) / (f.x_max - f.x_min);
  ColorBar bar{ColorMap::diverging,
               {-vmax, vmax},
               f.value_label,
               aspect * (f.width - 150.0 * s) >= 120.0 * s};
  ChartSpec spec{
      f.title, "x (µm)", "y (µm)", {f.x_min * um, f.x_max * um}, {f.y_min * um, f.y_max * um}, s};
  (bar.vertical ? spec.reserve_right : spec.reserve_bottom) = colorbar_reserve(bar, s);
  const Chart ch = Chart::with_aspect(f.width, aspect, spec);
  Canvas c(ch.width(), ch.height());
  const Frame& fr = ch.frame();
  const auto value = [&](std::size_t i, std::size_t j) { return f.values[j * f.nx + i]; };
  const double gx_per_px = double(f.nx - 1) / (fr.x1 - fr.x0);
  const double gy_per_px = double(f.ny - 1) / (fr.y1 - fr.y0);
  for (int j = fr.y0; j < fr.y1; ++j) {  // bilinear between the nodes
    const double gy = std::clamp((fr.y1 - j - 0.5) * gy_per_px, 0.0, double(f.ny - 1));
    const auto j0 = std::min(static_cast<std::size_t>(gy), f.ny - 2);
    for (int i = fr.x0; i < fr.x1; ++i) {
      const double gx = std::clamp((i + 0.5 - fr.x0) * gx_per_px, 0.0, double(f.nx - 1));
      const auto i0 = std::min(static_cast<std::size_t>(gx), f.nx - 2);
      const double u = gx - i0, v = gy - j0;
      const double val = (1 - v) * ((1 - u) * value(i0, j0) + u * value(i0 + 1, j0)) +
                         v * ((1 - u) * value(i0, j0 + 1) + u * value(i0 + 1, j0 + 1));
      c.paint(i, j, map_color(ColorMap::diverging, 0.5 + val / (2 * vmax)));
    }
  }
  if (f.zero_contour) {  // marching squares on the nodes
    ch.clip_to_frame(c);
    const auto px = [&](double gi, double gj) {
      return Point{fr.x0 + gi / gx_per_px, fr.y1 - gj / gy_per_px};
    };
    for (std::size_t j = 0; j + 1 < f.ny; ++j) {
      for (std::size_t i = 0; i + 1 < f.nx; ++i) {
        const double gi = double(i), gj = double(j);
        const double corner[4] = {value(i, j), value(i + 1, j), value(i + 1, j + 1),
                                  value(i, j + 1)};
        const Point at[4] = {{gi, gj}, {gi + 1, gj}, {gi + 1, gj + 1}, {gi, gj + 1}};
        std::vector<Point> cross;  // on edges 0-1, 1-2, 2-3, 3-0, in order
        for (int e = 0; e < 4; ++e) {
          const double a = corner[e], b = corner[(e + 1) % 4];
          if (!std::isfinite(a) || !std::isfinite(b) || (a >= 0) == (b >= 0)) continue;
          const double t = a / (a - b);
          const Point p = at[e], q = at[(e + 1) % 4];
          cross.push_back(px(p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)));
        }
        const Stroke line{dark, 1.0 * s};
        if (cross.size() == 2) c.line(cross[0], cross[1], line);
        if (cross.size() == 4) {  // a saddle: the centre's sign decides which corners are cut off
          const bool centre_like_0 =
              (corner[0] + corner[1] + corner[2] + corner[3] >= 0) == (corner[0] >= 0);
          c.line(cross[0], cross[centre_like_0 ? 1 : 3], line);
          c.line(cross[2], cross[centre_like_0 ? 3 : 1], line);
        }
      }
    }
  }
  ch.draw_axes(c);
  draw_colorbar(c, ch, bar);
  c.write_png(png);
}

void plot_series(const std::string& png, const SeriesFigure& f) {
  require(!f.series.empty(), png, "no series");
  require(f.width >= 200 && f.height >= 150, png, "the picture must be at least 200 x 150 pixels");
  Extent xs, ys;
  for (const Series& se : f.series) {
    require(se.y.size() == se.x.size() && (se.y_error.empty() || se.y_error.size() == se.x.size()),
            png, "series '" + se.label + "': x, y (and y_error) need the same size");
    for (std::size_t k = 0; k < se.x.size(); ++k) {
      const double e = se.y_error.empty() ? 0.0 : std::abs(se.y_error[k]);
      xs.add(se.x[k]), ys.add(se.y[k] - e), ys.add(se.y[k] + e);
    }
  }
  const int s = text_scale(f.width);
  const Chart ch = Chart::fixed(
      f.width, f.height, {f.title, f.x_label, f.y_label, xs.padded(0.05), ys.padded(0.08), s});
  Canvas c(ch.width(), ch.height());
  ch.draw_grid(c);
  ch.clip_to_frame(c);
  std::vector<LegendEntry> legend;
  std::vector<std::vector<Point>> avoid;
  for (std::size_t k = 0; k < f.series.size(); ++k) {
    const Series& se = f.series[k];
    const Rgb col = palette[k % std::size(palette)];
    for (std::size_t i = 0; i < se.x.size() && !se.y_error.empty(); ++i) {
      const Point lo = ch.to_px(se.x[i], se.y[i] - se.y_error[i]);
      const Point hi = ch.to_px(se.x[i], se.y[i] + se.y_error[i]);
      c.error_bar(lo.x, lo.y, hi.y, 3.0 * s, {col, 0.75 * s});
      avoid.push_back({lo, hi});
    }
    avoid.push_back(curve_px(ch, se.x, se.y));
    if (se.line) c.polyline(avoid.back(), {col, 1.25 * s});
    if (se.markers)
      for (Point p : avoid.back()) marker(c, p, 2.5 * s, col);
    if (!se.label.empty())
      legend.push_back({se.label, {col, se.line ? 1.25 * s : 0.0}, se.markers ? 2.5 * s : 0.0});
  }
  ch.draw_axes(c);
  draw_legend(c, ch, legend, avoid);
  c.write_png(png);
}

}  // namespace tonerdem::plot
