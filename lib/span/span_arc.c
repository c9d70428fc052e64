/* span_arc.c - per-span geometry shared by the slerp-type methods. */
#include "span/span_internal.h"

nrm_vec3 nrm_perpendicular(nrm_vec3 n)
{
    float ax = fabsf(n.x), ay = fabsf(n.y), az = fabsf(n.z);
    nrm_vec3 e = ax <= ay && ax <= az ? nrm_v3(1, 0, 0) : ay <= az ? nrm_v3(0, 1, 0) : nrm_v3(0, 0, 1);
    return nrm_normalize_robust(nrm_v3_cross(n, e));
}

void nrm_arc_setup_(nrm_vec3 a, nrm_vec3 b, nrm_arc_ *arc)
{
    nrm_vec3 d = nrm_v3_sub(b, a), s = nrm_v3_add(b, a);
    float dl = sqrtf(nrm_v3_dot(d, d)), sl = sqrtf(nrm_v3_dot(s, s));
    arc->a = a;
    arc->b = b;
    arc->psi = 2.0f * atan2f(dl, sl);
    arc->sin_psi = 0.5f * dl * sl;
    arc->sum_len = sl;
    /* The part of b orthogonal to a.  Near psi = 0, b - (a.b)a cancels; the
     * same vector from d = b - a keeps its relative accuracy, and so does the
     * one from s = b + a near psi = pi (both differences are exact there). */
    nrm_vec3 w = nrm_v3_dot(a, b) >= 0.0f ? d : s;
    nrm_vec3 p = nrm_v3_sub(w, nrm_v3_scale(a, nrm_v3_dot(a, w)));
    float pp = nrm_v3_dot(p, p);
    if (pp >= FLT_MIN) {
        nrm_vec3 k = nrm_v3_scale(p, 1.0f / sqrtf(pp));
        k = nrm_v3_sub(k, nrm_v3_scale(a, nrm_v3_dot(a, k))); /* second Gram-Schmidt pass */
        arc->k = nrm_normalize_classical(k);
    } else {
        arc->k = nrm_perpendicular(a); /* psi ~ 0 (k unused) or a = -b (plane undefined) */
    }
    arc->mid = sl > 0.0f ? nrm_v3_scale(s, 1.0f / sl) : arc->k;
}
