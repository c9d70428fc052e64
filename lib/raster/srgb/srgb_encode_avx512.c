/* srgb_encode_avx512.c - nrm_srgb_encode_() on AVX-512F, 16 values at a
 * time: the portable loop's operations (srgb_encode_body.h) with one
 * gather; built with -mavx512f and called only where the CPU has it. */
#include "raster/srgb_lut.h"
#if defined(__AVX512F__)
#include <immintrin.h>

void nrm_srgb_encode_avx512_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n)
{
    const __m512i lo = _mm512_set1_epi32(NRM_SRGB_LUT_E0 << 7), zero = _mm512_setzero_si512();
    const __m512i last = _mm512_set1_epi32(NRM_SRGB_LUT_N - 1), top = _mm512_set1_epi32(255), one1 = _mm512_set1_epi32(1);
    const __m512i low16 = _mm512_set1_epi32(0xffff), cut_mask = _mm512_set1_epi32((1 << NRM_SRGB_LUT_CUT_BITS) - 1);
    size_t i = 0;
    for (; i + 16 <= n; i += 16) {
        __m512 x = _mm512_loadu_ps(v + i);
        __m512i bits = _mm512_castps_si512(x);
        __m512i idx = _mm512_min_epi32(_mm512_max_epi32(_mm512_sub_epi32(_mm512_srli_epi32(bits, 16), lo), zero), last);
        __m512i e = _mm512_i32gather_epi32(idx, (const int *)t->bucket, 4);
        __m512i k = _mm512_srli_epi32(e, NRM_SRGB_LUT_CUT_BITS);
        __mmask16 up = _mm512_cmpge_epu32_mask(_mm512_and_si512(bits, low16), _mm512_and_si512(e, cut_mask));
        __m512i level = _mm512_mask_add_epi32(k, up, k, one1);
        __mmask16 tiny = _mm512_cmplt_epu32_mask(bits, _mm512_set1_epi32((NRM_SRGB_LUT_E0 << 7) << 16));
        __mmask16 one = _mm512_cmpge_epu32_mask(bits, _mm512_set1_epi32(0x3f800000));
        __mmask16 nan_or_neg = _mm512_cmpgt_epu32_mask(bits, _mm512_set1_epi32(0x7f800000));
        level = _mm512_mask_mov_epi32(level, one, top);
        level = _mm512_mask_mov_epi32(level, (__mmask16)(tiny | nan_or_neg), zero);
        _mm_storeu_si128((__m128i *)(void *)(out + i), _mm512_cvtepi32_epi8(level));
    }
    nrm_srgb_encode_portable_(t, v + i, out + i, n - i);
}
#else
void nrm_srgb_encode_avx512_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n) { nrm_srgb_encode_portable_(t, v, out, n); }
#endif
