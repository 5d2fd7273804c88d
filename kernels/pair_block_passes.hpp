#pragma once
// Two passes of the pair loop over one block of the pair list (contact_forces.cpp): the distances,
// which find the pairs within reach, and the contact law of those pairs. Each in the x86-64
// baseline's scalar code and, where the CPU has it, in AVX-512 vectors of eight pairs. Every lane
// does the scalar arithmetic in its order, and the kernels are compiled without FMA contraction,
// so both give the same bits (tests/unit/test_pair_block_passes.cpp).
#include <cstddef>
#include <cstdint>

#include "kernels/contact_law.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/views.hpp"

namespace tonerdem::kernels {

/// Loads of one pair on side a (side b gets -f); one record so the gather reads one cache line.
struct PairResult {
  double fx = 0.0, fy = 0.0;              ///< force on a [N]
  double torque_a = 0.0, torque_b = 0.0;  ///< [N m]
};

/// Pairs per block of the pair loop (compute_pair_forces), and the blocks of a list of n pairs.
inline constexpr std::size_t pair_block = 256;
constexpr std::size_t pair_block_count(std::size_t n) { return (n + pair_block - 1) / pair_block; }

/// The touching pairs of one block: their index k in the list, their spheres a and b (storage
/// indices) and their geometry (b's centre minus a's, minimum image; the distance r and 1/r),
/// filled by the pair loop's first two passes.
/// A block's geometry (~9 KB) stays in L1.
struct TouchingBlock {
  std::uint32_t n = 0;
  std::uint32_t k[pair_block], a[pair_block], b[pair_block];
  double dx[pair_block], dy[pair_block], r[pair_block], inv_r[pair_block];
};

/// The law of every pair when all spheres share one material.
struct OneLaw {
  ContactLaw law;
  const ContactLaw& operator()(std::uint32_t, std::uint32_t) const { return law; }
};

/// The pairs [k0, k1) of the list (k1 - k0 <= pair_block): those out of reach get touching[k] = 0
/// and their spring reset (eta[k] = 0); those within reach touching[k] = 1, and are appended to t
/// with r2 in place of r. `law_of(a, b)` is the material pair's law.
template <class LawOf>
[[gnu::always_inline]] inline void find_touching_pairs(const SphereView& s, const PeriodicBox& box,
                                                       const LawOf& law_of, const SpherePair* pairs,
                                                       std::size_t k0, std::size_t k1,
                                                       std::uint8_t* touching, double* eta,
                                                       TouchingBlock& t) {
  for (std::size_t k = k0; k < k1; ++k) {
    const std::uint32_t a = pairs[k].a, b = pairs[k].b;
    const double dx = box.dx(s.x[b] - s.x[a]), dy = box.dy(s.y[b] - s.y[a]);
    const double r2 = dx * dx + dy * dy;
    const double reach = s.radius[a] + s.radius[b] + law_of(a, b).reach();
    const bool within = r2 < reach * reach;
    touching[k] = within;
    if (!within) eta[k] = 0.0;
    t.k[t.n] = static_cast<std::uint32_t>(k);
    t.a[t.n] = a;
    t.b[t.n] = b;
    t.dx[t.n] = dx;
    t.dy[t.n] = dy;
    t.r[t.n] = r2;
    t.n += within;
  }
}

/// Pair j of block t under `law`: advances its spring eta[k] and writes result[k], k = t.k[j].
[[gnu::always_inline]] inline void evaluate_touching_pair(const ContactLaw& law,
                                                          const SphereView& s, double dt,
                                                          const TouchingBlock& t, std::uint32_t j,
                                                          double* __restrict eta,
                                                          PairResult* __restrict result) {
  const std::uint32_t k = t.k[j], a = t.a[j], b = t.b[j];
  const double r = t.r[j], nx = t.dx[j] * t.inv_r[j], ny = t.dy[j] * t.inv_r[j];  // a to b
  const double xi = s.radius[a] + s.radius[b] - r;
  const double dvx = s.vx[b] - s.vx[a], dvy = s.vy[b] - s.vy[a];
  const double v_n = dvx * nx + dvy * ny;
  // Lever arms to the contact point, the middle of the overlap: l_a + l_b = r (eq. 3.21).
  const double l_a = s.radius[a] - 0.5 * xi, l_b = s.radius[b] - 0.5 * xi;
  const double v_s = -dvx * ny + dvy * nx - (s.omega[a] * l_a + s.omega[b] * l_b);
  const double r_star = s.radius[a] * s.radius[b] / (s.radius[a] + s.radius[b]);
  const ContactForce f = contact_force(law, xi, r, r_star, v_n, v_s, dt, eta[k]);
  // Force on b: f_n n + f_s s; on a the opposite. Torques: (l_a n) x F_a, (-l_b n) x F_b.
  result[k] = {-(f.f_n * nx - f.f_s * ny), -(f.f_n * ny + f.f_s * nx), -l_a * f.f_s, -l_b * f.f_s};
}

/// The two passes of a block under one law (all spheres of one material). The views are taken by
/// value, so that the loops keep their pointers in registers across the one-byte stores.
struct PairBlockPasses {
  /// find_touching_pairs; t.n is 0 on entry.
  void (*find_touching)(const ContactLaw& law, SphereView s, PeriodicBox box,
                        const SpherePair* pairs, std::size_t k0, std::size_t k1,
                        std::uint8_t* __restrict touching, double* __restrict eta,
                        TouchingBlock& t);
  /// evaluate_touching_pair for every pair of t, with t.r the distance (no longer r2).
  void (*evaluate)(const ContactLaw& law, SphereView s, double dt, const TouchingBlock& t,
                   double* __restrict eta, PairResult* __restrict result);
};

/// The scalar passes, in the x86-64 baseline's code on any CPU: the reference.
PairBlockPasses pair_block_passes_baseline();

/// The widest versions this CPU runs (AVX-512 where it has it, else the baseline).
PairBlockPasses pair_block_passes_for_this_cpu();

}  // namespace tonerdem::kernels
