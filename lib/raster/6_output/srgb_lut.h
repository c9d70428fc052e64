/* srgb_lut.h - internal: nrm_srgb8() (nrm/color.h) without its powf, exactly.
 * Level k starts at threshold[k], the least float that nrm_srgb8() maps to k
 * or more (found by bisection on the float order, nrm_srgb8() being
 * monotonic: `make verify` checks it on every float in [0, 1]).  A float in
 * [2^-13, 1) picks its bucket by its exponent and top 7 mantissa bits (the
 * high 16 bits of the float); no bucket holds more than one threshold
 * (checked when the table is built), so the bucket's first level and one
 * comparison of the low 16 bits with that threshold's give the level: one
 * 32-bit entry a bucket holds both, so that a vector takes one gather. */
#ifndef NRM_SRGB_LUT_H
#define NRM_SRGB_LUT_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/simd.h"

#define NRM_SRGB_LUT_E0 114 /* biased exponent of 2^-13: below it every value encodes as 0 */
#define NRM_SRGB_LUT_N ((127 - NRM_SRGB_LUT_E0) << 7)

/* A bucket's entry: its least float's level k, above NRM_SRGB_LUT_CUT_BITS
 * bits that hold the low 16 bits of the least float of level k + 1 if that
 * float is in the bucket, else 0x10000, which no 16 bits reach. */
#define NRM_SRGB_LUT_CUT_BITS 17
/* The SIMD paths first estimate a value's level without the table: p =
 * 255 nrm_srgb_encode(v) + 0.5 with v^(1/2.4) = m^(1/2.4) 2^(e/2.4) (v = m
 * 2^e, m in [1, 2)), m^(1/2.4) by the Chebyshev interpolant of degree
 * NRM_SRGB_POLY_DEG at its nodes on [1, 2] (relative error below 2.5e-7,
 * in t = 2m - 3, monomial coefficients from the Chebyshev ones in double),
 * 2^(e/2.4) from a table, by multiply-adds; on every float in (0, 1) p
 * is within 9.2e-5 of the value nrm_srgb8() truncates (all of them tried).
 * So its floor is the level wherever p is over NRM_SRGB_NEAR from an
 * integer (0.1% of values); the lanes nearer one take the table (`make
 * verify` checks every float in [0, 1] on every path). */
#define NRM_SRGB_POLY_DEG 6
#define NRM_SRGB_NEAR 5e-4f
typedef struct nrm_srgb_lut_ {
    uint32_t bucket[NRM_SRGB_LUT_N];
    float threshold[257];          /* [k]: the least float of level k; [256] = +inf */
    float poly[NRM_SRGB_POLY_DEG + 1]; /* m^(1/2.4) ~ sum poly[j] t^j, t = 2m - 3 */
    float scale[16];               /* [e + 9]: 2^(e/2.4) for e = -9 .. 0; the rest 0 */
} nrm_srgb_lut_;

/* Fill t; 0 if a bucket would hold two thresholds (never, for this curve). */
int nrm_srgb_lut_init_(nrm_srgb_lut_ *t);

/* The levels of n values v[] into out[], exactly: a branch-free loop
 * (6_output/srgb_encode_body.h), the portable twin's; on AVX2 and AVX-512 8 or
 * 16 at a time by the estimate above, and that loop's operations with a
 * gather for the lanes near a level's threshold; SSE2 runs the portable
 * loop.  The frame stores its levels through nrm_srgb_rgb8_() (srgb_rgb8.h),
 * whose vector kernels share these paths' levels; this entry gives them as
 * bytes, for `make verify` (every float) and the tests. */
void nrm_srgb_encode_(nrm_simd p, const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n);
void nrm_srgb_encode_portable_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n);
void nrm_srgb_encode_avx2_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n);
void nrm_srgb_encode_avx512_(const nrm_srgb_lut_ *t, const float *v, uint8_t *out, size_t n);

/* One value's level, by the portable loop. */
static inline uint8_t nrm_srgb_lut_encode_(const nrm_srgb_lut_ *t, float v)
{
    uint8_t level;
    nrm_srgb_encode_portable_(t, &v, &level, 1);
    return level;
}

#endif
