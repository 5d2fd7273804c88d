#pragma once
// The chart layer under core/plot/charts.hpp: "nice" ticks, a Chart (the layout of a plot frame
// with its ticks, tick labels, axis titles and title, and the data-to-pixel mapping), a legend
// that places itself where it hides the least data, and colour bars.
#include <span>
#include <string>
#include <vector>

#include "core/plot/canvas.hpp"
#include "core/plot/colormap.hpp"

namespace tonerdem::plot {

struct Range {
  double lo = 0.0, hi = 1.0;
};

/// The smallest step of the form {1, 2, 5} x 10^k with span / step <= target (target >= 1).
double nice_step(double span, int target = 5);
/// The multiples of nice_step(hi - lo, target) within [lo, hi] (to 1e-9 of a step); none for
/// a range that is not finite.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);
/// A tick label: fixed notation with as many decimals as the step needs ("0.0014", "20"), or
/// "1.5e-9" style when the step is below 1e-4 or the value reaches 1e6.
std::string format_tick(double value, double step);

/// The plot frame in pixels: [x0, x1) x [y0, y1).
struct Frame {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct ChartSpec {
  std::string title, x_title, y_title;
  Range x, y;
  int scale = 2;           ///< text scale (font pixels per glyph pixel)
  int reserve_right = 0;   ///< pixels kept free right of the frame (a colour bar)
  int reserve_bottom = 0;  ///< pixels kept free below the x-axis title (a colour bar)
};

class Chart {
 public:
  /// A chart filling a canvas of the given size.
  static Chart fixed(int width, int height, ChartSpec spec);
  /// A chart `width` pixels wide whose frame has height/width = aspect, with equal scales on
  /// both axes (the y range centred in the frame, within half a pixel); the height follows.
  static Chart with_aspect(int width, double aspect, ChartSpec spec);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] const Frame& frame() const { return frame_; }
  [[nodiscard]] const ChartSpec& spec() const { return spec_; }
  [[nodiscard]] Point to_px(double x, double y) const;
  /// Where the space of spec().reserve_right begins (x) and of reserve_bottom (y).
  [[nodiscard]] int reserved_x() const;
  [[nodiscard]] int reserved_y() const;

  /// Light grid lines at the ticks.
  void draw_grid(Canvas& c) const;
  /// Limits drawing on c to the frame.
  void clip_to_frame(Canvas& c) const;
  /// Frame, ticks, tick labels, axis titles and title (clears the clip first).
  void draw_axes(Canvas& c) const;

 private:
  explicit Chart(ChartSpec spec) : spec_(std::move(spec)) {}
  void layout(int frame_w, int frame_h);

  ChartSpec spec_;
  int width_ = 0, height_ = 0;
  Frame frame_;
  std::vector<double> x_ticks_, y_ticks_;
  double x_step_ = 1.0, y_step_ = 1.0;
  int title_scale_ = 1;
  bool equal_scales_ = false;
};

struct LegendEntry {
  std::string label;
  Stroke line;                 ///< the sample line (width 0: none)
  double marker_radius = 0.0;  ///< a disc in line.color on the sample (0: none)
};

/// Draws the legend inside the chart's frame, at the corner, edge middle or centre (top right
/// first) where it covers the fewest points of `curves` (pixel polylines, sampled along them).
void draw_legend(Canvas& c, const Chart& chart, std::span<const LegendEntry> entries,
                 std::span<const std::vector<Point>> curves);

struct ColorBar {
  ColorMap map = ColorMap::viridis;
  Range range;
  std::string label;
  bool vertical = true;  ///< right of the frame; false: below the x-axis title
};

/// The pixels a colour bar needs beside (vertical) or below the chart at this text scale.
int colorbar_reserve(const ColorBar& bar, int scale);
/// Draws the bar in the space reserved for it (spec().reserve_right or reserve_bottom).
void draw_colorbar(Canvas& c, const Chart& chart, const ColorBar& bar);

}  // namespace tonerdem::plot
