#pragma once
// Contact force kernels: sphere pairs of the Verlet list, and spheres against boundaries of
// infinite mass (plane walls, rotating rollers). Each kernel writes its own outputs only, so the
// loops are data-parallel without atomics; forces are summed per sphere in a fixed order
// (gather_pair_forces), which makes results independent of thread count and storage order.
#include <cstdint>
#include <optional>
#include <vector>

#include "kernels/contact_law.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_block_passes.hpp"
#include "kernels/views.hpp"

namespace tonerdem::kernels {

/// Contact laws of all material pairs: law(ma, mb) = laws[ma * n_materials + mb] (symmetric).
struct ContactLawTable {
  const ContactLaw* laws = nullptr;
  int n_materials = 0;
  const ContactLaw& operator()(std::uint8_t ma, std::uint8_t mb) const {
    return laws[ma * n_materials + mb];
  }
};

/// Per-pair state and results, parallel to the pair list.
struct PairState {
  std::size_t n = 0;
  const SpherePair* pairs = nullptr;
  double* __restrict eta = nullptr;  ///< tangential spring (history) [m]
  std::uint8_t* __restrict touching = nullptr;
  PairResult* __restrict result = nullptr;
  /// Optional (both or neither): the indices of the touching pairs of block b, in increasing
  /// order, at within[b * pair_block + j] for j < within_count[b]. Written by the pair loop, read
  /// by scatter_pair_forces.
  std::uint32_t* __restrict within = nullptr;
  std::uint32_t* __restrict within_count = nullptr;
};

/// The material all spheres share, or none when they mix (or there are no spheres).
std::optional<std::uint8_t> shared_material(const SphereView& s);

/// Evaluates every listed pair; contacts that ended have their history reset to 0. `material` is
/// shared_material(s), which a caller may keep while the spheres stay the same (the law is then
/// hoisted out of the loop).
void compute_pair_forces(const SphereView& s, const PeriodicBox& box, const ContactLawTable& laws,
                         double dt, PairState& state, std::optional<std::uint8_t> material);
/// The same, finding the shared material first.
void compute_pair_forces(const SphereView& s, const PeriodicBox& box, const ContactLawTable& laws,
                         double dt, PairState& state);

/// A task over the spheres [begin, end), referenced, not owned (the callable must outlive it).
class SphereRangeTask {
 public:
  template <class F>
  SphereRangeTask(const F& f)  // NOLINT(google-explicit-constructor): a reference, like a lambda
      : callable_(&f), call_([](const void* c, std::size_t b, std::size_t e) {
          (*static_cast<const F*>(c))(b, e);
        }) {}
  void operator()(std::size_t begin, std::size_t end) const { call_(callable_, begin, end); }

 private:
  const void* callable_;
  void (*call_)(const void*, std::size_t, std::size_t);
};

/// compute_pair_forces, with `finish(begin, end)` run behind it for the spheres all of whose pairs
/// are evaluated, while their results are still in cache. Requires the list sorted by storage
/// index (a, then b; a < b), as the key-sorted list is when the spheres are stored in ID order:
/// once pairs [0, P) are done every sphere below pairs[P].a has all its pairs. On several threads a
/// sphere with a pair in an earlier thread's share is finished after a barrier at the end of the
/// loop. Every sphere is finished once, after all its pairs and before any other pair reads it, so
/// `finish` may update the sphere's own state (the second half-kick). `offsets`/`entries`: the
/// pairs of each sphere in increasing partner ID (the gather's), the first of which is its
/// lowest-numbered pair.
void compute_pair_forces_then(const SphereView& s, const PeriodicBox& box,
                              const ContactLawTable& laws, double dt, PairState& state,
                              std::optional<std::uint8_t> material, const std::uint32_t* offsets,
                              const std::uint32_t* entries, SphereRangeTask finish);

/// Spring energy sum 1/2 k xi^2 + 1/2 k_s eta^2 and the largest overlap of the touching pairs
/// (diagnostics; serial, deterministic).
struct ContactEnergy {
  double elastic = 0.0, max_overlap = 0.0;
};
ContactEnergy pair_contact_energy(const SphereView& s, const PeriodicBox& box,
                                  const ContactLawTable& laws, std::size_t n_pairs,
                                  const SpherePair* pairs, const double* eta,
                                  const std::uint8_t* touching);

/// f[i] = sum over the pairs of sphere i, in increasing partner ID (overwrites f).
void gather_pair_forces(std::size_t n_spheres, const std::uint32_t* offsets,
                        const std::uint32_t* entries, const PairState& state, SphereForces f);

/// The same sums bit for bit, as a pass over the touching pairs in key order after zeroing f: in
/// the key-sorted list the pairs of sphere i come in increasing partner ID too (those with a lower
/// ID have keys (j, i) < (i, k)). It visits only the pairs the pair loop found within reach
/// (state.within, required), so it is cheaper than the gather when few listed pairs touch. On
/// several threads each thread passes over all those pairs and adds to its own range of spheres.
void scatter_pair_forces(std::size_t n_spheres, const PairState& state, SphereForces f);

/// Whether the scatter beats the gather for a list with `touching` of `listed` pairs touching:
/// when fewer than a quarter touch (PERFORMANCE.md §1).
bool scatter_is_cheaper(std::size_t touching, std::size_t listed);

/// The two sums for the spheres [begin, end) only (one thread's share; n_spheres in all), the
/// same bits: for a caller that runs them in one parallel region with other per-sphere stages.
void gather_pair_forces_range(const std::uint32_t* offsets, const std::uint32_t* entries,
                              PairState state, SphereForces f, std::size_t begin, std::size_t end);
void scatter_pair_forces_range(PairState state, SphereForces f, std::size_t n_spheres,
                               std::size_t begin, std::size_t end);

/// Plane wall: points with (x - p).n > 0 are inside the domain. Surface velocity (ux, uy).
struct PlaneWall {
  double px = 0.0, py = 0.0, nx = 0.0, ny = 1.0;
  double ux = 0.0, uy = 0.0;
  std::uint8_t material = 0;
};

/// Rotating rigid cylinder with particles outside it. Surface speed omega * radius.
/// Optional radial surface profile (the "dredger profile" hook): `profile` holds profile_n radial
/// offsets [m] sampled uniformly over one turn in the roller's own frame, interpolated linearly;
/// `angle` is the roller's rotation angle at the current time.
struct Roller {
  double cx = 0.0, cy = 0.0, radius = 0.0, omega = 0.0, angle = 0.0;
  const double* profile = nullptr;
  int profile_n = 0;
  std::uint8_t material = 0;
};

/// Boundary contact state: one history column of n spheres per boundary (walls first, then
/// rollers).
struct BoundaryState {
  double* __restrict eta = nullptr;
  std::uint8_t* __restrict touching = nullptr;
  double* __restrict overlap = nullptr;  ///< per sphere: the largest boundary overlap [m]
  /// Per sphere: whether it may come within a boundary's reach before the next rebuild
  /// (mark_near_boundaries); null: every sphere may.
  const std::uint8_t* __restrict near = nullptr;
};

/// At a rebuild, from the spheres' positions then (x0, y0): near[i] = 0 where sphere i is out of
/// every boundary's reach by more than `margin` (a profiled roller at its highest) and more than
/// `margin` from a periodic edge (where its coordinate may wrap), else 1. A sphere that moves less
/// than margin before the next rebuild stays out of reach while near[i] = 0; its history is
/// reset here (eta 0, not touching), as the exact test of add_boundary_forces_range would.
void mark_near_boundaries(SphereView s, const double* x0, const double* y0, PeriodicBox box,
                          const PlaneWall* walls, int n_walls, const Roller* rollers, int n_rollers,
                          ContactLawTable laws, double margin, BoundaryState state,
                          std::uint8_t* near);

/// Adds the boundary contact forces to f for the spheres [begin, end), boundary by boundary in a
/// fixed order. A sphere with state.near[i] = 0 only gets the additions of nothing and a zero
/// overlap that the exact test would give it.
void add_boundary_forces_range(SphereView s, const PlaneWall* walls, int n_walls,
                               const Roller* rollers, int n_rollers, ContactLawTable laws,
                               double dt, BoundaryState state, SphereForces f, std::size_t begin,
                               std::size_t end);

}  // namespace tonerdem::kernels
