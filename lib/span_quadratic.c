/* span_quadratic.c - seed eqs. (10), (11): N(t) = G t^2 + P t + Q through
 * Na (t=0), the arc midpoint Nc (t=1/2, eq. 11) and Nb (t=1):
 *   Q = Na,  P = 4Nc - 3Na - Nb,  G = 2Na + 2Nb - 4Nc.
 * The parabola is used as the normal, unnormalized, as in the paper.
 * quadratic: forward differences, 6 adds a pixel; rounding accumulates
 * along the span.  quadratic-horner: (G t + P) t + Q per pixel, vectorizable. */
#include "span_internal.h"

void nrm_span_quadratic_(nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    nrm_vec3 q = arc->a, c = arc->mid, b = arc->b;
    nrm_vec3 p = nrm_v3_sub(nrm_v3_sub(nrm_v3_scale(c, 4.0f), nrm_v3_scale(q, 3.0f)), b);
    nrm_vec3 g = nrm_v3_sub(nrm_v3_scale(nrm_v3_add(q, b), 2.0f), nrm_v3_scale(c, 4.0f));
    float h = 1.0f / (float)(M - 1);
    if (kind == NRM_SPAN_QUADRATIC_HORNER) {
        for (size_t i = 0; i < M; i++) {
            float t = nrm_span_t_(i, M, h);
            nrm_put_(x, y, z, i, nrm_v3_add(nrm_v3_scale(nrm_v3_add(nrm_v3_scale(g, t), p), t), q));
        }
        return;
    }
    /* N(t+h) - N(t) = G(2th + h^2) + P h;  second difference 2 G h^2. */
    nrm_vec3 n = q;
    nrm_vec3 d1 = nrm_v3_add(nrm_v3_scale(g, h * h), nrm_v3_scale(p, h));
    nrm_vec3 d2 = nrm_v3_scale(g, 2.0f * h * h);
    for (size_t i = 0; i < M; i++) {
        nrm_put_(x, y, z, i, n);
        n = nrm_v3_add(n, d1);
        d1 = nrm_v3_add(d1, d2);
    }
}
