/* fixed_span.c - nrm_fx_span(): checks, the per-span arc setup and nlerp. */
#include "fixed/fixed_span_internal.h"

static nrm_fq3_ sub(nrm_fq3_ a, nrm_fq3_ b) { nrm_fq3_ r = {a.x - b.x, a.y - b.y, a.z - b.z}; return r; }
static nrm_fq3_ add(nrm_fq3_ a, nrm_fq3_ b) { nrm_fq3_ r = {a.x + b.x, a.y + b.y, a.z + b.z}; return r; }
static int64_t len30(nrm_fq3_ v) /* |v| for |v| <= 2, Q30 */
{
    return nrm_fx_isqrt64_((uint64_t)(v.x * v.x) + (uint64_t)(v.y * v.y) + (uint64_t)(v.z * v.z));
}

/* As nrm_arc_setup_(): psi = 2 atan2(|b-a|, |b+a|) (Kahan), k from the
 * difference or the sum, whichever does not cancel. */
static void arc_setup(nrm_fq3_ a, nrm_fq3_ b, nrm_fx_arc_ *arc)
{
    nrm_fq3_ d = sub(b, a), s = add(b, a);
    int64_t dl = len30(d), sl = len30(s);
    arc->a = a;
    arc->b = b;
    arc->psi = 2 * nrm_fx_atan2_(dl, sl);
    arc->sum_len = sl;
    nrm_fq3_ w = nrm_fx_dot30_(a, b) >= 0 ? d : s;
    int64_t aw = nrm_fx_dot30_(a, w);
    nrm_fq3_ p = {w.x - nrm_fx_round_shift_(a.x * aw, 30), w.y - nrm_fx_round_shift_(a.y * aw, 30),
                  w.z - nrm_fx_round_shift_(a.z * aw, 30)};
    /* below 2^-26 the plane is lost in rounding: psi ~ 0 (k unused) or a = -b */
    int64_t pm = (p.x < 0 ? -p.x : p.x) | (p.y < 0 ? -p.y : p.y) | (p.z < 0 ? -p.z : p.z);
    arc->k = pm >= 16 ? nrm_fx_unit_(p.x, p.y, p.z, 30) : nrm_fx_perpendicular_(a);
    arc->mid = sl >= 16 ? nrm_fx_unit_(s.x, s.y, s.z, 30) : arc->k; /* likewise a sum lost in rounding */
}

/* Ends whose lerp stays within 32-bit pieces: any q2.13 pair, q16.16 ones
 * below 2^17 (|b - a| < 2^18, and the lerp below 2^17). */
static int small_ends(nrm_format f, nrm_fx3 a, nrm_fx3 b)
{
    if (f == NRM_FORMAT_Q2_13)
        return 1;
    uint32_t m = nrm_fx_mag32_(a.x) | nrm_fx_mag32_(a.y) | nrm_fx_mag32_(a.z) | nrm_fx_mag32_(b.x) |
                 nrm_fx_mag32_(b.y) | nrm_fx_mag32_(b.z);
    return m < (1u << 17);
}

/* b - a by component as a sign and a magnitude (the ends' 32-bit lerps below). */
NRM_FX_INLINE_ void lerp_steps(nrm_fx3 a, nrm_fx3 b, int neg[3], uint32_t ad[3])
{
    const int64_t d[3] = {(int64_t)b.x - a.x, (int64_t)b.y - a.y, (int64_t)b.z - a.z};
    for (int j = 0; j < 3; j++) {
        neg[j] = d[j] < 0;
        ad[j] = (uint32_t)nrm_fx_mag_(d[j]);
    }
}

/* nlerp for newton, taylor (any format) and newton-2, newton-3 (q2.13):
 * the lerp and the normalizer in 32-bit pieces, the same bits as nlerp()
 * below.  A component's |b - a| below 2^16 (always in q2.13) takes two
 * 32-bit products; q16.16's larger ones a 32 x 32 -> 64 one.  k: 0 for
 * taylor, else newton's steps. */
NRM_FX_INLINE_ void nlerp_near_unit(int q13, int k, nrm_fx3 a, nrm_fx3 b, size_t M, const nrm_fx_out_ *o)
{
    int taylor = k == 0;
    nrm_normalizer m = taylor ? NRM_TAYLOR : k == 1 ? NRM_NEWTON : k == 2 ? NRM_NEWTON2 : NRM_NEWTON3;
    nrm_fx_tstep_ t = nrm_fx_tstep_start_(M);
    const int32_t ea[3] = {a.x, a.y, a.z};
    int neg[3];
    uint32_t ad[3];
    lerp_steps(a, b, neg, ad);
    for (size_t i = 0; i < M; i++, nrm_fx_tstep_next_(&t)) {
        int32_t l[3];
        NRM_FX_UNROLL3_
        for (int j = 0; j < 3; j++) { /* round(|b - a| t / 2^30) */
            int32_t q = q13 || ad[j] >> 16 == 0 ? (int32_t)nrm_fx_mul_round_(ad[j], t.t, 30)
                                                : (int32_t)((nrm_fx_umul32_(ad[j], t.t) + (1u << 29)) >> 30);
            l[j] = ea[j] + (neg[j] ? -q : q);
        }
        nrm_fx3 r;
        int got = k > 1 ? nrm_fx_newton_steps13_(k, l[0], l[1], l[2], &r)
                  : q13 ? nrm_fx_near_unit13_(taylor, l[0], l[1], l[2], &r)
                        : nrm_fx_near_unit16_(taylor, l[0], l[1], l[2], &r);
        if (!got)
            r = nrm_fx_normalize_checked_(o->f, m, (nrm_fx3){l[0], l[1], l[2]});
        o->x[i] = r.x; o->y[i] = r.y; o->z[i] = r.z;
    }
}

/* nlerp for the exact normalizer with small ends (small_ends()): its Q30
 * lerp by the same steps, the same bits as nlerp() below. */
static void nlerp_exact_small(nrm_fx3 a, nrm_fx3 b, size_t M, const nrm_fx_out_ *o)
{
    const int64_t ea[3] = {(int64_t)a.x * (1 << 14), (int64_t)a.y * (1 << 14), (int64_t)a.z * (1 << 14)};
    int neg[3];
    uint32_t ad[3];
    lerp_steps(a, b, neg, ad);
    nrm_fx_tstep_ t = nrm_fx_tstep_start_(M);
    for (size_t i = 0; i < M; i++, nrm_fx_tstep_next_(&t)) {
        int64_t l[3];
        NRM_FX_UNROLL3_
        for (int j = 0; j < 3; j++) {
            int64_t q = (int64_t)((nrm_fx_umul32_small_(ad[j], t.t) + (1u << 15)) >> 16); /* round(|b - a| t / 2^16) */
            l[j] = ea[j] + (neg[j] ? -q : q);
        }
        nrm_fq3_ u = nrm_fx_unit_(l[0], l[1], l[2], o->F);
        o->x[i] = nrm_fx_saturate_(o->f, u.x); o->y[i] = nrm_fx_saturate_(o->f, u.y); o->z[i] = nrm_fx_saturate_(o->f, u.z);
    }
}

/* nlerp_exact_small() for q2.13: the Q27 lerp below 2^31 in 32-bit
 * arithmetic (round(|b - a| t / 2^16) by nrm_fx_mul_round_, |b - a| < 2^16),
 * normalized by nrm_fx_unit13_ (the same bits as nrm_fx_unit_; a unit
 * vector's Q13 components stay within 2^13, so no saturation). */
static void nlerp_exact13(nrm_fx3 a, nrm_fx3 b, size_t M, const nrm_fx_out_ *o)
{
    const int32_t ea[3] = {a.x * (1 << 14), a.y * (1 << 14), a.z * (1 << 14)};
    int neg[3];
    uint32_t ad[3];
    lerp_steps(a, b, neg, ad);
    nrm_fx_tstep_ t = nrm_fx_tstep_start_(M);
    for (size_t i = 0; i < M; i++, nrm_fx_tstep_next_(&t)) {
        int32_t l[3], u[3];
        NRM_FX_UNROLL3_
        for (int j = 0; j < 3; j++) {
            int32_t q = (int32_t)nrm_fx_mul_round_(ad[j], t.t, 16);
            l[j] = ea[j] + (neg[j] ? -q : q);
        }
        nrm_fx_unit13_(l[0], l[1], l[2], u);
        o->x[i] = u[0]; o->y[i] = u[1]; o->z[i] = u[2];
    }
}

/* nlerp: the lerp in Q30 for the exact normalizer (a small lerp near
 * antiparallel endpoints keeps its direction), in the format for newton and
 * taylor, whose formulas are the format's own arithmetic. */
static void nlerp(nrm_format f, nrm_normalizer m, nrm_fx3 a, nrm_fx3 b, size_t M, const nrm_fx_out_ *o)
{
    int exact = m == NRM_CLASSICAL || m == NRM_ROBUST, F = o->F;
    nrm_fx_tstep_ t = nrm_fx_tstep_start_(M);
    const int64_t ea[3] = {a.x, a.y, a.z}, eb[3] = {b.x, b.y, b.z};
    int32_t *out[3] = {o->x, o->y, o->z};
    for (size_t i = 0; i < M; i++, nrm_fx_tstep_next_(&t)) {
        int64_t l[3]; /* exact: F + 30 - 16 bits (|l| < 2^48 for q16.16); else F bits */
        NRM_FX_UNROLL3_
        for (int j = 0; j < 3; j++)
            l[j] = exact ? ea[j] * ((int64_t)1 << 14) + nrm_fx_round_shift_(nrm_fx_smul32_(eb[j] - ea[j], (uint32_t)t.t), 16)
                         : ea[j] + nrm_fx_round_shift_(nrm_fx_smul32_(eb[j] - ea[j], (uint32_t)t.t), 30);
        if (exact) {
            nrm_fq3_ u = nrm_fx_unit_(l[0], l[1], l[2], F);
            o->x[i] = nrm_fx_saturate_(f, u.x); o->y[i] = nrm_fx_saturate_(f, u.y); o->z[i] = nrm_fx_saturate_(f, u.z);
        } else {
            nrm_fx3 r = nrm_fx_normalize_checked_(f, m, (nrm_fx3){(int32_t)l[0], (int32_t)l[1], (int32_t)l[2]});
            out[0][i] = r.x; out[1][i] = r.y; out[2][i] = r.z;
        }
    }
}

nrm_status nrm_fx_span(nrm_format f, nrm_method m, nrm_fx3 na, nrm_fx3 nb, size_t M, int32_t *x, int32_t *y,
                       int32_t *z)
{
    if (f == NRM_FORMAT_F32 || (unsigned)f >= NRM_FORMAT_COUNT || M == 0 || M > ((size_t)1 << 20) || !x || !y || !z)
        return NRM_E_ARG;
    if (!nrm_fx_has_kernel_(m))
        return NRM_E_UNSUPPORTED;
    if (!nrm_fx_in_format_(f, na) || !nrm_fx_in_format_(f, nb))
        return NRM_E_RANGE;
    return nrm_fx_span_checked_(f, m, na, nb, M, x, y, z);
}

nrm_status nrm_fx_span_checked_(nrm_format f, nrm_method m, nrm_fx3 na, nrm_fx3 nb, size_t M, int32_t *x, int32_t *y,
                                int32_t *z)
{
    nrm_fx_out_ o = {f, nrm_fx_frac_bits_(f), x, y, z};
    if (m.span == NRM_SPAN_NLERP) {
        if (M == 1) {
            nrm_fx3 r = nrm_fx_normalize_checked_(f, m.norm, na);
            *x = r.x; *y = r.y; *z = r.z;
        } else if ((m.norm == NRM_NEWTON || m.norm == NRM_TAYLOR) && small_ends(f, na, nb)) {
            int taylor = m.norm == NRM_TAYLOR; /* one loop a format and normalizer */
            if (f == NRM_FORMAT_Q2_13 && !taylor)
                nlerp_near_unit(1, 1, na, nb, M, &o);
            else if (f == NRM_FORMAT_Q2_13)
                nlerp_near_unit(1, 0, na, nb, M, &o);
            else if (!taylor)
                nlerp_near_unit(0, 1, na, nb, M, &o);
            else
                nlerp_near_unit(0, 0, na, nb, M, &o);
        } else if ((m.norm == NRM_CLASSICAL || m.norm == NRM_ROBUST) && f == NRM_FORMAT_Q2_13) {
            nlerp_exact13(na, nb, M, &o);
        } else if ((m.norm == NRM_CLASSICAL || m.norm == NRM_ROBUST) && small_ends(f, na, nb)) {
            nlerp_exact_small(na, nb, M, &o);
        } else if (f == NRM_FORMAT_Q2_13 && m.norm == NRM_NEWTON2) {
            nlerp_near_unit(1, 2, na, nb, M, &o);
        } else if (f == NRM_FORMAT_Q2_13 && m.norm == NRM_NEWTON3) {
            nlerp_near_unit(1, 3, na, nb, M, &o);
        } else {
            nlerp(f, m.norm, na, nb, M, &o);
        }
        return NRM_OK;
    }
    int za = na.x == 0 && na.y == 0 && na.z == 0, zb = nb.x == 0 && nb.y == 0 && nb.z == 0;
    if (za || zb)
        return NRM_E_ARG;
    nrm_fq3_ a = nrm_fx_unit_(na.x, na.y, na.z, 30), b = nrm_fx_unit_(nb.x, nb.y, nb.z, 30);
    if (M == 1 || (a.x == b.x && a.y == b.y && a.z == b.z)) { /* identical: Na everywhere (nrm/span.h) */
        for (size_t i = 0; i < M; i++)
            nrm_fx_put30_(&o, i, a);
        return NRM_OK;
    }
    nrm_fx_arc_ arc;
    arc_setup(a, b, &arc);
#define KERNEL_CASE_(ID, token, name, kernel, fixed_kernel, ...) \
    case NRM_SPAN_##ID: nrm_fx_span_##fixed_kernel##_(m.span, &arc, M, &o); break;
#define nrm_fx_span_none_(...) (void)0 /* no fixed kernel: refused by nrm_fx_has_kernel_() */
    switch (m.span) {
    NRM_SPAN_LIST(KERNEL_CASE_)
    case NRM_SPAN_NLERP: /* handled above */
    case NRM_SPAN_KIND_COUNT: break;
    }
#undef KERNEL_CASE_
#undef nrm_fx_span_none_
    return NRM_OK;
}
