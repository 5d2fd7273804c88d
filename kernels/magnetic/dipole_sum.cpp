#include "kernels/magnetic/dipole_sum.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "kernels/parallel.hpp"

namespace tonerdem::kernels::magnetic {
namespace {

/// One grid dimension: origin, cell count, cell size; periodic when the box period is > 0.
struct Axis {
  double origin = 0.0, size = 1.0;
  int cells = 1;
  bool periodic = false;

  int cell(double c) const {
    const double f = std::floor((c - origin) / size);
    if (periodic) {
      const int i = static_cast<int>(f) % cells;
      return i < 0 ? i + cells : i;
    }
    return std::clamp(static_cast<int>(f), 0, cells - 1);
  }
};

/// Cells of at least cell_min along one dimension: the period divided evenly, or the bounding
/// box of the coordinates (which depends on the set of positions, not on their order).
Axis make_axis(const double* c, std::size_t n, double origin, double period, double cell_min) {
  Axis ax;
  if (period > 0.0) {
    ax.periodic = true;
    ax.origin = origin;
    ax.cells = static_cast<int>(std::clamp(std::floor(period / cell_min), 1.0, 1e6));
    ax.size = period / ax.cells;
    return ax;
  }
  const auto [lo, hi] = std::minmax_element(c, c + n);
  ax.origin = *lo;
  ax.size = cell_min;
  ax.cells = static_cast<int>(std::clamp(std::floor((*hi - *lo) / cell_min) + 1.0, 1.0, 1e6));
  return ax;
}

/// Neighbour cells of i in the order i-1, i, i+1, wrapped or clipped, without duplicates (a
/// periodic axis of one or two cells).
int neighbors(const Axis& ax, int i, int out[3]) {
  int n = 0;
  for (int d = -1; d <= 1; ++d) {
    int j = i + d;
    if (ax.periodic) {
      j = (j + ax.cells) % ax.cells;
    } else if (j < 0 || j >= ax.cells) {
      continue;
    }
    if (std::find(out, out + n, j) == out + n) out[n++] = j;
  }
  return n;
}

void add(Vec2& acc, Vec2 v) {
  acc.x += v.x;
  acc.y += v.y;
}

}  // namespace

void dipole_sums_direct(std::size_t n, const double* x, const double* y, const double* mx,
                        const double* my, const PeriodicBox& box, double* out_bx, double* out_by,
                        double* out_fx, double* out_fy) {
  const bool force = out_fx != nullptr && out_fy != nullptr;
  parallel_for(n, [&](std::size_t i) {
    const Vec2 mi{mx[i], my[i]};
    Vec2 b, f;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec2 r{box.dx(x[i] - x[j]), box.dy(y[i] - y[j])};
      const Vec2 mj{mx[j], my[j]};
      add(b, dipole_field(mj, r));
      if (force) add(f, dipole_pair_force(mi, mj, r));
    }
    out_bx[i] = b.x;
    out_by[i] = b.y;
    if (force) {
      out_fx[i] = f.x;
      out_fy[i] = f.y;
    }
  });
}

void DipoleCellSum::bin(std::size_t n, const std::uint32_t* id, const double* x, const double* y,
                        const double* mx, const double* my, const PeriodicBox& box, double r_c) {
  // Cells >= r_c; coarser where the grid would exceed a few cells per particle (a stray
  // particle far out in an open dimension), which keeps memory O(n).
  const double max_cells = std::max(64.0, 4.0 * static_cast<double>(n));
  double cell_min = r_c;
  Axis ax, ay;
  for (;;) {
    ax = make_axis(x, n, box.origin_x, box.period_x, cell_min);
    ay = make_axis(y, n, box.origin_y, box.period_y, cell_min);
    const double cells = static_cast<double>(ax.cells) * ay.cells;
    if (cells <= max_cells) break;
    cell_min *= std::sqrt(cells / max_cells) * 1.01;
  }
  nx_ = ax.cells;
  ny_ = ay.cells;
  periodic_x_ = ax.periodic;
  periodic_y_ = ay.periodic;

  // Binned order: by cell, and by stable ID inside a cell.
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    cell_of_[i] = static_cast<std::uint32_t>(ay.cell(y[i]) * nx_ + ax.cell(x[i]));
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return cell_of_[a] != cell_of_[b] ? cell_of_[a] < cell_of_[b] : id[a] < id[b];
  });
  const std::size_t n_cells = static_cast<std::size_t>(nx_) * ny_;
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  group_first_.clear();
  for (std::size_t c = 0; c < n_cells; ++c)
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; k += dipole_group)
      group_first_.push_back(k);

  xs_.resize(n);
  ys_.resize(n);
  mxs_.resize(n);
  mys_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order_[k];
    xs_[k] = x[i];
    ys_[k] = y[i];
    mxs_[k] = mx[i];
    mys_[k] = my[i];
  }
}

void DipoleCellSum::compute(std::size_t n, const std::uint32_t* id, const double* x,
                            const double* y, const double* mx, const double* my,
                            const PeriodicBox& box, double r_c, double* out_bx, double* out_by,
                            double* out_fx, double* out_fy) {
  if (!(r_c > 0.0) || !std::isfinite(r_c))
    throw std::invalid_argument("dipole cut-off radius must be positive and finite");
  if (n == 0) return;
  bin(n, id, x, y, mx, my, box, r_c);
  const bool force = out_fx != nullptr && out_fy != nullptr;
  const double rc2 = r_c * r_c;
  const Axis ax{0.0, 1.0, nx_, periodic_x_}, ay{0.0, 1.0, ny_, periodic_y_};

  const BinnedDipoles binned{xs_.data(), ys_.data(), mxs_.data(), mys_.data(), cell_start_.data()};
  parallel_for(group_first_.size(), [&](std::size_t g) {
    const std::uint32_t first = group_first_[g], cell = cell_of_[order_[first]];
    const std::uint32_t count = std::min(dipole_group, cell_start_[cell + 1] - first);
    int cols[3], rows[3];
    const int n_cols = neighbors(ax, static_cast<int>(cell % nx_), cols);
    const int n_rows = neighbors(ay, static_cast<int>(cell / nx_), rows);
    std::uint32_t cells[9];  // rows bottom to top, cells left to right
    int n_cells = 0;
    for (int r = 0; r < n_rows; ++r)
      for (int c = 0; c < n_cols; ++c)
        cells[n_cells++] = static_cast<std::uint32_t>(rows[r] * nx_ + cols[c]);
    DipoleGroupSums sums;
    kernel_(binned, {first, count, cells, n_cells}, box, rc2, force, sums);
    for (std::uint32_t l = 0; l < count; ++l) {
      const std::uint32_t i = order_[first + l];
      out_bx[i] = sums.bx[l];
      out_by[i] = sums.by[l];
      if (force) {
        out_fx[i] = sums.fx[l];
        out_fy[i] = sums.fy[l];
      }
    }
  });
}

SelfConsistencyResult self_consistent_moments(std::size_t n, const std::uint32_t* id,
                                              const double* x, const double* y, const double* bm_x,
                                              const double* bm_y, const PeriodicBox& box,
                                              double r_c, const MomentCurve& curve,
                                              const SelfConsistencyParams& params,
                                              DipoleCellSum& sum, double* mx, double* my) {
  if (params.max_iterations < 1 || !(params.tolerance >= 0.0))
    throw std::invalid_argument("self-consistency needs max_iterations >= 1, tolerance >= 0");
  std::vector<double> ba_x(n), ba_y(n);
  SelfConsistencyResult res;
  while (res.iterations < params.max_iterations) {
    sum.compute(n, id, x, y, mx, my, box, r_c, ba_x.data(), ba_y.data(), nullptr, nullptr);
    ++res.iterations;
    double d_max = 0.0, m_max = 0.0;  // max is exact: the result is thread-count independent
#pragma omp parallel for schedule(static) reduction(max : d_max, m_max)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 m = curve(i, {bm_x[i] + ba_x[i], bm_y[i] + ba_y[i]});
      d_max = std::max(d_max, std::hypot(m.x - mx[i], m.y - my[i]));
      m_max = std::max(m_max, std::hypot(m.x, m.y));
      mx[i] = m.x;
      my[i] = m.y;
    }
    res.change = m_max > 0.0 ? d_max / m_max : 0.0;
    if (res.change <= params.tolerance) {
      res.converged = true;
      break;
    }
  }
  return res;
}

}  // namespace tonerdem::kernels::magnetic
