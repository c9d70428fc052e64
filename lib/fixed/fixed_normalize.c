/* fixed_normalize.c - the fixed-point normalizers, each written once here:
 * classical and robust exact (nrm_fx_unit_: a seed table and two Newton
 * steps); newton, seed eq. (4) corrected, N(3 - d)/2, and taylor, seed eq.
 * (5), N(1 - e/2 + 3e^2/8), e = d - 1, both in the format's own precision;
 * newton-2 and newton-3, its 2 and 3 steps in Q30: each for d = N.N < 3,
 * exact beyond. */
#include "fixed/fixed_internal.h"

/* c s for a raw component c and a scale s > 0: 32 x 32 bits where s fits
 * (q2.13's always; q16.16's reaches 1.5 2^32). */
NRM_FX_INLINE_ int64_t scaled(int64_t c, int64_t s)
{
    return s <= (int64_t)UINT32_MAX ? nrm_fx_smul32_(c, (uint32_t)s) : c * s;
}

/* exact: nrm_fx_unit_(), then saturated to the format (classical, robust). */
NRM_FX_INLINE_ nrm_fx3 exact(nrm_format f, nrm_fx3 v)
{
    nrm_fq3_ u = nrm_fx_unit_(v.x, v.y, v.z, nrm_fx_frac_bits_(f));
    nrm_fx3 r = {nrm_fx_saturate_(f, u.x), nrm_fx_saturate_(f, u.y), nrm_fx_saturate_(f, u.z)};
    return r;
}

/* newton (taylor 0) and taylor (1): their scale in the format's precision
 * for 0 < d < 3, by the 32-bit forms where they hold (the same bits), exact
 * beyond. */
NRM_FX_INLINE_ nrm_fx3 near_unit(nrm_format f, int taylor, nrm_fx3 v)
{
    nrm_fx3 r;
    if (f == NRM_FORMAT_Q2_13 ? nrm_fx_near_unit13_(taylor, v.x, v.y, v.z, &r)
                              : nrm_fx_near_unit16_(taylor, v.x, v.y, v.z, &r))
        return r;
    int F = nrm_fx_frac_bits_(f);
    int64_t x = v.x, y = v.y, z = v.z;
    uint64_t d = nrm_fx_norm2_(x, y, z); /* 2F fraction bits */
    uint64_t three = (uint64_t)3 << (2 * F);
    if (!(d > 0 && d < three))
        return exact(f, v);
    int64_t s; /* the scale, 2F fraction bits */
    if (!taylor) {
        s = nrm_fx_round_shift_((int64_t)(three - d), 1);
    } else {
        int64_t e = nrm_fx_round_shift_((int64_t)d - ((int64_t)1 << (2 * F)), F); /* F bits */
        int64_t p = ((int64_t)1 << F) - nrm_fx_round_shift_(e, 1) + nrm_fx_round_shift_(3 * e * e, F + 3);
        s = p * ((int64_t)1 << F);
    }
    r.x = nrm_fx_saturate_(f, nrm_fx_round_shift_(scaled(x, s), 2 * F));
    r.y = nrm_fx_saturate_(f, nrm_fx_round_shift_(scaled(y, s), 2 * F));
    r.z = nrm_fx_saturate_(f, nrm_fx_round_shift_(scaled(z, s), 2 * F));
    return r;
}

/* newton in k = 2 or 3 steps: y = (3 - d)/2, then k - 1 steps
 * y (3 - d y^2)/2, in Q30 by 32 x 32 -> 64 multiplies.  Each step scales y
 * by at most 3/2, so y < 3.375; and after the first, u = y sqrt(d) <= 1,
 * so d y = sqrt(d) u < 1.74 and d y^2 = u^2 <= 1 (plus rounding): every
 * value fits 32 bits, every product 64 (nrm/normalize.h's newton-2 and
 * newton-3 state the error); exact outside 0 < d < 3. */
NRM_FX_INLINE_ nrm_fx3 newton_steps(nrm_format f, int k, nrm_fx3 v)
{
    nrm_fx3 r;
    if (f == NRM_FORMAT_Q2_13 && nrm_fx_newton_steps13_(k, v.x, v.y, v.z, &r))
        return r;
    int F = nrm_fx_frac_bits_(f);
    uint64_t d = nrm_fx_norm2_(v.x, v.y, v.z); /* 2F fraction bits */
    if (!(d > 0 && d < (uint64_t)3 << (2 * F)))
        return exact(f, v);
    uint32_t d30 = (uint32_t)(F == 13 ? d << 4 : (d + 2) >> 2);       /* Q30, < 3 2^30 */
    uint32_t y = (uint32_t)(((3ull << 30) - d30 + 1) >> 1);            /* Q30, (3 - d)/2 */
    for (int j = 1; j < k; j++) {
        uint32_t dy = (uint32_t)((nrm_fx_umul32_(d30, y) + (1u << 29)) >> 30);   /* d y, Q30 */
        uint32_t dy2 = (uint32_t)((nrm_fx_umul32_(dy, y) + (1u << 29)) >> 30);   /* d y^2 <= 1 + 2^-28 */
        y = (uint32_t)((nrm_fx_umul32_(y, (3u << 30) - dy2) + (1u << 30)) >> 31);
    }
    r = (nrm_fx3){nrm_fx_saturate_(f, nrm_fx_round_shift_(nrm_fx_smul32_(v.x, y), 30)),
                  nrm_fx_saturate_(f, nrm_fx_round_shift_(nrm_fx_smul32_(v.y, y), 30)),
                  nrm_fx_saturate_(f, nrm_fx_round_shift_(nrm_fx_smul32_(v.z, y), 30))};
    return r;
}

/* The fixed form of each normalizer whose row's formats are ALL (nrm/method_list.h). */
NRM_FX_INLINE_ nrm_fx3 nrm_fx_norm_classical_(nrm_format f, nrm_fx3 v) { return exact(f, v); }
NRM_FX_INLINE_ nrm_fx3 nrm_fx_norm_robust_(nrm_format f, nrm_fx3 v) { return exact(f, v); } /* = classical in fixed point */
NRM_FX_INLINE_ nrm_fx3 nrm_fx_norm_newton_(nrm_format f, nrm_fx3 v) { return near_unit(f, 0, v); }
NRM_FX_INLINE_ nrm_fx3 nrm_fx_norm_newton2_(nrm_format f, nrm_fx3 v) { return newton_steps(f, 2, v); }
NRM_FX_INLINE_ nrm_fx3 nrm_fx_norm_newton3_(nrm_format f, nrm_fx3 v) { return newton_steps(f, 3, v); }
NRM_FX_INLINE_ nrm_fx3 nrm_fx_norm_taylor_(nrm_format f, nrm_fx3 v) { return near_unit(f, 1, v); }

/* Apply one fixed normalizer; v is in the format (checked by the caller). */
nrm_fx3 nrm_fx_normalize_checked_(nrm_format f, nrm_normalizer m, nrm_fx3 v)
{
#define IN_ALL_(token) return nrm_fx_norm_##token##_(f, v);
#define IN_F32_(token) break; /* refused by nrm_fx_has_kernel_() */
#define CASE_(ID, token, name, formats, ...) case NRM_##ID: IN_##formats##_(token)
    switch (m) {
    NRM_NORMALIZER_LIST(CASE_)
    case NRM_NORMALIZER_COUNT: break;
    }
#undef CASE_
#undef IN_ALL_
#undef IN_F32_
    return exact(f, v);
}

nrm_status nrm_fx_normalize(nrm_format f, nrm_normalizer m, nrm_fx3 v, nrm_fx3 *out)
{
    if (f == NRM_FORMAT_F32 || (unsigned)f >= NRM_FORMAT_COUNT || !out)
        return NRM_E_ARG;
    if (!nrm_fx_has_kernel_((nrm_method){NRM_SPAN_NLERP, m}))
        return NRM_E_UNSUPPORTED;
    if (!nrm_fx_in_format_(f, v))
        return NRM_E_RANGE;
    *out = nrm_fx_normalize_checked_(f, m, v);
    return NRM_OK;
}
