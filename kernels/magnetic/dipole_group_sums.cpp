#include "kernels/magnetic/dipole_group_sums.hpp"

#include "kernels/avx512_lanes.hpp"
#include "kernels/magnetic/dipole.hpp"

namespace tonerdem::kernels::magnetic {
namespace {

void group_sums_baseline(const BinnedDipoles& d, const DipoleGroup& g, const PeriodicBox& box,
                         double rc2, bool force, DipoleGroupSums& out) {
  for (std::uint32_t l = 0; l < g.count; ++l) {
    const std::uint32_t k = g.first + l;
    const double xi = d.x[k], yi = d.y[k];
    const Vec2 mi{d.mx[k], d.my[k]};
    Vec2 b, f;
    for (int c = 0; c < g.n_cells; ++c)
      for (std::uint32_t s = d.cell_start[g.cells[c]]; s < d.cell_start[g.cells[c] + 1]; ++s) {
        if (s == k) continue;
        const Vec2 r{box.dx(xi - d.x[s]), box.dy(yi - d.y[s])};
        if (r.x * r.x + r.y * r.y >= rc2) continue;
        const Vec2 mj{d.mx[s], d.my[s]};
        const Vec2 bj = dipole_field(mj, r);
        b.x += bj.x;
        b.y += bj.y;
        if (!force) continue;
        const Vec2 fj = dipole_pair_force(mi, mj, r);
        f.x += fj.x;
        f.y += fj.y;
      }
    out.bx[l] = b.x;
    out.by[l] = b.y;
    out.fx[l] = f.x;
    out.fy[l] = f.y;
  }
}

TONERDEM_AVX512_WARNINGS_OFF

/// dipole_field and dipole_pair_force (dipole.hpp) lane for lane, in their order of operations
/// (the field's m.r carries the + m_z r_z = + 0.0 of dipole_field_3d). A lane adds only where
/// `in` is set: the partner is within r_c and is not the lane's own particle.
[[gnu::target("avx512f")]] void group_sums_avx512(const BinnedDipoles& d, const DipoleGroup& g,
                                                  const PeriodicBox& box, double rc2, bool force,
                                                  DipoleGroupSums& out) {
  const auto lanes = static_cast<__mmask8>((1u << g.count) - 1u);
  const __m512d xi = _mm512_maskz_loadu_pd(lanes, d.x + g.first);
  const __m512d yi = _mm512_maskz_loadu_pd(lanes, d.y + g.first);
  const __m512d mix = _mm512_maskz_loadu_pd(lanes, d.mx + g.first);
  const __m512d miy = _mm512_maskz_loadu_pd(lanes, d.my + g.first);
  const __m512d cut = _mm512_set1_pd(rc2), zero = _mm512_setzero_pd();
  const __m512d one = _mm512_set1_pd(1.0), three = _mm512_set1_pd(3.0), five = _mm512_set1_pd(5.0);
  const __m512d prefactor = _mm512_set1_pd(kDipolePrefactor);
  const __m512d force_prefactor = _mm512_set1_pd(3.0 * kDipolePrefactor);
  __m512d bx = zero, by = zero, fx = zero, fy = zero;
  for (int c = 0; c < g.n_cells; ++c)
    for (std::uint32_t s = d.cell_start[g.cells[c]]; s < d.cell_start[g.cells[c] + 1]; ++s) {
      const __m512d dx = avx512::min_image(xi - _mm512_set1_pd(d.x[s]), box.period_x);
      const __m512d dy = avx512::min_image(yi - _mm512_set1_pd(d.y[s]), box.period_y);
      const __m512d r2 = dx * dx + dy * dy;
      __mmask8 in = lanes & _mm512_cmp_pd_mask(r2, cut, _CMP_NGE_UQ);
      if (s - g.first < g.count) in &= static_cast<__mmask8>(~(1u << (s - g.first)));
      if (in == 0) continue;
      const __m512d mjx = _mm512_set1_pd(d.mx[s]), mjy = _mm512_set1_pd(d.my[s]);
      const __m512d root = _mm512_sqrt_pd(r2);
      const __m512d inv_r3 = one / (r2 * root);
      const __m512d cb = three * ((mjx * dx + mjy * dy) + zero) / r2;
      bx = _mm512_mask_add_pd(bx, in, bx, prefactor * inv_r3 * (cb * dx - mjx));
      by = _mm512_mask_add_pd(by, in, by, prefactor * inv_r3 * (cb * dy - mjy));
      if (!force) continue;
      const __m512d k = force_prefactor / (r2 * r2 * root);
      const __m512d mi_r = mix * dx + miy * dy, mj_r = mjx * dx + mjy * dy;
      const __m512d cf = mix * mjx + miy * mjy - five * mi_r * mj_r / r2;
      fx = _mm512_mask_add_pd(fx, in, fx, k * (mi_r * mjx + mj_r * mix + cf * dx));
      fy = _mm512_mask_add_pd(fy, in, fy, k * (mi_r * mjy + mj_r * miy + cf * dy));
    }
  _mm512_storeu_pd(out.bx, bx);
  _mm512_storeu_pd(out.by, by);
  _mm512_storeu_pd(out.fx, fx);
  _mm512_storeu_pd(out.fy, fy);
}

TONERDEM_AVX512_WARNINGS_ON

}  // namespace

DipoleGroupKernel dipole_group_kernel_baseline() { return group_sums_baseline; }

DipoleGroupKernel dipole_group_kernel_for_this_cpu() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") ? group_sums_avx512 : group_sums_baseline;
}

}  // namespace tonerdem::kernels::magnetic
