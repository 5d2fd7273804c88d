#include "kernels/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/parallel.hpp"

namespace tonerdem::kernels {
namespace {

std::uint64_t pair_key(std::uint32_t ida, std::uint32_t idb) {
  return (static_cast<std::uint64_t>(ida) << 32) | idb;
}

bool within(const SphereView& s, const PeriodicBox& box, double skin, std::uint32_t a,
            std::uint32_t b) {
  if (s.body[a] == s.body[b] || s.id[a] >= s.id[b]) return false;
  const double dx = box.dx(s.x[b] - s.x[a]), dy = box.dy(s.y[b] - s.y[a]);
  const double cut = s.radius[a] + s.radius[b] + skin;
  return dx * dx + dy * dy < cut * cut;
}

void sort_by_key(std::vector<SpherePair>& pairs) {
  std::sort(pairs.begin(), pairs.end(),
            [](const SpherePair& p, const SpherePair& q) { return p.key < q.key; });
}

/// One grid dimension: origin, cell count, cell size; periodic when period > 0.
struct Axis {
  double origin = 0.0, size = 1.0;
  int cells = 1;
  bool periodic = false;

  int cell(double x) const {
    const double c = std::floor((x - origin) / size);
    if (periodic) {
      const int i = static_cast<int>(c) % cells;
      return i < 0 ? i + cells : i;
    }
    return std::clamp(static_cast<int>(c), 0, cells - 1);
  }
  /// Neighbour cells of i (i-1, i, i+1), wrapped or clipped, without duplicates.
  int neighbors(int i, int out[3]) const {
    int n = 0;
    for (int d = -1; d <= 1; ++d) {
      int j = i + d;
      if (periodic)
        j = (j % cells + cells) % cells;
      else if (j < 0 || j >= cells)
        continue;
      if (std::find(out, out + n, j) == out + n) out[n++] = j;
    }
    return n;
  }
};

Axis make_axis(const double* c, std::size_t n, double origin, double period, double cell_min) {
  Axis ax;
  if (period > 0.0) {
    ax.periodic = true;
    ax.origin = origin;
    ax.cells = std::max(1, static_cast<int>(std::floor(period / cell_min)));
    ax.size = period / ax.cells;
    return ax;
  }
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  for (std::size_t i = 0; i < n; ++i) {
    lo = std::min(lo, c[i]);
    hi = std::max(hi, c[i]);
  }
  ax.origin = lo;
  ax.size = cell_min;
  ax.cells = std::clamp(static_cast<int>((hi - lo) / cell_min) + 1, 1, 1 << 20);
  if (ax.cells == 1 << 20) ax.size = (hi - lo) / (ax.cells - 1);
  return ax;
}

}  // namespace

void find_pairs(const SphereView& s, const PeriodicBox& box, double skin, NeighborScratch& w,
                std::vector<SpherePair>& out) {
  out.clear();
  const std::size_t n = s.n;
  if (n == 0) return;
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) r_max = std::max(r_max, s.radius[i]);
  const double cell_min = 2.0 * r_max + skin;
  const Axis ax = make_axis(s.x, n, box.origin_x, box.period_x, cell_min);
  const Axis ay = make_axis(s.y, n, box.origin_y, box.period_y, cell_min);
  const std::size_t n_cells = static_cast<std::size_t>(ax.cells) * ay.cells;

  // Counting sort of the spheres into cells.
  w.cell_of.resize(n);
  w.cell_start.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    w.cell_of[i] = static_cast<std::uint32_t>(ay.cell(s.y[i]) * ax.cells + ax.cell(s.x[i]));
    ++w.cell_start[w.cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) w.cell_start[c + 1] += w.cell_start[c];
  w.cell_items.resize(n);
  w.counts.assign(w.cell_start.begin(), w.cell_start.end() - 1);  // fill cursors
  for (std::size_t i = 0; i < n; ++i)
    w.cell_items[w.counts[w.cell_of[i]]++] = static_cast<std::uint32_t>(i);

  // Two passes over the spheres (count, then fill at prefix offsets): parallel and race-free.
  const auto visit = [&](std::uint32_t a, auto&& emit) {
    const int cx = static_cast<int>(w.cell_of[a] % ax.cells);
    const int cy = static_cast<int>(w.cell_of[a] / ax.cells);
    int nxs[3], nys[3];
    const int mx = ax.neighbors(cx, nxs), my = ay.neighbors(cy, nys);
    for (int j = 0; j < my; ++j)
      for (int i = 0; i < mx; ++i) {
        const std::size_t c = static_cast<std::size_t>(nys[j]) * ax.cells + nxs[i];
        for (std::uint32_t k = w.cell_start[c]; k < w.cell_start[c + 1]; ++k) {
          const std::uint32_t b = w.cell_items[k];
          if (within(s, box, skin, a, b)) emit(b);
        }
      }
  };
  w.counts.assign(n + 1, 0);
  parallel_for(n, [&](std::size_t a) {
    std::uint32_t c = 0;
    visit(static_cast<std::uint32_t>(a), [&](std::uint32_t) { ++c; });
    w.counts[a + 1] = c;
  });
  for (std::size_t a = 0; a < n; ++a) w.counts[a + 1] += w.counts[a];
  out.resize(w.counts[n]);
  parallel_for(n, [&](std::size_t a) {
    std::uint32_t k = w.counts[a];
    const auto ua = static_cast<std::uint32_t>(a);
    visit(ua, [&](std::uint32_t b) { out[k++] = {ua, b, pair_key(s.id[ua], s.id[b])}; });
  });
  sort_by_key(out);
}

void find_pairs_brute_force(const SphereView& s, const PeriodicBox& box, double skin,
                            std::vector<SpherePair>& out) {
  out.clear();
  for (std::uint32_t a = 0; a < s.n; ++a)
    for (std::uint32_t b = 0; b < s.n; ++b)
      if (within(s, box, skin, a, b)) out.push_back({a, b, pair_key(s.id[a], s.id[b])});
  sort_by_key(out);
}

void build_incidence(const std::vector<SpherePair>& pairs, std::size_t n_spheres,
                     std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& entries) {
  offsets.assign(n_spheres + 1, 0);
  for (const SpherePair& p : pairs) {
    ++offsets[p.a + 1];
    ++offsets[p.b + 1];
  }
  for (std::size_t i = 0; i < n_spheres; ++i) offsets[i + 1] += offsets[i];
  entries.resize(offsets[n_spheres]);
  std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end() - 1);
  // Pairs come sorted by (id_a, id_b): for a sphere, the pairs where it is side b (partner ID
  // smaller) precede those where it is side a (partner ID larger), each in increasing partner ID.
  for (std::uint32_t k = 0; k < pairs.size(); ++k) {
    entries[cursor[pairs[k].a]++] = k << 1;
    entries[cursor[pairs[k].b]++] = (k << 1) | 1u;
  }
}

}  // namespace tonerdem::kernels
