#pragma once
// Neighbour search: uniform cell grid + Verlet pair list with a skin (O(N)).
// A pair (a, b) is listed when the surfaces are closer than the skin, |x_a - x_b| < R_a + R_b +
// skin, the spheres belong to different bodies, and id[a] < id[b]. The list comes sorted by the key
// (id[a], id[b]), so its order depends neither on storage order nor on the thread count.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernels/views.hpp"

namespace tonerdem::kernels {

struct SpherePair {
  std::uint32_t a = 0, b = 0;  ///< storage indices, id[a] < id[b]
  std::uint64_t key = 0;       ///< (id[a] << 32) | id[b]
};

/// Reusable buffers of the cell grid, kept between rebuilds to avoid reallocation.
struct NeighborScratch {
  std::vector<std::uint32_t> cell_of, cell_start, cell_items, counts, offsets;
};

/// Cell-list search. Open dimensions use the bounding box of the spheres.
void find_pairs(const SphereView& s, const PeriodicBox& box, double skin, NeighborScratch& scratch,
                std::vector<SpherePair>& out);

/// O(N^2) reference with the same contract (tests, tiny systems).
void find_pairs_brute_force(const SphereView& s, const PeriodicBox& box, double skin,
                            std::vector<SpherePair>& out);

/// Incidence lists: for each sphere, its entries (pair index << 1 | side, side 1 = b) ordered by
/// the partner's ID. Requires `pairs` sorted by key.
void build_incidence(const std::vector<SpherePair>& pairs, std::size_t n_spheres,
                     std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& entries);

/// Whether one of the spheres [begin, end) lies farther than sqrt(limit2) from its position at the
/// last build (x0, y0; minimum image): the list may then miss a pair within reach.
inline bool moved_beyond(const double* x, const double* y, const double* x0, const double* y0,
                         PeriodicBox box, double limit2, std::size_t begin, std::size_t end) {
  bool any = false;
  for (std::size_t i = begin; i < end; ++i) {
    const double dx = box.dx(x[i] - x0[i]), dy = box.dy(y[i] - y0[i]);
    any = dx * dx + dy * dy > limit2 || any;
  }
  return any;
}

}  // namespace tonerdem::kernels
