#pragma once
// A magnet field B = (Bx, By) given on a regular 2-D grid (a Flux2D-like field map, paper §5),
// interpolated smoothly for the force F = (m . grad) B (eq. 5.19). Scheme, accuracy and file
// layouts: docs/physics-magnetic.md §1-2.
//
// Scheme: bicubic Hermite interpolation per cell (tensor product of the 1-D cubic Hermite basis
// h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = 3s^2 - 2s^3, h11 = s^3 - s^2; de Boor, A
// Practical Guide to Splines, 2001, ch. IV) of the node values f, dF/dx, dF/dy, d2F/dxdy. The
// node derivatives are finite differences of the node values along the grid lines:
//   interior (2 nodes from the edge):  f'_k = (f_{k-2} - 8 f_{k-1} + 8 f_{k+1} - f_{k+2}) / (12 h),
//   edge nodes k = 0, 1 (mirrored at the far edge): the 4-point cubic stencils
//     f'_0 = (-11 f_0 + 18 f_1 - 9 f_2 + 2 f_3) / (6 h),  f'_1 = (-2 f_0 - 3 f_1 + 6 f_2 - f_3) /
//     (6 h),
//   and d2F/dxdy = the y stencil applied to dF/dx. Every stencil is exact for cubics, so any
//   field that is a cubic polynomial in x times a cubic in y (bicubic) is reproduced exactly.
// The interpolant is C1 across cell edges (shared node values and derivatives). Accuracy for a
// smooth field: B to O(h^4), grad B to O(h^3) (the Hermite remainder is O(h^4) and the node
// derivatives are at least third order). grad B is the exact derivative of the interpolant, so
// the interpolated force field is consistent with the interpolated B; it is not exactly curl- or
// divergence-free (the errors are of the interpolation order).
//
// Outside the grid, sample() returns zero B and zero grad B with inside = false: no magnet force
// (and no induced moment) rather than an extrapolated one. A polynomial extrapolation of a field
// that steepens towards the magnet can produce arbitrarily large, wrong forces; clamping to the
// edge value keeps a moment but no force, a discontinuous field that hides the error. The flag
// lets the caller count or report particles outside the map, which should cover the whole domain.
#include <cstddef>
#include <span>
#include <vector>

#include "kernels/magnetic/dipole.hpp"

namespace tonerdem::kernels::magnetic {

/// A regular grid: node (i, j) at (x0 + i hx, y0 + j hy), 0 <= i < nx, 0 <= j < ny, stored
/// row-major (x fastest): index j nx + i.
struct FieldMapGrid {
  double x0 = 0.0, y0 = 0.0;   ///< first node [m]
  double hx = 0.0, hy = 0.0;   ///< node spacing [m], > 0
  std::size_t nx = 0, ny = 0;  ///< nodes per direction, >= FieldMap::kMinNodes
};

/// B and its gradient at one point, from the interpolant.
struct FieldSample {
  Vec2 b;               ///< B [T]
  FieldGradient grad;   ///< dB_i/dx_j [T/m]; zz = 0 (the map does not depend on z)
  bool inside = false;  ///< false: the point is outside the grid (or not finite); b, grad zero
};

/// An interpolated field map. Immutable after construction: sample() is const, thread-safe and
/// allocation-free.
class FieldMap {
 public:
  /// Minimum nodes per direction: the cubic edge stencils need 4.
  static constexpr std::size_t kMinNodes = 4;

  /// Node values Bx, By [T], row-major (size nx ny each). Throws std::invalid_argument naming the
  /// problem if the grid is too small, a spacing is not positive and finite, the origin or the far
  /// corner is not finite, a size differs from nx ny, or a value is not finite.
  FieldMap(const FieldMapGrid& grid, std::span<const double> bx, std::span<const double> by);

  /// B and grad B of the interpolant at (x, y) [m]. Inside means within the closed rectangle of
  /// the nodes, widened by 1e-9 spacings to absorb rounding of coordinates on the edge.
  /// Evaluated as sample_each of one point; the same bits as sample_baseline().
  [[nodiscard]] FieldSample sample(double x, double y) const;
  /// sample() with the x86-64 baseline's code (SSE2) on any CPU: the reference that the wider
  /// version must equal bit for bit.
  [[nodiscard]] FieldSample sample_baseline(double x, double y) const;
  /// out[k] = sample(x[k], y[k]) for k < n, the same bits; eight points per AVX-512 vector (a lane
  /// each) where the CPU has it.
  void sample_each(std::size_t n, const double* x, const double* y, FieldSample* out) const;

  [[nodiscard]] const FieldMapGrid& grid() const { return grid_; }
  /// The node value B at node (i, j) [T], i < nx, j < ny (unchecked).
  [[nodiscard]] Vec2 node_b(std::size_t i, std::size_t j) const;

  /// Per node (public for the AVX-512 version of the interpolation): value and derivatives in index
  /// units (h dF/dx, h dF/dy, hx hy d2F/dxdy), for component 0 (Bx) and 1 (By): 64 bytes, all a
  /// query needs from the node, aligned to one cache line (a query reads two pairs of adjacent
  /// nodes: two lines each instead of three).
  struct alignas(64) Node {
    double f[2], fs[2], ft[2], fst[2];
  };
  static_assert(sizeof(Node) == 64);
  /// What a query reads (public for the ISA versions of sample_each).
  struct Layout {
    const FieldMapGrid& grid;
    double inv_hx, inv_hy;
    const Node* nodes;
  };
  /// Up to eight points [0, count) of x, y sampled at once (sample_each's kernel).
  using SampleLanes = void (*)(const Layout& map, std::size_t count, const double* x,
                               const double* y, FieldSample* out);

 private:
  FieldMapGrid grid_;
  double inv_hx_ = 0.0, inv_hy_ = 0.0;
  std::vector<Node> nodes_;
};

/// Samples field(Vec2 p) -> Vec2 B [T] at every node of `grid` into a FieldMap (for analytic
/// fields, e.g. magnet_field of magnet_blocks.hpp).
template <class Field>
FieldMap tabulate_field_map(const FieldMapGrid& grid, Field&& field) {
  std::vector<double> bx(grid.nx * grid.ny), by(grid.nx * grid.ny);
  for (std::size_t j = 0; j < grid.ny; ++j) {
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const Vec2 b = field(Vec2{grid.x0 + static_cast<double>(i) * grid.hx,
                                grid.y0 + static_cast<double>(j) * grid.hy});
      bx[j * grid.nx + i] = b.x;
      by[j * grid.nx + i] = b.y;
    }
  }
  return FieldMap(grid, bx, by);
}

}  // namespace tonerdem::kernels::magnetic
