#pragma once
// Helpers of the AVX-512 versions of the kernels (pair_block_passes.cpp, magnetic/
// dipole_group_sums.cpp, magnetic/field_map.cpp): eight doubles per vector, each lane doing the
// scalar code's arithmetic. Include only in a translation unit that chooses the version at run time
// (__builtin_cpu_supports): these functions are compiled for AVX-512 whatever the build's target.
#include <immintrin.h>

#include <cstdint>

/// An AVX-512 helper, inlined into its AVX-512 caller.
#define TONERDEM_AVX512 [[gnu::target("avx512f"), gnu::always_inline]] inline

/// Around the AVX-512 code: GCC 12's intrinsics leave the unused lanes of a result "undefined" by
/// initialising a variable with itself, which -W(maybe-)uninitialized reports where they are
/// inlined.
#if defined(__GNUC__) && !defined(__clang__)
#define TONERDEM_AVX512_WARNINGS_OFF                                                   \
  _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wuninitialized\"") \
      _Pragma("GCC diagnostic ignored \"-Wmaybe-uninitialized\"")
#define TONERDEM_AVX512_WARNINGS_ON _Pragma("GCC diagnostic pop")
#else
#define TONERDEM_AVX512_WARNINGS_OFF
#define TONERDEM_AVX512_WARNINGS_ON
#endif

namespace tonerdem::kernels::avx512 {

TONERDEM_AVX512 __m512d negate(__m512d v) {
  return _mm512_castsi512_pd(
      _mm512_xor_si512(_mm512_castpd_si512(v), _mm512_set1_epi64(INT64_MIN)));
}

TONERDEM_AVX512 __m512d magnitude(__m512d v) {
  return _mm512_castsi512_pd(
      _mm512_and_si512(_mm512_castpd_si512(v), _mm512_set1_epi64(INT64_MAX)));
}

/// PeriodicBox::min_image of eight differences.
TONERDEM_AVX512 __m512d min_image(__m512d d, double period) {
  const __m512d half = _mm512_set1_pd(0.5 * period), shift = _mm512_set1_pd(period);
  const __mmask8 periodic = period > 0.0 ? 0xff : 0;
  const __m512d down =
      _mm512_maskz_mov_pd(periodic & _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ), shift);
  const __m512d up =
      _mm512_maskz_mov_pd(periodic & _mm512_cmp_pd_mask(d, negate(half), _CMP_LT_OQ), shift);
  return _mm512_sub_pd(d, _mm512_sub_pd(down, up));
}

}  // namespace tonerdem::kernels::avx512
