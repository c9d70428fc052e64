/* fixed_span_quadratic.c - seed eqs. (10), (11) in fixed point: the parabola
 * G t^2 + P t + Q through Na, the arc midpoint and Nb (as span_quadratic.c).
 * Forward differences run in 64-bit accumulators with F + 31 fraction bits,
 * the differences being exact rationals 2G/(M-1)^2, G/(M-1)^2 + P/(M-1)
 * rounded once; their rounding still grows like M^2 along the span.
 * Horner runs in Q28 coefficients with t in Q30. */
#include "fixed/fixed_span_internal.h"

static int64_t div_round(int64_t n, int64_t d) { return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d); }

void nrm_fx_span_quadratic_(nrm_span_kind kind, const nrm_fx_arc_ *arc, size_t M, const nrm_fx_out_ *o)
{
    const int64_t qa[3] = {arc->a.x, arc->a.y, arc->a.z}, qb[3] = {arc->b.x, arc->b.y, arc->b.z};
    const int64_t qc[3] = {arc->mid.x, arc->mid.y, arc->mid.z};
    int64_t q[3], p[3], g[3]; /* Q30 */
    for (int j = 0; j < 3; j++) {
        q[j] = qa[j];
        p[j] = 4 * qc[j] - 3 * qa[j] - qb[j];
        g[j] = 2 * qa[j] + 2 * qb[j] - 4 * qc[j];
    }
    int32_t *out[3] = {o->x, o->y, o->z};
    int64_t m1 = (int64_t)(M - 1);
    if (kind == NRM_SPAN_QUADRATIC_HORNER) {
        nrm_fx_tstep_ ts = nrm_fx_tstep_start_(M);
        for (size_t i = 0; i < M; i++, nrm_fx_tstep_next_(&ts)) {
            int64_t t = ts.t;
            for (int j = 0; j < 3; j++) {
                int64_t g28 = nrm_fx_round_shift_(g[j], 2), p28 = nrm_fx_round_shift_(p[j], 2);
                int64_t v = nrm_fx_round_shift_((nrm_fx_round_shift_(g28 * t, 30) + p28) * t, 30) + q[j] / 4;
                out[j][i] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(v, 28 - o->F));
            }
        }
        return;
    }
    int acc = o->F + 31, up = acc - 30;
    for (int j = 0; j < 3; j++) {
        int64_t G = g[j] * ((int64_t)1 << up), P = p[j] * ((int64_t)1 << up);
        int64_t n = q[j] * ((int64_t)1 << up);
        int64_t d1 = div_round(G, m1 * m1) + div_round(P, m1), d2 = div_round(2 * G, m1 * m1);
        for (size_t i = 0; i < M; i++) {
            out[j][i] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(n, acc - o->F));
            n += d1;
            d1 += d2;
        }
    }
}
