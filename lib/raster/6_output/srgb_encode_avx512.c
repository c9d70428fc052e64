/* srgb_encode_avx512.c - nrm_srgb_encode_() on AVX-512F, 16 values at a
 * time: the estimate of srgb_lut.h, and for the lanes near a threshold the
 * portable loop's operations (srgb_encode_body.h) with one gather; built
 * with -mavx512f and called only where the CPU has it. */
#include "raster/6_output/srgb_lut.h"
#if defined(__AVX512F__)
#include <immintrin.h>

/* The table's levels of the lanes of `want` (the others 0). */
static inline __m512i table_levels(const nrm_srgb_lut_ *t, __m512i bits, __mmask16 want)
{
    const __m512i lo = _mm512_set1_epi32(NRM_SRGB_LUT_E0 << 7), zero = _mm512_setzero_si512();
    __m512i idx = _mm512_min_epi32(_mm512_max_epi32(_mm512_sub_epi32(_mm512_srli_epi32(bits, 16), lo), zero),
                                   _mm512_set1_epi32(NRM_SRGB_LUT_N - 1));
    __m512i e = _mm512_mask_i32gather_epi32(zero, want, idx, (const int *)t->bucket, 4);
    __m512i k = _mm512_srli_epi32(e, NRM_SRGB_LUT_CUT_BITS);
    __mmask16 up = _mm512_cmpge_epu32_mask(_mm512_and_si512(bits, _mm512_set1_epi32(0xffff)),
                                           _mm512_and_si512(e, _mm512_set1_epi32((1 << NRM_SRGB_LUT_CUT_BITS) - 1)));
    __mmask16 tiny = _mm512_cmplt_epu32_mask(bits, _mm512_set1_epi32((NRM_SRGB_LUT_E0 << 7) << 16));
    __m512i level = _mm512_mask_add_epi32(k, up, k, _mm512_set1_epi32(1));
    return _mm512_mask_mov_epi32(level, tiny, zero);
}

void nrm_srgb_encode_avx512_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n)
{
    const __m512 scale = _mm512_loadu_ps(t->scale), near = _mm512_set1_ps(NRM_SRGB_NEAR);
    const __m512 far = _mm512_set1_ps(1.0f - NRM_SRGB_NEAR);
    __m512 c[NRM_SRGB_POLY_DEG + 1];
    for (int j = 0; j <= NRM_SRGB_POLY_DEG; j++)
        c[j] = _mm512_set1_ps(t->poly[j]);
    size_t i = 0;
    for (; i + 16 <= n; i += 16) {
        /* clamped to [0, 1]: NaN and negatives to +0 (max takes its second operand on NaN and on zeros), 1 and above to 1 */
        __m512 x = _mm512_min_ps(_mm512_max_ps(_mm512_loadu_ps(v + i), _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
        __m512i bits = _mm512_castps_si512(x);
        /* x = m 2^e: m in [1, 2), 2^(e/2.4) for e = -9 .. 0 at e + 9 (other lanes take the linear part or a mask) */
        __m512 m = _mm512_castsi512_ps(_mm512_or_si512(_mm512_and_si512(bits, _mm512_set1_epi32(0x007fffff)),
                                                       _mm512_set1_epi32(0x3f800000)));
        __m512 s = _mm512_permutexvar_ps(_mm512_sub_epi32(_mm512_srli_epi32(bits, 23), _mm512_set1_epi32(127 - 9)), scale);
        __m512 u = _mm512_fmsub_ps(m, _mm512_set1_ps(2.0f), _mm512_set1_ps(3.0f));
        __m512 q = c[NRM_SRGB_POLY_DEG];
#pragma GCC unroll 8
        for (int j = NRM_SRGB_POLY_DEG - 1; j >= 0; j--)
            q = _mm512_fmadd_ps(q, u, c[j]);
        /* p = 255 (1.055 x^(1/2.4) - 0.055) + 0.5, or 255 (12.92 x) + 0.5 up to 0.0031308 (nrm/color.h) */
        __m512 p = _mm512_fmadd_ps(_mm512_mul_ps(q, s), _mm512_set1_ps(255.0f * 1.055f), _mm512_set1_ps(0.5f - 255.0f * 0.055f));
        __mmask16 linear = _mm512_cmp_ps_mask(x, _mm512_set1_ps(0.0031308f), _CMP_LE_OQ);
        p = _mm512_mask_mov_ps(p, linear, _mm512_fmadd_ps(x, _mm512_set1_ps(255.0f * 12.92f), _mm512_set1_ps(0.5f)));
        __m512i level = _mm512_cvttps_epi32(p);
        __m512 frac = _mm512_sub_ps(p, _mm512_cvtepi32_ps(level));
        /* 0 and 1 end at p = 0.5 and 255.5, far from a threshold */
        __mmask16 close = _mm512_cmp_ps_mask(frac, near, _CMP_LT_OQ) | _mm512_cmp_ps_mask(frac, far, _CMP_GT_OQ);
        if (close)
            level = _mm512_mask_mov_epi32(level, close, table_levels(t, bits, close));
        _mm_storeu_si128((__m128i *)(void *)(out + i), _mm512_cvtepi32_epi8(level));
    }
    nrm_srgb_encode_portable_(t, v + i, out + i, n - i);
}
#else
void nrm_srgb_encode_avx512_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n) { nrm_srgb_encode_portable_(t, v, out, n); }
#endif
