/* srgb_encode_avx2.c - nrm_srgb_encode_() on AVX2 with FMA, 8 values at a
 * time: the estimate of srgb_lut.h, and for the lanes near a threshold the
 * portable loop's operations (srgb_encode_body.h) with one gather; built
 * with -mavx2 -mfma and called only where the CPU has them. */
#include "raster/6_output/srgb_lut.h"
#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

/* The table's levels of the lanes of `want` (all ones in a lane; the others 0). */
static inline __m256i table_levels(const nrm_srgb_lut_ *t, __m256i bits, __m256i want)
{
    const __m256i lo = _mm256_set1_epi32(NRM_SRGB_LUT_E0 << 7), zero = _mm256_setzero_si256();
    __m256i idx = _mm256_min_epi32(_mm256_max_epi32(_mm256_sub_epi32(_mm256_srli_epi32(bits, 16), lo), zero),
                                   _mm256_set1_epi32(NRM_SRGB_LUT_N - 1));
    __m256i e = _mm256_mask_i32gather_epi32(zero, (const int *)t->bucket, idx, want, 4);
    __m256i k = _mm256_srli_epi32(e, NRM_SRGB_LUT_CUT_BITS);
    /* k + (low >= cut) = k + 1 - (cut > low), as signed words (both below 2^17); true is -1 */
    __m256i below = _mm256_cmpgt_epi32(_mm256_and_si256(e, _mm256_set1_epi32((1 << NRM_SRGB_LUT_CUT_BITS) - 1)),
                                       _mm256_and_si256(bits, _mm256_set1_epi32(0xffff)));
    __m256i level = _mm256_add_epi32(_mm256_add_epi32(k, _mm256_set1_epi32(1)), below);
    /* as signed words: the tiny bits are non-negative ones below 2^-13's */
    __m256i tiny = _mm256_cmpgt_epi32(_mm256_set1_epi32((NRM_SRGB_LUT_E0 << 7) << 16), bits);
    return _mm256_andnot_si256(tiny, level);
}

void nrm_srgb_encode_avx2_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n)
{
    const __m256 scale = _mm256_loadu_ps(t->scale + 1), scale_9 = _mm256_set1_ps(t->scale[0]);
    const __m256 near = _mm256_set1_ps(NRM_SRGB_NEAR), far = _mm256_set1_ps(1.0f - NRM_SRGB_NEAR);
    __m256 c[NRM_SRGB_POLY_DEG + 1];
#pragma GCC unroll 8 /* in registers, not on the stack */
    for (int j = 0; j <= NRM_SRGB_POLY_DEG; j++)
        c[j] = _mm256_set1_ps(t->poly[j]);
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        /* clamped to [0, 1 - 2^-24], whose levels are those of [0, 1] and beyond (the table's exponents end at -1):
         * NaN and negatives to +0 (max takes its second operand on NaN and on zeros) */
        __m256 x = _mm256_min_ps(_mm256_max_ps(_mm256_loadu_ps(v + i), _mm256_setzero_ps()), _mm256_set1_ps(0x1.fffffep-1f));
        __m256i bits = _mm256_castps_si256(x);
        /* x = m 2^e: m in [1, 2), 2^(e/2.4) for e = -8 .. -1 at e + 8, e = -9 apart */
        __m256 m = _mm256_castsi256_ps(_mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)),
                                                       _mm256_set1_epi32(0x3f800000)));
        __m256i eb = _mm256_srli_epi32(bits, 23);
        __m256 s = _mm256_permutevar8x32_ps(scale, _mm256_sub_epi32(eb, _mm256_set1_epi32(127 - 8)));
        s = _mm256_blendv_ps(s, scale_9, _mm256_castsi256_ps(_mm256_cmpeq_epi32(eb, _mm256_set1_epi32(127 - 9))));
        __m256 u = _mm256_fmsub_ps(m, _mm256_set1_ps(2.0f), _mm256_set1_ps(3.0f));
        __m256 q = c[NRM_SRGB_POLY_DEG];
#pragma GCC unroll 8
        for (int j = NRM_SRGB_POLY_DEG - 1; j >= 0; j--)
            q = _mm256_fmadd_ps(q, u, c[j]);
        /* p = 255 (1.055 x^(1/2.4) - 0.055) + 0.5, or 255 (12.92 x) + 0.5 up to 0.0031308 (nrm/color.h) */
        __m256 p = _mm256_fmadd_ps(_mm256_mul_ps(q, s), _mm256_set1_ps(255.0f * 1.055f), _mm256_set1_ps(0.5f - 255.0f * 0.055f));
        __m256 linear = _mm256_cmp_ps(x, _mm256_set1_ps(0.0031308f), _CMP_LE_OQ);
        p = _mm256_blendv_ps(p, _mm256_fmadd_ps(x, _mm256_set1_ps(255.0f * 12.92f), _mm256_set1_ps(0.5f)), linear);
        __m256i level = _mm256_cvttps_epi32(p);
        __m256 frac = _mm256_sub_ps(p, _mm256_cvtepi32_ps(level));
        /* 0 and 1 - 2^-24 end at p = 0.5 and near 255.5, far from a threshold */
        __m256i close = _mm256_castps_si256(_mm256_or_ps(_mm256_cmp_ps(frac, near, _CMP_LT_OQ), _mm256_cmp_ps(frac, far, _CMP_GT_OQ)));
        if (!_mm256_testz_si256(close, close))
            level = _mm256_blendv_epi8(level, table_levels(t, bits, close), close);
        __m128i w = _mm_packus_epi32(_mm256_castsi256_si128(level), _mm256_extracti128_si256(level, 1));
        _mm_storel_epi64((__m128i *)(void *)(out + i), _mm_packus_epi16(w, w));
    }
    nrm_srgb_encode_portable_(t, v + i, out + i, n - i);
}
#else
void nrm_srgb_encode_avx2_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n) { nrm_srgb_encode_portable_(t, v, out, n); }
#endif
