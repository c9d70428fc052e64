/* span_internal.h - internal: what the span kernels share. */
#ifndef NRM_SPAN_INTERNAL_H
#define NRM_SPAN_INTERNAL_H

#define NRM_SPAN_SIMD_MIN_ 8 /* pixels: nrm_span() runs shorter nlerp spans portably */

#include "nrm/span.h"

/* The plane and angle of a pair of unit endpoints, set up once per span. */
typedef struct nrm_arc_ {
    nrm_vec3 a, b;  /* the endpoints */
    nrm_vec3 k;     /* unit, orthogonal to a, in the plane of a and b (toward b) */
    nrm_vec3 mid;   /* the unit arc midpoint (a+b)/|a+b|, or k when a = -b */
    float psi;      /* angle from a to b, [0, pi] */
    float sin_psi;  /* sin(psi) >= 0, from |a-b||a+b|/2 */
    float sum_len;  /* |a+b| = 2cos(psi/2) */
} nrm_arc_;

/* Kahan's angle psi = 2 atan2(|a-b|, |a+b|) (accurate at both ends, unlike
 * acos(a.b)); k from the difference or the sum, whichever does not cancel. */
void nrm_arc_setup_(nrm_vec3 a, nrm_vec3 b, nrm_arc_ *arc);

/* t_i = i/(M-1) with t_{M-1} exactly 1; h = 1/(M-1). */
static inline float nrm_span_t_(size_t i, size_t M, float h)
{
    return i + 1 == M ? 1.0f : (float)i * h;
}

/* Pixels [from, M) of Phong's lerp (1-t)a + t b, exact at both ends (M >= 2). */
static inline void nrm_lerp_range_(nrm_vec3 a, nrm_vec3 b, size_t M, size_t from, float *x, float *y, float *z)
{
    float h = 1.0f / (float)(M - 1);
    for (size_t i = from; i < M; i++) {
        float t = nrm_span_t_(i, M, h), u = 1.0f - t;
        x[i] = u * a.x + t * b.x;
        y[i] = u * a.y + t * b.y;
        z[i] = u * a.z + t * b.z;
    }
}

static inline void nrm_put_(float *x, float *y, float *z, size_t i, nrm_vec3 v)
{
    x[i] = v.x; y[i] = v.y; z[i] = v.z;
}


/* nlerp on 1 <= M < NRM_SPAN_SIMD_MIN_ pixels, finite endpoints: what
 * nrm_span() runs there (the portable loop), inline for the rasterizer's
 * short spans. */
static inline void nrm_span_nlerp_short_(nrm_normalizer norm, nrm_vec3 a, nrm_vec3 b, size_t M, float *x, float *y,
                                         float *z)
{
    if (M == 1) {
        nrm_put_(x, y, z, 0, nrm_normalize(norm, a));
        return;
    }
    nrm_lerp_range_(a, b, M, 0, x, y, z);
    if (norm == NRM_CLASSICAL) /* the common case, without the switch a pixel */
        for (size_t i = 0; i < M; i++)
            nrm_put_(x, y, z, i, nrm_normalize_classical(nrm_v3(x[i], y[i], z[i])));
    else
        for (size_t i = 0; i < M; i++)
            nrm_put_(x, y, z, i, nrm_normalize(norm, nrm_v3(x[i], y[i], z[i])));
}

/* The parabola N(t) = G t^2 + P t + Q through a (Q), the arc midpoint and b (seed eqs. 10, 11). */
static inline void nrm_parabola_(const nrm_arc_ *arc, nrm_vec3 *g, nrm_vec3 *p)
{
    nrm_vec3 q = arc->a, c = arc->mid, b = arc->b;
    *p = nrm_v3_sub(nrm_v3_sub(nrm_v3_scale(c, 4.0f), nrm_v3_scale(q, 3.0f)), b);
    *g = nrm_v3_sub(nrm_v3_scale(nrm_v3_add(q, b), 2.0f), nrm_v3_scale(c, 4.0f));
}

/* nlerp's kernel: M >= 2, finite endpoints; path p's fused kernel where the
 * build has one (span/nlerp/span_nlerp_body.h; 0 where not), else the lerp
 * and the batch normalizer. */
void nrm_span_nlerp_(nrm_simd p, nrm_normalizer norm, nrm_vec3 a, nrm_vec3 b, size_t M, float *x, float *y, float *z);
int nrm_span_nlerp_sse2_(nrm_normalizer m, nrm_vec3 a, nrm_vec3 b, size_t M, float *x, float *y, float *z);
int nrm_span_nlerp_avx2_(nrm_normalizer m, nrm_vec3 a, nrm_vec3 b, size_t M, float *x, float *y, float *z);
int nrm_span_nlerp_avx512_(nrm_normalizer m, nrm_vec3 a, nrm_vec3 b, size_t M, float *x, float *y, float *z);
/* The other kinds' kernels, nrm_span_<kernel>_ of nrm/method_list.h's rows,
 * for M >= 2 and unit endpoints set up as arc, on path `path` (which the CPU has). */
#define NRM_SPAN_KERNEL_(ID, token, name, kernel, ...) \
    void nrm_span_##kernel##_(nrm_simd path, nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z);
NRM_SPAN_LIST(NRM_SPAN_KERNEL_)
#undef NRM_SPAN_KERNEL_
/* nrm_span_lanes_(): the lane-parallel quadratic and angular-recurrence
 * (span_lanes_body.h), on path p's kernel; each path's, 1 if kind is one of the two. */
int nrm_span_lanes_portable_(nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z);
int nrm_span_lanes_sse2_(nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z);
int nrm_span_lanes_avx2_(nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z);
int nrm_span_lanes_avx512_(nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z);

#endif
