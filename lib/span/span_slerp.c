/* span_slerp.c - seed eq. (6), direct: N = Na sin((1-t)psi)/sin psi + Nb sin(t psi)/sin psi.
 * Two sinf per pixel.  As psi -> pi the weights grow like 1/(pi - psi) and the
 * two terms cancel (from 1e-5 rad short of pi the endpoints themselves came
 * out at length 1.5): beyond 120 deg (|a + b| < 1, where the weights' error
 * pi u / sin psi passes the rotation's few u) it rotates instead,
 * N = Na cos(t psi) + Nk sin(t psi) (seed eq. 12, as angular does), the same
 * model without 1/sin psi.  That form is also nrm/span.h's rule at psi = pi
 * (Nk the fixed perpendicular), so slerp is unit length and continuous from
 * 120 deg up to and into antiparallel endpoints. */
#include "span/span_internal.h"

void nrm_span_slerp_(nrm_simd path, nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    (void)path;
    (void)kind;
    float h = 1.0f / (float)(M - 1), psi = arc->psi;
    if (arc->sin_psi == 0.0f || arc->sum_len < 1.0f) {
        /* psi = 0: the limit weights 1-t, t give Na everywhere.  Beyond 120 deg,
         * and Na = -Nb (0/0): rotate through k. */
        for (size_t i = 0; i < M; i++) {
            float t = nrm_span_t_(i, M, h);
            nrm_vec3 v = psi == 0.0f ? arc->a
                       : nrm_v3_add(nrm_v3_scale(arc->a, cosf(t * psi)), nrm_v3_scale(arc->k, sinf(t * psi)));
            nrm_put_(x, y, z, i, v);
        }
        return;
    }
    float inv = 1.0f / arc->sin_psi;
    for (size_t i = 0; i < M; i++) {
        float t = nrm_span_t_(i, M, h);
        float wa = sinf((1.0f - t) * psi) * inv, wb = sinf(t * psi) * inv;
        nrm_put_(x, y, z, i, nrm_v3_add(nrm_v3_scale(arc->a, wa), nrm_v3_scale(arc->b, wb)));
    }
}
