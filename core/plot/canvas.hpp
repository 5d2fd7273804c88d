#pragma once
// An RGB raster canvas for tonerdem's pictures: anti-aliased lines, polylines, discs and rings
// (coverage from the exact distance to the shape, so any width and any radius, even a roller's
// 10 mm seen through a 100 µm window), rectangles with exact box coverage, dashed lines, error
// bars, and text in the embedded bitmap font (core/plot/font.hpp) at integer scales.
//
// Coordinates are pixels, x to the right and y downwards; pixel (i, j) covers [i, i+1) x [j, j+1),
// so its centre is (i + 0.5, j + 0.5). Every primitive blends with the given opacity and is
// limited to the clip rectangle (the whole canvas unless set_clip).
//
// write_png writes 8-bit RGB through libpng to `path + ".partial"` and renames it to `path`
// (io::durable_rename), so a file under the final name is always complete; any failure throws
// std::runtime_error naming the path and leaves no file under either name.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tonerdem::plot {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

inline constexpr Rgb white{255, 255, 255};
inline constexpr Rgb black{0, 0, 0};

struct Point {
  double x = 0.0, y = 0.0;
};

/// How a line is drawn: width in pixels (at least 1), opacity, and an optional dash pattern
/// (dash > 0: `dash` pixels on, `gap` off, measured along the line).
struct Stroke {
  Rgb color = black;
  double width = 1.0;
  double alpha = 1.0;
  double dash = 0.0;
  double gap = 0.0;
};

namespace detail {
struct Mask;
}  // namespace detail

enum class Align { start, center, end };

/// Text direction: `right` reads left to right; `up` is turned 90° anticlockwise (a y-axis title).
enum class Direction { right, up };

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = white);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

  /// Blends one pixel with `color` at opacity `alpha` (clamped to 1); outside the clip: nothing.
  void paint(int x, int y, Rgb color, double alpha = 1.0);
  /// Limits drawing to the pixels [x0, x1) x [y0, y1) (intersected with the canvas).
  void set_clip(int x0, int y0, int x1, int y1);
  void clear_clip();

  void fill_rect(double x0, double y0, double x1, double y1, Rgb color, double alpha = 1.0);
  /// The outline of a rectangle, the stroke centred on its edges.
  void stroke_rect(double x0, double y0, double x1, double y1, const Stroke& stroke);
  void line(Point a, Point b, const Stroke& stroke);
  /// Joined segments; overlapping parts are painted once (a faint curve has no dark joints).
  void polyline(std::span<const Point> points, const Stroke& stroke);
  void disc(Point centre, double radius, Rgb color, double alpha = 1.0);
  /// A circle of the given radius, the stroke centred on it.
  void ring(Point centre, double radius, const Stroke& stroke);
  /// A vertical bar from y_lo to y_hi at x with caps of half-width `cap`.
  void error_bar(double x, double y_lo, double y_hi, double cap, const Stroke& stroke);

  /// UTF-8 text at `scale` pixels per font pixel. `h` aligns the run's length and `v` the capital
  /// height to `anchor` (start = left/top, in reading direction); descenders hang below.
  void text(Point anchor, std::string_view utf8, Rgb color, int scale, Align h = Align::start,
            Align v = Align::start, Direction dir = Direction::right);
  /// Length of a text run in pixels along its reading direction.
  [[nodiscard]] static int text_width(std::string_view utf8, int scale);
  /// Capital height in pixels.
  [[nodiscard]] static int text_height(int scale);

  void write_png(const std::string& path) const;

 private:
  void composite(const detail::Mask& mask, Rgb color, double alpha);
  [[nodiscard]] detail::Mask mask_around(double x0, double y0, double x1, double y1) const;

  int width_, height_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_, clip_y1_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace tonerdem::plot
