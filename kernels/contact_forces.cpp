#include "kernels/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include "kernels/parallel.hpp"

namespace tonerdem::kernels {

namespace {

/// r = sqrt(r2) in place and inv_r = 1/r: the loop that each ISA version below compiles for its
/// vector width. The divider's throughput per element grows with the width. Square root and
/// division are correctly rounded at any width, and there is no product to contract into an FMA,
/// so the bits do not depend on the version.
[[gnu::always_inline]] inline void root_and_inverse_loop(double* __restrict r,
                                                         double* __restrict inv_r,
                                                         std::uint32_t n) {
  for (std::uint32_t j = 0; j < n; ++j) {
    r[j] = std::sqrt(r[j]);
    inv_r[j] = 1.0 / r[j];
  }
}

[[gnu::target("avx512f")]] void root_and_inverse_avx512(double* __restrict r,
                                                        double* __restrict inv_r, std::uint32_t n) {
  root_and_inverse_loop(r, inv_r, n);
}
[[gnu::target("avx2")]] void root_and_inverse_avx2(double* __restrict r, double* __restrict inv_r,
                                                   std::uint32_t n) {
  root_and_inverse_loop(r, inv_r, n);
}
void root_and_inverse_baseline(double* __restrict r, double* __restrict inv_r, std::uint32_t n) {
  root_and_inverse_loop(r, inv_r, n);
}

using RootAndInverse = void (*)(double*, double*, std::uint32_t);

/// The widest version this CPU runs. Chosen in plain code, not by an ifunc resolver (GCC's
/// target_clones): a resolver runs before ThreadSanitizer's runtime is up and crashes it.
RootAndInverse root_and_inverse_for_this_cpu() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return root_and_inverse_avx512;
  if (__builtin_cpu_supports("avx2")) return root_and_inverse_avx2;
  return root_and_inverse_baseline;
}

void root_and_inverse(double* r, double* inv_r, std::uint32_t n) {
  static const RootAndInverse version = root_and_inverse_for_this_cpu();
  version(r, inv_r, n);
}

/// Blocks [first, end) of the pair list, each in three passes: distances (resets the pairs out of
/// reach and compacts those within it), r and 1/r of the compacted pairs (independent iterations,
/// which vectorise: the divider's latency no longer stalls each pair), then the contact law. The
/// first and the last pass run in AVX-512 vectors where the CPU has them and all spheres share one
/// law (pair_block_passes.hpp). The arithmetic of each pair is that of one pass; only the order of
/// evaluation differs. `law_of(a, b)` picks the material pair's law (hoisted when all spheres share
/// one). The arguments are by value, so that the loops keep them in registers across the stores (a
/// one-byte store may alias anything reached through a pointer).
template <class LawOf>
void pair_blocks(SphereView s, PeriodicBox box, LawOf law_of, double dt, PairState st,
                 std::size_t first, std::size_t end) {
  const std::size_t n = st.n;
  constexpr bool one_law = std::is_same_v<LawOf, OneLaw>;
  static const PairBlockPasses widest = pair_block_passes_for_this_cpu();
  for (std::size_t blk = first; blk < end; ++blk) {
    TouchingBlock t;
    const std::size_t k0 = blk * pair_block, k1 = k0 + pair_block < n ? k0 + pair_block : n;
    if constexpr (one_law)
      widest.find_touching(law_of.law, s, box, st.pairs, k0, k1, st.touching, st.eta, t);
    else
      find_touching_pairs(s, box, law_of, st.pairs, k0, k1, st.touching, st.eta, t);
    if (st.within != nullptr) {
      std::copy(t.k, t.k + t.n, st.within + k0);
      st.within_count[blk] = t.n;
    }
    root_and_inverse(t.r, t.inv_r, t.n);
    if constexpr (one_law) {
      widest.evaluate(law_of.law, s, dt, t, st.eta, st.result);
    } else {
      for (std::uint32_t j = 0; j < t.n; ++j)
        evaluate_touching_pair(law_of(t.a[j], t.b[j]), s, dt, t, j, st.eta, st.result);
    }
  }
}

/// The blocks split statically over the threads.
template <class LawOf>
void pair_loop(const SphereView& s, const PeriodicBox& box, LawOf law_of, double dt,
               const PairState& st) {
  parallel_chunks(pair_block_count(st.n), [&](std::size_t first, std::size_t end) {
    pair_blocks(s, box, law_of, dt, st, first, end);
  });
}

/// Pair blocks between finishing the spheres they complete: 4,096 pairs, whose results (128 KB)
/// are still in L2 when the gather reads them (16 measured ~1% faster than 4 at 10^4 and 10^6).
constexpr std::size_t blocks_per_finish = 16;

/// The pair loop of compute_pair_forces_then: each thread's share of the blocks, then behind it
/// the spheres that share completes; the spheres that also have pairs in an earlier share after
/// the barrier.
template <class LawOf>
void pair_loop_then(const SphereView& s, const PeriodicBox& box, LawOf law_of, double dt,
                    const PairState& st, const std::uint32_t* offsets, const std::uint32_t* entries,
                    SphereRangeTask finish) {
  const std::size_t n = st.n, blocks = pair_block_count(n);
  // Spheres below done(p) have all their pairs in [0, p).
  const auto done = [&](std::size_t p) { return p < n ? std::size_t{st.pairs[p].a} : s.n; };
  const auto first_pair = [&](std::size_t i) {
    return offsets[i] < offsets[i + 1] ? std::size_t{entries[offsets[i]] >> 1} : n;
  };
  const auto share = [&](std::size_t first, std::size_t end, std::vector<IndexRange>& later) {
    const std::size_t p_begin = std::min(first * pair_block, n);
    std::size_t next = first == 0 ? 0 : done(p_begin);  // the first sphere not yet finished
    for (std::size_t blk = first; blk < end;) {
      const std::size_t stop = std::min(blk + blocks_per_finish, end);
      pair_blocks(s, box, law_of, dt, st, blk, stop);
      blk = stop;
      const std::size_t ready = stop == blocks ? s.n : done(stop * pair_block);
      if (p_begin == 0) {
        finish(next, ready);
      } else {
        for (std::size_t i = next; i < ready;) {  // alternate runs: finished now, and later
          const bool now = first_pair(i) >= p_begin;
          std::size_t j = i + 1;
          while (j < ready && (first_pair(j) >= p_begin) == now) ++j;
          if (now)
            finish(i, j);
          else if (!later.empty() && later.back().end == i)
            later.back().end = j;
          else
            later.push_back({i, j});
          i = j;
        }
      }
      next = ready;
    }
  };
  if (blocks == 0) {
    finish(0, s.n);
    return;
  }
  if (runs_inline()) {
    std::vector<IndexRange> none;
    share(0, blocks, none);
    return;
  }
#pragma omp parallel
  {
    std::vector<IndexRange> later;
    const IndexRange c = static_chunk(blocks);
    share(c.begin, c.end, later);
#pragma omp barrier
    for (const IndexRange r : later) finish(r.begin, r.end);
  }
}

}  // namespace

std::optional<std::uint8_t> shared_material(const SphereView& s) {
  if (s.n == 0) return std::nullopt;
  for (std::size_t i = 1; i < s.n; ++i)
    if (s.material[i] != s.material[0]) return std::nullopt;
  return s.material[0];
}

namespace {

/// run(law_of) with law_of(a, b) the law of the material pair: one hoisted law when all spheres
/// share `material`, the table's lookup otherwise.
template <class Run>
void with_law_of(const SphereView& s, const ContactLawTable& laws,
                 std::optional<std::uint8_t> material, Run run) {
  if (material) {
    run(OneLaw{laws(*material, *material)});
  } else {
    run([&](std::uint32_t a, std::uint32_t b) -> const ContactLaw& {
      return laws(s.material[a], s.material[b]);
    });
  }
}

}  // namespace

void compute_pair_forces(const SphereView& s, const PeriodicBox& box, const ContactLawTable& laws,
                         double dt, PairState& st, std::optional<std::uint8_t> material) {
  with_law_of(s, laws, material, [&](auto law_of) { pair_loop(s, box, law_of, dt, st); });
}

void compute_pair_forces_then(const SphereView& s, const PeriodicBox& box,
                              const ContactLawTable& laws, double dt, PairState& st,
                              std::optional<std::uint8_t> material, const std::uint32_t* offsets,
                              const std::uint32_t* entries, SphereRangeTask finish) {
  with_law_of(s, laws, material, [&](auto law_of) {
    pair_loop_then(s, box, law_of, dt, st, offsets, entries, finish);
  });
}

void compute_pair_forces(const SphereView& s, const PeriodicBox& box, const ContactLawTable& laws,
                         double dt, PairState& st) {
  compute_pair_forces(s, box, laws, dt, st, shared_material(s));
}

ContactEnergy pair_contact_energy(const SphereView& s, const PeriodicBox& box,
                                  const ContactLawTable& laws, std::size_t n_pairs,
                                  const SpherePair* pairs, const double* eta,
                                  const std::uint8_t* touching) {
  ContactEnergy e;
  for (std::size_t k = 0; k < n_pairs; ++k) {
    if (!touching[k]) continue;
    const std::uint32_t a = pairs[k].a, b = pairs[k].b;
    const double r = std::hypot(box.dx(s.x[b] - s.x[a]), box.dy(s.y[b] - s.y[a]));
    const double xi = std::fmax(0.0, s.radius[a] + s.radius[b] - r);
    const ContactLaw& law = laws(s.material[a], s.material[b]);
    e.elastic += 0.5 * law.k * xi * xi + 0.5 * law.k_s * eta[k] * eta[k];
    e.max_overlap = std::fmax(e.max_overlap, xi);
  }
  return e;
}

void gather_pair_forces_range(const std::uint32_t* offsets, const std::uint32_t* entries,
                              PairState st, SphereForces f, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    double fx = 0.0, fy = 0.0, tq = 0.0;
    for (std::uint32_t e = offsets[i]; e < offsets[i + 1]; ++e) {
      const std::uint32_t k = entries[e] >> 1;
      if (!st.touching[k]) continue;
      const PairResult& r = st.result[k];
      if (entries[e] & 1u) {
        fx -= r.fx;
        fy -= r.fy;
        tq += r.torque_b;
      } else {
        fx += r.fx;
        fy += r.fy;
        tq += r.torque_a;
      }
    }
    f.fx[i] = fx;
    f.fy[i] = fy;
    f.torque[i] = tq;
  }
}

namespace {

void zero_range(SphereForces f, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    f.fx[i] = 0.0;
    f.fy[i] = 0.0;
    f.torque[i] = 0.0;
  }
}

}  // namespace

void gather_pair_forces(std::size_t n_spheres, const std::uint32_t* offsets,
                        const std::uint32_t* entries, const PairState& st, SphereForces f) {
  parallel_chunks(n_spheres, [&](std::size_t begin, std::size_t end) {
    gather_pair_forces_range(offsets, entries, st, f, begin, end);
  });
}

namespace {

/// The scatter's additions to the spheres [begin, end) (all of them when Whole), in pair order.
template <bool Whole>
void scatter_range(PairState st, SphereForces f, std::size_t begin, std::size_t end) {
  zero_range(f, begin, end);
  const auto owns = [&](std::uint32_t i) { return Whole || (i >= begin && i < end); };
  for (std::size_t blk = 0; blk < pair_block_count(st.n); ++blk)
    for (std::uint32_t j = 0; j < st.within_count[blk]; ++j) {
      const std::uint32_t k = st.within[blk * pair_block + j];
      const std::uint32_t a = st.pairs[k].a, b = st.pairs[k].b;
      const PairResult& r = st.result[k];
      if (owns(a)) {
        f.fx[a] += r.fx;
        f.fy[a] += r.fy;
        f.torque[a] += r.torque_a;
      }
      if (owns(b)) {
        f.fx[b] -= r.fx;
        f.fy[b] -= r.fy;
        f.torque[b] += r.torque_b;
      }
    }
}

}  // namespace

void scatter_pair_forces_range(PairState st, SphereForces f, std::size_t n_spheres,
                               std::size_t begin, std::size_t end) {
  if (begin == 0 && end == n_spheres)
    scatter_range<true>(st, f, begin, end);
  else
    scatter_range<false>(st, f, begin, end);
}

void scatter_pair_forces(std::size_t n_spheres, const PairState& st, SphereForces f) {
  // Each thread owns a range of spheres and makes the additions to those only: the one-thread
  // scatter's additions, split by sphere. Every thread reads all the index lists.
  parallel_chunks(n_spheres, [&](std::size_t begin, std::size_t end) {
    scatter_pair_forces_range(st, f, n_spheres, begin, end);
  });
}

bool scatter_is_cheaper(std::size_t touching, std::size_t listed) { return 4 * touching < listed; }

namespace {

/// Radial offset of a roller's surface profile at world angle phi (linear interpolation).
double profile_offset(const Roller& r, double phi) {
  if (r.profile_n == 0) return 0.0;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double u = (phi - r.angle) / two_pi;
  u = (u - std::floor(u)) * r.profile_n;
  const int i0 = static_cast<int>(u) % r.profile_n, i1 = (i0 + 1) % r.profile_n;
  const double t = u - std::floor(u);
  return (1.0 - t) * r.profile[i0] + t * r.profile[i1];
}

/// Contact of sphere i with a boundary point: n from the sphere centre towards the boundary,
/// (ux, uy) the boundary's surface velocity at the contact. Adds to the sphere's loads.
void boundary_contact(const SphereView& s, std::size_t i, const ContactLaw& law, double xi,
                      double r, double r_star, double nx, double ny, double ux, double uy,
                      double dt, double& eta, double& fx, double& fy, double& tq) {
  const double dvx = ux - s.vx[i], dvy = uy - s.vy[i];
  const double v_n = dvx * nx + dvy * ny;
  const double lever = s.radius[i] - 0.5 * xi;  // to the middle of the overlap, as for pairs
  const double v_s = -dvx * ny + dvy * nx - s.omega[i] * lever;
  const ContactForce f = contact_force(law, xi, r, r_star, v_n, v_s, dt, eta);
  fx -= f.f_n * nx - f.f_s * ny;
  fy -= f.f_n * ny + f.f_s * nx;
  tq -= lever * f.f_s;
}

}  // namespace

void mark_near_boundaries(SphereView s, const double* x0, const double* y0, PeriodicBox box,
                          const PlaneWall* walls, int n_walls, const Roller* rollers, int n_rollers,
                          ContactLawTable laws, double margin, BoundaryState st,
                          std::uint8_t* near) {
  const auto near_edge = [margin](double c, double origin, double period) {
    return period > 0.0 && (c - origin < margin || origin + period - c < margin);
  };
  std::vector<double> highest(static_cast<std::size_t>(n_rollers));  // surface radius at most
  for (int w = 0; w < n_rollers; ++w) {
    const Roller& rl = rollers[w];
    highest[w] = rl.profile_n == 0
                     ? rl.radius
                     : rl.radius + *std::max_element(rl.profile, rl.profile + rl.profile_n);
  }
  parallel_for(s.n, [&](std::size_t i) {
    bool close = near_edge(x0[i], box.origin_x, box.period_x) ||
                 near_edge(y0[i], box.origin_y, box.period_y);
    for (int w = 0; w < n_walls && !close; ++w) {
      const PlaneWall& pw = walls[w];
      const double gap = (x0[i] - pw.px) * pw.nx + (y0[i] - pw.py) * pw.ny - s.radius[i];
      close = gap <= laws(s.material[i], pw.material).reach() + margin;
    }
    for (int w = 0; w < n_rollers && !close; ++w) {
      const Roller& rl = rollers[w];
      const double dx = x0[i] - rl.cx, dy = y0[i] - rl.cy;
      const double far =
          s.radius[i] + highest[w] + laws(s.material[i], rl.material).reach() + margin;
      close = dx * dx + dy * dy <= far * far;
    }
    near[i] = close;
    if (close) return;
    for (int w = 0; w < n_walls + n_rollers; ++w) {
      const std::size_t h = static_cast<std::size_t>(w) * s.n + i;
      st.eta[h] = 0.0;
      st.touching[h] = 0;
    }
  });
}

void add_boundary_forces_range(SphereView s, const PlaneWall* walls, int n_walls,
                               const Roller* rollers, int n_rollers, ContactLawTable laws,
                               double dt, BoundaryState st, SphereForces f, std::size_t begin,
                               std::size_t end) {
  const std::size_t n = s.n;
  for (std::size_t i = begin; i < end; ++i) {
    if (st.near && !st.near[i]) {
      // Out of reach until the next rebuild, its history reset then: the exact test's additions
      // of +0.0 (which turn a -0.0 sum into +0.0) and its zero overlap.
      f.fx[i] += 0.0;
      f.fy[i] += 0.0;
      f.torque[i] += 0.0;
      st.overlap[i] = 0.0;
      continue;
    }
    double fx = 0.0, fy = 0.0, tq = 0.0, max_xi = 0.0;
    for (int w = 0; w < n_walls + n_rollers; ++w) {
      const std::size_t h = static_cast<std::size_t>(w) * n + i;
      const bool is_wall = w < n_walls;
      // The overlap first; the divisions of the normal and the reduced radius only within reach.
      double xi, r, dx = 0.0, dy = 0.0, surface = 0.0;
      std::uint8_t material;
      if (is_wall) {
        const PlaneWall& pw = walls[w];
        r = (s.x[i] - pw.px) * pw.nx + (s.y[i] - pw.py) * pw.ny;  // centre to plane
        xi = s.radius[i] - r;
        material = pw.material;
      } else {
        const Roller& rl = rollers[w - n_walls];
        dx = s.x[i] - rl.cx;
        dy = s.y[i] - rl.cy;
        const double d2 = dx * dx + dy * dy;
        // A smooth roller farther than its reach by a millionth of the distance: out of reach
        // without the square root (the margin is ~10^9 times the rounding of the test below).
        if (rl.profile_n == 0) {
          const double far = s.radius[i] + rl.radius + laws(s.material[i], rl.material).reach();
          if (d2 > far * far * (1.0 + 1e-6)) {
            st.eta[h] = 0.0;
            st.touching[h] = 0;
            continue;
          }
        }
        r = std::sqrt(d2);
        surface =
            rl.profile_n == 0 ? rl.radius : rl.radius + profile_offset(rl, std::atan2(dy, dx));
        xi = s.radius[i] + surface - r;
        material = rl.material;
      }
      const ContactLaw& law = laws(s.material[i], material);
      if (xi <= -law.reach() || (xi <= 0.0 && law.adhesion == AdhesionModel::none)) {
        st.eta[h] = 0.0;
        st.touching[h] = 0;
        continue;
      }
      double nx, ny, ux, uy, r_star;
      if (is_wall) {
        const PlaneWall& pw = walls[w];
        r_star = s.radius[i];  // R_b -> infinity
        nx = -pw.nx;
        ny = -pw.ny;
        ux = pw.ux;
        uy = pw.uy;
      } else {
        const Roller& rl = rollers[w - n_walls];
        r_star = s.radius[i] * surface / (s.radius[i] + surface);
        nx = -dx / r;
        ny = -dy / r;
        ux = rl.omega * surface * ny;  // omega z x (surface * (-n))
        uy = -rl.omega * surface * nx;
      }
      st.touching[h] = 1;
      max_xi = xi > max_xi ? xi : max_xi;
      boundary_contact(s, i, law, xi, r, r_star, nx, ny, ux, uy, dt, st.eta[h], fx, fy, tq);
    }
    f.fx[i] += fx;
    f.fy[i] += fy;
    f.torque[i] += tq;
    st.overlap[i] = max_xi;
  }
}

}  // namespace tonerdem::kernels
