/* srgb_encode_avx2.c - nrm_srgb_encode_() on AVX2 with FMA, 8 values at a
 * time: the estimate of srgb_lut.h, and for the lanes near a threshold the
 * portable loop's operations (srgb_encode_body.h) with one gather; and
 * nrm_srgb_rgb8_() (srgb_rgb8.h), the same levels stored as RGB8 pixels
 * from registers.  Built with -mavx2 -mfma and called only where the CPU
 * has them. */
#include "raster/6_output/srgb_rgb8.h"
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

/* The loop's constants, made once a call. */
typedef struct srgb8 {
    __m256 scale, scale_9, near, far, c[NRM_SRGB_POLY_DEG + 1];
} srgb8;
static inline srgb8 srgb8_of(const nrm_srgb_lut_ *t)
{
    srgb8 k;
    k.scale = _mm256_loadu_ps(t->scale + 1);
    k.scale_9 = _mm256_set1_ps(t->scale[0]);
    k.near = _mm256_set1_ps(NRM_SRGB_NEAR);
    k.far = _mm256_set1_ps(1.0f - NRM_SRGB_NEAR);
#pragma GCC unroll 8 /* in registers, not on the stack */
    for (int j = 0; j <= NRM_SRGB_POLY_DEG; j++)
        k.c[j] = _mm256_set1_ps(t->poly[j]);
    return k;
}

/* The levels of 8 values. */
static inline __m256i levels8(const nrm_srgb_lut_ *t, const srgb8 *k, __m256 v)
{
    /* clamped to [0, 1 - 2^-24], whose levels are those of [0, 1] and beyond (the table's exponents end at -1):
     * NaN and negatives to +0 (max takes its second operand on NaN and on zeros) */
    __m256 x = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(0x1.fffffep-1f));
    __m256i bits = _mm256_castps_si256(x);
    /* x = m 2^e: m in [1, 2), 2^(e/2.4) for e = -8 .. -1 at e + 8, e = -9 apart */
    __m256 m = _mm256_castsi256_ps(_mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)),
                                                   _mm256_set1_epi32(0x3f800000)));
    __m256i eb = _mm256_srli_epi32(bits, 23);
    __m256 s = _mm256_permutevar8x32_ps(k->scale, _mm256_sub_epi32(eb, _mm256_set1_epi32(127 - 8)));
    s = _mm256_blendv_ps(s, k->scale_9, _mm256_castsi256_ps(_mm256_cmpeq_epi32(eb, _mm256_set1_epi32(127 - 9))));
    __m256 u = _mm256_fmsub_ps(m, _mm256_set1_ps(2.0f), _mm256_set1_ps(3.0f));
    __m256 q = k->c[NRM_SRGB_POLY_DEG];
#pragma GCC unroll 8
    for (int j = NRM_SRGB_POLY_DEG - 1; j >= 0; j--)
        q = _mm256_fmadd_ps(q, u, k->c[j]);
    /* p = 255 (1.055 x^(1/2.4) - 0.055) + 0.5, or 255 (12.92 x) + 0.5 up to 0.0031308 (nrm/color.h) */
    __m256 p = _mm256_fmadd_ps(_mm256_mul_ps(q, s), _mm256_set1_ps(255.0f * 1.055f), _mm256_set1_ps(0.5f - 255.0f * 0.055f));
    __m256 linear = _mm256_cmp_ps(x, _mm256_set1_ps(0.0031308f), _CMP_LE_OQ);
    p = _mm256_blendv_ps(p, _mm256_fmadd_ps(x, _mm256_set1_ps(255.0f * 12.92f), _mm256_set1_ps(0.5f)), linear);
    __m256i level = _mm256_cvttps_epi32(p);
    __m256 frac = _mm256_sub_ps(p, _mm256_cvtepi32_ps(level));
    /* 0 and 1 - 2^-24 end at p = 0.5 and near 255.5, far from a threshold */
    __m256i close = _mm256_castps_si256(_mm256_or_ps(_mm256_cmp_ps(frac, k->near, _CMP_LT_OQ), _mm256_cmp_ps(frac, k->far, _CMP_GT_OQ)));
    if (!_mm256_testz_si256(close, close))
        level = _mm256_blendv_epi8(level, table_levels(t, bits, close), close);
    return level;
}

void nrm_srgb_encode_avx2_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n)
{
    const srgb8 k = srgb8_of(t);
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256i level = levels8(t, &k, _mm256_loadu_ps(v + i));
        __m128i w = _mm_packus_epi32(_mm256_castsi256_si128(level), _mm256_extracti128_si256(level, 1));
        _mm_storel_epi64((__m128i *)(void *)(out + i), _mm_packus_epi16(w, w));
    }
    nrm_srgb_encode_portable_(t, v + i, out + i, n - i);
}

/* Entries i .. i + 7 are pixels p, p + 1, ..., p + 7 (srgb_rgb8.h). */
static inline int consecutive8(const uint32_t *px)
{
    __m256i at = _mm256_and_si256(_mm256_loadu_si256((const __m256i *)(const void *)px), _mm256_set1_epi32((int)NRM_PX_INDEX_));
    __m256i off = _mm256_sub_epi32(at, _mm256_set1_epi32((int)(px[0] & NRM_PX_INDEX_)));
    return _mm256_movemask_epi8(_mm256_cmpeq_epi32(off, _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))) == -1;
}

/* nrm_srgb_rgb8_() on AVX2, as on AVX-512 (srgb_encode_avx512.c) 8 entries
 * at a time: 8 consecutive pixels go out as 24 bytes, whose dword j holds
 * bytes 4j .. 4j + 3 of the run, from pixels 4j / 3 and the next. */
void nrm_srgb_rgb8_avx2_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                         size_t n, uint8_t *dst)
{
    const srgb8 k = srgb8_of(t);
    const __m256i first = _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 0, 0), second = _mm256_setr_epi32(1, 2, 3, 5, 6, 7, 0, 0);
    const __m256i down = _mm256_setr_epi32(0, 8, 16, 0, 8, 16, 0, 0), up = _mm256_setr_epi32(24, 16, 8, 24, 16, 8, 32, 32);
    for (size_t i = 0; i < n; i += 8) {
        __m256i lr = levels8(t, &k, _mm256_loadu_ps(r + i)), lg = levels8(t, &k, _mm256_loadu_ps(g + i));
        __m256i lb = levels8(t, &k, _mm256_loadu_ps(b + i));
        __m256i pix = _mm256_or_si256(lr, _mm256_or_si256(_mm256_slli_epi32(lg, 8), _mm256_slli_epi32(lb, 16)));
        if (i + 8 <= n && consecutive8(px + i)) {
            __m256i w = _mm256_or_si256(_mm256_srlv_epi32(_mm256_permutevar8x32_epi32(pix, first), down),
                                        _mm256_sllv_epi32(_mm256_permutevar8x32_epi32(pix, second), up));
            uint8_t *out = dst + 3 * (size_t)(px[i] & NRM_PX_INDEX_);
            _mm_storeu_si128((__m128i *)(void *)out, _mm256_castsi256_si128(w));
            _mm_storel_epi64((__m128i *)(void *)(out + 16), _mm256_extracti128_si256(w, 1));
        } else {
            uint32_t lane[8];
            _mm256_storeu_si256((__m256i *)(void *)lane, pix);
            nrm_rgb8_store_packed_(lane, px + i, n - i < 8 ? n - i : 8, dst);
        }
    }
}
#else
void nrm_srgb_encode_avx2_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n) { nrm_srgb_encode_portable_(t, v, out, n); }
void nrm_srgb_rgb8_avx2_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                         size_t n, uint8_t *dst)
{
    nrm_srgb_rgb8_portable_(t, r, g, b, px, n, dst);
}
#endif
