/* fixed_normalize.c - the fixed-point normalizers.
 * classical/robust: exact (nrm_fx_unit_: a seed table and two Newton steps).  newton: seed eq. (4) corrected,
 * N(3 - d)/2.  taylor: seed eq. (5), N(1 - e/2 + 3e^2/8), e = d - 1.  Both in
 * the format's own precision, for d = N.N < 3; exact beyond. */
#include "fixed/fixed_internal.h"

/* c s for a raw component c and a scale s > 0: 32 x 32 bits where s fits
 * (q2.13's always; q16.16's reaches 1.5 2^32). */
NRM_FX_INLINE_ int64_t scaled(int64_t c, int64_t s)
{
    return s <= (int64_t)UINT32_MAX ? nrm_fx_smul32_(c, (uint32_t)s) : c * s;
}

/* Apply one fixed normalizer; v is in the format (checked by the caller). */
nrm_fx3 nrm_fx_normalize_checked_(nrm_format f, nrm_normalizer m, nrm_fx3 v)
{
    if (m == NRM_NEWTON || m == NRM_TAYLOR) { /* the 32-bit forms where they hold: the same bits */
        nrm_fx3 r;
        if (f == NRM_FORMAT_Q2_13 ? nrm_fx_near_unit13_(m == NRM_TAYLOR, v.x, v.y, v.z, &r)
                                  : nrm_fx_near_unit16_(m == NRM_TAYLOR, v.x, v.y, v.z, &r))
            return r;
    }
    int F = nrm_fx_frac_bits_(f);
    int64_t x = v.x, y = v.y, z = v.z;
    uint64_t d = nrm_fx_norm2_(x, y, z); /* 2F fraction bits */
    uint64_t three = (uint64_t)3 << (2 * F);
    nrm_fx3 r;
    if ((m == NRM_NEWTON || m == NRM_TAYLOR) && d > 0 && d < three) {
        int64_t s; /* the scale, 2F fraction bits */
        if (m == NRM_NEWTON) {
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
    nrm_fq3_ u = nrm_fx_unit_(x, y, z, F);
    r.x = nrm_fx_saturate_(f, u.x);
    r.y = nrm_fx_saturate_(f, u.y);
    r.z = nrm_fx_saturate_(f, u.z);
    return r;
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
