/* nrm/normalize.h - single-vector normalizers, N -> N/|N|, in float32.
 *
 * Every normalizer has a *domain* of d = N.N where it runs its own formula.
 * Outside it (zero, NaN, Inf, N.N overflowing or underflowing, or an input
 * too far from unit length for a near-unit method) it returns exactly what
 * nrm_normalize_robust() returns, so that no method ever returns NaN or Inf
 * for a finite non-zero input:
 *   zero vector        -> the input, signed zeros kept;
 *   any NaN component  -> (NaN, NaN, NaN);
 *   Inf components     -> each Inf becomes +-1, each finite one +-0, then normalized
 *                         ((Inf,-Inf,3) -> (0.7071068,-0.7071068,0)), as OpenCL's normalize();
 *   finite non-zero    -> the unit vector, each component within 1 ulp.
 * The near-unit methods (newton, taylor) are the exception: their domain is
 * FLT_MIN <= d < 3 (d >= 3 would flip or blow up the vector), where they take
 * their one step from 1/sqrt(d) ~ 1 whatever d is, so their length error
 * grows with |d - 1| (nrm/error_model.h): newton gives (1.5e-19, 1.5e-19,
 * 1.5e-19) for (1e-19, 1e-19, 1e-19), whose d = 3e-38 is a normal float.
 * They are for inputs near unit length; normalize others with classical,
 * robust or rsqrt.
 *
 * The error bounds quoted are relative errors of the length.  Each 1/sqrt
 * scale is checked on every normal d by `make verify` (docs/verify.md); a
 * length adds the rounding of d and of the three products, and
 * tests/normalize/test_normalize.c holds the lengths on random and extreme
 * vectors. */
#ifndef NRM_NORMALIZE_H
#define NRM_NORMALIZE_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "nrm/method_id.h"
#include "nrm/vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Relative length-error bounds |(|out| - 1)| over each method's domain,
 * excluding near-unit methods whose error depends on d (see nrm/error_model.h). */
#define NRM_FASTINV_REL_ERR    1.76e-3  /* Lomont 2003: 1.75e-3 */
#define NRM_FASTINV_WM_REL_ERR 6.6e-4   /* Walczyk, Moroz & Cieslinski 2019, InvSqrt1: 6.502e-4 */
#define NRM_RSQRT_REL_ERR      6.0e-7   /* 1.5*2^-12 estimate squared by Newton, plus rounding */

/* robust: widen to double, where N.N of any float vector, subnormals
 * included, neither overflows nor underflows and each square is exact;
 * one correctly rounded division per component gives <= 0.5 ulp + 2^-50. */
static inline nrm_vec3 nrm_normalize_robust(nrm_vec3 v)
{
    if (isnan(v.x) || isnan(v.y) || isnan(v.z))
        return nrm_v3(NAN, NAN, NAN);
    if (isinf(v.x) || isinf(v.y) || isinf(v.z))
        v = nrm_v3(isinf(v.x) ? copysignf(1.0f, v.x) : copysignf(0.0f, v.x),
                   isinf(v.y) ? copysignf(1.0f, v.y) : copysignf(0.0f, v.y),
                   isinf(v.z) ? copysignf(1.0f, v.z) : copysignf(0.0f, v.z));
    double x = v.x, y = v.y, z = v.z;
    double d = x * x + y * y + z * z;
    if (d == 0.0)
        return v;
    double l = sqrt(d);
    return nrm_v3((float)(x / l), (float)(y / l), (float)(z / l));
}

/* classical: r = 1/sqrt(d), N*r.  r is within 1.5 ulp of 1/sqrt(d) for every
 * normal d (make verify); with d's rounding (3u, u = 2^-24) and the
 * products' (u), the length is within 2.25 ulp of 1 where the squares are
 * normal floats, 2.75 where some are subnormal; the worst found are 1.52 and
 * 1.63 ulp. */
static inline nrm_vec3 nrm_normalize_classical(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d <= FLT_MAX))
        return nrm_normalize_robust(v);
    float r = 1.0f / sqrtf(d);
    return nrm_v3(v.x * r, v.y * r, v.z * r);
}

/* classical-3div: the seed paper's operation count, N/l with l = sqrt(d) (eq. 2). */
static inline nrm_vec3 nrm_normalize_classical_3div(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d <= FLT_MAX))
        return nrm_normalize_robust(v);
    float l = sqrtf(d);
    return nrm_v3(v.x / l, v.y / l, v.z / l);
}

/* newton: one Newton-Raphson step for 1/sqrt(d) from y0 = 1 (Barrera, Hast &
 * Bengtsson 2006; the seed's eq. (4) misprints /2 as /3).  Length becomes
 * sqrt(d)(3 - d)/2: error (3/8)(d-1)^2 near d = 1. */
static inline float nrm_rsqrt_newton(float d) { return 0.5f * (3.0f - d); }
static inline nrm_vec3 nrm_normalize_newton(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d < 3.0f))
        return nrm_normalize_robust(v);
    return nrm_v3_scale(v, nrm_rsqrt_newton(d));
}

/* newton-2, newton-3: 2 and 3 Newton steps for 1/sqrt(d) from y0 = 1, the
 * first newton's (3 - d)/2, each next y (1.5 - 0.5 d y^2): the relative
 * error delta = 1 - y sqrt(d) squares each step (delta' = 3/2 delta^2 -
 * 1/2 delta^3), so the length error is ~(3/2)^(2^k - 1) ((1 - d)/2)^(2^k)
 * after k steps.  Domain FLT_MIN <= d < 3, as newton's. */
static inline float nrm_rsqrt_newton2(float d)
{
    float y = 0.5f * (3.0f - d);
    return y * (1.5f - 0.5f * d * y * y);
}
static inline float nrm_rsqrt_newton3(float d)
{
    float y = nrm_rsqrt_newton2(d);
    return y * (1.5f - 0.5f * d * y * y);
}
static inline nrm_vec3 nrm_normalize_newton2(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d < 3.0f))
        return nrm_normalize_robust(v);
    return nrm_v3_scale(v, nrm_rsqrt_newton2(d));
}
static inline nrm_vec3 nrm_normalize_newton3(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d < 3.0f))
        return nrm_normalize_robust(v);
    return nrm_v3_scale(v, nrm_rsqrt_newton3(d));
}

/* taylor: seed eq. (5), Lyon 1993: 1/sqrt(d) ~ 1 - e/2 + 3e^2/8, e = d - 1.
 * Length error (5/16)|e|^3 near d = 1. */
static inline float nrm_rsqrt_taylor(float d)
{
    float e = d - 1.0f;
    return 1.0f - 0.5f * e + 0.375f * e * e;
}
static inline nrm_vec3 nrm_normalize_taylor(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d < 3.0f))
        return nrm_normalize_robust(v);
    return nrm_v3_scale(v, nrm_rsqrt_taylor(d));
}

/* The 1/sqrt(d) kernels of fastinv, fastinv-wm and portable rsqrt, for d in
 * [FLT_MIN, FLT_MAX], where `make verify` checks them on every float
 * (relative errors NRM_FASTINV_REL_ERR, NRM_FASTINV_WM_REL_ERR and
 * NRM_RSQRT_REL_ERR); outside it their values mean nothing.
 * nrm_rsqrt_seed(): the bits of magic - bits(d)/2, the integer estimate. */
static inline float nrm_rsqrt_seed(uint32_t magic, float d)
{
    uint32_t u;
    memcpy(&u, &d, sizeof u);
    u = magic - (u >> 1);
    float y;
    memcpy(&y, &u, sizeof y);
    return y;
}
/* fastinv's: 0x5f3759df and one Newton step y (1.5 - 0.5 d y^2) (Lomont 2003). */
static inline float nrm_rsqrt_fastinv(float d)
{
    float y = nrm_rsqrt_seed(0x5f3759dfu, d);
    return y * (1.5f - 0.5f * d * y * y);
}
/* fastinv-wm's: Walczyk, Moroz & Cieslinski 2019 (Computation 7(3):41), InvSqrt1. */
static inline float nrm_rsqrt_fastinv_wm(float d)
{
    float y = nrm_rsqrt_seed(0x5f1ffff9u, d);
    return 0.703952253f * y * (2.38924456f - d * y * y);
}

/* fastinv: integer estimate 0x5f3759df - (bits(d) >> 1), then one Newton step
 * (Quake III; Lomont 2003).  Relative error <= NRM_FASTINV_REL_ERR. */
static inline nrm_vec3 nrm_normalize_fastinv(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d <= FLT_MAX))
        return nrm_normalize_robust(v);
    return nrm_v3_scale(v, nrm_rsqrt_fastinv(d));
}

/* fastinv-wm: Walczyk, Moroz & Cieslinski 2019 (Computation 7(3):41), InvSqrt1: magic 0x5f1ffff9
 * and a Newton step with tuned constants.  Relative error <= NRM_FASTINV_WM_REL_ERR. */
static inline nrm_vec3 nrm_normalize_fastinv_wm(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d <= FLT_MAX))
        return nrm_normalize_robust(v);
    return nrm_v3_scale(v, nrm_rsqrt_fastinv_wm(d));
}

/* rsqrt's portable twin of the SIMD estimate: 0x5f3759df and three Newton
 * steps, reaching the SIMD paths' bound NRM_RSQRT_REL_ERR. */
static inline float nrm_rsqrt_portable(float d)
{
    float y = nrm_rsqrt_seed(0x5f3759dfu, d);
    y = y * (1.5f - 0.5f * d * y * y);
    y = y * (1.5f - 0.5f * d * y * y);
    return y * (1.5f - 0.5f * d * y * y);
}

/* rsqrt, portable path.  The batch entry point nrm_normalize_soa() runs the
 * SSE2/AVX2/AVX-512 estimate + 1 Newton step where the CPU has it. */
static inline nrm_vec3 nrm_normalize_rsqrt(nrm_vec3 v)
{
    float d = nrm_v3_dot(v, v);
    if (!(d >= FLT_MIN && d <= FLT_MAX))
        return nrm_normalize_robust(v);
    return nrm_v3_scale(v, nrm_rsqrt_portable(d));
}

/* Any normalizer by id (an unknown id behaves as NRM_ROBUST).  Keep the
 * switch out of per-pixel loops: select once per span. */
static inline nrm_vec3 nrm_normalize(nrm_normalizer m, nrm_vec3 v)
{
#define NRM_NORMALIZE_CASE_(ID, token, ...) case NRM_##ID: return nrm_normalize_##token(v);
    switch (m) {
    NRM_NORMALIZER_LIST(NRM_NORMALIZE_CASE_)
    case NRM_NORMALIZER_COUNT: break;
    }
#undef NRM_NORMALIZE_CASE_
    return nrm_normalize_robust(v);
}

#ifdef __cplusplus
}
#endif

#endif
