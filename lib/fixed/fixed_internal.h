/* fixed_internal.h - internal: the integer helpers of the fixed-point core.
 * Internal vectors are Q2.30 in int64 (unit vectors and sums of two). */
#ifndef NRM_FIXED_INTERNAL_H
#define NRM_FIXED_INTERNAL_H

#include "nrm/fixed.h"

#define NRM_FX_ONE30 ((int64_t)1 << 30)

typedef struct nrm_fq3_ { int64_t x, y, z; } nrm_fq3_;

/* floor(sqrt(n)), digit by digit (Crenshaw's integer square root). */
uint32_t nrm_fx_isqrt64_(uint64_t n);
/* 2^61 / sqrt(d) for d in [2^60, 2^62): a seed table (fixed_tables.h) and two
 * Newton steps in 32x32 -> 64 multiplies, within about 2^-29 relative (the
 * Cortex-M0 has no divide: this is 8 times cheaper there than a square root
 * digit by digit and a 64-bit divide; tools/target/m0_costs.c races both). */
uint32_t nrm_fx_rsqrt_q31_(uint64_t d);
/* Always inlined, even at -Os (the Cortex-M0 build), where a call costs more
 * than these bodies and a constant shift count folds into the code. */
#if defined(__GNUC__)
#define NRM_FX_INLINE_ static inline __attribute__((always_inline))
#else
#define NRM_FX_INLINE_ static inline
#endif
/* a b, 32 x 32 -> 64 bits, exactly.  The Cortex-M0's multiply gives the low
 * 32 bits only, and C's (uint64_t)a * b becomes libgcc's 64 x 64 multiply
 * there (__aeabi_lmul): four 16 x 16 partial products are less than half its
 * instructions.  Elsewhere the compiler's own widening multiply. */
NRM_FX_INLINE_ uint64_t nrm_fx_umul32_(uint32_t a, uint32_t b)
{
#if defined(__ARM_ARCH_6M__)
    uint32_t al = a & 0xffffu, ah = a >> 16, bl = b & 0xffffu, bh = b >> 16;
    uint32_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
    uint32_t mid = lh + hl, midc = mid < lh; /* a carry out of mid is worth 2^48 */
    uint32_t lo = ll + (mid << 16), loc = lo < ll;
    uint32_t hi = hh + (mid >> 16) + (midc << 16) + loc;
    return (uint64_t)hi << 32 | lo;
#else
    return (uint64_t)a * b;
#endif
}
/* |v|, any int64 (INT64_MIN included). */
NRM_FX_INLINE_ uint64_t nrm_fx_mag_(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }
/* |v| for |v| <= 2^32 - 1, in 32-bit arithmetic (the low word decides). */
NRM_FX_INLINE_ uint32_t nrm_fx_mag32_(int64_t v)
{
    uint32_t u = (uint32_t)v;
    return v < 0 ? 0u - u : u;
}
/* m v for |v| <= 2^32 - 1 and |m v| < 2^63, exactly, by nrm_fx_umul32_ on
 * the magnitudes. */
NRM_FX_INLINE_ int64_t nrm_fx_smul32_(int64_t v, uint32_t m)
{
    uint64_t p = nrm_fx_umul32_(nrm_fx_mag32_(v), m);
    return v < 0 ? -(int64_t)p : (int64_t)p;
}
/* x^2 + y^2 + z^2 for |components| <= 2^31, exactly (below 2^64). */
NRM_FX_INLINE_ uint64_t nrm_fx_norm2_(int64_t x, int64_t y, int64_t z)
{
    uint32_t ax = nrm_fx_mag32_(x), ay = nrm_fx_mag32_(y), az = nrm_fx_mag32_(z);
    return nrm_fx_umul32_(ax, ax) + nrm_fx_umul32_(ay, ay) + nrm_fx_umul32_(az, az);
}
/* v / 2^sh rounded to nearest, half away from zero (sh >= 0; sh < 0 multiplies).
 * Inline, as the saturation below: both run per component per pixel. */
NRM_FX_INLINE_ int64_t nrm_fx_round_shift_(int64_t v, int sh)
{
    if (sh <= 0)
        return v * ((int64_t)1 << -sh);
    int64_t half = (int64_t)1 << (sh - 1);
    return v >= 0 ? (v + half) >> sh : -((-v + half) >> sh);
}
/* The value clamped to the raw range of format f (nrm_format_raw_min/max). */
NRM_FX_INLINE_ int32_t nrm_fx_saturate_(nrm_format f, int64_t v)
{
    int64_t lo = f == NRM_FORMAT_Q2_13 ? INT16_MIN : INT32_MIN, hi = f == NRM_FORMAT_Q2_13 ? INT16_MAX : INT32_MAX;
    return (int32_t)(v < lo ? lo : v > hi ? hi : v);
}
/* Exact normalization of (x, y, z), any common scale, |components| < 2^62,
 * into `frac` fraction bits (<= 30); zero gives zero. */
nrm_fq3_ nrm_fx_unit_(int64_t x, int64_t y, int64_t z, int frac);
/* The fixed perpendicular of a unit Q30 vector (as nrm_perpendicular()). */
nrm_fq3_ nrm_fx_perpendicular_(nrm_fq3_ n);
/* CORDIC (Volder 1959): cos and sin of a Q3.29 angle in [-pi, pi], as Q30. */
void nrm_fx_sincos_(int32_t angle, int64_t *c, int64_t *s);
/* CORDIC vectoring: atan2(y, x) for x, y >= 0 (Q30, <= 4), as a Q3.29 angle. */
int32_t nrm_fx_atan2_(int64_t y, int64_t x);
/* Every raw component of v lies in format f's range. */
/* Non-zero when the fixed-point core has a kernel for m (by exhaustive switch;
 * tests/test_methods.c holds it to the registry's formats). */
int nrm_fx_has_kernel_(nrm_method m);

static inline int nrm_fx_in_format_(nrm_format f, nrm_fx3 v)
{
    int32_t lo = nrm_format_raw_min(f), hi = nrm_format_raw_max(f);
    return v.x >= lo && v.x <= hi && v.y >= lo && v.y <= hi && v.z >= lo && v.z <= hi;
}

/* t_i = i/(M-1) in Q30, rounded, stepped exactly without a divide per
 * pixel (a DDA): t_0 = 0 and t_{M-1} = 2^30. */
typedef struct nrm_fx_tstep_ { int64_t t, rem, dq, dr, den; } nrm_fx_tstep_;
static inline nrm_fx_tstep_ nrm_fx_tstep_start_(size_t M)
{
    uint32_t den = (uint32_t)M - 1; /* M <= 2^20: a 32-bit divide, not a 64-bit one (none in hardware on an M0) */
    nrm_fx_tstep_ s = {0, den / 2, (1u << 30) / den, (1u << 30) % den, den};
    return s;
}
static inline void nrm_fx_tstep_next_(nrm_fx_tstep_ *s)
{
    s->t += s->dq;
    s->rem += s->dr;
    if (s->rem >= s->den) { s->t++; s->rem -= s->den; }
}

/* (a . b) >> 30 for Q30 vectors. */
int64_t nrm_fx_dot30_(nrm_fq3_ a, nrm_fq3_ b);

#endif
