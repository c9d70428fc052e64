/* fixed_internal.h - internal: the integer helpers of the fixed-point core.
 * Internal vectors are Q2.30 in int64 (unit vectors and sums of two). */
#ifndef NRM_FIXED_INTERNAL_H
#define NRM_FIXED_INTERNAL_H

#include "nrm/fixed.h"
#include "fixed/fixed_tables.h"
#if defined(__ARM_FEATURE_SAT)
#include <arm_acle.h>
#endif

#define NRM_FX_ONE30 ((int64_t)1 << 30)

typedef struct nrm_fq3_ { int64_t x, y, z; } nrm_fq3_;

/* floor(sqrt(n)), digit by digit (Crenshaw's integer square root). */
uint32_t nrm_fx_isqrt64_(uint64_t n);
/* 2^61 / sqrt(d) for d in [2^60, 2^62): a seed table (fixed_tables.h) and two
 * Newton steps in 32x32 -> 64 multiplies, within about 2^-29 relative (the
 * Cortex-M0 has no divide: this is 8 times cheaper there than a square root
 * digit by digit and a 64-bit divide; tools/target/common/costs.c races both). */
uint32_t nrm_fx_rsqrt_q31_(uint64_t d);
/* Always inlined, even at -Os (the Cortex-M0 build), where a call costs more
 * than these bodies and a constant shift count folds into the code. */
#if defined(__GNUC__)
#define NRM_FX_INLINE_ static inline __attribute__((always_inline))
#else
#define NRM_FX_INLINE_ static inline
#endif
/* Kept out of line: on the M0 a large caller's registers spill. */
#if defined(__GNUC__)
#define NRM_FX_NOINLINE_ __attribute__((noinline))
#else
#define NRM_FX_NOINLINE_
#endif
/* A condition that rarely holds, for the block layout of a pixel loop. */
#if defined(__GNUC__)
#define NRM_FX_RARELY_(c) __builtin_expect(!!(c), 0)
#else
#define NRM_FX_RARELY_(c) (c)
#endif
/* Unroll the next loop of 3 (a vector's components): -Os keeps loops, and
 * its counter costs the M0 more than these bodies. */
#if defined(__GNUC__) && !defined(__clang__)
#define NRM_FX_UNROLL3_ _Pragma("GCC unroll 3")
#else
#define NRM_FX_UNROLL3_
#endif
/* min(x, 65535) for x in [0, 2^31): a channel's Q16 clamp.  One USAT where
 * the core saturates (ARMv7E-M: ACLE's __usat), else a compare. */
NRM_FX_INLINE_ uint32_t nrm_fx_min16_(int32_t x)
{
#if defined(__ARM_FEATURE_SAT)
    return __usat(x, 16);
#else
    return (uint32_t)x < 65535u ? (uint32_t)x : 65535u;
#endif
}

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
/* floor(a b / 2^32): on the M0, the high word from the partial products'
 * high halves and the carry of their low ones, without the low word. */
NRM_FX_INLINE_ uint32_t nrm_fx_umulhi32_(uint32_t a, uint32_t b)
{
#if defined(__ARM_ARCH_6M__)
    uint32_t al = a & 0xffffu, ah = a >> 16, bl = b & 0xffffu, bh = b >> 16, m1 = ah * bl, m2 = al * bh;
    return ah * bh + (m1 >> 16) + (m2 >> 16) + (((al * bl >> 16) + (m1 & 0xffffu) + (m2 & 0xffffu)) >> 16);
#else
    return (uint32_t)(((uint64_t)a * b) >> 32);
#endif
}
/* s o for s < 2^16, exactly: two partial products on the M0. */
NRM_FX_INLINE_ uint64_t nrm_fx_umul16_(uint32_t s, uint32_t o)
{
#if defined(__ARM_ARCH_6M__)
    uint32_t lo = s * (o & 0xffffu), mid = s * (o >> 16), sum = lo + (mid << 16);
    return (uint64_t)((mid >> 16) + (sum < lo)) << 32 | sum;
#else
    return (uint64_t)s * o;
#endif
}
/* a b, by two partial products where either side is below 2^16 (a test
 * that pays where operands vary: a near-unit q16.16 component often is). */
NRM_FX_INLINE_ uint64_t nrm_fx_umul32_small_(uint32_t a, uint32_t b)
{
    if (a >> 16 == 0) return nrm_fx_umul16_(a, b);
    if (b >> 16 == 0) return nrm_fx_umul16_(b, a);
    return nrm_fx_umul32_(a, b);
}
/* a^2: one 32-bit multiply below 2^16; above, three partial products on the
 * M0 (a^2 = ah^2 2^32 + ah al 2^17 + al^2). */
NRM_FX_INLINE_ uint64_t nrm_fx_usq_(uint32_t a)
{
    if (a >> 16 == 0)
        return (uint64_t)(a * a);
#if defined(__ARM_ARCH_6M__)
    uint32_t al = a & 0xffffu, ah = a >> 16, mid = ah * al, ll = al * al;
    uint32_t lo = ll + (mid << 17), hi = ah * ah + (mid >> 15) + (lo < ll);
    return (uint64_t)hi << 32 | lo;
#else
    return (uint64_t)a * a;
#endif
}
/* The bit length of v (0 for 0): its top non-zero byte's from a table (the
 * M0 has no CLZ). */
extern const uint8_t nrm_fx_bits8_[256];
NRM_FX_INLINE_ int nrm_fx_bits32_(uint32_t v)
{
    if (v >> 16)
        return v >> 24 ? 24 + nrm_fx_bits8_[v >> 24] : 16 + nrm_fx_bits8_[v >> 16];
    return v >> 8 ? 8 + nrm_fx_bits8_[v >> 8] : nrm_fx_bits8_[v];
}
NRM_FX_INLINE_ int nrm_fx_bits64_(uint64_t v)
{
    uint32_t hi = (uint32_t)(v >> 32);
    return hi ? 32 + nrm_fx_bits32_(hi) : nrm_fx_bits32_((uint32_t)v);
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
/* nrm_format_frac_bits(), inline: 13 for q2.13, else 16 (the fixed formats). */
NRM_FX_INLINE_ int nrm_fx_frac_bits_(nrm_format f) { return f == NRM_FORMAT_Q2_13 ? 13 : 16; }
/* The value clamped to the raw range of format f (nrm_format_raw_min/max). */
NRM_FX_INLINE_ int32_t nrm_fx_saturate_(nrm_format f, int64_t v)
{
    int64_t lo = f == NRM_FORMAT_Q2_13 ? INT16_MIN : INT32_MIN, hi = f == NRM_FORMAT_Q2_13 ? INT16_MAX : INT32_MAX;
    return (int32_t)(v < lo ? lo : v > hi ? hi : v);
}
/* Exact normalization of (x, y, z), any common scale, |components| < 2^62,
 * into `frac` fraction bits (<= 30); zero gives zero. */
nrm_fq3_ nrm_fx_unit_(int64_t x, int64_t y, int64_t z, int frac);
/* nrm_fx_unit_(x, y, z, 13) for 32-bit components, the same bits: in 32-bit
 * arithmetic throughout where every |component| < 2^15 (V, L and H, once a span). */
void nrm_fx_unit13_(int32_t x, int32_t y, int32_t z, int32_t out[3]);
/* nrm_fx_unit13_() with the reciprocal square root to one Newton step
 * (within 2.4e-5 of it, relatively) where every |component| < 2^28: each
 * component within 0.7 of a unit of q2.13 of the exact unit vector's (0.5
 * where exact), zero gives zero. */
void nrm_fx_unit13_near_(int32_t x, int32_t y, int32_t z, int32_t out[3]);
/* The fixed perpendicular of a unit Q30 vector (as nrm_perpendicular()). */
nrm_fq3_ nrm_fx_perpendicular_(nrm_fq3_ n);
/* CORDIC (Volder 1959): cos and sin of a Q3.29 angle in [-pi, pi], as Q30. */
void nrm_fx_sincos_(int32_t angle, int64_t *c, int64_t *s);
/* CORDIC vectoring: atan2(y, x) for x, y >= 0 (Q30, <= 4), as a Q3.29 angle. */
int32_t nrm_fx_atan2_(int64_t y, int64_t x);
/* Every raw component of v lies in format f's range. */
/* Non-zero when the fixed-point core has a kernel for m (by exhaustive switch;
 * tests/methods/test_methods.c holds it to the registry's formats). */
int nrm_fx_has_kernel_(nrm_method m);
/* nrm_fx_span() for arguments it would accept (a fixed format, a kernel
 * nrm_fx_has_kernel_() has, 1 <= M <= 2^20, ends in the format): its checks
 * once a kernel for the integer pipeline, not once a span. */
nrm_status nrm_fx_span_checked_(nrm_format f, nrm_method m, nrm_fx3 na, nrm_fx3 nb, size_t M, int32_t *x, int32_t *y,
                                int32_t *z);

static inline int nrm_fx_in_format_(nrm_format f, nrm_fx3 v)
{
    int q13 = f == NRM_FORMAT_Q2_13; /* nrm_format_raw_min/max(), inline */
    int32_t lo = q13 ? INT16_MIN : INT32_MIN, hi = q13 ? INT16_MAX : INT32_MAX;
    return v.x >= lo && v.x <= hi && v.y >= lo && v.y <= hi && v.z >= lo && v.z <= hi;
}

/* t_i = i/(M-1) in Q30, rounded, stepped exactly without a divide per
 * pixel (a DDA): t_0 = 0 and t_{M-1} = 2^30. */
typedef struct nrm_fx_tstep_ { uint32_t t, rem, dq, dr, den; } nrm_fx_tstep_;
static inline nrm_fx_tstep_ nrm_fx_tstep_start_(size_t M)
{
    uint32_t den = (uint32_t)M - 1; /* M <= 2^20: a 32-bit divide, not a 64-bit one (none in hardware on an M0) */
    uint32_t dq = den < 512 ? nrm_fx_recip30_[den] : (1u << 30) / den; /* a span: a table, not a divide */
    nrm_fx_tstep_ s = {0, den / 2, dq, (1u << 30) - dq * den, den};
    return s;
}
/* floor(n / d) for d >= 1 from r = floor((2^32 - 1) / d), made once for many n:
 * n r / 2^32 is at most 2 below it, and the remainder corrects it. */
NRM_FX_INLINE_ uint32_t nrm_fx_div_recip_(uint32_t n, uint32_t d, uint32_t r)
{
    uint32_t q = nrm_fx_umulhi32_(n, r), rem = n - q * d;
    while (rem >= d) { q++; rem -= d; }
    return q;
}
/* floor(2^58 / w) for 2^28 <= w < 2^32, exactly, with two 32-bit divides
 * in place of a 64-bit one (a libgcc call on every target): long division
 * in base 2^16 (Knuth, TAOCP vol. 2, 4.3.1, algorithm D) of 2^(58 + s) by
 * v = w 2^s >= 2^31.  Each quotient digit comes from v's top half vh and is
 * corrected by its low half vl until it is exact (with a two-digit divisor
 * the test is exact: no add-back).  The dividend's high word 2^(26 + s) is
 * below v, so the quotient has two digits; checked against the divide by
 * test_fixed_pieces. */
NRM_FX_INLINE_ uint32_t nrm_fx_recip58_(uint32_t w)
{
    int s = 32 - nrm_fx_bits32_(w); /* 0 .. 3 */
    uint32_t v = w << s, vh = v >> 16, vl = v & 0xffffu, u1 = 1u << (26 + s);
    uint32_t q1 = u1 / vh, rh = u1 - q1 * vh; /* q1 <= 2^14: no overflow below */
    while (q1 * vl > rh << 16) {
        q1--;
        if ((rh += vh) >> 16)
            break;
    }
    uint32_t r = (u1 << 16) - q1 * v; /* u1 2^16 - q1 v, below v: exact mod 2^32 */
    uint32_t q0 = r / vh;
    rh = r - q0 * vh;
    while (q0 >> 16 || q0 * vl > rh << 16) { /* q0 < 2^16 before its product */
        q0--;
        if ((rh += vh) >> 16)
            break;
    }
    return q1 << 16 | q0;
}
/* floor(2^30 / d) for 2^15 <= d < 2^16, exactly: between the table's
 * neighbours at d / 2^7 linearly (1/x is convex, and the chord with the
 * entries' floors is within 1 of it: checked for every d by
 * test_fixed_pieces), and the remainder corrects. */
NRM_FX_INLINE_ uint32_t nrm_fx_recip30_16_(uint32_t d)
{
    uint32_t i = d >> 7, f = d & 127, r1 = i < 511 ? nrm_fx_recip30_[i + 1] : 1u << 21;
    uint32_t q = (nrm_fx_recip30_[i] * (128 - f) + r1 * f) >> 14, p = q * d; /* p < 2^31 + 2^16 */
    if (p > (1u << 30))
        return q - 1;
    return (1u << 30) - p >= d ? q + 1 : q;
}
/* floor(n / den) for n < 2^16 and 1 <= den < 512, exactly: from n floor(2^16 / den)
 * / 2^16, within 2 below, and up by the remainder. */
NRM_FX_INLINE_ uint32_t nrm_fx_div_small_(uint32_t n, uint32_t den)
{
    uint32_t q = (n * (nrm_fx_recip30_[den] >> 14)) >> 16, r = n - q * den;
    while (r >= den) { q++; r -= den; }
    return q;
}
NRM_FX_INLINE_ void nrm_fx_tstep_next_(nrm_fx_tstep_ *s)
{
    s->t += s->dq;
    s->rem += s->dr;
    if (s->rem >= s->den) { s->t++; s->rem -= s->den; }
}

/* round(a m / 2^S), half up, exactly, in 32-bit multiplies (the M0's): for
 * a < 2^16, m >> 15 < 2^32 / a and 15 <= S <= 30.  m = mh 2^15 + ml, and
 * floor((mh a 2^15 + ml a + h) / 2^S) = floor((mh a + floor((ml a + h) / 2^15)) / 2^(S - 15)). */
NRM_FX_INLINE_ uint32_t nrm_fx_mul_round_(uint32_t a, uint32_t m, int S)
{
    uint32_t hi = a * (m >> 15), lo = a * (m & 0x7fffu) + (1u << (S - 1));
    return (hi + (lo >> 15)) >> (S - 15);
}

/* Newton or taylor (fixed_normalize.c's formulas) on a q2.13 vector, in
 * 32-bit arithmetic and the same bits as the 64-bit form: 0 when N.N is 0
 * or at least 3, which the exact normalizer takes instead.  |x| <= 2^15, so
 * N.N < 3 2^30 fits, and the scale (Q26 below 1.5 2^26, or taylor's Q13
 * below 2^14) times a component is split by nrm_fx_mul_round_. */
NRM_FX_INLINE_ int nrm_fx_near_unit13_(int taylor, int32_t x, int32_t y, int32_t z, nrm_fx3 *r)
{
    uint32_t ax = nrm_fx_mag32_(x), ay = nrm_fx_mag32_(y), az = nrm_fx_mag32_(z);
    uint32_t d = ax * ax + ay * ay + az * az, three = 3u << 26; /* Q26 */
    if (d == 0 || d >= three)
        return 0;
    uint32_t qx, qy, qz;
    if (!taylor) {
        uint32_t s = (three - d + 1) >> 1; /* (3 - d) / 2, Q26 */
        qx = nrm_fx_mul_round_(ax, s, 26); qy = nrm_fx_mul_round_(ay, s, 26); qz = nrm_fx_mul_round_(az, s, 26);
    } else {
        int32_t e = (int32_t)nrm_fx_round_shift_((int32_t)d - (1 << 26), 13); /* Q13, in (-2^13, 2^14) */
        uint32_t e2 = (uint32_t)(3 * e * e);                                    /* below 3 2^28 */
        uint32_t p = (uint32_t)((1 << 13) - (int32_t)nrm_fx_round_shift_(e, 1)) + ((e2 + (1u << 15)) >> 16);
        qx = (ax * p + 4096) >> 13; qy = (ay * p + 4096) >> 13; qz = (az * p + 4096) >> 13; /* p < 2^14 */
    }
    /* no saturation: for 0 < N.N < 3 a component's |c| s is at most |N| s(|N|), which
     * peaks at 8192 for newton (N (3 - N^2) / 2 <= 1) and below 21300 for taylor (at N^2 -> 3) */
    r->x = x < 0 ? -(int32_t)qx : (int32_t)qx;
    r->y = y < 0 ? -(int32_t)qy : (int32_t)qy;
    r->z = z < 0 ? -(int32_t)qz : (int32_t)qz;
    return 1;
}

/* floor((a b + 2^(S-1)) / 2^S) mod 2^32 for 16 < S < 32, by
 * four 16 x 16-bit products (the M0's multiply gives 32 bits): with
 * a b = 2^32 hh + 2^16 (m1 + m2) + ll, floor((a b + 2^(S-1)) / 2^16) =
 * 2^16 (hh + m1_hi + m2_hi) + t, t = ll_hi + m1_lo + m2_lo + 2^(S-17) below
 * 2^18 (and hh + m1_hi + m2_hi below 2^32): no carry to propagate.
 * Elsewhere the compiler's widening multiply. */
NRM_FX_INLINE_ uint32_t nrm_fx_mul_rs32_(uint32_t a, uint32_t b, int S)
{
    uint32_t al = a & 0xffffu, ah = a >> 16, bl = b & 0xffffu, bh = b >> 16;
    uint32_t m1 = al * bh, m2 = ah * bl;
    uint32_t t = (al * bl >> 16) + (m1 & 0xffffu) + (m2 & 0xffffu) + (1u << (S - 17));
    return ((ah * bh + (m1 >> 16) + (m2 >> 16)) << (32 - S)) + (t >> (S - 16));
}
NRM_FX_INLINE_ uint32_t nrm_fx_mul_rs_(uint32_t a, uint32_t b, int S)
{
#if defined(__ARM_ARCH_6M__)
    return nrm_fx_mul_rs32_(a, b, S);
#else
    return (uint32_t)(((uint64_t)a * b + (1u << (S - 1))) >> S);
#endif
}

/* newton-2 and newton-3 (fixed_normalize.c's newton_steps, k = 2 or 3) on a
 * q2.13 vector in 32-bit arithmetic, the same bits: 0 when N.N is 0 or at
 * least 3.  d30 = 16 d and y = (3 2^30 - d30 + 1) / 2 = 8 (3 2^26 - d)
 * exactly; every step's product is below 2^32 after its shift, and the
 * components (below 14190) times y (below 2^32) take nrm_fx_mul_round_.
 * No saturation: after a step y |N| <= 1 plus roundings, so |c| y / 2^30
 * stays near 2^13. */
NRM_FX_INLINE_ int nrm_fx_newton_steps13_(int k, int32_t x, int32_t y, int32_t z, nrm_fx3 *r)
{
    uint32_t ax = nrm_fx_mag32_(x), ay = nrm_fx_mag32_(y), az = nrm_fx_mag32_(z);
    uint32_t d = ax * ax + ay * ay + az * az;
    if (d == 0 || d >= 3u << 26)
        return 0;
    uint32_t d30 = d << 4, s = ((3u << 26) - d) << 3; /* Q30 */
    for (int j = 1; j < k; j++) {
        uint32_t dy = nrm_fx_mul_rs_(d30, s, 30), dy2 = nrm_fx_mul_rs_(dy, s, 30);
        s = nrm_fx_mul_rs_(s, (3u << 30) - dy2, 31);
    }
    uint32_t qx = nrm_fx_mul_round_(ax, s, 30), qy = nrm_fx_mul_round_(ay, s, 30), qz = nrm_fx_mul_round_(az, s, 30);
    r->x = x < 0 ? -(int32_t)qx : (int32_t)qx;
    r->y = y < 0 ? -(int32_t)qy : (int32_t)qy;
    r->z = z < 0 ? -(int32_t)qz : (int32_t)qz;
    return 1;
}

/* A q16.16 component a < 2^18 times the scale, rounded: newton's scale is
 * 2^32 sh + sl (sh 0 or 1, Q32), taylor's p = sl below 2^17 (Q16). */
NRM_FX_INLINE_ uint32_t nrm_fx_q16_scaled_(uint32_t a, int taylor, uint32_t sh, uint32_t sl)
{
    if (a >> 16 == 0) {
        /* the usual case: 32-bit products, by floor((2^16 x + y) / 2^k) = floor((x + floor(y / 2^16)) / 2^(k-16)) */
        uint32_t hi = a * (sl >> 16), lo = a * (sl & 0xffffu); /* each below 2^32 - 2^17 */
        if (taylor) /* p < 2^17, so hi = a (p >> 16): round(a p / 2^16) */
            return hi + ((lo + (1u << 15)) >> 16);
        return ((hi + (1u << 15) + (lo >> 16)) >> 16) + (sh ? a : 0); /* round(a sl / 2^32) */
    }
    if (taylor)
        return (uint32_t)((nrm_fx_umul32_small_(a, sl) + (1u << 15)) >> 16);
    return (uint32_t)((nrm_fx_umul32_small_(a, sl) + (1u << 31)) >> 32) + (sh ? a : 0);
}
/* nrm_fx_near_unit13_() for a q16.16 vector with components below 2^18
 * (else 0): N.N < 3 2^32 needs 64 bits, the rest takes 32-bit pieces. */
NRM_FX_INLINE_ int nrm_fx_near_unit16_(int taylor, int32_t x, int32_t y, int32_t z, nrm_fx3 *r)
{
    uint32_t ax = nrm_fx_mag32_(x), ay = nrm_fx_mag32_(y), az = nrm_fx_mag32_(z);
    if ((ax | ay | az) >> 18)
        return 0;
    uint64_t d = nrm_fx_usq_(ax) + nrm_fx_usq_(ay) + nrm_fx_usq_(az), three = (uint64_t)3 << 32;
    if (d == 0 || d >= three)
        return 0;
    uint32_t sh = 0, sl;
    if (!taylor) {
        uint64_t s = (three - d + 1) >> 1; /* (3 - d) / 2, Q32 */
        sh = (uint32_t)(s >> 32);
        sl = (uint32_t)s;
    } else {
        /* e = round((d - 2^32) / 2^16), Q16 in (-2^16, 2^17), from d's words (d = 2^32 dh + dl, dh <= 2, d > 0):
         * floor((x + 2^15) / 2^16) = floor((floor(x / 2) + 2^14) / 2^15) keeps each sum in 32 bits */
        uint32_t dh = (uint32_t)(d >> 32), dl = (uint32_t)d;
        uint32_t ae = dh ? ((dh - 1) << 16) + (((dl >> 1) + (1u << 14)) >> 15) : ((((0u - dl) >> 1) + (1u << 14)) >> 15);
        int32_t e = dh ? (int32_t)ae : -(int32_t)ae;
        uint64_t e2 = nrm_fx_usq_(ae); /* below 2^34 */
        /* round(3 e^2 / 2^19) = 3 h + floor((3 l + 2^18) / 2^19) for e^2 = 2^19 h + l: 32-bit, where
         * 3 e^2 in 64 bits would be libgcc's multiply */
        uint32_t eh = (uint32_t)(e2 >> 19), el = (uint32_t)e2 & 0x7ffffu;
        int32_t half = e >= 0 ? (e + 1) >> 1 : -((-e + 1) >> 1); /* round(e / 2), half away from zero */
        sl = (uint32_t)((1 << 16) - half + (int32_t)(3 * eh + ((3 * el + (1u << 18)) >> 19)));
    }
    uint32_t qx = nrm_fx_q16_scaled_(ax, taylor, sh, sl), qy = nrm_fx_q16_scaled_(ay, taylor, sh, sl),
             qz = nrm_fx_q16_scaled_(az, taylor, sh, sl);
    r->x = x < 0 ? -(int32_t)qx : (int32_t)qx; /* below 2^19 */
    r->y = y < 0 ? -(int32_t)qy : (int32_t)qy;
    r->z = z < 0 ? -(int32_t)qz : (int32_t)qz;
    return 1;
}

/* (a . b) >> 30 for Q30 vectors. */
int64_t nrm_fx_dot30_(nrm_fq3_ a, nrm_fq3_ b);

#endif
