/* fixed_span_internal.h - internal: what the fixed-point span kernels share. */
#ifndef NRM_FIXED_SPAN_INTERNAL_H
#define NRM_FIXED_SPAN_INTERNAL_H

#include "fixed/fixed_internal.h"
#include "fixed/fixed_tables.h"

/* The pair's plane and angle, Q30 unit vectors (as nrm_arc_ in span_internal.h). */
typedef struct nrm_fx_arc_ {
    nrm_fq3_ a, b, k, mid;
    int32_t psi;     /* Q3.29 radians, [0, pi] */
    int64_t sum_len; /* |a + b|, Q30 */
} nrm_fx_arc_;

typedef struct nrm_fx_out_ {
    nrm_format f;
    int F;
    int32_t *x, *y, *z;
} nrm_fx_out_;

/* Pixel i = v (Q30), rounded to the format and saturated. */
static inline void nrm_fx_put30_(const nrm_fx_out_ *o, size_t i, nrm_fq3_ v)
{
    o->x[i] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(v.x, 30 - o->F));
    o->y[i] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(v.y, 30 - o->F));
    o->z[i] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(v.z, 30 - o->F));
}

/* (a * ca + k * sk) >> 30 for Q30 vectors and coefficients. */
static inline nrm_fq3_ nrm_fx_comb30_(nrm_fq3_ a, int64_t ca, nrm_fq3_ k, int64_t sk)
{
    nrm_fq3_ r = {nrm_fx_round_shift_(a.x * ca + k.x * sk, 30), nrm_fx_round_shift_(a.y * ca + k.y * sk, 30),
                  nrm_fx_round_shift_(a.z * ca + k.z * sk, 30)};
    return r;
}

nrm_fx3 nrm_fx_normalize_checked_(nrm_format f, nrm_normalizer m, nrm_fx3 v);
/* The dichotomy kernels' 1/|N_lo + N_hi| for N_lo.N_hi = z (format F): the
 * exact 1/sqrt(2 + z), or the variant's quantized polynomial (seed eqs. (8),
 * (9), fixed/fixed_tables.h) where z is at least its domain's floor; the
 * error model replays the same steps (error/error_model_fixed.c). */
static inline int64_t nrm_fx_dichotomy_reciprocal_(nrm_span_kind kind, int F, int64_t z)
{
    static const int64_t c13[3][3] = {NRM_FX13_CHEB1, NRM_FX13_CHEB2, NRM_FX13_PAPER2};
    static const int64_t c16[3][3] = {NRM_FX16_CHEB1, NRM_FX16_CHEB2, NRM_FX16_PAPER2};
    int64_t zmin = F == 13 ? NRM_FX13_ZMIN : NRM_FX16_ZMIN;
    if (kind == NRM_SPAN_DICHOTOMY || z < zmin) {
        /* 1/sqrt(v), v = 2 + z: sqrt in Q30 from v in Q30, reciprocal in F bits */
        uint64_t v30 = (uint64_t)(((int64_t)2 << F) + z) << (30 - F);
        uint64_t s30 = nrm_fx_isqrt64_(v30 << 30);
        return (int64_t)((((uint64_t)1 << (30 + F)) + s30 / 2) / s30);
    }
    int p = kind == NRM_SPAN_DICHOTOMY_CHEB1 ? 0 : kind == NRM_SPAN_DICHOTOMY_CHEB2 ? 1 : 2;
    const int64_t *c = F == 13 ? c13[p] : c16[p];
    return c[0] + nrm_fx_round_shift_((c[1] + nrm_fx_round_shift_(c[2] * z, F)) * z, F);
}
/* The kernels, nrm_fx_span_<fixed_kernel>_ of nrm/method_list.h's rows. */
#define NRM_FX_SPAN_KERNEL_(ID, token, name, kernel, fixed_kernel, ...) \
    void nrm_fx_span_##fixed_kernel##_(nrm_span_kind kind, const nrm_fx_arc_ *arc, size_t M, const nrm_fx_out_ *o);
NRM_SPAN_LIST(NRM_FX_SPAN_KERNEL_)
#undef NRM_FX_SPAN_KERNEL_

#endif
