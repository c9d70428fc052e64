/* srgb_rgb8.c - nrm_srgb_rgb8_(): the path's kernel, and the portable twin (srgb_rgb8.h). */
#include "raster/6_output/srgb_rgb8.h"

void nrm_srgb_rgb8_portable_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                             size_t n, uint8_t *dst)
{
    uint8_t e[3][NRM_SHADE_BATCH];
    nrm_srgb_encode_portable_(t, r, e[0], n);
    nrm_srgb_encode_portable_(t, g, e[1], n);
    nrm_srgb_encode_portable_(t, b, e[2], n);
    for (size_t i = 0; i < n; i++) {
        uint8_t *c = dst + 3 * (size_t)(px[i] & NRM_PX_INDEX_);
        c[0] = e[0][i]; c[1] = e[1][i]; c[2] = e[2][i];
    }
}

void nrm_srgb_rgb8_(nrm_simd p, const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b,
                    const uint32_t *px, size_t n, uint8_t *dst)
{
    switch (p) {
    case NRM_SIMD_AVX512: nrm_srgb_rgb8_avx512_(t, r, g, b, px, n, dst); return;
    case NRM_SIMD_AVX2: nrm_srgb_rgb8_avx2_(t, r, g, b, px, n, dst); return;
    case NRM_SIMD_PORTABLE:
    case NRM_SIMD_SSE2: /* no gather: the scalar loop */
    case NRM_SIMD_COUNT: break;
    }
    nrm_srgb_rgb8_portable_(t, r, g, b, px, n, dst);
}
