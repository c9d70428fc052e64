/* rgb8_scatter.c - nrm_rgb8_scatter_() and nrm_srgb_rgb8_(): the path's
 * loop, and the portable twins (rgb8_scatter.h). */
#include "raster/6_output/rgb8_scatter.h"

void nrm_rgb8_scatter_portable_(const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint32_t *px, size_t n,
                                uint8_t *dst)
{
    nrm_rgb8_store_(r, g, b, px, 0, n, dst);
}

void nrm_rgb8_scatter_(nrm_simd p, const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint32_t *px, size_t n,
                       uint8_t *dst)
{
    if (p == NRM_SIMD_AVX2 || p == NRM_SIMD_AVX512)
        nrm_rgb8_scatter_avx2_(r, g, b, px, n, dst);
    else
        nrm_rgb8_scatter_portable_(r, g, b, px, n, dst);
}

/* The three channels' levels, then their scatter, on path p (SSE2 as well as the twin). */
static void encode_then_scatter(nrm_simd p, const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b,
                                const uint32_t *px, size_t n, uint8_t *dst)
{
    uint8_t e[3][NRM_SHADE_BATCH];
    size_t padded = (n + 15) & ~(size_t)15; /* whole vectors: the padding is readable */
    nrm_srgb_encode_(p, t, r, e[0], padded);
    nrm_srgb_encode_(p, t, g, e[1], padded);
    nrm_srgb_encode_(p, t, b, e[2], padded);
    nrm_rgb8_scatter_(p, e[0], e[1], e[2], px, n, dst);
}

void nrm_srgb_rgb8_portable_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                             size_t n, uint8_t *dst)
{
    encode_then_scatter(NRM_SIMD_PORTABLE, t, r, g, b, px, n, dst);
}

void nrm_srgb_rgb8_(nrm_simd p, const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b,
                    const uint32_t *px, size_t n, uint8_t *dst)
{
    if (p == NRM_SIMD_AVX512)
        nrm_srgb_rgb8_avx512_(t, r, g, b, px, n, dst);
    else if (p == NRM_SIMD_AVX2)
        nrm_srgb_rgb8_avx2_(t, r, g, b, px, n, dst);
    else
        encode_then_scatter(p, t, r, g, b, px, n, dst);
}
