#include "core/plot/axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tonerdem::plot {
namespace {

constexpr Rgb ink{40, 40, 40};
constexpr Rgb grid_grey{228, 228, 228};

// Spacing in units of the text scale s: padding, tick length, gap between tick and label.
int pad(int s) { return 6 * s; }
int tick_len(int s) { return 4 * s; }
int gap(int s) { return 3 * s; }

double snap(double px) { return std::floor(px) + 0.5; }  // a 1-pixel line on a pixel column

int widest_label(const std::vector<double>& ticks, double step, int s) {
  int w = 0;
  for (double t : ticks) w = std::max(w, Canvas::text_width(format_tick(t, step), s));
  return w;
}

/// The most ticks (at most `most`) whose labels, `extent(label width)` pixels each, fit apart.
template <class Extent>
std::vector<double> fitting_ticks(Range r, double length_px, int most, Extent extent,
                                  double& step) {
  for (int target = std::max(most, 2);; --target) {
    std::vector<double> ticks = nice_ticks(r.lo, r.hi, target);
    step = nice_step(r.hi - r.lo, target);
    if (target <= 2) return ticks;
    if (length_px * step / (r.hi - r.lo) >= extent(ticks, step)) return ticks;
  }
}

}  // namespace

double nice_step(double span, int target) {
  const double raw = std::abs(span) / std::max(target, 1);
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw * (1.0 - 1e-12)) return m * decade;
  return 10.0 * decade;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  const double step = nice_step(hi - lo, target);
  std::vector<double> ticks;
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  for (double k = k0; k <= k1; k += 1.0) ticks.push_back(k == 0.0 ? 0.0 : k * step);
  return ticks;
}

std::string format_tick(double value, double step) {
  if (std::abs(value) < std::abs(step) * 1e-6) return "0";
  char buf[64];
  const double lstep = std::floor(std::log10(std::abs(step)) + 1e-9);
  if (std::abs(step) >= 1e-4 && std::abs(value) < 1e6) {
    std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(std::max(0.0, -lstep)), value);
    return buf;
  }
  const double digits = std::floor(std::log10(std::abs(value)) + 1e-9) - lstep;
  std::snprintf(buf, sizeof buf, "%.*e", static_cast<int>(std::clamp(digits, 0.0, 6.0)), value);
  std::string s = buf;  // "1.5e-09" -> "1.5e-9", "2e+06" -> "2e6"
  const std::size_t e = s.find('e');
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, exponent.find_first_not_of("+-0"));
  return s.substr(0, e + 1) + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
}

Chart Chart::fixed(int width, int height, ChartSpec spec) {
  Chart c(std::move(spec));
  int frame_w = width / 2, frame_h = height / 2;
  for (int pass = 0; pass < 3; ++pass) {
    c.layout(frame_w, frame_h);
    frame_w = std::max(1, frame_w + width - c.width_);
    frame_h = std::max(1, frame_h + height - c.height_);
  }
  c.layout(frame_w, frame_h);
  c.height_ = height;
  return c;
}

Chart Chart::with_aspect(int width, double aspect, ChartSpec spec) {
  Chart c(std::move(spec));
  int frame_w = width / 2;
  for (int pass = 0; pass < 3; ++pass) {
    c.layout(frame_w, std::max(1, static_cast<int>(std::lround(aspect * frame_w))));
    frame_w = std::max(1, frame_w + width - c.width_);
  }
  c.layout(frame_w, std::max(1, static_cast<int>(std::lround(aspect * frame_w))));
  c.equal_scales_ = true;
  return c;
}

void Chart::layout(int frame_w, int frame_h) {
  const int s = spec_.scale, th = Canvas::text_height(s);
  x_ticks_ = fitting_ticks(
      spec_.x, frame_w, std::clamp(frame_w / (55 * s), 2, 10),
      [s](const std::vector<double>& t, double step) {
        return widest_label(t, step, s) + 4 * gap(s);
      },
      x_step_);
  y_ticks_ = fitting_ticks(
      spec_.y, frame_h, std::clamp(frame_h / (35 * s), 2, 8),
      [th, s](const std::vector<double>&, double) { return th + 4 * gap(s); }, y_step_);
  const int left = pad(s) + (spec_.y_title.empty() ? 0 : th + 3 * gap(s)) +
                   widest_label(y_ticks_, y_step_, s) + gap(s) + tick_len(s);
  const int bottom = tick_len(s) + gap(s) + th + (spec_.x_title.empty() ? 0 : 4 * gap(s) + th) +
                     pad(s) + spec_.reserve_bottom;
  const std::string last = x_ticks_.empty() ? "" : format_tick(x_ticks_.back(), x_step_);
  const int right =
      std::max(pad(s) + spec_.reserve_right, Canvas::text_width(last, s) / 2 + pad(s));
  width_ = left + frame_w + right;
  // the title one size up where it fits the width
  title_scale_ = Canvas::text_width(spec_.title, s + 1) <= width_ - 2 * pad(s) ? s + 1 : s;
  const int top =
      spec_.title.empty() ? pad(s) + th / 2 : 2 * pad(s) + Canvas::text_height(title_scale_);
  frame_ = {left, top, left + frame_w, top + frame_h};
  height_ = frame_.y1 + bottom;
}

Point Chart::to_px(double x, double y) const {
  const Range& rx = spec_.x;
  const Range& ry = spec_.y;
  const double sx = (frame_.x1 - frame_.x0) / (rx.hi - rx.lo);
  if (equal_scales_) {  // y centred in the frame, whose height is rounded to whole pixels
    return {frame_.x0 + (x - rx.lo) * sx,
            (frame_.y0 + frame_.y1) / 2.0 - (y - (ry.lo + ry.hi) / 2) * sx};
  }
  return {frame_.x0 + (x - rx.lo) * sx,
          frame_.y1 - (y - ry.lo) / (ry.hi - ry.lo) * (frame_.y1 - frame_.y0)};
}

int Chart::reserved_x() const { return width_ - spec_.reserve_right; }
int Chart::reserved_y() const { return height_ - spec_.reserve_bottom; }

void Chart::clip_to_frame(Canvas& c) const {
  c.set_clip(frame_.x0, frame_.y0, frame_.x1, frame_.y1);
}

void Chart::draw_grid(Canvas& c) const {
  clip_to_frame(c);
  const Stroke grid{grid_grey, 1.0};
  for (double t : x_ticks_) {
    const double x = snap(to_px(t, 0.0).x);
    c.line({x, double(frame_.y0)}, {x, double(frame_.y1)}, grid);
  }
  for (double t : y_ticks_) {
    const double y = snap(to_px(0.0, t).y);
    c.line({double(frame_.x0), y}, {double(frame_.x1), y}, grid);
  }
}

void Chart::draw_axes(Canvas& c) const {
  c.clear_clip();
  const int s = spec_.scale, th = Canvas::text_height(s), tl = tick_len(s);
  const Stroke line{ink, 1.0};
  const auto x0 = double(frame_.x0), x1 = double(frame_.x1);
  const auto y0 = double(frame_.y0), y1 = double(frame_.y1);
  c.stroke_rect(x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5, line);
  for (double t : x_ticks_) {
    const double x = snap(to_px(t, 0.0).x);
    c.line({x, y1}, {x, y1 + tl}, line);
    c.text({x, y1 + tl + gap(s)}, format_tick(t, x_step_), ink, s, Align::center);
  }
  for (double t : y_ticks_) {
    const double y = snap(to_px(0.0, t).y);
    c.line({x0 - tl, y}, {x0, y}, line);
    c.text({x0 - tl - gap(s), y}, format_tick(t, y_step_), ink, s, Align::end, Align::center);
  }
  if (!spec_.x_title.empty())
    c.text({(x0 + x1) / 2, y1 + tl + 5 * gap(s) + th}, spec_.x_title, ink, s, Align::center);
  if (!spec_.y_title.empty())
    c.text({double(pad(s)), (y0 + y1) / 2}, spec_.y_title, ink, s, Align::center, Align::start,
           Direction::up);
  if (!spec_.title.empty()) {  // centred over the frame, kept inside the picture
    const double half = Canvas::text_width(spec_.title, title_scale_) / 2.0;
    const double x =
        std::clamp((x0 + x1) / 2, pad(s) + half, std::max(pad(s) + half, width_ - pad(s) - half));
    c.text({x, double(pad(s))}, spec_.title, ink, title_scale_, Align::center);
  }
}

void draw_legend(Canvas& c, const Chart& chart, std::span<const LegendEntry> entries,
                 std::span<const std::vector<Point>> curves) {
  if (entries.empty()) return;
  const int s = chart.spec().scale, th = Canvas::text_height(s), row = th + 3 * gap(s);
  const int swatch = 12 * s;
  int label_w = 0;
  for (const LegendEntry& e : entries) label_w = std::max(label_w, Canvas::text_width(e.label, s));
  const double w = 2 * pad(s) + swatch + 2 * gap(s) + label_w;
  const double h = 2 * pad(s) + th + static_cast<double>(entries.size() - 1) * row;
  const Frame& f = chart.frame();
  const double in = pad(s), l = f.x0 + in, r = f.x1 - in - w, t = f.y0 + in, b = f.y1 - in - h;
  const double mx = (f.x0 + f.x1 - w) / 2, my = (f.y0 + f.y1 - h) / 2;
  const Point candidates[] = {{r, t},  {l, t},  {r, b},  {l, b},  {mx, t},
                              {mx, b}, {r, my}, {l, my}, {mx, my}};
  Point best = candidates[0];
  long best_hits = std::numeric_limits<long>::max();
  for (Point p : candidates) {
    long hits = 0;
    const auto inside = [&](Point q) {
      return q.x >= p.x - 3 && q.x <= p.x + w + 3 && q.y >= p.y - 3 && q.y <= p.y + h + 3;
    };
    for (const auto& curve : curves) {
      for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
        const Point a = curve[k], z = curve[k + 1];
        const int n = 1 + static_cast<int>(std::hypot(z.x - a.x, z.y - a.y) / 3.0);
        for (int i = 0; i < n; ++i)
          hits += inside({a.x + (z.x - a.x) * i / n, a.y + (z.y - a.y) * i / n});
      }
      if (curve.size() == 1) hits += inside(curve[0]);
    }
    if (hits < best_hits) best_hits = hits, best = p;
  }
  c.clear_clip();
  const double x = std::round(best.x), y = std::round(best.y);
  c.fill_rect(x, y, x + w, y + h, white, 0.88);
  c.stroke_rect(x + 0.5, y + 0.5, x + w - 0.5, y + h - 0.5, Stroke{{190, 190, 190}, 1.0});
  double cy = y + pad(s) + th / 2.0;
  for (const LegendEntry& e : entries) {
    const double sx = x + pad(s);
    if (e.line.width > 0.0) c.line({sx, cy}, {sx + swatch, cy}, e.line);
    if (e.marker_radius > 0.0) c.disc({sx + swatch / 2.0, cy}, e.marker_radius, e.line.color);
    c.text({sx + swatch + 2 * gap(s), cy}, e.label, ink, s, Align::start, Align::center);
    cy += row;
  }
}

namespace {
std::vector<double> colorbar_ticks(const ColorBar& bar, double length_px, int s, double& step) {
  const int th = Canvas::text_height(s);
  if (bar.vertical) {
    return fitting_ticks(
        bar.range, length_px, std::clamp(int(length_px) / (30 * s), 2, 8),
        [&](const std::vector<double>&, double) { return th + 3 * gap(s); }, step);
  }
  return fitting_ticks(
      bar.range, length_px, std::clamp(int(length_px) / (55 * s), 2, 8),
      [&](const std::vector<double>& t, double st) { return widest_label(t, st, s) + 4 * gap(s); },
      step);
}
}  // namespace

int colorbar_reserve(const ColorBar& bar, int s) {
  const int th = Canvas::text_height(s);
  const int title = bar.label.empty() ? 0 : 4 * gap(s) + th;
  if (!bar.vertical) return 2 * pad(s) + 8 * s + tick_len(s) + gap(s) + th + title;
  int widest = 0;
  for (int target = 2; target <= 8; ++target) {
    const double step = nice_step(bar.range.hi - bar.range.lo, target);
    widest =
        std::max(widest, widest_label(nice_ticks(bar.range.lo, bar.range.hi, target), step, s));
  }
  return 3 * pad(s) + 8 * s + tick_len(s) + gap(s) + widest + title;
}

void draw_colorbar(Canvas& c, const Chart& chart, const ColorBar& bar) {
  c.clear_clip();
  const int s = chart.spec().scale, th = Canvas::text_height(s), thick = 8 * s;
  const Frame& f = chart.frame();
  const Range r = bar.range;
  const Stroke line{ink, 1.0};
  const bool v = bar.vertical;
  // the bar's long side [a0, a1] and its short side [b0, b0 + thick], in pixels
  const int a0 = v ? f.y0 : f.x0, a1 = v ? f.y1 : f.x1;
  const int b0 = v ? chart.reserved_x() + 2 * pad(s) : chart.reserved_y() + pad(s);
  for (int a = a0; a < a1; ++a) {
    const double t = (a + 0.5 - a0) / (a1 - a0);
    const Rgb col = map_color(bar.map, v ? 1.0 - t : t);
    if (v)
      c.fill_rect(b0, a, b0 + thick, a + 1, col);
    else
      c.fill_rect(a, b0, a + 1, b0 + thick, col);
  }
  if (v)
    c.stroke_rect(b0 - 0.5, a0 - 0.5, b0 + thick + 0.5, a1 + 0.5, line);
  else
    c.stroke_rect(a0 - 0.5, b0 - 0.5, a1 + 0.5, b0 + thick + 0.5, line);
  double step = 1.0;
  const double tip = b0 + thick + tick_len(s), label_at = tip + gap(s);
  int widest = 0;
  for (double t : colorbar_ticks(bar, a1 - a0, s, step)) {
    const double frac = (t - r.lo) / (r.hi - r.lo);
    const double a = snap(v ? a1 - frac * (a1 - a0) : a0 + frac * (a1 - a0));
    const std::string label = format_tick(t, step);
    widest = std::max(widest, Canvas::text_width(label, s));
    if (v) {
      c.line({double(b0 + thick), a}, {tip, a}, line);
      c.text({label_at, a}, label, ink, s, Align::start, Align::center);
    } else {
      c.line({a, double(b0 + thick)}, {a, tip}, line);
      c.text({a, label_at}, label, ink, s, Align::center);
    }
  }
  if (bar.label.empty()) return;
  if (v) {
    c.text({label_at + widest + 3 * gap(s), (a0 + a1) / 2.0}, bar.label, ink, s, Align::center,
           Align::start, Direction::up);
  } else {
    c.text({(a0 + a1) / 2.0, label_at + th + 3 * gap(s)}, bar.label, ink, s, Align::center);
  }
}

}  // namespace tonerdem::plot
