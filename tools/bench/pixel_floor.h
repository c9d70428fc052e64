/* pixel_floor.h - the pixel floor (issue 38): a minimal Blinn-Phong kernel
 * over a contiguous run of pixels from precomputed inputs, with no raster
 * work, written apart from lib/raster/: what a shaded pixel of the frame
 * costs at least on this machine.  Per pixel, as the frame's classical
 * pixel (nrm/raster.h):
 *   N = n / |n|, P = q / qw, V = unit(eye - P), H = unit(L + V),
 *   d = N.L, h = N.H, c = ka + Lc (kd d + ks h^s) where d > 0 (the
 *   specular where h > 0 too), each channel sRGB-encoded to 8 bits as
 *   nrm_srgb8() does, RGB8 out;
 * h^s by the frame's method (shade_kernels.h: log2 by atanh's series to
 * u^9, 2^t by e^y's to y^7), written again here.  One directional light.
 * As a floor should, it takes the cheapest exact-enough form of each step:
 * 1/sqrt and the reciprocals from the hardware's estimate and one Newton
 * step (within 2^-22 on AVX-512's, 2^-21 on AVX2's; the portable twin
 * divides), and the sRGB level from an estimate, 255 (1.055 v^(1/2.4) -
 * 0.055) + 1/2 with v^(1/2.4) = m^(1/2.4) 2^(e/2.4) (v = m 2^e) by a
 * Chebyshev interpolant in m and a table in e (within 2e-4 levels), its
 * floor wherever that is over FLOOR_SRGB_NEAR from an integer, else
 * nrm_srgb8()'s own threshold there (a gather, only for a block with such a
 * lane).  Paths: the portable twin, AVX2 (8 lanes) and AVX-512F (16), one
 * body (pixel_floor_body.h); tests/bench/test_pixel_floor.c holds each to
 * the frame's colours and to nrm_srgb8(). */
#ifndef PIXEL_FLOOR_H
#define PIXEL_FLOOR_H

#include <stddef.h>
#include <stdint.h>

#define FLOOR_SRGB_NEAR 1e-3f

typedef struct floor_params {
    float eye[3], l[3], lc[3]; /* L: unit, toward the light */
    float ka[3], kd[3], ks[3], shininess;
    int specular;              /* 0: no H and no pow */
    float scale[16];           /* [e + 9]: 2^(e/2.4) for e = -9 .. 0 (floor_srgb_tables) */
    const float *threshold;    /* 257: [k] the least float that nrm_srgb8() takes to k or more; [256] +inf */
} floor_params;

/* n pixels (a multiple of 16), structure of arrays: n (any length, not 0),
 * q = P/w and qw = 1/w (qw > 0). */
typedef struct floor_pixels {
    const float *nx, *ny, *nz, *qx, *qy, *qz, *qw;
    size_t n;
} floor_pixels;

/* 3 n bytes of RGB into rgb, which has 16 bytes more (the vector paths' last store). */
void pixel_floor_portable(const floor_params *p, const floor_pixels *in, uint8_t *rgb);
/* The same; 0 where this build has no such kernel (the caller checks the CPU). */
int pixel_floor_avx2(const floor_params *p, const floor_pixels *in, uint8_t *rgb);
int pixel_floor_avx512(const floor_params *p, const floor_pixels *in, uint8_t *rgb);
/* The sRGB levels the kernels give n linear values (n a multiple of 16), into out. */
void pixel_floor_levels_portable(const floor_params *p, const float *v, int32_t *out, size_t n);
int pixel_floor_levels_avx2(const floor_params *p, const float *v, int32_t *out, size_t n);
int pixel_floor_levels_avx512(const floor_params *p, const float *v, int32_t *out, size_t n);

/* p's sRGB tables: threshold (257 floats) from nrm_srgb8() (nrm/color.h) by
 * bisection on the float order, and p->scale. */
void floor_srgb_tables(floor_params *p, float threshold[257]);

#endif
