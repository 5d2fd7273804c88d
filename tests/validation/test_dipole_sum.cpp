// Dipole sums of the magnetized toner (kernels/magnetic/dipole_sum.hpp): the cell sum against the
// direct sum and a brute-force truncated sum, Newton's third law, determinism, a 3-dipole chain in
// closed form, the self-consistent moments, and the 1% default cut-off. The hidden
// "[.dipole-study]" prints the r_c table of docs/physics-dipoles.md §3. Run with -s to see the
// measured figures.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numeric>
#include <random>
#include <vector>

#include "kernels/magnetic/dipole_sum.hpp"
#include "kernels/magnetic/magnetization.hpp"

using namespace tonerdem::kernels::magnetic;
using tonerdem::kernels::PeriodicBox;

namespace {

constexpr double kA = 8e-6;   // lattice spacing [m] (touching spheres of radius kA/2)
constexpr double kM = 1e-12;  // moment [A m^2] (M ~ 4 kA/m in a 8 um sphere)
constexpr double kPi = 3.141592653589793;
const double kRow = kA * std::sqrt(3.0) / 2.0;  // hexagonal row spacing

enum class Geometry { periodic, open, strip };  // strip: periodic in x, open in y
enum class Moments { aligned, random };         // aligned: all along y (the magnet's radial field)

struct Layer {
  std::vector<std::uint32_t> id;
  std::vector<double> x, y, mx, my;
  PeriodicBox box;
  std::size_t n() const { return x.size(); }
};

/// Hexagonal lattice of cols x rows (rows even), each site jittered by up to jitter*kA per
/// coordinate; stable IDs shuffled so that ID order is not storage order.
Layer hex_layer(int cols, int rows, Geometry g, Moments mo, unsigned seed = 7) {
  Layer l;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      l.x.push_back((i + 0.25 + 0.5 * (j % 2) + 0.1 * u(rng)) * kA);
      l.y.push_back((j + 0.5) * kRow + 0.1 * kA * u(rng));
      const double t = mo == Moments::aligned ? 0.5 * kPi : kPi * u(rng);
      l.mx.push_back(kM * std::cos(t));
      l.my.push_back(kM * std::sin(t));
    }
  l.id.resize(l.n());
  std::iota(l.id.begin(), l.id.end(), 0u);
  std::shuffle(l.id.begin(), l.id.end(), rng);
  if (g != Geometry::open) l.box.period_x = cols * kA;
  if (g == Geometry::periodic) l.box.period_y = rows * kRow;
  return l;
}

struct Sums {
  std::vector<double> bx, by, fx, fy;
  explicit Sums(std::size_t n) : bx(n), by(n), fx(n), fy(n) {}
};

Sums direct(const Layer& l) {
  Sums s(l.n());
  dipole_sums_direct(l.n(), l.x.data(), l.y.data(), l.mx.data(), l.my.data(), l.box, s.bx.data(),
                     s.by.data(), s.fx.data(), s.fy.data());
  return s;
}

Sums cell(const Layer& l, double r_c) {
  static DipoleCellSum sum;
  Sums s(l.n());
  sum.compute(l.n(), l.id.data(), l.x.data(), l.y.data(), l.mx.data(), l.my.data(), l.box, r_c,
              s.bx.data(), s.by.data(), s.fx.data(), s.fy.data());
  return s;
}

/// Truncated sum by brute force: every pair whose minimum image is closer than r_c.
Sums truncated_brute(const Layer& l, double r_c) {
  Sums s(l.n());
  for (std::size_t i = 0; i < l.n(); ++i)
    for (std::size_t j = 0; j < l.n(); ++j) {
      const Vec2 r{l.box.dx(l.x[i] - l.x[j]), l.box.dy(l.y[i] - l.y[j])};
      if (j == i || std::hypot(r.x, r.y) >= r_c) continue;
      const Vec2 b = dipole_field({l.mx[j], l.my[j]}, r);
      const Vec2 f = dipole_pair_force({l.mx[i], l.my[i]}, {l.mx[j], l.my[j]}, r);
      s.bx[i] += b.x, s.by[i] += b.y, s.fx[i] += f.x, s.fy[i] += f.y;
    }
  return s;
}

/// sqrt(sum_i |a_i - b_i|^2 / sum_i |b_i|^2): RMS error relative to the RMS reference.
double rms_rel(const std::vector<double>& ax, const std::vector<double>& ay,
               const std::vector<double>& bx, const std::vector<double>& by) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < ax.size(); ++i) {
    num += (ax[i] - bx[i]) * (ax[i] - bx[i]) + (ay[i] - by[i]) * (ay[i] - by[i]);
    den += bx[i] * bx[i] + by[i] * by[i];
  }
  return std::sqrt(num / den);
}

double max_dev(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    m = std::max(m, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return m / scale;
}

double max_dev(const Sums& a, const Sums& b) {
  return std::max(
      {max_dev(a.bx, b.bx), max_dev(a.by, b.by), max_dev(a.fx, b.fx), max_dev(a.fy, b.fy)});
}

const char* name(Geometry g) {
  return g == Geometry::periodic ? "periodic" : g == Geometry::open ? "open" : "strip";
}

}  // namespace

TEST_CASE("cell sum equals the direct sum when r_c covers the box", "[dipole-sum]") {
  for (const Geometry g : {Geometry::periodic, Geometry::open, Geometry::strip}) {
    const Layer l = hex_layer(24, 16, g, Moments::random);
    const double r_c = 1.01 * std::hypot(24 * kA, 16 * kRow);  // > the bounding-box diagonal
    const double dev = max_dev(cell(l, r_c), direct(l));
    INFO("measured: " << name(g) << " cell vs direct, max dev / max |.| = " << dev);
    CHECK(dev < 1e-12);
  }
}

TEST_CASE("cell sum finds exactly the pairs within r_c", "[dipole-sum]") {
  // 2.5 spacings: a 3 x 3 stencil on most grids; the 6-column box has 2 periodic cells, the
  // 4-row strip one open cell row.
  for (const auto& [cols, rows, g] :
       {std::tuple{20, 18, Geometry::periodic}, std::tuple{20, 18, Geometry::open},
        std::tuple{6, 18, Geometry::periodic}, std::tuple{30, 4, Geometry::strip}}) {
    const Layer l = hex_layer(cols, rows, g, Moments::random);
    const double dev = max_dev(cell(l, 2.5 * kA), truncated_brute(l, 2.5 * kA));
    INFO("measured: " << name(g) << " " << cols << "x" << rows << " cell vs brute = " << dev);
    CHECK(dev < 1e-12);
  }
}

TEST_CASE("dipole forces sum to zero (Newton's third law, open layer)", "[dipole-sum]") {
  const Layer l = hex_layer(30, 30, Geometry::open, Moments::random);
  for (const double r_c : {kDefaultCutoffSpacings * kA, 1e3 * kA}) {
    const Sums s = cell(l, r_c);
    double sx = 0.0, sy = 0.0, sum_abs = 0.0;
    for (std::size_t i = 0; i < l.n(); ++i) {
      sx += s.fx[i], sy += s.fy[i];
      sum_abs += std::hypot(s.fx[i], s.fy[i]);
    }
    INFO("measured: |sum F| / sum |F| = " << std::hypot(sx, sy) / sum_abs
                                          << " at r_c/a = " << r_c / kA);
    CHECK(std::hypot(sx, sy) < 1e-13 * sum_abs);
  }
}

TEST_CASE("cell sums are bitwise identical across thread counts and storage orders",
          "[dipole-sum]") {
  const int saved = omp_get_max_threads();
  const Layer l = hex_layer(40, 40, Geometry::periodic, Moments::random);
  Layer p = l;  // the same particles (same IDs) stored in a random order
  std::vector<std::size_t> perm(l.n());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::shuffle(perm.begin(), perm.end(), std::mt19937_64(99));
  for (std::size_t k = 0; k < l.n(); ++k) {
    p.id[k] = l.id[perm[k]], p.x[k] = l.x[perm[k]], p.y[k] = l.y[perm[k]];
    p.mx[k] = l.mx[perm[k]], p.my[k] = l.my[perm[k]];
  }
  const double r_c = kDefaultCutoffSpacings * kA;
  omp_set_num_threads(1);
  const Sums ref = cell(l, r_c);
  omp_set_num_threads(2);
  const Sums two = cell(l, r_c), permuted = cell(p, r_c);
  omp_set_num_threads(saved);
  CHECK(two.bx == ref.bx);
  CHECK(two.by == ref.by);
  CHECK(two.fx == ref.fx);
  CHECK(two.fy == ref.fy);
  bool same = true;
  for (std::size_t k = 0; k < l.n(); ++k) {
    const std::size_t i = perm[k];
    same = same && permuted.bx[k] == ref.bx[i] && permuted.by[k] == ref.by[i] &&
           permuted.fx[k] == ref.fx[i] && permuted.fy[k] == ref.fy[i];
  }
  CHECK(same);
}

TEST_CASE("the AVX-512 group kernel gives the baseline kernel's bits", "[dipole-sum]") {
  // Dense cells (r_c = 8 spacings: ~70 particles, full groups and a partial one), cells of one
  // group or less (2.5 spacings), and a sparse gas (cells of 0-3 particles); field and force, and
  // the field alone.
  const auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  };
  Layer gas;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::uint32_t i = 0; i < 300; ++i) {
    gas.id.push_back(299 - i);
    gas.x.push_back(400 * kA * u(rng));
    gas.y.push_back(300 * kA * u(rng));
    gas.mx.push_back(kM * (2.0 * u(rng) - 1.0));
    gas.my.push_back(kM * (2.0 * u(rng) - 1.0));
  }
  gas.box.period_x = 400 * kA;
  const std::vector<std::pair<Layer, const char*>> layers{
      {hex_layer(40, 40, Geometry::periodic, Moments::random), "periodic 40x40"},
      {hex_layer(30, 30, Geometry::open, Moments::aligned), "open 30x30"},
      {hex_layer(30, 4, Geometry::strip, Moments::random), "strip 30x4"},
      {gas, "gas"}};
  DipoleCellSum baseline(dipole_group_kernel_baseline()), widest;
  for (const auto& [layer, what] : layers)
    for (const double r_c : {kDefaultCutoffSpacings * kA, 2.5 * kA, 30.0 * kA})
      for (const bool force : {true, false}) {
        const Layer& l = layer;  // a local a lambda can capture (Clang 14: no structured binding)
        Sums a(l.n()), b(l.n());
        const auto run = [&](DipoleCellSum& sum, Sums& out) {
          sum.compute(l.n(), l.id.data(), l.x.data(), l.y.data(), l.mx.data(), l.my.data(), l.box,
                      r_c, out.bx.data(), out.by.data(), force ? out.fx.data() : nullptr,
                      force ? out.fy.data() : nullptr);
        };
        run(baseline, a);
        run(widest, b);
        INFO(what << ", r_c/a = " << r_c / kA << (force ? ", field and force" : ", field"));
        CHECK(same_bits(a.bx, b.bx));
        CHECK(same_bits(a.by, b.by));
        CHECK(same_bits(a.fx, b.fx));
        CHECK(same_bits(a.fy, b.fy));
        CHECK(std::any_of(a.fx.begin(), a.fx.end(), [&](double v) { return force == (v != 0.0); }));
      }
}

TEST_CASE("head-to-tail chain of three dipoles against the closed form", "[dipole-sum]") {
  // m along x at x = 0, d, 2d. k = mu0/(4 pi). Ends: B = 2km/d^3 (1 + 1/8), |F| = 6km^2/d^4
  // (1 + 1/16) towards the chain; middle: B = 4km/d^3, F = 0. With r_c = 1.5 d only the
  // neighbours count: ends B = 2km/d^3, |F| = 6km^2/d^4.
  const double d = 9e-6, m = 3e-12, k = 1e-7;
  Layer l;
  l.id = {5, 2, 9};
  l.x = {0.0, d, 2.0 * d};
  l.y = {0.0, 0.0, 0.0};
  l.mx = {m, m, m};
  l.my = {0.0, 0.0, 0.0};
  const double b1 = 2.0 * k * m / std::pow(d, 3), f1 = 6.0 * k * m * m / std::pow(d, 4);
  for (const double r_c : {1.5 * d, 3.0 * d}) {
    const bool all = r_c > 2.0 * d;
    const double b_end = b1 * (all ? 1.125 : 1.0), f_end = f1 * (all ? 1.0625 : 1.0);
    for (const Sums& s : {cell(l, r_c), all ? direct(l) : cell(l, r_c)}) {
      CHECK(s.bx[0] == Approx(b_end).epsilon(1e-14));
      CHECK(s.bx[1] == Approx(2.0 * b1).epsilon(1e-14));
      CHECK(s.bx[2] == Approx(b_end).epsilon(1e-14));
      CHECK(s.fx[0] == Approx(f_end).epsilon(1e-14));
      CHECK(std::abs(s.fx[1]) < 1e-14 * f1);
      CHECK(s.fx[2] == Approx(-f_end).epsilon(1e-14));
      for (std::size_t i = 0; i < 3; ++i) CHECK(s.by[i] == 0.0);
      for (std::size_t i = 0; i < 3; ++i) CHECK(s.fy[i] == 0.0);
    }
  }
}

namespace {

/// A static toner layer in a non-uniform magnet field (0.1 T along y, +-20 mT modulation), with the
/// default curve (Langevin, chi = 0.4, M_s = 61.2 kA/m) and touching spheres of radius kA/2.
struct MagnetizedLayer {
  Layer l = hex_layer(30, 30, Geometry::periodic, Moments::aligned);
  std::vector<double> bm_x, bm_y;
  MagnetizationParams curve_params;
  double volume = 4.0 / 3.0 * kPi * std::pow(0.5 * kA, 3);
  double r_c = kDefaultCutoffSpacings * kA;
  DipoleCellSum sum;

  MagnetizedLayer() {
    for (std::size_t i = 0; i < l.n(); ++i) {
      bm_x.push_back(0.02 * std::sin(2.0 * kPi * l.x[i] / l.box.period_x));
      bm_y.push_back(0.1 + 0.02 * std::cos(2.0 * kPi * l.y[i] / l.box.period_y));
    }
    start();
  }
  MomentCurve curve() const {
    return [this](std::size_t, Vec2 b) { return magnetic_moment(curve_params, b, volume); };
  }
  void start() {  // m^0 = curve(B_m)
    for (std::size_t i = 0; i < l.n(); ++i) {
      const Vec2 m = magnetic_moment(curve_params, {bm_x[i], bm_y[i]}, volume);
      l.mx[i] = m.x, l.my[i] = m.y;
    }
  }
  SelfConsistencyResult iterate(double tol, int max_it) {
    return self_consistent_moments(l.n(), l.id.data(), l.x.data(), l.y.data(), bm_x.data(),
                                   bm_y.data(), l.box, r_c, curve(), {tol, max_it}, sum,
                                   l.mx.data(), l.my.data());
  }
  /// The contraction bound q = chi V/(4 pi) max_i sum_{r_ij < r_c} 2/r_ij^3.
  double contraction_bound() const {
    double worst = 0.0;
    for (std::size_t i = 0; i < l.n(); ++i) {
      double s = 0.0;
      for (std::size_t j = 0; j < l.n(); ++j) {
        const double r = std::hypot(l.box.dx(l.x[i] - l.x[j]), l.box.dy(l.y[i] - l.y[j]));
        if (j != i && r < r_c) s += 2.0 / (r * r * r);
      }
      worst = std::max(worst, s);
    }
    return curve_params.chi * volume / (4.0 * kPi) * worst;
  }
  double distance(const std::vector<double>& mx, const std::vector<double>& my) const {
    double d = 0.0;
    for (std::size_t i = 0; i < l.n(); ++i)
      d = std::max(d, std::hypot(mx[i] - l.mx[i], my[i] - l.my[i]));
    return d;
  }
};

}  // namespace

TEST_CASE("self-consistent moments converge at the contraction rate", "[dipole-sum]") {
  MagnetizedLayer s;
  const double q = s.contraction_bound();
  INFO("measured: contraction bound q = " << q << " (chi = " << s.curve_params.chi << ")");
  CHECK(q < 1.0);  // ~0.92 chi for touching spheres on a perfect lattice (docs §4)
  std::vector<double> px = s.l.mx, py = s.l.my;
  double prev = 0.0, worst_ratio = 0.0;
  for (int k = 0; k < 8; ++k) {  // while the steps stay far above round-off
    s.iterate(0.0, 1);
    const double step = s.distance(px, py);
    if (k > 0) worst_ratio = std::max(worst_ratio, step / prev);
    prev = step, px = s.l.mx, py = s.l.my;
  }
  INFO("measured: observed contraction max |dm^{k+1}| / |dm^k| = " << worst_ratio);
  CHECK(worst_ratio <= q);
  s.start();
  const SelfConsistencyResult r = s.iterate(1e-12, 100);
  INFO("measured: iterations to 1e-12 = " << r.iterations);
  CHECK(r.converged);
  CHECK(r.change <= 1e-12);
  CHECK(r.iterations < 25);
}

TEST_CASE("lagged moments agree with the iterated ones within the contraction", "[dipole-sum]") {
  MagnetizedLayer s;
  const double q = s.contraction_bound();
  // Static: one lagged step from m^0 = curve(B_m) against the fixed point m*.
  const std::vector<double> m0x = s.l.mx, m0y = s.l.my;
  s.iterate(1e-14, 100);
  const std::vector<double> sx = s.l.mx, sy = s.l.my;
  const double e0 = s.distance(m0x, m0y);
  s.l.mx = m0x, s.l.my = m0y;
  s.iterate(0.0, 1);
  const double e1 = s.distance(sx, sy);
  INFO("measured: static |m_lag - m*| / |m^0 - m*| = " << e1 / e0 << " (bound q = " << q << ")");
  CHECK(e1 <= q * e0);
  // Moving: the particles move by up to 1% of a spacing; the lagged step starts from the old
  // fixed point m*_A, the iteration converges to the new m*_B.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.01 * kA, 0.01 * kA);
  for (std::size_t i = 0; i < s.l.n(); ++i) s.l.x[i] += u(rng), s.l.y[i] += u(rng);
  s.l.mx = sx, s.l.my = sy;
  s.iterate(0.0, 1);
  const std::vector<double> lx = s.l.mx, ly = s.l.my;
  s.iterate(1e-14, 100);
  const double moved = s.distance(sx, sy), lag_err = s.distance(lx, ly);
  double m_max = 0.0;
  for (std::size_t i = 0; i < s.l.n(); ++i) m_max = std::max(m_max, std::hypot(sx[i], sy[i]));
  INFO("measured: moving |m_lag - m*_B| / |m*_A - m*_B| = "
       << lag_err / moved << ", |m*_A - m*_B| / max|m| = " << moved / m_max);
  CHECK(lag_err <= q * moved);
}

TEST_CASE("the default cut-off keeps the RMS force error below 1%", "[dipole-sum]") {
  for (const auto& [cols, rows, g] :
       {std::tuple{50, 40, Geometry::periodic}, std::tuple{50, 40, Geometry::open},
        std::tuple{200, 10, Geometry::strip}})
    for (const Moments mo : {Moments::aligned, Moments::random}) {
      const Layer l = hex_layer(cols, rows, g, mo);
      const Sums ref = direct(l), s = cell(l, kDefaultCutoffSpacings * kA);
      const double err = rms_rel(s.fx, s.fy, ref.fx, ref.fy);
      INFO("measured: " << name(g) << (mo == Moments::aligned ? " aligned" : " random")
                        << " RMS force error at the default r_c = " << err);
      CHECK(err < 0.01);
    }
}

TEST_CASE("r_c study: RMS force and field errors and cost of the cell sum", "[.dipole-study]") {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const double chi = 0.4, volume = 4.0 / 3.0 * kPi * std::pow(0.5 * kA, 3);
  const auto seconds = [](auto&& f) {      // mean CPU time of f over >= 0.05 s (one thread: robust
    const std::clock_t t0 = std::clock();  // against other processes sharing the cores)
    int reps = 0;
    double t = 0.0;
    do {
      f();
      ++reps;
      t = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    } while (t < 0.05);
    return t / reps;
  };
  std::printf("geometry  moments  r_c/a  force_rms  field_rms  dB/B(chi=.4)  cpu_ns/particle\n");
  for (const auto& [cols, rows, g] :
       {std::tuple{100, 100, Geometry::periodic}, std::tuple{100, 100, Geometry::open},
        std::tuple{1000, 10, Geometry::strip}})
    for (const Moments mo : {Moments::aligned, Moments::random}) {
      const Layer l = hex_layer(cols, rows, g, mo);
      const char* mname = mo == Moments::aligned ? "aligned" : "random";
      Sums ref(l.n());
      const double t_direct = seconds([&] { ref = direct(l); });
      std::printf("%-9s %-8s direct %47.0f\n", name(g), mname, 1e9 * t_direct / l.n());
      for (const double c : {1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 12.0, 16.0, 24.0}) {
        Sums s(l.n());
        const double t = seconds([&] { s = cell(l, c * kA); });
        double db2 = 0.0;
        for (std::size_t i = 0; i < l.n(); ++i)
          db2 += std::pow(s.bx[i] - ref.bx[i], 2) + std::pow(s.by[i] - ref.by[i], 2);
        const double db_rel = std::sqrt(db2 / l.n()) * chi * volume / (kMu0 * kM);
        std::printf("%-9s %-8s %5.1f  %9.2e  %9.2e  %12.2e  %15.0f\n", name(g), mname, c,
                    rms_rel(s.fx, s.fy, ref.fx, ref.fy), rms_rel(s.bx, s.by, ref.bx, ref.by),
                    db_rel, 1e9 * t / l.n());
      }
    }
  omp_set_num_threads(saved);
}
