#include "kernels/magnetic/field_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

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
/// the cell's left and right node), v1 (node slopes), and d0, d1 their s-derivatives; each in
/// both lanes of a Pair, to weight both components.
struct Hermite {
  Pair v0[2], v1[2], d0[2], d1[2];
  explicit Hermite(double x) {
    const Pair s = {x, x}, s2 = s * s, s3 = s2 * s;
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

/// FieldMap::WeighCell in SSE2 pairs (the lanes Bx, By): for each node and each of its four values
/// (f, fs, ft, fst) a weight that is a product of an s- and a t-basis function; the node's four
/// terms are summed in that order and added to the running sum, node by node.
void weigh_cell_pairs(const FieldMap::Node* const (&n)[2][2], double s, double t,
                      double (&out)[6]) {
  const Hermite hs(s), ht(t);
  Pair f = {0.0, 0.0}, fs = {0.0, 0.0}, ft = {0.0, 0.0};  // lanes Bx, By
  for (int b = 0; b < 2; ++b) {
    for (int a = 0; a < 2; ++a) {
      const FieldMap::Node& node = *n[b][a];
      const Pair nf = load_pair(node.f), nfs = load_pair(node.fs), nft = load_pair(node.ft),
                 nfst = load_pair(node.fst);
      // Weights of the node's f, fs, ft, fst in the value, its s- and its t-derivative.
      const Pair w[4] = {hs.v0[a] * ht.v0[b], hs.v1[a] * ht.v0[b], hs.v0[a] * ht.v1[b],
                         hs.v1[a] * ht.v1[b]};
      const Pair ws[4] = {hs.d0[a] * ht.v0[b], hs.d1[a] * ht.v0[b], hs.d0[a] * ht.v1[b],
                          hs.d1[a] * ht.v1[b]};
      const Pair wt[4] = {hs.v0[a] * ht.d0[b], hs.v1[a] * ht.d0[b], hs.v0[a] * ht.d1[b],
                          hs.v1[a] * ht.d1[b]};
      f += w[0] * nf + w[1] * nfs + w[2] * nft + w[3] * nfst;
      fs += ws[0] * nf + ws[1] * nfs + ws[2] * nft + ws[3] * nfst;
      ft += wt[0] * nf + wt[1] * nfs + wt[2] * nft + wt[3] * nfst;
    }
  }
  out[0] = f[0], out[1] = f[1], out[2] = fs[0], out[3] = fs[1], out[4] = ft[0], out[5] = ft[1];
}

/// The same arithmetic, lane for lane, with f, fs and ft side by side in one AVX-512 vector
/// (lanes 6, 7 repeat f and are dropped): per node 4 weight products, 4 products and 4 additions
/// instead of 12, 12 and 12 pairs. The kernels are compiled without FMA contraction, so every
/// product and sum rounds as in the SSE2 version (test_field_map.cpp checks the bits).
using Lanes = double __attribute__((vector_size(64)));

[[gnu::target("avx512f")]] void weigh_cell_avx512(const FieldMap::Node* const (&n)[2][2], double s,
                                                  double t, double (&out)[6]) {
  const Hermite hs(s), ht(t);
  // s-weights: value, value, s-derivative, s-derivative, value, value (the lanes of f, fs, ft);
  // the t-weights alike, with the t-derivative in the lanes of ft.
  Lanes sum = {};
  for (int b = 0; b < 2; ++b) {
    const double tv0 = ht.v0[b][0], td0 = ht.d0[b][0], tv1 = ht.v1[b][0], td1 = ht.d1[b][0];
    const Lanes t0 = {tv0, tv0, tv0, tv0, td0, td0, tv0, tv0};
    const Lanes t1 = {tv1, tv1, tv1, tv1, td1, td1, tv1, tv1};
    for (int a = 0; a < 2; ++a) {
      const double sv0 = hs.v0[a][0], sd0 = hs.d0[a][0], sv1 = hs.v1[a][0], sd1 = hs.d1[a][0];
      const Lanes s0 = {sv0, sv0, sd0, sd0, sv0, sv0, sv0, sv0};
      const Lanes s1 = {sv1, sv1, sd1, sd1, sv1, sv1, sv1, sv1};
      const FieldMap::Node& nd = *n[b][a];
      const Lanes nf = {nd.f[0], nd.f[1], nd.f[0], nd.f[1], nd.f[0], nd.f[1], nd.f[0], nd.f[1]};
      const Lanes nfs = {nd.fs[0], nd.fs[1], nd.fs[0], nd.fs[1],
                         nd.fs[0], nd.fs[1], nd.fs[0], nd.fs[1]};
      const Lanes nft = {nd.ft[0], nd.ft[1], nd.ft[0], nd.ft[1],
                         nd.ft[0], nd.ft[1], nd.ft[0], nd.ft[1]};
      const Lanes nfst = {nd.fst[0], nd.fst[1], nd.fst[0], nd.fst[1],
                          nd.fst[0], nd.fst[1], nd.fst[0], nd.fst[1]};
      sum += s0 * t0 * nf + s1 * t0 * nfs + s0 * t1 * nft + s1 * t1 * nfst;
    }
  }
  for (int k = 0; k < 6; ++k) out[k] = sum[k];
}

/// The AVX-512 version where the CPU runs it (chosen in plain code: see contact_forces.cpp).
FieldMap::WeighCell weigh_cell_for_this_cpu() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") ? weigh_cell_avx512 : weigh_cell_pairs;
}

}  // namespace

FieldSample FieldMap::sample(double x, double y) const {
  static const WeighCell widest = weigh_cell_for_this_cpu();
  return sample_using(widest, x, y);
}

FieldSample FieldMap::sample_baseline(double x, double y) const {
  return sample_using(weigh_cell_pairs, x, y);
}

FieldSample FieldMap::sample_using(WeighCell weigh_cell, double x, double y) const {
  constexpr double kSlack = 1e-9;  // [spacings]
  const double u_max = static_cast<double>(grid_.nx - 1), v_max = static_cast<double>(grid_.ny - 1);
  const double u = (x - grid_.x0) * inv_hx_, v = (y - grid_.y0) * inv_hy_;
  if (!(u >= -kSlack && u <= u_max + kSlack && v >= -kSlack && v <= v_max + kSlack)) return {};
  const double uc = std::clamp(u, 0.0, u_max), vc = std::clamp(v, 0.0, v_max);
  const std::size_t i = std::min(static_cast<std::size_t>(uc), grid_.nx - 2);
  const std::size_t j = std::min(static_cast<std::size_t>(vc), grid_.ny - 2);
  const Node* row = &nodes_[j * grid_.nx + i];
  const Node* const cell[2][2] = {{row, row + 1}, {row + grid_.nx, row + grid_.nx + 1}};
  double c[6];
  weigh_cell(cell, uc - static_cast<double>(i), vc - static_cast<double>(j), c);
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
