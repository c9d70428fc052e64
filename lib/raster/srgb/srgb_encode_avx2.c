/* srgb_encode_avx2.c - nrm_srgb_encode_() on AVX2, 8 values at a time: the
 * portable loop's operations (srgb_encode_body.h) with one gather; built
 * with -mavx2 and called only where the CPU has it. */
#include "raster/srgb_lut.h"
#if defined(__AVX2__)
#include <immintrin.h>

void nrm_srgb_encode_avx2_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n)
{
    const __m256i lo = _mm256_set1_epi32(NRM_SRGB_LUT_E0 << 7), zero = _mm256_setzero_si256();
    const __m256i last = _mm256_set1_epi32(NRM_SRGB_LUT_N - 1), top = _mm256_set1_epi32(255), one1 = _mm256_set1_epi32(1);
    const __m256i low16 = _mm256_set1_epi32(0xffff), cut_mask = _mm256_set1_epi32((1 << NRM_SRGB_LUT_CUT_BITS) - 1);
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256 x = _mm256_loadu_ps(v + i);
        __m256i bits = _mm256_castps_si256(x);
        __m256i idx = _mm256_min_epi32(_mm256_max_epi32(_mm256_sub_epi32(_mm256_srli_epi32(bits, 16), lo), zero), last);
        __m256i e = _mm256_i32gather_epi32((const int *)t->bucket, idx, 4);
        __m256i k = _mm256_srli_epi32(e, NRM_SRGB_LUT_CUT_BITS);
        /* k + (low >= cut) = k + 1 - (cut > low), as signed words (both below 2^17); true is -1 */
        __m256i below = _mm256_cmpgt_epi32(_mm256_and_si256(e, cut_mask), _mm256_and_si256(bits, low16));
        __m256i level = _mm256_add_epi32(_mm256_add_epi32(k, one1), below);
        /* as signed words: negative bits are negative floats; the rest order as the floats */
        __m256i tiny = _mm256_cmpgt_epi32(_mm256_set1_epi32((NRM_SRGB_LUT_E0 << 7) << 16), bits);
        __m256i one = _mm256_cmpgt_epi32(bits, _mm256_set1_epi32(0x3f7fffff));
        __m256i nan_or_neg = _mm256_or_si256(_mm256_cmpgt_epi32(bits, _mm256_set1_epi32(0x7f800000)), _mm256_cmpgt_epi32(zero, bits));
        level = _mm256_blendv_epi8(level, top, one);
        level = _mm256_andnot_si256(_mm256_or_si256(tiny, nan_or_neg), level);
        __m128i w = _mm_packus_epi32(_mm256_castsi256_si128(level), _mm256_extracti128_si256(level, 1));
        _mm_storel_epi64((__m128i *)(void *)(out + i), _mm_packus_epi16(w, w));
    }
    nrm_srgb_encode_portable_(t, v + i, out + i, n - i);
}
#else
void nrm_srgb_encode_avx2_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n) { nrm_srgb_encode_portable_(t, v, out, n); }
#endif
