/* span_stage.c - the span stage: which kernel a span gets (the options',
 * or --method auto's pick under its plan) and the span's normals from it. */
#include <math.h>
#include "nrm/normalize.h"
#include "raster/raster_internal.h"
#include "span/span_internal.h"

/* The plan's pick for a span whose N/w endpoints ea, eb have lengths la, lb:
 * the cheapest candidate whose bound meets the budget at its angle and length. */
static nrm_kernel plan_pick(nrm_band_ *b, nrm_vec3 ea, nrm_vec3 eb, float la, float lb, size_t M)
{
    const nrm_auto_plan *plan = b->opt->plan;
    /* as the span is scaled below: are both within 1e-4 of unit length? */
    float k = la + lb > 0 ? 2.0f / (la + lb) : 1.0f;
    /* psi from the chord of the unit endpoints, 2 asin(|ua - ub| / 2): accurate
     * at small angles, and cheap; the margin covers float rounding (<= 3e-7 rad) */
    double psi = M_PI;
    if (la > 0 && lb > 0) {
        nrm_vec3 d = nrm_v3_sub(nrm_v3_scale(ea, 1.0f / la), nrm_v3_scale(eb, 1.0f / lb));
        float half = 0.5f * sqrtf(nrm_v3_dot(d, d));
        psi = half < 1.0f ? fmin(M_PI, 2.0 * asinf(half) * (1 + 1e-6) + 1e-6) : M_PI;
    }
    int unit = fabsf(la * k - 1.0f) <= 1e-4f && fabsf(lb * k - 1.0f) <= 1e-4f;
    size_t c = nrm_auto_pick_quantized(plan, psi, M, unit, la > 0 && lb > 0 ? (double)lb / la : 1.0);
    b->auto_spans[c]++;
    b->auto_pixels[c] += M;
    return *nrm_auto_plan_candidate(plan, c);
}

nrm_status nrm_raster_span_normals_(nrm_band_ *b, nrm_vec3 ea, nrm_vec3 eb, size_t M, float *x, float *y, float *z,
                                    int32_t *raw)
{
    float la = sqrtf(nrm_v3_dot(ea, ea)), lb = sqrtf(nrm_v3_dot(eb, eb));
    nrm_kernel k = b->opt->plan ? plan_pick(b, ea, eb, la, lb, M) : b->opt->kernel;
    /* in a fused band classical takes N/w as it comes, as the shading kernel
     * does (nrm_planes_fused_scale_()): the same bits whichever made them */
    if (!(b->fused && !b->scale_fused_ends && nrm_v3_finite(ea) && nrm_v3_finite(eb)))
        nrm_raster_span_scale_(&ea, &eb, la, lb);
    /* fixed formats: near unit already (the headroom of q2.13 holds nlerp's
     * lerp); the other methods normalize their endpoints anyway: quantize them
     * unit, so that a short N/w keeps its bits */
    if (k.format != NRM_FORMAT_F32 && k.method.span != NRM_SPAN_NLERP) {
        ea = nrm_normalize_robust(ea);
        eb = nrm_normalize_robust(eb);
    }
    if (b->opt->probe)
        b->opt->probe(b->opt->probe_ctx, b->row, (int)b->x0, M, k, ea, eb);
    if (k.format == NRM_FORMAT_F32 && k.method.span == NRM_SPAN_NLERP && M < NRM_SPAN_SIMD_MIN_ &&
        nrm_v3_finite(ea) && nrm_v3_finite(eb)) { /* as nrm_span() runs it, without the calls */
        nrm_span_nlerp_short_(k.method.norm, ea, eb, M, x, y, z);
        return NRM_OK;
    }
    nrm_status st = nrm_span_any(k, ea, eb, M, x, y, z, raw);
    if (st == NRM_E_ARG) { /* a zero endpoint (normals cancelling exactly): Phong's value */
        nrm_kernel phong = {{NRM_SPAN_NLERP, k.format == NRM_FORMAT_F32 ? NRM_ROBUST : NRM_CLASSICAL}, k.format};
        if (b->opt->probe) /* the span's normals are these after all */
            b->opt->probe(b->opt->probe_ctx, b->row, (int)b->x0, M, phong, ea, eb);
        st = nrm_span_any(phong, ea, eb, M, x, y, z, raw);
    }
    return st;
}
