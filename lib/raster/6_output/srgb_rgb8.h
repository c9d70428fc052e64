/* srgb_rgb8.h - internal: a shaded batch's linear colours into the
 * framebuffer's RGB8 pixels: entry i's r[i], g[i], b[i], each encoded to
 * its 8-bit sRGB level (srgb_lut.h), to pixel px[i] & NRM_PX_INDEX_ of
 * dst, in entry order, so that a later entry of a pixel wins.  The
 * portable twin, and SSE2, encode each channel, then store byte by byte;
 * AVX-512 and AVX2 take 16 or 8 entries at a time in registers, their
 * levels packed into pixels, and store a run of that many consecutive
 * pixels at once (srgb_encode_avx512.c, srgb_encode_avx2.c): every path
 * leaves the same bytes. */
#ifndef NRM_SRGB_RGB8_H
#define NRM_SRGB_RGB8_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/simd.h"
#include "raster/5_shade/shade_kernels.h"
#include "raster/6_output/srgb_lut.h"

/* m pixels packed r | g << 8 | b << 16 in lane[0 .. m - 1] to entries
 * px[0 .. m - 1], byte by byte, in entry order: the vector kernels' store
 * where a run is not consecutive. */
static inline void nrm_rgb8_store_packed_(const uint32_t *lane, const uint32_t *px, size_t m, uint8_t *dst)
{
    for (size_t j = 0; j < m; j++) {
        uint8_t *c = dst + 3 * (size_t)(px[j] & NRM_PX_INDEX_);
        c[0] = (uint8_t)lane[j]; c[1] = (uint8_t)(lane[j] >> 8); c[2] = (uint8_t)(lane[j] >> 16);
    }
}

/* n <= NRM_SHADE_BATCH entries; r, g, b readable up to n rounded up to 16
 * (the queue's padding), which the vector paths read and never store. */
void nrm_srgb_rgb8_(nrm_simd p, const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b,
                    const uint32_t *px, size_t n, uint8_t *dst);
void nrm_srgb_rgb8_portable_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                             size_t n, uint8_t *dst);
void nrm_srgb_rgb8_avx2_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                         size_t n, uint8_t *dst);
void nrm_srgb_rgb8_avx512_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                           size_t n, uint8_t *dst);

#endif
