#include "kernels/pair_block_passes.hpp"

#include <cstdint>

#include "kernels/avx512_lanes.hpp"

namespace tonerdem::kernels {

namespace {

void find_touching_baseline(const ContactLaw& law, SphereView s, PeriodicBox box,
                            const SpherePair* pairs, std::size_t k0, std::size_t k1,
                            std::uint8_t* __restrict touching, double* __restrict eta,
                            TouchingBlock& t) {
  find_touching_pairs(s, box, OneLaw{law}, pairs, k0, k1, touching, eta, t);
}

void evaluate_baseline(const ContactLaw& law, SphereView s, double dt, const TouchingBlock& t,
                       double* __restrict eta, PairResult* __restrict result) {
  for (std::uint32_t j = 0; j < t.n; ++j) evaluate_touching_pair(law, s, dt, t, j, eta, result);
}

// The AVX-512 passes: find_touching_pairs, and contact_force (contact_law.hpp) with
// evaluate_touching_pair, eight pairs per vector, each operation in the scalar order; branches
// become masks, except the uniform ones (the adhesion model) and the friction cap's, taken only
// when a lane slides.

TONERDEM_AVX512_WARNINGS_OFF

using avx512::magnitude;
using avx512::min_image;
using avx512::negate;

/// base[index[0]], ..., base[index[7]] by scalar loads (cheaper than a gather instruction).
template <class Index>
TONERDEM_AVX512 __m512d load8(const double* base, const Index& index) {
  const __m128d l0 = _mm_loadh_pd(_mm_load_sd(base + index[0]), base + index[1]);
  const __m128d l1 = _mm_loadh_pd(_mm_load_sd(base + index[2]), base + index[3]);
  const __m128d l2 = _mm_loadh_pd(_mm_load_sd(base + index[4]), base + index[5]);
  const __m128d l3 = _mm_loadh_pd(_mm_load_sd(base + index[6]), base + index[7]);
  const __m256d lo = _mm256_insertf128_pd(_mm256_castpd128_pd256(l0), l1, 1);
  const __m256d hi = _mm256_insertf128_pd(_mm256_castpd128_pd256(l2), l3, 1);
  return _mm512_insertf64x4(_mm512_castpd256_pd512(lo), hi, 1);
}

/// base[index[l]] = v[l] for the eight lanes l, by scalar stores.
TONERDEM_AVX512 void store8(double* base, const std::uint32_t* index, __m512d v) {
  alignas(64) double lane[8];
  _mm512_store_pd(lane, v);
  for (int l = 0; l < 8; ++l) base[index[l]] = lane[l];
}

/// Software prefetch of the pair arrays this many pairs ahead (16 KB of results): at 10^6
/// spheres a step streams ~20 arrays at once, more than this machine's prefetchers follow
/// (PERFORMANCE.md §1). A prefetch never faults, so the address may lie past an array's end; it is
/// formed as an integer, without pointer arithmetic beyond the array.
constexpr std::size_t prefetch_pairs_ahead = 512;

/// Prefetches the line of at[prefetch_pairs_ahead + extra], to be read or (Write) written.
template <bool Write, class T>
TONERDEM_AVX512 void prefetch_ahead(const T* at, std::size_t extra = 0) {
  const std::uintptr_t address =
      reinterpret_cast<std::uintptr_t>(at) + (prefetch_pairs_ahead + extra) * sizeof(T);
  __builtin_prefetch(reinterpret_cast<const void*>(address), Write ? 1 : 0);
}

/// Sphere a or b of the pairs p[0], p[1], ... (an index for load8).
template <std::uint32_t SpherePair::*Side>
struct PairSide {
  const SpherePair* p;
  std::uint32_t operator[](int l) const { return p[l].*Side; }
};

/// The lanes of v where `keep` is set, packed to the front, stored at out (all eight lanes are
/// written: out has room for them).
TONERDEM_AVX512 void compress_store(std::uint32_t* out, __mmask8 keep, __m256i v) {
  _mm256_storeu_si256(
      reinterpret_cast<__m256i*>(out),
      _mm512_castsi512_si256(_mm512_maskz_compress_epi32(keep, _mm512_castsi256_si512(v))));
}
TONERDEM_AVX512 void compress_store(double* out, __mmask8 keep, __m512d v) {
  _mm512_storeu_pd(out, _mm512_maskz_compress_pd(keep, v));
}

[[gnu::target("avx512f")]] void find_touching_avx512(const ContactLaw& law, SphereView s,
                                                     PeriodicBox box, const SpherePair* pairs,
                                                     std::size_t k0, std::size_t k1,
                                                     std::uint8_t* __restrict touching,
                                                     double* __restrict eta, TouchingBlock& t) {
  const double law_reach = law.reach();
  const __m512d zero = _mm512_setzero_pd();
  const __m512i lane = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
  std::size_t k = k0;
  for (; k + 8 <= k1; k += 8) {
    const SpherePair* p = pairs + k;
    // prefetch_pairs_ahead further on: the pair list's two lines, the springs' line and, every 64
    // pairs, the flags' line.
    prefetch_ahead<false>(p);
    prefetch_ahead<false>(p, 4);
    prefetch_ahead<true>(eta + k);
    if (k % 64 == 0) prefetch_ahead<true>(touching + k);
    const PairSide<&SpherePair::a> a{p};
    const PairSide<&SpherePair::b> b{p};
    const __m512d dx = min_image(_mm512_sub_pd(load8(s.x, b), load8(s.x, a)), box.period_x);
    const __m512d dy = min_image(_mm512_sub_pd(load8(s.y, b), load8(s.y, a)), box.period_y);
    const __m512d r2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    const __m512d reach = _mm512_add_pd(_mm512_add_pd(load8(s.radius, a), load8(s.radius, b)),
                                        _mm512_set1_pd(law_reach));
    const __mmask8 within = _mm512_cmp_pd_mask(r2, _mm512_mul_pd(reach, reach), _CMP_LT_OQ);
    // One byte per pair: 1 within reach, else 0.
    _mm_storel_epi64(reinterpret_cast<__m128i*>(touching + k),
                     _mm512_cvtepi64_epi8(_mm512_maskz_mov_epi64(within, _mm512_set1_epi64(1))));
    _mm512_mask_storeu_pd(eta + k, static_cast<__mmask8>(~within), zero);
    const __m512i ab = _mm512_permutex2var_epi64(
        _mm512_loadu_si512(p), _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0),
        _mm512_loadu_si512(p + 4));  // a | b << 32 of the eight pairs
    const __m256i index =
        _mm512_cvtepi64_epi32(_mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(k)), lane));
    compress_store(t.k + t.n, within, index);
    compress_store(t.a + t.n, within, _mm512_cvtepi64_epi32(ab));
    compress_store(t.b + t.n, within, _mm512_cvtepi64_epi32(_mm512_srli_epi64(ab, 32)));
    compress_store(t.dx + t.n, within, dx);
    compress_store(t.dy + t.n, within, dy);
    compress_store(t.r + t.n, within, r2);
    t.n += static_cast<std::uint32_t>(__builtin_popcount(within));
  }
  find_touching_pairs(s, box, OneLaw{law}, pairs, k, k1, touching, eta, t);
}

/// adhesion_force for eight pairs (gap = -xi), R* = R_a R_b / (R_a + R_b) taken only with adhesion.
TONERDEM_AVX512 __m512d adhesion_forces(const ContactLaw& law, __m512d xi, __m512d r, __m512d ra,
                                        __m512d rb) {
  if (law.adhesion == AdhesionModel::none) return _mm512_setzero_pd();
  const __m512d gap = negate(xi);
  // The force where !(gap >= pull_off), as the scalar test reads (NaN included).
  const __mmask8 within = _mm512_cmp_pd_mask(gap, _mm512_set1_pd(law.pull_off), _CMP_NGE_UQ);
  __m512d d = r;
  if (law.adhesion == AdhesionModel::surface) {
    const __m512d z0 = _mm512_set1_pd(law.z0);
    d = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(gap, z0, _CMP_GT_OQ), z0, gap);
  }
  const __m512d r_star = _mm512_div_pd(_mm512_mul_pd(ra, rb), _mm512_add_pd(ra, rb));
  const __m512d num = _mm512_mul_pd(_mm512_set1_pd(law.hamaker), r_star);
  const __m512d den = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(12.0), d), d);
  return _mm512_maskz_div_pd(within, num, den);
}

/// The low and high halves of v as two records.
TONERDEM_AVX512 void store_pair_of_records(__m512d v, PairResult* low, PairResult* high) {
  _mm256_storeu_pd(&low->fx, _mm512_castpd512_pd256(v));
  _mm256_storeu_pd(&high->fx, _mm512_extractf64x4_pd(v, 1));
}

/// The four loads of pairs j .. j + 7 (one vector each) stored as their eight records.
TONERDEM_AVX512 void store_results(__m512d fx, __m512d fy, __m512d ta, __m512d tb,
                                   const std::uint32_t* k, PairResult* result) {
  // Records 2i and 2i + 1 side by side: [fx fy ta tb] of the even lanes, then of the odd ones.
  const __m512d xy_even = _mm512_unpacklo_pd(fx, fy), xy_odd = _mm512_unpackhi_pd(fx, fy);
  const __m512d t_even = _mm512_unpacklo_pd(ta, tb), t_odd = _mm512_unpackhi_pd(ta, tb);
  // 128-bit lanes: xy of lane l in [l/2], t of lane l in [l/2] (l even; the odd alike).
  const __m512i low = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0);
  const __m512i high = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
  const __m512d r02 = _mm512_permutex2var_pd(xy_even, low, t_even);
  const __m512d r46 = _mm512_permutex2var_pd(xy_even, high, t_even);
  const __m512d r13 = _mm512_permutex2var_pd(xy_odd, low, t_odd);
  const __m512d r57 = _mm512_permutex2var_pd(xy_odd, high, t_odd);
  store_pair_of_records(r02, result + k[0], result + k[2]);
  store_pair_of_records(r13, result + k[1], result + k[3]);
  store_pair_of_records(r46, result + k[4], result + k[6]);
  store_pair_of_records(r57, result + k[5], result + k[7]);
}

[[gnu::target("avx512f")]] void evaluate_avx512(const ContactLaw& law, SphereView s, double dt,
                                                const TouchingBlock& t, double* __restrict eta,
                                                PairResult* __restrict result) {
  static_assert(sizeof(PairResult) == 32);  // store_results writes records of four doubles
  const __m512d zero = _mm512_setzero_pd(), half = _mm512_set1_pd(0.5);
  const __m512d k_n = _mm512_set1_pd(law.k), gamma = _mm512_set1_pd(law.gamma);
  const __m512d minus_k_s = _mm512_set1_pd(-law.k_s), gamma_s = _mm512_set1_pd(law.gamma_s);
  const __m512d mu_s = _mm512_set1_pd(law.mu_s), mu_d = _mm512_set1_pd(law.mu_d);
  const __m512d step = _mm512_set1_pd(dt);
  const std::uint32_t whole = t.n & ~7u;
  for (std::uint32_t j = 0; j < whole; j += 8) {
    for (std::size_t l = 0; l < 8; l += 2) prefetch_ahead<true>(result + t.k[j], l);  // 4 lines
    const std::uint32_t *a = t.a + j, *b = t.b + j;
    const __m512d ra = load8(s.radius, a), rb = load8(s.radius, b);
    const __m512d r = _mm512_loadu_pd(t.r + j), inv_r = _mm512_loadu_pd(t.inv_r + j);
    const __m512d nx = _mm512_mul_pd(_mm512_loadu_pd(t.dx + j), inv_r);
    const __m512d ny = _mm512_mul_pd(_mm512_loadu_pd(t.dy + j), inv_r);
    const __m512d xi = _mm512_sub_pd(_mm512_add_pd(ra, rb), r);
    const __m512d dvx = _mm512_sub_pd(load8(s.vx, b), load8(s.vx, a));
    const __m512d dvy = _mm512_sub_pd(load8(s.vy, b), load8(s.vy, a));
    const __m512d v_n = _mm512_add_pd(_mm512_mul_pd(dvx, nx), _mm512_mul_pd(dvy, ny));
    const __m512d half_xi = _mm512_mul_pd(half, xi);
    const __m512d l_a = _mm512_sub_pd(ra, half_xi), l_b = _mm512_sub_pd(rb, half_xi);
    const __m512d spin =
        _mm512_add_pd(_mm512_mul_pd(load8(s.omega, a), l_a), _mm512_mul_pd(load8(s.omega, b), l_b));
    const __m512d v_s =
        _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(negate(dvx), ny), _mm512_mul_pd(dvy, nx)), spin);
    // contact_force
    const __m512d f_el = _mm512_maskz_sub_pd(_mm512_cmp_pd_mask(xi, zero, _CMP_GT_OQ),
                                             _mm512_mul_pd(k_n, xi), _mm512_mul_pd(gamma, v_n));
    const __m512d f_rep = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(f_el, zero, _CMP_GT_OQ), f_el);
    const __m512d f_adh = adhesion_forces(law, xi, r, ra, rb);
    const __m512d load = _mm512_add_pd(f_rep, f_adh);
    __m512d spring = _mm512_add_pd(load8(eta, t.k + j), _mm512_mul_pd(v_s, step));
    __m512d f_s = _mm512_sub_pd(_mm512_mul_pd(minus_k_s, spring), _mm512_mul_pd(gamma_s, v_s));
    const __m512d cap = _mm512_mul_pd(mu_s, load);
    const __mmask8 slides = _mm512_cmp_pd_mask(magnitude(f_s), cap, _CMP_GT_OQ);
    if (slides != 0) {
      const __m512d dir = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(f_s, zero, _CMP_GT_OQ),
                                               _mm512_set1_pd(-1.0), _mm512_set1_pd(1.0));
      f_s = _mm512_mask_mul_pd(f_s, slides, _mm512_mul_pd(dir, mu_d), load);
      spring = law.k_s > 0.0 ? _mm512_mask_div_pd(spring, slides, _mm512_mul_pd(negate(dir), cap),
                                                  _mm512_set1_pd(law.k_s))
                             : _mm512_mask_mov_pd(spring, slides, zero);
    }
    store8(eta, t.k + j, spring);
    const __m512d f_n = _mm512_sub_pd(f_rep, f_adh);
    store_results(negate(_mm512_sub_pd(_mm512_mul_pd(f_n, nx), _mm512_mul_pd(f_s, ny))),
                  negate(_mm512_add_pd(_mm512_mul_pd(f_n, ny), _mm512_mul_pd(f_s, nx))),
                  _mm512_mul_pd(negate(l_a), f_s), _mm512_mul_pd(negate(l_b), f_s), t.k + j,
                  result);
  }
  for (std::uint32_t j = whole; j < t.n; ++j) evaluate_touching_pair(law, s, dt, t, j, eta, result);
}

TONERDEM_AVX512_WARNINGS_ON

}  // namespace

PairBlockPasses pair_block_passes_baseline() { return {find_touching_baseline, evaluate_baseline}; }

PairBlockPasses pair_block_passes_for_this_cpu() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return {find_touching_avx512, evaluate_avx512};
  return pair_block_passes_baseline();
}

}  // namespace tonerdem::kernels
