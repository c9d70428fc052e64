/* rgb8_scatter.h - internal: a shaded batch's 8-bit colours into the
 * framebuffer's RGB8 pixels: entry i's r[i], g[i], b[i] to pixel
 * px[i] & NRM_PX_INDEX_ of dst, in entry order, so that a later entry of a
 * pixel wins.  On AVX2 and AVX-512, 16 entries whose pixels run one after
 * another in order go in one interleaved store of 48 bytes (pshufb); the
 * portable twin, and SSE2, which has no pshufb, store byte by byte: every
 * path leaves the same bytes.  Long spans gain; short ones (2-3 pixels)
 * take the byte loop as before. */
#ifndef NRM_RGB8_SCATTER_H
#define NRM_RGB8_SCATTER_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/simd.h"
#include "raster/5_shade/shade_kernels.h"
#include "raster/6_output/srgb_lut.h"

/* Entries i .. n - 1 byte by byte: the portable twin's loop. */
static inline void nrm_rgb8_store_(const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint32_t *px, size_t i,
                                   size_t n, uint8_t *dst)
{
    for (; i < n; i++) {
        uint8_t *c = dst + 3 * (size_t)(px[i] & NRM_PX_INDEX_);
        c[0] = r[i]; c[1] = g[i]; c[2] = b[i];
    }
}

void nrm_rgb8_scatter_(nrm_simd p, const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint32_t *px, size_t n,
                       uint8_t *dst);
void nrm_rgb8_scatter_portable_(const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint32_t *px, size_t n,
                                uint8_t *dst);
void nrm_rgb8_scatter_avx2_(const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint32_t *px, size_t n,
                            uint8_t *dst);

/* A shaded batch's linear colours encoded (nrm_srgb_encode_()) and
 * scattered as above: n <= NRM_SHADE_BATCH entries, and r, g, b readable up
 * to n rounded up to 16 (the queue's padding).  The twin encodes the three
 * channels, then scatters; AVX-512 and AVX2 do both 16 or 8 entries at a
 * time in registers (srgb_encode_avx512.c, srgb_encode_avx2.c), the same
 * bytes; SSE2 takes the twin's route. */
void nrm_srgb_rgb8_(nrm_simd p, const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b,
                    const uint32_t *px, size_t n, uint8_t *dst);
void nrm_srgb_rgb8_portable_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                             size_t n, uint8_t *dst);
void nrm_srgb_rgb8_avx2_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                         size_t n, uint8_t *dst);
void nrm_srgb_rgb8_avx512_(const nrm_srgb_lut_ *t, const float *r, const float *g, const float *b, const uint32_t *px,
                           size_t n, uint8_t *dst);

#endif
