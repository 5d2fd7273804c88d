#include "kernels/magnetic/field_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "kernels/avx512_lanes.hpp"

namespace tonerdem::kernels::magnetic {
namespace {

/// Derivative in index units at node k of the n samples f(0) ... f(n - 1), n >= 4: the 5-point
/// central stencil two nodes or more from an edge, the 4-point cubic stencils at the edges.
template <class Sample>
double node_derivative(const Sample& f, std::size_t k, std::size_t n) {
  if (k >= 2 && k + 2 < n) return (f(k - 2) - 8.0 * f(k - 1) + 8.0 * f(k + 1) - f(k + 2)) / 12.0;
  if (k == 0) return (-11.0 * f(0) + 18.0 * f(1) - 9.0 * f(2) + 2.0 * f(3)) / 6.0;
  if (k == 1) return (-2.0 * f(0) - 3.0 * f(1) + 6.0 * f(2) - f(3)) / 6.0;
  const std::size_t e = n - 1;  // the far edge: the same stencils mirrored
  if (k == e) return (11.0 * f(e) - 18.0 * f(e - 1) + 9.0 * f(e - 2) - 2.0 * f(e - 3)) / 6.0;
  return (2.0 * f(e) + 3.0 * f(e - 1) - 6.0 * f(e - 2) + f(e - 3)) / 6.0;  // k == n - 2
}

/// Two doubles in one SSE2 register (a GCC/Clang vector extension): the components (Bx, By) of
/// a node, or one weight in both lanes. Each lane does the scalar arithmetic, in its order.
using Pair = double __attribute__((vector_size(16)));

Pair load_pair(const double (&v)[2]) {
  Pair p;
  std::memcpy(&p, v, sizeof p);
  return p;
}

/// The cubic Hermite basis at s in [0, 1] and its derivative: value weights v0 (node values of
/// the cell's left and right node), v1 (node slopes), and d0, d1 their s-derivatives. V is a
/// vector type of the GCC/Clang extension: a Pair with s in both lanes (to weight both
/// components), or eight fractions in AVX-512 lanes (FieldMap::sample_each); each lane does the
/// scalar arithmetic, in its order.
template <class V>
struct HermiteBasis {
  V v0[2], v1[2], d0[2], d1[2];
  [[gnu::always_inline]] explicit HermiteBasis(const V& s) {
    const V s2 = s * s, s3 = s2 * s;
    v0[0] = 2.0 * s3 - 3.0 * s2 + 1.0;
    v0[1] = 3.0 * s2 - 2.0 * s3;
    v1[0] = s3 - 2.0 * s2 + s;
    v1[1] = s3 - s2;
    d0[0] = 6.0 * (s2 - s);
    d0[1] = -d0[0];
    d1[0] = 3.0 * s2 - 4.0 * s + 1.0;
    d1[1] = 3.0 * s2 - 2.0 * s;
  }
};

/// Adds node (row b, column a) of a cell with values nf, nfs, nft, fst to the sums of the value f
/// and its s- and t-derivatives: for each of the four values a weight that is a product of an s-
/// and a t-basis function, the node's four terms summed in that order.
template <class V>
[[gnu::always_inline]] inline void add_node(const HermiteBasis<V>& hs, const HermiteBasis<V>& ht,
                                            int a, int b, const V& nf, const V& nfs, const V& nft,
                                            const V& nfst, V& f, V& fs, V& ft) {
  const V w[4] = {hs.v0[a] * ht.v0[b], hs.v1[a] * ht.v0[b], hs.v0[a] * ht.v1[b],
                  hs.v1[a] * ht.v1[b]};
  const V ws[4] = {hs.d0[a] * ht.v0[b], hs.d1[a] * ht.v0[b], hs.d0[a] * ht.v1[b],
                   hs.d1[a] * ht.v1[b]};
  const V wt[4] = {hs.v0[a] * ht.d0[b], hs.v1[a] * ht.d0[b], hs.v0[a] * ht.d1[b],
                   hs.v1[a] * ht.d1[b]};
  f += w[0] * nf + w[1] * nfs + w[2] * nft + w[3] * nfst;
  fs += ws[0] * nf + ws[1] * nfs + ws[2] * nft + ws[3] * nfst;
  ft += wt[0] * nf + wt[1] * nfs + wt[2] * nft + wt[3] * nfst;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("FieldMap: " + what);
}

}  // namespace

FieldMap::FieldMap(const FieldMapGrid& grid, std::span<const double> bx, std::span<const double> by)
    : grid_(grid) {
  const std::size_t nx = grid.nx, ny = grid.ny;
  require(nx >= kMinNodes && ny >= kMinNodes,
          "need at least 4 x 4 nodes, got " + std::to_string(nx) + " x " + std::to_string(ny));
  require(std::isfinite(grid.hx) && std::isfinite(grid.hy) && grid.hx > 0.0 && grid.hy > 0.0,
          "spacings hx, hy must be positive and finite");
  require(std::isfinite(grid.x0 + static_cast<double>(nx - 1) * grid.hx) &&
              std::isfinite(grid.y0 + static_cast<double>(ny - 1) * grid.hy),
          "origin and far corner must be finite");
  require(nx <= std::numeric_limits<std::size_t>::max() / ny && bx.size() == nx * ny &&
              by.size() == nx * ny,
          "Bx and By must hold nx * ny values each");
  inv_hx_ = 1.0 / grid.hx;
  inv_hy_ = 1.0 / grid.hy;
  nodes_.resize(nx * ny);
  for (std::size_t k = 0; k < nx * ny; ++k) {
    if (!std::isfinite(bx[k]) || !std::isfinite(by[k])) {
      require(false, std::string(std::isfinite(bx[k]) ? "By" : "Bx") + " at node (i, j) = (" +
                         std::to_string(k % nx) + ", " + std::to_string(k / nx) +
                         ") is not finite");
    }
    nodes_[k].f[0] = bx[k];
    nodes_[k].f[1] = by[k];
  }
  for (int c = 0; c < 2; ++c) {
    for (std::size_t j = 0; j < ny; ++j) {
      const auto row = [&](std::size_t i) { return nodes_[j * nx + i].f[c]; };
      for (std::size_t i = 0; i < nx; ++i) nodes_[j * nx + i].fs[c] = node_derivative(row, i, nx);
    }
    for (std::size_t i = 0; i < nx; ++i) {
      const auto col = [&](std::size_t j) { return nodes_[j * nx + i].f[c]; };
      const auto col_s = [&](std::size_t j) { return nodes_[j * nx + i].fs[c]; };
      for (std::size_t j = 0; j < ny; ++j) {
        nodes_[j * nx + i].ft[c] = node_derivative(col, j, ny);
        nodes_[j * nx + i].fst[c] = node_derivative(col_s, j, ny);
      }
    }
  }
}

namespace {

/// The cell of nodes n[row][column] weighed at the fractions (s, t) of the cell, out = {Bx, By,
/// dBx/ds, dBy/ds, dBx/dt, dBy/dt} (index units), in SSE2 pairs (the lanes Bx, By): for each node
/// and each of its four values (f, fs, ft, fst) a weight that is a product of an s- and a t-basis
/// function; the node's four terms are summed in that order and added to the running sum, node by
/// node.
void weigh_cell_pairs(const FieldMap::Node* const (&n)[2][2], double s, double t,
                      double (&out)[6]) {
  const HermiteBasis<Pair> hs(Pair{s, s}), ht(Pair{t, t});
  Pair f = {0.0, 0.0}, fs = {0.0, 0.0}, ft = {0.0, 0.0};  // lanes Bx, By
  for (int b = 0; b < 2; ++b) {
    for (int a = 0; a < 2; ++a) {
      const FieldMap::Node& node = *n[b][a];
      add_node(hs, ht, a, b, load_pair(node.f), load_pair(node.fs), load_pair(node.ft),
               load_pair(node.fst), f, fs, ft);
    }
  }
  out[0] = f[0], out[1] = f[1], out[2] = fs[0], out[3] = fs[1], out[4] = ft[0], out[5] = ft[1];
}

/// Eight doubles, one AVX-512 vector (a GCC/Clang vector extension; __m512d's attributes would be
/// lost as a template argument).
using Lanes = double __attribute__((vector_size(64)));

constexpr double kSlack = 1e-9;  // [spacings]: sample()'s tolerance at the edges of the grid

TONERDEM_AVX512_WARNINGS_OFF

/// std::clamp(c, 0, hi) lane for lane, and 0 in the lanes not inside (which then read node 0 and
/// are dropped).
TONERDEM_AVX512 __m512d clamp_inside(__m512d c, __m512d hi, __mmask8 inside) {
  const __m512d zero = _mm512_setzero_pd();
  c = _mm512_mask_mov_pd(c, _mm512_cmp_pd_mask(c, zero, _CMP_LT_OQ), zero);
  c = _mm512_mask_mov_pd(c, _mm512_cmp_pd_mask(hi, c, _CMP_LT_OQ), hi);
  return _mm512_maskz_mov_pd(inside, c);
}

/// The 8 x 8 doubles r[row][column] transposed in place (three rounds of shuffles).
TONERDEM_AVX512 void transpose(Lanes (&r)[8]) {
  Lanes t[8], u[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);      // columns 0 2 4 6 of rows 2k, 2k+1
    t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);  // columns 1 3 5 7
  }
  for (int h = 0; h < 2; ++h)      // rows 0-3, then 4-7
    for (int o = 0; o < 2; ++o) {  // even columns, then odd
      const __m512d lo = t[4 * h + o], hi = t[4 * h + 2 + o];
      u[4 * h + o] = _mm512_shuffle_f64x2(lo, hi, 0x88);      // columns 0 4 (or 1 5)
      u[4 * h + 2 + o] = _mm512_shuffle_f64x2(lo, hi, 0xDD);  // columns 2 6 (or 3 7)
    }
  // u[q] (q < 4) holds rows 0-3 of columns (q&1) + 2 (q>>1) and (q&1) + 2 (q>>1) + 4; u[4 + q]
  // rows 4-7 of the same.
  for (int q = 0; q < 4; ++q) {
    const int c = (q & 1) + 2 * (q >> 1);
    r[c] = _mm512_shuffle_f64x2(u[q], u[4 + q], 0x88);
    r[c + 4] = _mm512_shuffle_f64x2(u[q], u[4 + q], 0xDD);
  }
}

/// sample_baseline(x, y) for up to eight points, one per lane, each doing the
/// scalar code's operations in its order (the cell, its fractions, the basis, the node weights and
/// the node-by-node sums); each lane's node records loaded whole and transposed into the values'
/// vectors. Lanes outside the grid read node 0 and are dropped.
[[gnu::target("avx512f")]] void sample_lanes_avx512(const FieldMap::Layout& m, std::size_t count,
                                                    const double* px, const double* py,
                                                    FieldSample* out) {
  const FieldMapGrid& g = m.grid;
  const auto lanes = static_cast<__mmask8>((1u << count) - 1u);
  const double u_max = static_cast<double>(g.nx - 1), v_max = static_cast<double>(g.ny - 1);
  const __m512d u =
      (_mm512_maskz_loadu_pd(lanes, px) - _mm512_set1_pd(g.x0)) * _mm512_set1_pd(m.inv_hx);
  const __m512d v =
      (_mm512_maskz_loadu_pd(lanes, py) - _mm512_set1_pd(g.y0)) * _mm512_set1_pd(m.inv_hy);
  const __m512d low = _mm512_set1_pd(-kSlack);
  const __m512d u_hi = _mm512_set1_pd(u_max), v_hi = _mm512_set1_pd(v_max);
  const __mmask8 inside = lanes & _mm512_cmp_pd_mask(u, low, _CMP_GE_OQ) &
                          _mm512_cmp_pd_mask(u, _mm512_set1_pd(u_max + kSlack), _CMP_LE_OQ) &
                          _mm512_cmp_pd_mask(v, low, _CMP_GE_OQ) &
                          _mm512_cmp_pd_mask(v, _mm512_set1_pd(v_max + kSlack), _CMP_LE_OQ);
  const __m512d uc = clamp_inside(u, u_hi, inside), vc = clamp_inside(v, v_hi, inside);
  const __m256i i =
      _mm256_min_epi32(_mm512_cvttpd_epi32(uc), _mm256_set1_epi32(static_cast<int>(g.nx - 2)));
  const __m256i j =
      _mm256_min_epi32(_mm512_cvttpd_epi32(vc), _mm256_set1_epi32(static_cast<int>(g.ny - 2)));
  const HermiteBasis<Lanes> hs(uc - _mm512_cvtepi32_pd(i)), ht(vc - _mm512_cvtepi32_pd(j));
  // Each lane's lower left node j nx + i.
  alignas(32) int ci[8], cj[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(ci), i);
  _mm256_store_si256(reinterpret_cast<__m256i*>(cj), j);
  const FieldMap::Node* corner[8];
  for (int l = 0; l < 8; ++l)
    corner[l] = m.nodes + static_cast<std::size_t>(cj[l]) * g.nx + static_cast<std::size_t>(ci[l]);
  Lanes f[2] = {}, fs[2] = {}, ft[2] = {};
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      const std::size_t step = static_cast<std::size_t>(b) * g.nx + static_cast<std::size_t>(a);
      Lanes node[8];  // lane l's node record, then its values f, fs, ft, fst across the lanes
      for (int l = 0; l < 8; ++l) node[l] = _mm512_load_pd((corner[l] + step)->f);
      transpose(node);
      for (int c = 0; c < 2; ++c)  // Node: f[2], fs[2], ft[2], fst[2]
        add_node(hs, ht, a, b, node[c], node[2 + c], node[4 + c], node[6 + c], f[c], fs[c], ft[c]);
    }
  const __m512d hx = _mm512_set1_pd(m.inv_hx), hy = _mm512_set1_pd(m.inv_hy);
  alignas(64) double bx[8], by[8], xx[8], xy[8], yx[8], yy[8];
  _mm512_store_pd(bx, f[0]);
  _mm512_store_pd(by, f[1]);
  _mm512_store_pd(xx, fs[0] * hx);
  _mm512_store_pd(xy, ft[0] * hy);
  _mm512_store_pd(yx, fs[1] * hx);
  _mm512_store_pd(yy, ft[1] * hy);
  for (std::size_t l = 0; l < count; ++l)
    out[l] = (inside >> l) & 1u
                 ? FieldSample{{bx[l], by[l]}, {xx[l], xy[l], yx[l], yy[l], 0.0}, true}
                 : FieldSample{};
}

TONERDEM_AVX512_WARNINGS_ON

/// The lanes' kernel where the CPU runs it, else none (sample_each then samples point by point).
FieldMap::SampleLanes sample_lanes_for_this_cpu() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") ? sample_lanes_avx512 : nullptr;
}

}  // namespace

FieldSample FieldMap::sample(double x, double y) const {
  FieldSample out;
  sample_each(1, &x, &y, &out);
  return out;
}

void FieldMap::sample_each(std::size_t n, const double* x, const double* y,
                           FieldSample* out) const {
  static const SampleLanes lanes = sample_lanes_for_this_cpu();
  // The lanes' cell indices are 32-bit.
  if (lanes == nullptr || grid_.nx > (1u << 30) || grid_.ny > (1u << 30)) {
    for (std::size_t k = 0; k < n; ++k) out[k] = sample_baseline(x[k], y[k]);
    return;
  }
  const Layout layout{grid_, inv_hx_, inv_hy_, nodes_.data()};
  for (std::size_t k = 0; k < n; k += 8)
    lanes(layout, std::min<std::size_t>(8, n - k), x + k, y + k, out + k);
}

FieldSample FieldMap::sample_baseline(double x, double y) const {
  const double u_max = static_cast<double>(grid_.nx - 1), v_max = static_cast<double>(grid_.ny - 1);
  const double u = (x - grid_.x0) * inv_hx_, v = (y - grid_.y0) * inv_hy_;
  if (!(u >= -kSlack && u <= u_max + kSlack && v >= -kSlack && v <= v_max + kSlack)) return {};
  const double uc = std::clamp(u, 0.0, u_max), vc = std::clamp(v, 0.0, v_max);
  const std::size_t i = std::min(static_cast<std::size_t>(uc), grid_.nx - 2);
  const std::size_t j = std::min(static_cast<std::size_t>(vc), grid_.ny - 2);
  const Node* row = &nodes_[j * grid_.nx + i];
  const Node* const cell[2][2] = {{row, row + 1}, {row + grid_.nx, row + grid_.nx + 1}};
  double c[6];
  weigh_cell_pairs(cell, uc - static_cast<double>(i), vc - static_cast<double>(j), c);
  FieldSample out;
  out.b = {c[0], c[1]};
  out.grad = {c[2] * inv_hx_, c[4] * inv_hy_, c[3] * inv_hx_, c[5] * inv_hy_, 0.0};
  out.inside = true;
  return out;
}

Vec2 FieldMap::node_b(std::size_t i, std::size_t j) const {
  const Node& n = nodes_[j * grid_.nx + i];
  return {n.f[0], n.f[1]};
}

}  // namespace tonerdem::kernels::magnetic
