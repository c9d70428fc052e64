/* span_angular_recurrence.c - seed eq. (13) exactly as printed:
 * N(t+1) = 2 cos(phi) N(t) - N(t-1), phi = psi/(M-1), from N(0) = Na and
 * N(1) by (12).  Rounding of 2cos(phi) near 2 shifts the phase by about
 * u/sin(phi) per step, so the error grows like M^2 in float32 on long spans:
 * see angular-stable. */
#include "span_internal.h"

void nrm_span_angular_recurrence_(const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    float phi = arc->psi / (float)(M - 1), c2 = 2.0f * cosf(phi);
    nrm_vec3 prev = arc->a;
    nrm_vec3 cur = nrm_v3_add(nrm_v3_scale(arc->a, cosf(phi)), nrm_v3_scale(arc->k, sinf(phi)));
    nrm_put_(x, y, z, 0, prev);
    for (size_t i = 1; i < M; i++) {
        nrm_put_(x, y, z, i, cur);
        nrm_vec3 next = nrm_v3_sub(nrm_v3_scale(cur, c2), prev);
        prev = cur;
        cur = next;
    }
}
