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
