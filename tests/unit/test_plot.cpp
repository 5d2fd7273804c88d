// The plot layer: PNGs written and read back with libpng, nice ticks, colour maps, atomic writes.
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>
#include "support/temp_dir.hpp"

#include "core/errors.hpp"
#include "core/plot/axes.hpp"
#include "core/plot/canvas.hpp"
#include "core/plot/charts.hpp"
#include "core/plot/colormap.hpp"

namespace fs = std::filesystem;
using namespace tonerdem::plot;

namespace {

using TempDir = tonerdem::testing::TempDir;

// A PNG read back with libpng's simplified API, as 8-bit RGB.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  [[nodiscard]] Rgb at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return {1, 2, 3};  // outside: no colour used
    const auto k = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                   3;
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
  [[nodiscard]] bool dark(int x, int y) const {
    const Rgb c = at(x, y);
    return c.r + c.g + c.b < 3 * 100;
  }
};

Image read_png(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&img, path.c_str()) != 0);
  img.format = PNG_FORMAT_RGB;
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  REQUIRE(png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr) != 0);
  return out;
}

// The pixels of exactly one colour: count, centroid and bounding box.
struct Blob {
  long count = 0;
  double cx = 0.0, cy = 0.0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

// Only pixels left of x_end count (so a colour bar on the right can be left out).
Blob find_color(const Image& im, Rgb color, int x_end = 1 << 30) {
  Blob b;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < std::min(im.width, x_end); ++x) {
      if (!(im.at(x, y) == color)) continue;
      ++b.count, b.cx += x, b.cy += y;
      b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
    }
  }
  if (b.count > 0) b.cx /= double(b.count), b.cy /= double(b.count);
  return b;
}

bool any_dark(const Image& im, int x0, int y0, int x1, int y1) {
  for (int y = std::max(y0, 0); y < std::min(y1, im.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, im.width); ++x)
      if (im.dark(x, y)) return true;
  return false;
}

// One sphere at (-40, 100) um in a 200 x 200 um window between two rollers.
ParticleFigure nip_figure() {
  ParticleFigure f;
  f.x = {-40e-6};
  f.y = {100e-6};
  f.radius = {6e-6};
  f.value = {0.25};
  f.value_min = 0.0;
  f.value_max = 1.0;
  f.value_label = "charge (fC)";
  f.imaging_roller = {0.0, -10e-3, 10e-3};  // surface at y = 0
  f.drum = {0.0, 200e-6 + 15e-3, 15e-3};    // surface at y = 200 um
  f.x_min = -100e-6, f.x_max = 100e-6, f.y_min = -20e-6, f.y_max = 220e-6;
  f.width = 900;
  return f;
}

}  // namespace

namespace Catch {
template <>
struct StringMaker<Rgb> {
  static std::string convert(const Rgb& c) {
    return "rgb(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) +
           ")";
  }
};
}  // namespace Catch

TEST_CASE("nice ticks are 1-2-5 steps inside the range", "[plot]") {
  CHECK(nice_ticks(0.0, 37.0) == std::vector<double>{0.0, 10.0, 20.0, 30.0});
  const std::vector<double> t = nice_ticks(0.0013, 0.0021);
  REQUIRE(t.size() == 4);
  CHECK(t.front() == Approx(0.0014));
  CHECK(t.back() == Approx(0.0020));
  for (std::size_t k = 1; k < t.size(); ++k) CHECK(t[k] - t[k - 1] == Approx(2e-4));
  CHECK(nice_step(0.0008, 5) == Approx(2e-4));
  CHECK(nice_step(100.0, 5) == Approx(20.0));
  CHECK(nice_step(50.0, 10) == Approx(5.0));
  const std::vector<double> sym = nice_ticks(-5.3e-8, 5.3e-8);
  CHECK(std::count(sym.begin(), sym.end(), 0.0) == 1);  // zero is exactly zero
  CHECK(format_tick(0.0014, 2e-4) == "0.0014");
  CHECK(format_tick(20.0, 10.0) == "20");
  CHECK(format_tick(-0.5, 0.5) == "-0.5");
  CHECK(format_tick(-1.5e-9, 5e-10) == "-1.5e-9");
  CHECK(format_tick(2e6, 1e6) == "2e6");
  CHECK(format_tick(1e-17, 0.1) == "0");
}

TEST_CASE("colour maps: endpoints, white centre, clamping, names", "[plot]") {
  CHECK(map_color(ColorMap::viridis, 0.0) == Rgb{68, 1, 84});
  CHECK(map_color(ColorMap::viridis, 1.0) == Rgb{253, 231, 37});
  CHECK(map_color(ColorMap::viridis, -3.0) == Rgb{68, 1, 84});
  CHECK(map_color(ColorMap::diverging, 0.0) == Rgb{33, 102, 172});
  CHECK(map_color(ColorMap::diverging, 0.5) == white);
  CHECK(map_color(ColorMap::diverging, 1.0) == Rgb{178, 24, 43});
  CHECK(map_color(ColorMap::diverging, 7.0) == Rgb{178, 24, 43});
  CHECK(color_map_named("viridis") == ColorMap::viridis);
  CHECK(color_map_named("diverging") == ColorMap::diverging);
  CHECK_THROWS_AS(color_map_named("jet"), tonerdem::InputError);
}

TEST_CASE("canvas primitives survive a PNG round trip", "[plot]") {
  TempDir dir;
  Canvas c(200, 120);
  c.fill_rect(10, 10, 30, 30, Rgb{200, 10, 10});
  c.disc({100, 60}, 12.0, Rgb{10, 200, 10});
  c.line({5, 100}, {195, 103}, Stroke{black, 1.0});
  c.line({5, 112}, {195, 112}, Stroke{black, 2.0, 1.0, 10.0, 10.0});
  c.text({140, 10}, "Hg", black, 2);
  const std::string path = dir.file("canvas.png");
  c.write_png(path);
  const Image im = read_png(path);
  REQUIRE(im.width == 200);
  REQUIRE(im.height == 120);
  CHECK(im.at(20, 20) == Rgb{200, 10, 10});
  CHECK(im.at(100, 60) == Rgb{10, 200, 10});
  CHECK(im.at(100, 60 - 14) == white);  // just outside the disc
  CHECK(im.at(180, 40) == white);
  // anti-aliased: the slanted line has pixels between ink and paper
  bool grey = false;
  for (int y = 95; y < 108; ++y) {
    const Rgb p = im.at(70, y);  // the line's centre is at y = 101.03 there
    grey = grey || (p.r > 20 && p.r < 235);
  }
  CHECK(grey);
  // dashed: ink on the dashes, paper in the gaps (dash 10 on, 10 off from x = 5)
  CHECK(im.dark(10, 112));
  CHECK(im.at(20, 112) == white);
  CHECK(im.dark(30, 112));
  // text: ink inside its box (capital height 14, descender 4), none around it
  const int w = Canvas::text_width("Hg", 2);
  CHECK(w == 22);
  CHECK(any_dark(im, 140, 10, 140 + w, 10 + 14));
  CHECK(any_dark(im, 140, 24, 140 + w, 28));  // the g's descender
  CHECK_FALSE(any_dark(im, 130, 0, 175, 10));
  CHECK_FALSE(any_dark(im, 140 + w, 0, 175, 40));
}

TEST_CASE("PNG writes are atomic", "[plot]") {
  TempDir dir;
  Canvas c(10, 10);
  SECTION("a missing directory: throws naming the path, creates nothing") {
    const std::string path = dir.file("no/such/dir/out.png");
    try {
      c.write_png(path);
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
    CHECK_FALSE(fs::exists(dir.path / "no"));
    CHECK(fs::is_empty(dir.path));
  }
  SECTION("the final name taken by a directory: throws, no partial file left") {
    fs::create_directory(dir.path / "taken.png");
    CHECK_THROWS_AS(c.write_png(dir.file("taken.png")), std::runtime_error);
    CHECK_FALSE(fs::exists(dir.path / "taken.png.partial"));
    CHECK(fs::is_directory(dir.path / "taken.png"));
  }
  SECTION("success replaces an old file and leaves no partial file") {
    Canvas(20, 5).write_png(dir.file("a.png"));
    c.write_png(dir.file("a.png"));
    CHECK(read_png(dir.file("a.png")).width == 10);
    CHECK_FALSE(fs::exists(dir.path / "a.png.partial"));
  }
}

TEST_CASE("particle snapshot: disc colour, aspect, white background, clipped rollers", "[plot]") {
  TempDir dir;
  ParticleFigure f = nip_figure();
  const std::string path = dir.file("nip.png");
  plot_particles(path, f);
  const Image im = read_png(path);
  CHECK(im.width == 900);
  const Blob disc = find_color(im, map_color(ColorMap::viridis, 0.25), im.width / 2);
  REQUIRE(disc.count > 50);
  const int cx = static_cast<int>(std::lround(disc.cx)),
            cy = static_cast<int>(std::lround(disc.cy));
  CHECK(im.at(cx, cy) == map_color(ColorMap::viridis, 0.25));  // the centre pixel
  const int dx = disc.x1 - disc.x0, dy = disc.y1 - disc.y0;
  CHECK(std::abs(dx - dy) <= 1);  // round: the window's aspect ratio is kept
  const double px_per_um = (dx + 1) / 12.0;
  const auto px = [&](double x_um, double y_um) {
    return std::pair{static_cast<int>(std::lround(cx + (x_um + 40.0) * px_per_um)),
                     static_cast<int>(std::lround(cy - (y_um - 100.0) * px_per_um))};
  };
  const auto [ax, ay] = px(30.0, 60.0);  // empty nip, far from the particle
  CHECK(im.at(ax, ay) == white);
  const auto [dx_, dy_] = px(70.0, 212.0);  // inside the drum, inside the window, off its label
  CHECK(im.at(dx_, dy_) == Rgb{226, 226, 226});
  const auto [ix, iy] = px(70.0, -12.0);  // inside the imaging roller
  CHECK(im.at(ix, iy) == Rgb{226, 226, 226});
  const auto [ox, oy] = px(0.0, 226.0);  // inside the drum's circle but above the window: clipped
  REQUIRE(oy >= 0);
  CHECK(im.at(ox, oy) == white);
  // a taller window gives a taller picture of the same width
  f.y_max = 420e-6;
  plot_particles(dir.file("tall.png"), f);
  const Image tall = read_png(dir.file("tall.png"));
  CHECK(tall.width == 900);
  CHECK(tall.height > im.height + 100);
  // bad input: InputError before anything is written
  f.value.push_back(1.0);
  CHECK_THROWS_AS(plot_particles(dir.file("bad.png"), f), tonerdem::InputError);
  f.value.pop_back();
  f.colormap = "rainbow";
  CHECK_THROWS_AS(plot_particles(dir.file("bad.png"), f), tonerdem::InputError);
  CHECK_FALSE(fs::exists(dir.path / "bad.png"));
}

TEST_CASE("field map: diverging endpoints on either side, zero contour", "[plot]") {
  TempDir dir;
  FieldFigure f;
  f.nx = 4, f.ny = 3;
  f.values = {-2, -2, 2, 2, -2, -2, 2, 2, -2, -2, 2, 2};  // negative left, positive right
  f.x_min = 0.0, f.x_max = 300e-6, f.y_min = 0.0, f.y_max = 150e-6;
  f.value_label = "F (N)";
  f.zero_contour = true;
  f.width = 800;
  plot_field(dir.file("field.png"), f);
  const Image im = read_png(dir.file("field.png"));
  CHECK(im.width == 800);
  const Blob blue = find_color(im, map_color(ColorMap::diverging, 0.0));
  const Blob red = find_color(im, map_color(ColorMap::diverging, 1.0));
  REQUIRE(blue.count > 1000);
  REQUIRE(red.count > 1000);
  CHECK(blue.cx < red.cx);
  // the zero contour: a dark line between the blue and the red part of the frame's middle row
  const int y = (blue.y0 + blue.y1) / 2;
  int x = 0;
  while (x < im.width && !(im.at(x, y) == map_color(ColorMap::diverging, 0.0))) ++x;
  while (x < im.width && im.at(x, y) == map_color(ColorMap::diverging, 0.0)) ++x;
  const int blue_end = x;
  while (x < im.width && !(im.at(x, y) == map_color(ColorMap::diverging, 1.0))) ++x;
  REQUIRE(x < im.width);
  CHECK(x - blue_end > 50);
  CHECK(any_dark(im, blue_end, y, x, y + 1));
  f.values.pop_back();
  CHECK_THROWS_AS(plot_field(dir.file("bad.png"), f), tonerdem::InputError);
}

TEST_CASE("series and coverage charts: size, title text, colours of the series", "[plot]") {
  TempDir dir;
  SeriesFigure s;
  s.x_label = "voltage (V)";
  s.y_label = "sharpness (µm)";
  s.series = {{"front", {20, 30, 40}, {30, 25, 21}, {2, 2, 3}, true, true}};
  plot_series(dir.file("plain.png"), s);
  s.title = "SHARPNESS";
  plot_series(dir.file("titled.png"), s);
  const Image plain = read_png(dir.file("plain.png")), titled = read_png(dir.file("titled.png"));
  CHECK(titled.width == 1000);
  CHECK(titled.height == 650);
  CHECK(any_dark(titled, 400, 0, 600, 30));  // the title's ink above the frame
  CHECK_FALSE(any_dark(plain, 400, 0, 600, 12));
  CHECK(find_color(titled, Rgb{31, 119, 180}).count > 100);  // the first series' colour

  CoverageFigure c;
  for (int k = 0; k <= 100; ++k) {
    const double x = 5.0 * k;
    c.x_um.push_back(x);
    c.front_fit.push_back(100 / (1 + std::exp(-(x - 150) / 8)));
    c.back_fit.push_back(100 / (1 + std::exp((x - 350) / 5)));
    c.coverage.push_back(std::min(c.front_fit.back(), c.back_fit.back()));
  }
  c.front_x10 = 150 - 8 * std::log(9.0), c.front_x90 = 150 + 8 * std::log(9.0);
  c.back_x10 = 350 + 5 * std::log(9.0), c.back_x90 = 350 - 5 * std::log(9.0);
  c.front_sharpness = 16 * std::log(9.0), c.back_sharpness = 10 * std::log(9.0);
  c.members = {c.coverage, c.coverage};
  plot_coverage(dir.file("coverage.png"), c);
  const Image cov = read_png(dir.file("coverage.png"));
  CHECK(cov.width == 1200);
  CHECK(cov.height == 750);
  const Blob front = find_color(cov, Rgb{31, 119, 180}), back = find_color(cov, Rgb{214, 39, 40});
  REQUIRE(front.count > 100);
  REQUIRE(back.count > 100);
  CHECK(front.x0 < back.x0);  // the front edge's fit on the left
  c.front_fit.pop_back();
  CHECK_THROWS_AS(plot_coverage(dir.file("bad.png"), c), tonerdem::InputError);
}
