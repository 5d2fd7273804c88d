#include "core/plot/canvas.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "core/io/hdf5_file.hpp"
#include "core/plot/font.hpp"

namespace tonerdem::plot {

namespace detail {
/// Per-pixel coverage in [0, 1] over a box of the canvas (already clipped).
struct Mask {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::vector<float> coverage;
  [[nodiscard]] bool empty() const { return x1 <= x0 || y1 <= y0; }
  float& at(int x, int y) {
    return coverage[static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(x1 - x0) +
                    static_cast<std::size_t>(x - x0)];
  }
};
}  // namespace detail

using detail::Mask;

namespace {

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

/// Distance from p to the segment ab.
double segment_distance(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? clamp01(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// Visits every pixel of the mask within the box [x0, x1] x [y0, y1] with its centre.
template <class F>
void for_pixels(Mask& m, double x0, double y0, double x1, double y1, F&& f) {
  const int i0 = std::max(m.x0, static_cast<int>(std::floor(x0)));
  const int i1 = std::min(m.x1, static_cast<int>(std::ceil(x1)));
  const int j0 = std::max(m.y0, static_cast<int>(std::floor(y0)));
  const int j1 = std::min(m.y1, static_cast<int>(std::ceil(y1)));
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) f(m.at(i, j), Point{i + 0.5, j + 0.5});
}

void paint_segment(Mask& m, Point a, Point b, double width) {
  const double h = std::max(width, 1.0) / 2.0 + 0.5;
  for_pixels(m, std::min(a.x, b.x) - h, std::min(a.y, b.y) - h, std::max(a.x, b.x) + h,
             std::max(a.y, b.y) + h, [&](float& c, Point p) {
               c = std::max(c, static_cast<float>(clamp01(h - segment_distance(p, a, b))));
             });
}

/// The "on" pieces of a dashed polyline.
std::vector<std::vector<Point>> dash_pieces(std::span<const Point> pts, double dash, double gap) {
  std::vector<std::vector<Point>> pieces(1);
  bool on = true;
  double left = dash;  // length left in the current dash or gap
  pieces.back().push_back(pts.front());
  for (std::size_t k = 1; k < pts.size(); ++k) {
    Point a = pts[k - 1];
    const Point b = pts[k];
    double seg = std::hypot(b.x - a.x, b.y - a.y);
    while (seg > left) {
      const double t = left / seg;
      a = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      seg -= left;
      if (on) pieces.back().push_back(a);
      on = !on;
      left = on ? dash : gap;
      if (on) pieces.push_back({a});
    }
    left -= seg;
    if (on) pieces.back().push_back(b);
  }
  return pieces;
}

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  std::snprintf(static_cast<char*>(png_get_error_ptr(png)), 256, "%s", message);
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp, so this function holds no object with a destructor.
bool encode_png(std::FILE* file, int width, int height, png_bytep* rows, char (&error)[256]) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(error, sizeof error, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), clip_x1_(width), clip_y1_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("canvas size must be positive");
  rgb_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t k = 0; k < rgb_.size(); k += 3) {
    rgb_[k] = background.r;
    rgb_[k + 1] = background.g;
    rgb_[k + 2] = background.b;
  }
}

void Canvas::set_clip(int x0, int y0, int x1, int y1) {
  clip_x0_ = std::clamp(x0, 0, width_);
  clip_y0_ = std::clamp(y0, 0, height_);
  clip_x1_ = std::clamp(x1, clip_x0_, width_);
  clip_y1_ = std::clamp(y1, clip_y0_, height_);
}

void Canvas::clear_clip() { set_clip(0, 0, width_, height_); }

void Canvas::paint(int x, int y, Rgb color, double alpha) {
  if (x < clip_x0_ || y < clip_y0_ || x >= clip_x1_ || y >= clip_y1_ || alpha <= 0.0) return;
  const double a = std::min(alpha, 1.0);
  std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                           static_cast<std::size_t>(x)) *
                          3];
  const auto mix = [a](std::uint8_t old, std::uint8_t c) {
    return static_cast<std::uint8_t>(std::lround(old + a * (c - old)));
  };
  p[0] = mix(p[0], color.r);
  p[1] = mix(p[1], color.g);
  p[2] = mix(p[2], color.b);
}

Mask Canvas::mask_around(double x0, double y0, double x1, double y1) const {
  Mask m;
  m.x0 = std::max(clip_x0_, static_cast<int>(std::floor(std::max(x0, -1.0))));
  m.y0 = std::max(clip_y0_, static_cast<int>(std::floor(std::max(y0, -1.0))));
  m.x1 = std::min(clip_x1_, static_cast<int>(std::ceil(std::min(x1, width_ + 1.0))));
  m.y1 = std::min(clip_y1_, static_cast<int>(std::ceil(std::min(y1, height_ + 1.0))));
  if (!m.empty()) m.coverage.assign(static_cast<std::size_t>(m.x1 - m.x0) * (m.y1 - m.y0), 0.0f);
  return m;
}

void Canvas::composite(const Mask& m, Rgb color, double alpha) {
  for (int j = m.y0; j < m.y1; ++j)
    for (int i = m.x0; i < m.x1; ++i)
      paint(i, j, color,
            alpha * m.coverage[static_cast<std::size_t>(j - m.y0) * (m.x1 - m.x0) + (i - m.x0)]);
}

void Canvas::fill_rect(double x0, double y0, double x1, double y1, Rgb color, double alpha) {
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  Mask m = mask_around(x0, y0, x1, y1);
  if (m.empty()) return;
  for_pixels(m, x0, y0, x1, y1, [&](float& c, Point p) {
    const double cx = std::min(x1, p.x + 0.5) - std::max(x0, p.x - 0.5);
    const double cy = std::min(y1, p.y + 0.5) - std::max(y0, p.y - 0.5);
    c = static_cast<float>(clamp01(cx) * clamp01(cy));
  });
  composite(m, color, alpha);
}

void Canvas::stroke_rect(double x0, double y0, double x1, double y1, const Stroke& stroke) {
  const Point corners[] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
  polyline(corners, stroke);
}

void Canvas::line(Point a, Point b, const Stroke& stroke) {
  const Point pts[] = {a, b};
  polyline(pts, stroke);
}

void Canvas::polyline(std::span<const Point> points, const Stroke& stroke) {
  if (points.size() < 2) return;
  const double h = std::max(stroke.width, 1.0) / 2.0 + 1.0;
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (Point p : points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  Mask m = mask_around(x0 - h, y0 - h, x1 + h, y1 + h);
  if (m.empty()) return;
  const auto paint_piece = [&](std::span<const Point> piece) {
    for (std::size_t k = 1; k < piece.size(); ++k)
      paint_segment(m, piece[k - 1], piece[k], stroke.width);
  };
  if (stroke.dash > 0.0) {
    for (const auto& piece : dash_pieces(points, stroke.dash, std::max(stroke.gap, 0.0)))
      paint_piece(piece);
  } else {
    paint_piece(points);
  }
  composite(m, stroke.color, stroke.alpha);
}

void Canvas::disc(Point centre, double radius, Rgb color, double alpha) {
  const double h = radius + 0.5;
  Mask m = mask_around(centre.x - h, centre.y - h, centre.x + h, centre.y + h);
  if (m.empty()) return;
  for_pixels(m, centre.x - h, centre.y - h, centre.x + h, centre.y + h, [&](float& c, Point p) {
    c = static_cast<float>(clamp01(h - std::hypot(p.x - centre.x, p.y - centre.y)));
  });
  composite(m, color, alpha);
}

void Canvas::ring(Point centre, double radius, const Stroke& stroke) {
  const double w = std::max(stroke.width, 1.0) / 2.0 + 0.5, h = radius + w;
  Mask m = mask_around(centre.x - h, centre.y - h, centre.x + h, centre.y + h);
  if (m.empty()) return;
  for_pixels(m, centre.x - h, centre.y - h, centre.x + h, centre.y + h, [&](float& c, Point p) {
    c = static_cast<float>(
        clamp01(w - std::abs(std::hypot(p.x - centre.x, p.y - centre.y) - radius)));
  });
  composite(m, stroke.color, stroke.alpha);
}

void Canvas::error_bar(double x, double y_lo, double y_hi, double cap, const Stroke& stroke) {
  line({x, y_lo}, {x, y_hi}, stroke);
  line({x - cap, y_lo}, {x + cap, y_lo}, stroke);
  line({x - cap, y_hi}, {x + cap, y_hi}, stroke);
}

int Canvas::text_width(std::string_view utf8, int scale) {
  const auto n = static_cast<int>(font::decode_utf8(utf8).size());
  return n == 0 ? 0 : (n * font::advance - (font::advance - font::glyph_width)) * scale;
}

int Canvas::text_height(int scale) { return font::cap_height * scale; }

void Canvas::text(Point anchor, std::string_view utf8, Rgb color, int scale, Align h, Align v,
                  Direction dir) {
  const auto offset = [](Align a, int length) {
    return a == Align::start ? 0.0 : a == Align::center ? -length / 2.0 : -double(length);
  };
  // (u, v): along the reading direction and across it (towards the glyphs' bottom)
  const double du = offset(h, text_width(utf8, scale)), dv = offset(v, text_height(scale));
  const bool up = dir == Direction::up;
  const auto ox = static_cast<int>(std::lround(anchor.x + (up ? dv : du)));
  const auto oy = static_cast<int>(std::lround(anchor.y + (up ? -du : dv)));
  int pen = 0;
  for (char32_t code : font::decode_utf8(utf8)) {
    const font::Glyph& g = font::glyph(code);
    for (int row = 0; row < font::glyph_rows; ++row) {
      for (int col = 0; col < font::glyph_width; ++col) {
        if (((g[static_cast<std::size_t>(row)] >> (font::glyph_width - 1 - col)) & 1u) == 0)
          continue;
        const int u = (pen + col) * scale, w = row * scale;
        for (int a = 0; a < scale; ++a)
          for (int b = 0; b < scale; ++b)
            paint(up ? ox + w + b : ox + u + a, up ? oy - u - a - 1 : oy + w + b, color, 1.0);
      }
    }
    pen += font::advance;
  }
}

void Canvas::write_png(const std::string& path) const {
  const std::string partial = path + ".partial";
  const auto fail = [&](const std::string& why) {
    std::remove(partial.c_str());
    return std::runtime_error("cannot write PNG '" + path + "': " + why);
  };
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("cannot write PNG '" + path +
                             "': " + std::error_code(errno, std::generic_category()).message());
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height_));
  for (std::size_t j = 0; j < rows.size(); ++j)
    rows[j] = const_cast<png_bytep>(&rgb_[j * static_cast<std::size_t>(width_) * 3]);
  char error[256] = "";
  const bool encoded = encode_png(file, width_, height_, rows.data(), error);
  const bool closed = std::fclose(file) == 0;
  if (!encoded) throw fail(error);
  if (!closed) throw fail("cannot close '" + partial + "'");
  try {
    io::durable_rename(partial, path);
  } catch (const std::runtime_error& e) {
    throw fail(e.what());
  }
}

}  // namespace tonerdem::plot
