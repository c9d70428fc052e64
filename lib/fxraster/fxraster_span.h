/* fxraster_span.h - internal: the integer pipeline's steps for one span once
 * its ends' normals are known (fxraster.c draws with them; the targets'
 * costs.c counts them one by one). */
#ifndef NRM_FXRASTER_SPAN_H
#define NRM_FXRASTER_SPAN_H

#include "fixed/fixed_internal.h"
#include "fxraster/fxraster_shade.h"

/* Q28 n scaled by t = round(s / 2^15) (s Q30, at most 1.5 2^30:
 * nrm_fxr_pair_scale_) into q2.13, round(|n| t / 2^30) with its sign, from
 * two 32-bit products: |n| = 2^16 h + l, |n| t / 2^16 = h t + l t / 2^16
 * (h t below 2^27 and l t below 2^32 for |n| < 2^29 and t <= 49152), l t's
 * fraction dropped.  t's rounding moves |n| t / 2^30 by at most 2^-3 of a
 * unit from |n| s / 2^45 for |n| <= 1, so the result is within 0.63 of a
 * unit of it (exact rounding: 0.5), and at most 1.5 (2^13 1.5). */
NRM_FX_INLINE_ int32_t nrm_fxr_to_q13_(int32_t n, uint32_t t)
{
    uint32_t m = nrm_fx_mag32_(n), q = ((m >> 16) * t + (((m & 0xffffu) * t) >> 16) + (1u << 13)) >> 14;
    return n < 0 ? -(int32_t)q : (int32_t)q;
}
/* |na|^2 and |nb|^2 (Q30, from Q28 ends) into *sqa, *sqb, and the pair's
 * scale toward unit length, Q30: one Newton step for 1/sqrt of their mean. */
uint32_t nrm_fxr_pair_scale_(const int32_t na[3], const int32_t nb[3], uint32_t *sqa, uint32_t *sqb);
/* The kernel every cell of plan p holds, into *k; 0 where two differ (the
 * first difference ends the search).  p's dimensions and cells are set. */
static inline int nrm_fxr_plan_single_(const nrm_fxr_plan *p, nrm_fxr_kernel *k)
{
    size_t n = (size_t)p->highlight_bins * NRM_FXR_PLAN_RATIOS * (p->psi_bins + 1) * p->length_bins;
    for (size_t i = 1; i < n; i++)
        if (p->cell[i].format != p->cell[0].format || p->cell[i].span != p->cell[0].span ||
            p->cell[i].norm != p->cell[0].norm)
            return 0;
    *k = p->cell[0];
    return 1;
}
/* Whether nrm_fxr_plan_pick_() may search the angle bins by halves. */
int nrm_fxr_plan_halves_(const nrm_fxr_plan *p);
/* The plan's cell for the span of M pixels with Q28 ends na, nb, their
 * squares and scale s from nrm_fxr_pair_scale_(), sh's H (the highlight). */
nrm_fxr_kernel nrm_fxr_plan_pick_(const nrm_fxr_plan *p, const nrm_fxr_shader_ *sh, const int32_t na[3],
                                  const int32_t nb[3], uint32_t sqa, uint32_t sqb, uint32_t s, uint32_t M, int halves);
/* The span's colours (and linear colours and normals where px asks) from
 * its ends A, B in format f by method *m: in dot-product space where
 * nrm_fxr_shade_dots_() takes it (q2.13 nlerp by nrm_fxr_dots_normalizer_(),
 * one light; A and B then within its bounds), else the kernel's
 * normals into px's X, Y, Z, then the shader.  A zero end that the kernel
 * refuses takes Phong's nlerp, classical, into *m.  The pixels shaded into
 * *shaded; the kernel's status.  The dots' test inline, the kernel's way
 * out of line (span_shade.c: nrm_fxr_span_kernel_). */
nrm_status nrm_fxr_span_kernel_(const nrm_fxr_shader_ *sh, nrm_format f, nrm_method *m, const nrm_fx3 *A,
                                const nrm_fx3 *B, nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z, int32_t M,
                                uint32_t *shaded);
static inline nrm_status nrm_fxr_span_shade_(const nrm_fxr_shader_ *sh, nrm_format f, nrm_method *m, const nrm_fx3 *A,
                                             const nrm_fx3 *B, nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z, int32_t M,
                                             uint32_t *shaded)
{
    if (f == NRM_FORMAT_Q2_13 && m->span == NRM_SPAN_NLERP && sh->n == 1 && nrm_fxr_dots_normalizer_(m->norm)) {
        *shaded = nrm_fxr_shade_dots_(sh, m->norm, A, B, px, z, M);
        return NRM_OK;
    }
    return nrm_fxr_span_kernel_(sh, f, m, A, B, px, z, M, shaded);
}

#endif
