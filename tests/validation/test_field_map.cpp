// Field maps: bicubic fields reproduced to round-off, accuracy and convergence order against the
// analytic magnet-block field of a magnetic knife, C1 continuity, the gradient as the exact
// derivative of the interpolant, the outside behaviour, and the HDF5 / CSV formats with every
// kind of malformed input. Run with -s for the measured figures (docs/physics-magnetic.md §1).
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>
#include "support/temp_dir.hpp"

#include "core/errors.hpp"
#include "core/field_map_io.hpp"
#include "core/io/hdf5_file.hpp"
#include "kernels/magnetic/field_map.hpp"
#include "kernels/magnetic/magnet_blocks.hpp"

using namespace tonerdem::kernels::magnetic;
using Catch::Contains;

namespace {

/// A magnetic knife: a tall NdFeB-like block magnetized upwards (B_r = 1.13 T) between two
/// flanking blocks magnetized towards it (0.88 T), all with their top faces at y = 0.
std::vector<MagnetBlock> knife() {
  return {{{0.0, -3e-3}, 1e-3, 3e-3, 0.0, {0.0, 9e5}},
          {{-2.25e-3, -3e-3}, 1.25e-3, 3e-3, 0.0, {7e5, 0.0}},
          {{2.25e-3, -3e-3}, 1.25e-3, 3e-3, 0.0, {-7e5, 0.0}}};
}

/// The knife's field on a grid of spacing h over x in [-5, 5] mm, y in [0.5, 3.5] mm (the map
/// region above the knife, >= 0.5 mm from it).
FieldMap knife_map(double h) {
  const auto blocks = knife();
  const auto nodes = [h](double length) {
    return static_cast<std::size_t>(std::lround(length / h)) + 1;
  };
  const FieldMapGrid grid{-5e-3, 0.5e-3, h, h, nodes(10e-3), nodes(3e-3)};
  return tabulate_field_map(grid, [&](Vec2 p) { return magnet_field(blocks, p).b; });
}

double norm(const FieldGradient& g) {
  return std::sqrt(g.xx * g.xx + g.xy * g.xy + g.yx * g.yx + g.yy * g.yy);
}
double diff(const FieldGradient& a, const FieldGradient& b) {
  return norm({a.xx - b.xx, a.xy - b.xy, a.yx - b.yx, a.yy - b.yy, 0.0});
}
double diff(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::vector<Vec2> random_points(const FieldMapGrid& g, int n, double y_min) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(g.x0, g.x0 + static_cast<double>(g.nx - 1) * g.hx);
  std::uniform_real_distribution<double> uy(y_min, g.y0 + static_cast<double>(g.ny - 1) * g.hy);
  std::vector<Vec2> pts(static_cast<std::size_t>(n));
  for (Vec2& p : pts) p = {ux(rng), uy(rng)};
  return pts;
}

struct Errors {
  double b = 0.0, grad = 0.0;
};

/// Largest error of the map against the analytic field, relative to the local scale: the largest
/// |B| (resp. Frobenius |grad B|) of the analytic field over the 4 x 4 nodes around the point.
/// Points: 3000 random ones, or (`snapped`) the position (0.2, 0.7) spacings into the cell of each
/// node of a fixed 0.25 mm lattice over the map, so that the points converge as h shrinks.
Errors knife_errors(double h, bool snapped) {
  const auto blocks = knife();
  const FieldMap map = knife_map(h);
  const FieldMapGrid& g = map.grid();
  Errors e;
  std::vector<Vec2> points = random_points(g, 3000, g.y0);
  if (snapped) {
    points.clear();
    for (int k = 0; k <= 40; ++k) {
      for (int l = 0; l <= 12; ++l) points.push_back({-5e-3 + 0.25e-3 * k, 0.5e-3 + 0.25e-3 * l});
    }
  }
  for (Vec2 p : points) {
    const auto i = std::min(static_cast<long>((p.x - g.x0) / h), static_cast<long>(g.nx) - 2);
    const auto j = std::min(static_cast<long>((p.y - g.y0) / h), static_cast<long>(g.ny) - 2);
    if (snapped) {
      p = {g.x0 + (static_cast<double>(i) + 0.2) * h, g.y0 + (static_cast<double>(j) + 0.7) * h};
    }
    double scale_b = 0.0, scale_g = 0.0;
    for (long jj = std::max(0L, j - 1); jj <= std::min(static_cast<long>(g.ny) - 1, j + 2); ++jj) {
      for (long ii = std::max(0L, i - 1); ii <= std::min(static_cast<long>(g.nx) - 1, i + 2);
           ++ii) {
        const auto q = magnet_field(
            blocks, {g.x0 + static_cast<double>(ii) * h, g.y0 + static_cast<double>(jj) * h});
        scale_b = std::max(scale_b, std::hypot(q.b.x, q.b.y));
        scale_g = std::max(scale_g, norm(q.grad));
      }
    }
    const FieldSample s = map.sample(p.x, p.y);
    const MagnetFieldSample exact = magnet_field(blocks, p);
    REQUIRE(s.inside);
    e.b = std::max(e.b, diff(s.b, exact.b) / scale_b);
    e.grad = std::max(e.grad, diff(s.grad, exact.grad) / scale_g);
  }
  return e;
}

/// A bicubic field sum_{p,q<=3} a_pq X^p Y^q (X = x/L, Y = y/L) and its derivatives [T, T/m].
struct Bicubic {
  std::array<double, 16> a{};
  double length = 1e-3;
  double eval(double x, double y, int dx, int dy) const {
    const double X = x / length, Y = y / length;
    double sum = 0.0;
    for (int p = dx; p < 4; ++p) {
      for (int q = dy; q < 4; ++q) {
        const double cx = dx == 0 ? 1.0 : p, cy = dy == 0 ? 1.0 : q;
        sum += a[static_cast<std::size_t>(4 * p + q)] * cx * cy * std::pow(X, p - dx) *
               std::pow(Y, q - dy);
      }
    }
    return sum / std::pow(length, dx + dy);
  }
};

using TempDir = tonerdem::testing::TempDir;

/// CSV lines "x,y,Bx,By" of all nodes of a map, in a shuffled order, printed with 17 digits.
std::vector<std::string> csv_lines(const FieldMap& map) {
  const FieldMapGrid& g = map.grid();
  std::vector<std::string> lines;
  char buf[160];
  for (std::size_t j = 0; j < g.ny; ++j) {
    for (std::size_t i = 0; i < g.nx; ++i) {
      const Vec2 b = map.node_b(i, j);
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g",
                    g.x0 + static_cast<double>(i) * g.hx, g.y0 + static_cast<double>(j) * g.hy, b.x,
                    b.y);
      lines.emplace_back(buf);
    }
  }
  std::shuffle(lines.begin(), lines.end(), std::mt19937_64(5));
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

}  // namespace

TEST_CASE("a bicubic field is reproduced to round-off", "[fieldmap]") {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  Bicubic bx, by;
  for (double& a : bx.a) a = coef(rng);
  for (double& a : by.a) a = coef(rng);
  for (const FieldMapGrid g : {FieldMapGrid{1e-3, -5e-4, 2e-4, 3e-4, 7, 5},
                               FieldMapGrid{-2e-3, 1e-3, 5e-4, 2.5e-4, 4, 4}}) {
    const FieldMap map = tabulate_field_map(g, [&](Vec2 p) {
      return Vec2{bx.eval(p.x, p.y, 0, 0), by.eval(p.x, p.y, 0, 0)};
    });
    double err_b = 0.0, err_g = 0.0, scale_b = 0.0, scale_g = 0.0;  // relative to the largest
    for (Vec2 p : random_points(g, 500, g.y0)) {
      const FieldSample s = map.sample(p.x, p.y);
      const Vec2 b{bx.eval(p.x, p.y, 0, 0), by.eval(p.x, p.y, 0, 0)};
      const FieldGradient grad{bx.eval(p.x, p.y, 1, 0), bx.eval(p.x, p.y, 0, 1),
                               by.eval(p.x, p.y, 1, 0), by.eval(p.x, p.y, 0, 1), 0.0};
      err_b = std::max(err_b, diff(s.b, b));
      err_g = std::max(err_g, diff(s.grad, grad));
      scale_b = std::max(scale_b, std::hypot(b.x, b.y));
      scale_g = std::max(scale_g, norm(grad));
    }
    err_b /= scale_b;
    err_g /= scale_g;
    INFO("measured: bicubic on " << g.nx << " x " << g.ny << ": B " << err_b << ", grad " << err_g);
    CHECK(err_b < 1e-12);
    CHECK(err_g < 1e-12);
  }
}

TEST_CASE("the knife map is accurate to 1e-3 and converges at the scheme's order", "[fieldmap]") {
  // Accuracy over the whole map (>= d = 0.5 mm from the magnets): 1e-3 is met from h = d/10.
  for (const double h : {200e-6, 100e-6, 50e-6, 25e-6}) {
    const Errors e = knife_errors(h, false);
    INFO("measured: knife map h = " << h << ", random points: B " << e.b << ", grad " << e.grad);
    CHECK((h > 50e-6 || (e.b < 1e-3 && e.grad < 1e-3)));
  }
  // Orders from successive halvings: B as h^4, grad B as h^3, approached from below.
  Errors previous;
  double order_b = 0.0, order_g = 0.0;
  for (const double h : {50e-6, 25e-6, 12.5e-6, 6.25e-6}) {
    const Errors e = knife_errors(h, true);
    if (previous.b > 0.0) {
      order_b = std::log2(previous.b / e.b);
      order_g = std::log2(previous.grad / e.grad);
    }
    INFO("measured: knife map h = " << h << ": B " << e.b << ", grad " << e.grad << ", order B "
                                    << order_b << ", grad " << order_g);
    CHECK((previous.b == 0.0 || (order_b > 3.4 && order_b < 4.3)));
    CHECK((previous.b == 0.0 || (order_g > 2.5 && order_g < 3.3)));
    previous = e;
  }
  CHECK(order_b > 3.8);
  CHECK(order_g > 2.8);
}

TEST_CASE("the interpolant is C1, interpolates the nodes, and its gradient is exact",
          "[fieldmap]") {
  const FieldMap map = knife_map(100e-6);
  const FieldMapGrid& g = map.grid();
  double node_err = 0.0, jump_b = 0.0, jump_g = 0.0, fd_err = 0.0;
  for (std::size_t j = 0; j < g.ny; j += 3) {
    for (std::size_t i = 0; i < g.nx; i += 7) {
      const double x = g.x0 + static_cast<double>(i) * g.hx,
                   y = g.y0 + static_cast<double>(j) * g.hy;
      const Vec2 b = map.node_b(i, j);
      node_err = std::max(node_err, diff(map.sample(x, y).b, b) / std::hypot(b.x, b.y));
      if (i == 0 || j == 0) continue;
      // Across the vertical and the horizontal cell edge through the node, half-way to the next.
      for (const auto [px, py, dx, dy] : {std::array{x, y + 0.5 * g.hy, 1e-9 * g.hx, 0.0},
                                          std::array{x + 0.5 * g.hx, y, 0.0, 1e-9 * g.hy}}) {
        const FieldSample lo = map.sample(px - dx, py - dy), hi = map.sample(px + dx, py + dy);
        jump_b = std::max(jump_b, diff(lo.b, hi.b) / std::hypot(lo.b.x, lo.b.y));
        jump_g = std::max(jump_g, diff(lo.grad, hi.grad) / norm(lo.grad));
      }
    }
  }
  for (Vec2 p : random_points(g, 300, g.y0 + g.hy)) {
    const double d = 1e-5 * g.hx;  // central differences of the interpolant itself
    const Vec2 bxp = map.sample(p.x + d, p.y).b, bxm = map.sample(p.x - d, p.y).b;
    const Vec2 byp = map.sample(p.x, p.y + d).b, bym = map.sample(p.x, p.y - d).b;
    const FieldGradient fd{(bxp.x - bxm.x) / (2 * d), (byp.x - bym.x) / (2 * d),
                           (bxp.y - bxm.y) / (2 * d), (byp.y - bym.y) / (2 * d), 0.0};
    const FieldGradient grad = map.sample(p.x, p.y).grad;
    fd_err = std::max(fd_err, diff(fd, grad) / norm(grad));
  }
  INFO("measured: node values " << node_err << ", jump across edges B " << jump_b << ", grad "
                                << jump_g << ", grad vs FD of the interpolant " << fd_err);
  CHECK(node_err < 1e-14);
  CHECK(jump_b < 1e-8);
  CHECK(jump_g < 1e-7);
  CHECK(fd_err < 1e-6);
}

TEST_CASE("outside the grid the field is zero and flagged", "[fieldmap]") {
  const FieldMap map = knife_map(200e-6);
  const FieldMapGrid& g = map.grid();
  const double x1 = g.x0 + static_cast<double>(g.nx - 1) * g.hx;
  const double y1 = g.y0 + static_cast<double>(g.ny - 1) * g.hy;
  for (const Vec2 p : {Vec2{g.x0, g.y0}, Vec2{x1, y1}, Vec2{g.x0, y1}, Vec2{0.0, y1}}) {
    CHECK(map.sample(p.x, p.y).inside);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Vec2 p :
       {Vec2{g.x0 - 1e-3 * g.hx, 1e-3}, Vec2{x1 + 1e-3 * g.hx, 1e-3}, Vec2{0.0, g.y0 - 1e-6},
        Vec2{0.0, y1 + 1e-6}, Vec2{nan, 1e-3}, Vec2{0.0, nan}, Vec2{inf, 1e-3}, Vec2{0.0, -inf}}) {
    const FieldSample s = map.sample(p.x, p.y);
    CHECK_FALSE(s.inside);
    CHECK(s.b.x == 0.0);
    CHECK(s.b.y == 0.0);
    CHECK(norm(s.grad) == 0.0);
  }
}

TEST_CASE("FieldMap rejects invalid grids and values", "[fieldmap]") {
  const std::vector<double> v16(16, 0.1), v12(12, 0.1);
  std::vector<double> with_nan = v16;
  with_nan[5] = std::numeric_limits<double>::quiet_NaN();
  const auto make = [](std::size_t nx, double hx, double hy, const std::vector<double>& bx,
                       const std::vector<double>& by) {
    return FieldMap({0.0, 0.0, hx, hy, nx, 4}, bx, by);
  };
  CHECK_NOTHROW(make(4, 1e-4, 1e-4, v16, v16));
  CHECK_THROWS_AS(make(3, 1e-4, 1e-4, v12, v12), std::invalid_argument);
  CHECK_THROWS_AS(make(4, 0.0, 1e-4, v16, v16), std::invalid_argument);
  CHECK_THROWS_AS(make(4, 1e-4, -1e-4, v16, v16), std::invalid_argument);
  CHECK_THROWS_AS(make(4, std::numeric_limits<double>::infinity(), 1e-4, v16, v16),
                  std::invalid_argument);
  CHECK_THROWS_AS(make(4, 1e-4, 1e-4, v16, v12), std::invalid_argument);
  CHECK_THROWS_WITH(make(4, 1e-4, 1e-4, v16, with_nan),
                    Contains("By at node (i, j) = (1, 1) is not finite"));
}

TEST_CASE("HDF5 field maps round-trip and malformed files are InputErrors", "[fieldmap]") {
  TempDir dir;
  const FieldMap map = knife_map(250e-6);
  const std::string path = dir.file("knife.h5");
  tonerdem::save_field_map_hdf5(map, path);
  const FieldMap back = tonerdem::load_field_map_hdf5(path);
  const FieldMapGrid &g = map.grid(), &h = back.grid();
  CHECK((h.nx == g.nx && h.ny == g.ny && h.x0 == g.x0 && h.y0 == g.y0 && h.hx == g.hx &&
         h.hy == g.hy));
  bool same = true;  // bitwise: the same node values give the same node derivatives
  for (Vec2 p : random_points(g, 50, g.y0)) {
    const FieldSample a = map.sample(p.x, p.y), b = back.sample(p.x, p.y);
    same = same && a.b.x == b.b.x && a.b.y == b.b.y && a.grad.xy == b.grad.xy;
  }
  CHECK(same);

  // Malformed files: each written by hand, each an InputError naming the file and the problem.
  struct Bad {
    const char* name;
    std::vector<std::uint64_t> bx_shape, by_shape;  // empty: dataset absent
    double hx;
    bool with_nan;
    const char* says;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Bad& bad : {Bad{"no_by.h5", {5, 6}, {}, 1e-4, false, "has no '/By'"},
                         Bad{"rank1.h5", {30}, {30}, 1e-4, false, "must be a 2-D dataset"},
                         Bad{"shapes.h5", {5, 6}, {6, 5}, 1e-4, false, "differ in shape"},
                         Bad{"small.h5", {3, 6}, {3, 6}, 1e-4, false, "fewer than 4 x 4 nodes"},
                         Bad{"hx0.h5", {5, 6}, {5, 6}, 0.0, false, "must be a positive spacing"},
                         Bad{"hxnan.h5", {5, 6}, {5, 6}, nan, false, "hx is not finite"},
                         Bad{"nan.h5", {5, 6}, {5, 6}, 1e-4, true, "/By[2][3]"}}) {
    const std::string p = dir.file(bad.name);
    {
      tonerdem::io::Hdf5File f = tonerdem::io::Hdf5File::create(p);
      for (const auto& [ds, shape] :
           {std::pair{"/Bx", bad.bx_shape}, std::pair{"/By", bad.by_shape}}) {
        if (shape.empty()) continue;
        const std::size_t rows = shape[0], cols = shape.size() > 1 ? shape[1] : 1;
        std::vector<double> v(rows * cols, 0.2);
        if (bad.with_nan && std::string(ds) == "/By") v[2 * cols + 3] = nan;
        if (shape.size() == 1) {
          f.write(ds, v);
        } else {
          f.write_matrix(ds, v, rows, cols);
        }
      }
      for (const char* a : {"x0", "y0", "hy"}) f.set_attribute("/", a, 1e-4);
      f.set_attribute("/", "hx", bad.hx);
      f.commit();
    }
    INFO(bad.name);
    CHECK_THROWS_WITH(tonerdem::load_field_map_hdf5(p), Contains(bad.name) && Contains(bad.says));
  }
  CHECK_THROWS_AS(tonerdem::load_field_map_hdf5(dir.file("missing.h5")), tonerdem::InputError);
  CHECK_THROWS_AS(tonerdem::load_field_map_hdf5(dir.file("text.h5", "x,y,Bx,By\n")),
                  tonerdem::InputError);
}

TEST_CASE("CSV field maps load in any row order; malformed files are InputErrors", "[fieldmap]") {
  TempDir dir;
  const FieldMap map = knife_map(1e-3);  // 11 x 4 nodes
  std::vector<std::string> lines = csv_lines(map);
  const std::string good = dir.file(
      "good.csv", "# exported field\r\nx [m], y [m], Bx [T], By [T]\r\n\r\n" + join(lines));
  const FieldMap loaded = tonerdem::load_field_map_csv(good);
  const FieldMapGrid &g = map.grid(), &h = loaded.grid();
  REQUIRE(h.nx == g.nx);
  REQUIRE(h.ny == g.ny);
  CHECK(h.hx == Approx(g.hx).epsilon(1e-12));
  CHECK(h.hy == Approx(g.hy).epsilon(1e-12));
  double err = 0.0;
  for (Vec2 p : random_points(g, 100, g.y0)) {
    err = std::max(err, diff(loaded.sample(p.x, p.y).b, map.sample(p.x, p.y).b));
  }
  CHECK(err < 1e-12);
  // Coordinates printed with 6 digits (off by up to 5e-6 relative) still form the grid.
  std::string rounded;
  for (std::size_t j = 0; j < g.ny; ++j) {
    for (std::size_t i = 0; i < g.nx; ++i) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.6g, %.6g, %.6g, +%.6g\n",
                    g.x0 + static_cast<double>(i) * g.hx + 3e-10,
                    g.y0 + static_cast<double>(j) * g.hy, map.node_b(i, j).x,
                    std::abs(map.node_b(i, j).y));
      rounded += buf;
    }
  }
  CHECK(tonerdem::load_field_map_csv(dir.file("rounded.csv", rounded)).grid().nx == g.nx);

  // Each kind of malformed file, from the good lines (the first line of `lines` is line 1).
  const auto replaced = [&](std::size_t k, const std::string& with) {
    std::vector<std::string> l = lines;
    l[k] = with;
    return join(l);
  };
  const std::string first_x = lines[4].substr(0, lines[4].find(','));
  std::vector<std::string> small;  // 3 x 5 nodes
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 3; ++i)
      small.push_back(std::to_string(i) + "," + std::to_string(j) + ",1,2");
  }
  const std::pair<std::string, std::string> bad[] = {
      {replaced(4, first_x + ",1e-3,0.1"), "line 5: expected 4 comma-separated columns"},
      {replaced(6, "0.001,abc,0.1,0.2"), "line 7, column 2 (y): 'abc' is not a number"},
      {replaced(7, "0.001,0.0015,nan,0.2"), "line 8, column 3 (Bx): value nan is not finite"},
      {replaced(8, "0.001,0.0015,0.1,-inf"), "line 9, column 4 (By): value -inf is not finite"},
      {replaced(9, "0.0012,0.0015,0.1,0.2"), "irregular grid: x = 0.0012"},
      {replaced(10, lines[11]), "duplicate node"},
      {join({lines.begin() + 1, lines.end()}), "missing node"},
      {join(small), "fewer than 4 x 4 nodes: only 3 distinct x value(s)"},
      {"# nothing\n\n", "no data rows"},
      {"y,x,By,Bx\n" + join(lines), "the header must name the columns x, y, Bx, By"},
  };
  for (const auto& [content, says] : bad) {
    INFO(says);
    CHECK_THROWS_WITH(tonerdem::load_field_map_csv(dir.file("bad.csv", content)),
                      Contains("bad.csv") && Contains(says));
  }
  CHECK_THROWS_WITH(tonerdem::load_field_map_csv(dir.file("absent.csv")),
                    Contains("absent.csv") && Contains("does not exist"));
}

TEST_CASE("the widest version of the sample gives the baseline's bits", "[fieldmap]") {
  // sample() takes AVX-512 where the CPU has it; every product and sum must round as in the SSE2
  // baseline. Random points, and points on the node lines and the edges (fractions 0 and 1, where
  // basis values are -0).
  const FieldMapGrid g{1e-3, -5e-4, 2e-4, 3e-4, 7, 5};
  const FieldMap map = tabulate_field_map(g, [](Vec2 p) {
    return Vec2{std::sin(3e3 * p.x) * std::cos(2e3 * p.y), std::exp(1e3 * (p.x - p.y))};
  });
  std::vector<Vec2> points = random_points(g, 2000, g.y0);
  for (std::size_t i = 0; i < g.nx; ++i)
    for (std::size_t j = 0; j < g.ny; ++j)
      points.push_back(
          {g.x0 + static_cast<double>(i) * g.hx, g.y0 + static_cast<double>(j) * g.hy});
  const auto bits = [](const FieldSample& s) {
    return std::array<std::uint64_t, 6>{
        std::bit_cast<std::uint64_t>(s.b.x),     std::bit_cast<std::uint64_t>(s.b.y),
        std::bit_cast<std::uint64_t>(s.grad.xx), std::bit_cast<std::uint64_t>(s.grad.xy),
        std::bit_cast<std::uint64_t>(s.grad.yx), std::bit_cast<std::uint64_t>(s.grad.yy)};
  };
  int differ = 0;
  for (const Vec2 p : points) {
    const FieldSample wide = map.sample(p.x, p.y), base = map.sample_baseline(p.x, p.y);
    REQUIRE(wide.inside == base.inside);
    differ += bits(wide) != bits(base);
  }
  CHECK(differ == 0);

  // sample_each, eight points per vector: the same points with some outside the grid (by a few
  // spacings, and on the slack's edge) and not finite, in runs of 1 to 19 (full and partial
  // vectors).
  const double u_edge = g.x0 + static_cast<double>(g.nx - 1) * g.hx;
  for (const double x :
       {g.x0 - 3 * g.hx, g.x0 - 2e-9 * g.hx, u_edge + 0.5e-9 * g.hx, u_edge + 2e-9 * g.hx,
        std::nan(""), std::numeric_limits<double>::infinity()})
    for (const double y : {g.y0 + 0.3 * g.hy, g.y0 - 1e-3, std::nan("")}) points.push_back({x, y});
  std::vector<double> xs, ys;
  for (const Vec2 p : points) xs.push_back(p.x), ys.push_back(p.y);
  int differ_each = 0, inside = 0, outside = 0;
  for (std::size_t first = 0, run = 1; first < points.size(); first += run, run = run % 19 + 1) {
    const std::size_t count = std::min(run, points.size() - first);
    std::vector<FieldSample> each(count);
    map.sample_each(count, xs.data() + first, ys.data() + first, each.data());
    for (std::size_t k = 0; k < count; ++k) {
      const FieldSample base = map.sample_baseline(xs[first + k], ys[first + k]);
      differ_each += each[k].inside != base.inside || bits(each[k]) != bits(base);
      (base.inside ? inside : outside) += 1;
    }
  }
  CAPTURE(inside, outside);
  CHECK(outside == 17);  // the 18 added points but the one within the slack
  CHECK(differ_each == 0);
}
