/* fixed_span_dichotomy.c - seed eq. (7) in the format's own precision: every
 * bisection (N(lo) + N(hi)) r_L is rounded to F bits, with the headroom of
 * q2.13 holding the sum of two unit vectors.  r_L = 1/sqrt(2 + z_L) exactly
 * (digit-by-digit sqrt) or by the minimax polynomials quantized to F bits
 * (lib/fixed/fixed_tables.h); z_{L+1} = (2 + z_L) r_L.  As span_dichotomy.c,
 * near antiparallel endpoints too (|a + b| < 2^-4: the midpoint and z_1 from
 * the plane, by CORDIC). */
#include "fixed/fixed_span_internal.h"
#include "fixed/fixed_tables.h"

#define MAX_DEPTH 24

static void bisect(const nrm_fx_out_ *o, size_t lo, size_t hi, const int64_t *r, int depth)
{
    while (hi - lo >= 2) {
        size_t mid = lo + (hi - lo) / 2;
        int64_t rr = r[depth];
        o->x[mid] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(((int64_t)o->x[lo] + o->x[hi]) * rr, o->F));
        o->y[mid] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(((int64_t)o->y[lo] + o->y[hi]) * rr, o->F));
        o->z[mid] = nrm_fx_saturate_(o->f, nrm_fx_round_shift_(((int64_t)o->z[lo] + o->z[hi]) * rr, o->F));
        bisect(o, lo, mid, r, depth + 1);
        lo = mid;
        depth++;
    }
}

void nrm_fx_span_dichotomy_(nrm_span_kind kind, const nrm_fx_arc_ *arc, size_t M, const nrm_fx_out_ *o)
{
    int F = o->F;
    int64_t r[MAX_DEPTH + 1];
    int64_t zl = nrm_fx_round_shift_(arc->sum_len, 30 - F); /* z_1 = |a+b|, F bits */
    nrm_fq3_ mid = arc->mid;
    if (arc->sum_len < ((int64_t)1 << 26) && arc->sum_len >= 16) {
        int64_t c, s;
        nrm_fx_sincos_(arc->psi / 2, &c, &s);
        mid = nrm_fx_comb30_(arc->a, c, arc->k, s);
        zl = nrm_fx_round_shift_(2 * c, 30 - F);
    }
    int depth = 1; /* levels below the first that M - 1 intervals need */
    while (depth < MAX_DEPTH && ((size_t)1 << depth) < M - 1)
        depth++;
    for (int L = 1; L <= depth; L++) {
        r[L] = nrm_fx_dichotomy_reciprocal_(kind, F, zl);
        zl = nrm_fx_round_shift_((((int64_t)2 << F) + zl) * r[L], F);
    }
    nrm_fx_put30_(o, 0, arc->a);
    nrm_fx_put30_(o, M - 1, arc->b);
    if (M < 3)
        return;
    size_t m = (M - 1) / 2;
    nrm_fx_put30_(o, m, mid);
    bisect(o, 0, m, r, 1);
    bisect(o, m, M - 1, r, 1);
}
