/* span_bounds.c - `make verify`, the span half: a search for inputs on which
 * a method's span breaks the bound the library states for it.
 *
 * Every method, in every format its row in nrm/method_list.h names, runs on
 * at least 10^6 spans (deterministic seeds), each held to its exact model
 * (nrm/reference.h's definitions: nlerp, slerp, dyadic slerp, the parabola)
 * computed here in long double from the span's own endpoints, independently
 * of lib/reference/reference.c:
 *   f32     nrm_span() against nrm_error_model(): the length error
 *           ||N| - 1|, the angle to the method's model and the angle to
 *           nlerp, each at most its bound;
 *   q2.13, q16.16   nrm_fx_span() on the raw endpoints against
 *           nrm_fx_error_bound(): every output component within that many
 *           LSB of the model on the same raw endpoints.
 * Inputs are drawn where bounds break: psi near 0, near pi/2 and near pi
 * (and 1e-3 to 1e-9 rad short of it), at the error table's psi edges,
 * exactly 0 and exactly pi; M log-uniform in [2, 8192] and the powers of two
 * and their neighbours; endpoints near the axes and uniform on the sphere
 * (in the fixed formats also far from unit length, for the methods that
 * normalize them; nlerp's bounds are for unit endpoints).
 * Spans longer than 48 pixels are held to the models at a sample of their
 * pixels (both ends, the middle, the parabola's length extrema, one in each
 * of 12 strata); then, from the 4 worst inputs of each method and format, a
 * coordinate ascent on the endpoints' components (steps of 2^20 down to 1
 * ulp or LSB) and on M climbs the ratio error / bound on whole spans.
 *
 * An error over its bound, or a non-finite or refused output, is a
 * violation: printed with its input in %a, and the exit status is 1.
 *   span_bounds [--threads N] [--stride K] [--method NAME] [--format F] [--seed S]
 *               [--psi LO,HI] [--m LO,HI] [--replay SPAN] [--bands NAME]
 * (make verify passes VERIFY_ARGS, --threads and --stride, to it); --stride K runs 10^6 / K spans a method and format (smoke runs);
 * --replay "ax,ay,az,bx,by,bz,M" holds one span of the first matching method
 * and format, pixel by pixel; --bands NAME prints an f32 method's worst
 * errors against nlerp by 10 deg band of psi; --psi LO,HI (degrees) and
 * --m LO,HI narrow the random draw. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <unistd.h>
#include "error/error_bins.h"
#include "nrm/error_model.h"
#include "nrm/fixed_error_model.h"
#include "nrm/methods.h"

#define SPANS 1000000ul  /* per method and format */
#define CHUNKS 16        /* work units a method and format, for the threads */
#define MAX_M 8192
#define DENSE_M 48       /* spans up to this long are checked at every pixel */
#define STRATA 12
#define TOPK 4           /* climb starts a method and format */
#define CLIMB_EVALS 240  /* whole-span evaluations a start */
#define SHOW 4           /* violations printed a method and format */

typedef long double ld;
typedef struct lv { ld x, y, z; } lv;

static lv lv3(ld x, ld y, ld z) { lv v = {x, y, z}; return v; }
static lv ladd(lv a, lv b) { return lv3(a.x + b.x, a.y + b.y, a.z + b.z); }
static lv lsub(lv a, lv b) { return lv3(a.x - b.x, a.y - b.y, a.z - b.z); }
static lv lscale(lv a, ld s) { return lv3(a.x * s, a.y * s, a.z * s); }
static ld ldot(lv a, lv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static ld llen(lv a) { return sqrtl(ldot(a, a)); }
static lv lunit(lv a) { ld l = llen(a); return l > 0 ? lscale(a, 1 / l) : a; }
static lv lcross(lv a, lv b) { return lv3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }

/* The angle between two non-zero vectors, Kahan's 2 atan2(|u - v|, |u + v|)
 * of the unit vectors; below a chord of 0.1 the series 2 asin(d/2) =
 * d + d^3/24 + 3 d^5/640 + ..., rounded up.  In double: the models are in
 * long double, the outputs floats, and an error of 1e-7 is measured to 1e-9
 * of itself. */
typedef struct dv { double x, y, z; } dv;
static dv dvof(lv v) { dv r = {(double)v.x, (double)v.y, (double)v.z}; return r; }
static double dlen(dv v) { return sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
static double dangle(dv u, double lu, dv v, double lv_)
{
    double ux = u.x / lu - v.x / lv_, uy = u.y / lu - v.y / lv_, uz = u.z / lu - v.z / lv_;
    double d = sqrt(ux * ux + uy * uy + uz * uz);
    if (d < 0.1)
        return d * (1 + d * d * (1.0 / 24 + d * d * 0.005));
    double sx = u.x / lu + v.x / lv_, sy = u.y / lu + v.y / lv_, sz = u.z / lu + v.z / lv_;
    double r = 2 * atan2(d, sqrt(sx * sx + sy * sy + sz * sz));
    return r < M_PI ? r : M_PI;
}

/* splitmix64 (Steele, Lea & Flood 2014) */
static uint64_t next64(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}
static double rnd(uint64_t *s) { return (double)(next64(s) >> 11) * 0x1.0p-53; }
static double uni(uint64_t *s, double lo, double hi) { return lo + (hi - lo) * rnd(s); }

/* ---- the jobs: a method in a format ---- */

typedef struct job {
    const nrm_method_info *info;
    nrm_format f;
} job;

typedef struct input {
    float a[3], b[3];     /* f32 endpoints */
    int32_t qa[3], qb[3]; /* raw endpoints in a fixed format */
    size_t M;
} input;

enum { C_LENGTH, C_MODEL, C_NLERP, C_LSB, C_COUNT };
static const char *const crit_name[C_COUNT] = {"length", "angle to model", "angle to nlerp", "LSB to model"};

typedef struct finding {
    double ratio, err, bound, psi;
    size_t pixel;
    input in;
    int set, crit; /* crit: the criterion (of a violation: -1 refused or not finite) */
} finding;

typedef struct result {
    finding worst[C_COUNT]; /* the largest ratio of each criterion */
    finding top[TOPK];      /* the worst inputs over all criteria, for the climb */
    finding shown[SHOW];    /* the first violations */
    double worst170;        /* the largest ratio over spans with psi <= 170 deg */
    unsigned long spans, violations, evals;
} result;

/* ---- the exact models, in long double ---- */

typedef struct model {
    lv ra, rb;  /* the raw endpoints (nlerp's model lerps them as they are) */
    lv a, b, k; /* unit a, unit b; unit k orthogonal to a in their plane, toward b */
    lv c;       /* the unit arc midpoint */
    ld psi;
    int same;   /* a = b: the model is a at every pixel */
} model;

/* nrm/span.h's rule for a = -b: the plane through n x e, e the axis of n's
 * smallest-magnitude component (the first on ties). */
static lv perpendicular(lv n)
{
    ld ax = fabsl(n.x), ay = fabsl(n.y), az = fabsl(n.z);
    lv e = ax <= ay && ax <= az ? lv3(1, 0, 0) : ay <= az ? lv3(0, 1, 0) : lv3(0, 0, 1);
    return lunit(lcross(n, e));
}

/* The plane from n = ra x rb, whose products are exact in long double (a
 * float's or a 32-bit raw value's 24 or 31 bits, twice, fit its 64): n = 0
 * exactly for parallel or antiparallel endpoints, and otherwise k = n x a
 * keeps its relative accuracy however close to 0 or pi psi is. */
static void model_setup(lv ra, lv rb, model *md)
{
    md->ra = ra;
    md->rb = rb;
    md->a = lunit(ra);
    md->b = lunit(rb);
    lv n = lcross(ra, rb);
    ld dot = ldot(ra, rb), nl = llen(n);
    md->same = nl == 0 && dot > 0;
    if (nl == 0) {
        md->psi = dot > 0 ? 0 : 3.14159265358979323846264338327950288L;
        md->k = perpendicular(md->a);
    } else {
        md->psi = atan2l(nl, dot);
        md->k = lunit(lcross(n, md->a));
    }
    md->c = md->same ? md->a : ladd(lscale(md->a, cosl(md->psi / 2)), lscale(md->k, sinl(md->psi / 2)));
}

static lv slerp_at(const model *md, ld f)
{
    if (md->same)
        return md->a;
    ld th = f * md->psi;
    return ladd(lscale(md->a, cosl(th)), lscale(md->k, sinl(th)));
}

/* The fraction recursive bisection gives pixel i of M (nrm/span.h): the
 * arc midpoint at (M-1)/2, then [lo, hi] split at lo + (hi-lo)/2. */
static ld dyadic(size_t i, size_t M)
{
    if (i == 0) return 0;
    if (i + 1 == M) return 1;
    size_t lo = 0, hi = M - 1;
    ld flo = 0, fhi = 1;
    for (;;) {
        size_t m = lo + (hi - lo) / 2;
        ld fm = (flo + fhi) / 2;
        if (i == m) return fm;
        if (i < m) { hi = m; fhi = fm; } else { lo = m; flo = fm; }
    }
}

static lv model_pixel(const model *md, nrm_model kind, size_t i, size_t M, lv *nlerp)
{
    ld t = M < 2 ? 0 : (ld)i / (ld)(M - 1);
    *nlerp = lunit(ladd(lscale(md->ra, 1 - t), lscale(md->rb, t)));
    switch (kind) {
    case NRM_MODEL_NLERP: return *nlerp;
    case NRM_MODEL_DYADIC: return slerp_at(md, dyadic(i, M));
    case NRM_MODEL_PARABOLA: {
        if (md->same)
            return md->a;
        ld la = 2 * (t - 0.5L) * (t - 1), lc = -4 * t * (t - 1), lb = 2 * t * (t - 0.5L);
        return ladd(ladd(lscale(md->a, la), lscale(md->c, lc)), lscale(md->b, lb));
    }
    case NRM_MODEL_SLERP:
    case NRM_MODEL_COUNT: break;
    }
    return slerp_at(md, t);
}

/* ---- one span: run it, hold it to its model and bound ---- */

typedef struct scratch {
    float x[MAX_M + 2], y[MAX_M + 2], z[MAX_M + 2];
    int32_t X[MAX_M + 2], Y[MAX_M + 2], Z[MAX_M + 2];
    size_t idx[DENSE_M + STRATA + 16];
} scratch;

/* The pixels checked: all of a short span; of a long one, both ends, the
 * middle, the parabola's length extrema (t = 1/2 -+ 1/(2 sqrt 2)) and one in
 * each of STRATA strata. */
static size_t pick_pixels(size_t M, int full, uint64_t *rng, size_t *idx)
{
    if (full || M <= DENSE_M)
        return 0; /* every pixel */
    size_t n = 0, m1 = M - 1;
    const double at[] = {0.5 - 0.35355339, 0.5 + 0.35355339};
    idx[n++] = 0; idx[n++] = 1; idx[n++] = m1 - 1; idx[n++] = m1;
    idx[n++] = m1 / 2; idx[n++] = m1 / 2 + 1; idx[n++] = m1 / 2 - 1;
    for (int j = 0; j < 2; j++) {
        size_t p = (size_t)(at[j] * (double)m1);
        idx[n++] = p; idx[n++] = p + 1;
    }
    for (size_t s = 0; s < STRATA; s++) {
        size_t lo = m1 * s / STRATA, hi = m1 * (s + 1) / STRATA;
        idx[n++] = lo + (size_t)(rnd(rng) * (double)(hi - lo + 1));
    }
    for (size_t j = 0; j < n; j++)
        if (idx[j] > m1) idx[j] = m1;
    return n;
}

typedef struct span_eval {
    double ratio[C_COUNT], err[C_COUNT], bound[C_COUNT];
    size_t pixel[C_COUNT];
    double psi;
    int bad; /* refused, or a non-finite output */
} span_eval;

static void note(span_eval *e, int c, double err, double bound, size_t i)
{
    double r = err / bound;
    if (!(bound > 0)) r = err > 0 ? INFINITY : 0;
    if (r > e->ratio[c] || isnan(r)) {
        e->ratio[c] = isnan(r) ? INFINITY : r;
        e->err[c] = err;
        e->bound[c] = bound;
        e->pixel[c] = i;
    }
}

static int eval_span(const job *j, const input *in, int full, uint64_t *rng, scratch *s, span_eval *e)
{
    memset(e, 0, sizeof *e);
    nrm_method m = j->info->method;
    nrm_model kind = j->info->model;
    size_t M = in->M;
    model md;
    double one = 1.0;
    if (j->f == NRM_FORMAT_F32) {
        nrm_vec3 a = nrm_v3(in->a[0], in->a[1], in->a[2]), b = nrm_v3(in->b[0], in->b[1], in->b[2]);
        if (nrm_span(m, a, b, M, s->x, s->y, s->z) != NRM_OK) {
            e->bad = 1;
            return 1;
        }
        model_setup(lv3(a.x, a.y, a.z), lv3(b.x, b.y, b.z), &md);
    } else {
        nrm_fx3 qa = {in->qa[0], in->qa[1], in->qa[2]}, qb = {in->qb[0], in->qb[1], in->qb[2]};
        if (nrm_fx_span(j->f, m, qa, qb, M, s->X, s->Y, s->Z) != NRM_OK) {
            e->bad = 1;
            return 1;
        }
        one = ldexp(1.0, nrm_format_frac_bits(j->f));
        model_setup(lscale(lv3(qa.x, qa.y, qa.z), 1 / (ld)one), lscale(lv3(qb.x, qb.y, qb.z), 1 / (ld)one), &md);
    }
    double psi = (double)md.psi;
    if (psi > M_PI) psi = M_PI;
    e->psi = psi;
    nrm_span_error bd = {0, 0, 0};
    double lsb = 0;
    if (j->f == NRM_FORMAT_F32) {
        if (nrm_error_model(m, psi, M, &bd) != NRM_OK) {
            e->bad = 1;
            return 1;
        }
    } else {
        lsb = nrm_fx_error_bound(j->f, m, psi, M);
    }
    size_t n = pick_pixels(M, full, rng, s->idx), count = n ? n : M;
    for (size_t q = 0; q < count; q++) {
        size_t i = n ? s->idx[q] : q;
        lv nl, ref = model_pixel(&md, kind, i, M, &nl);
        if (j->f == NRM_FORMAT_F32) {
            dv v = {s->x[i], s->y[i], s->z[i]}, r = dvof(ref), rn = dvof(nl);
            if (!isfinite(v.x) || !isfinite(v.y) || !isfinite(v.z)) {
                e->bad = 1;
                e->pixel[C_LENGTH] = i;
                return 1;
            }
            double L = dlen(v), lr = dlen(r), ln = dlen(rn);
            double am = L > 0 && lr > 0 ? dangle(v, L, r, lr) : M_PI; /* a zero N has no direction */
            note(e, C_LENGTH, fabs(L - 1), bd.length, i);
            if (lr > 0) /* nlerp's own midpoint at a = -b is zero: no direction to miss */
                note(e, C_MODEL, am, bd.angle_model, i);
            if (ln > 0)
                note(e, C_NLERP, kind == NRM_MODEL_NLERP ? am : L > 0 ? dangle(v, L, rn, ln) : M_PI, bd.angle_nlerp, i);
        } else {
            ld dx = fabsl(s->X[i] - one * ref.x), dy = fabsl(s->Y[i] - one * ref.y), dz = fabsl(s->Z[i] - one * ref.z);
            ld d = dx > dy ? dx : dy;
            d = d > dz ? d : dz;
            note(e, C_LSB, (double)d, lsb, i);
        }
    }
    return 0;
}

static double span_ratio(const span_eval *e)
{
    if (e->bad)
        return INFINITY;
    double r = 0;
    for (int c = 0; c < C_COUNT; c++)
        r = fmax(r, e->ratio[c]);
    return r;
}

static void keep_top(finding *top, const input *in, double ratio, double psi)
{
    int w = 0; /* an empty slot, else the least bad */
    for (int k = 0; k < TOPK; k++) {
        if (!top[k].set) { w = k; break; }
        if (top[k].ratio < top[w].ratio) w = k;
    }
    if (top[w].set && top[w].ratio >= ratio)
        return;
    top[w] = (finding){ratio, 0, 0, psi, 0, *in, 1, 0};
}

static void record(result *r, const input *in, const span_eval *e)
{
    r->spans++;
    if (e->psi <= 170 * M_PI / 180 && !e->bad) /* the rounding's criteria (not the gap-led angle to nlerp) */
        for (int c = 0; c < C_COUNT; c++)
            if (c != C_NLERP || e->bound[C_MODEL] == e->bound[C_NLERP])
                r->worst170 = fmax(r->worst170, e->ratio[c]);
    int violated = e->bad;
    for (int c = 0; c < C_COUNT; c++) {
        if (e->ratio[c] > r->worst[c].ratio || (!r->worst[c].set && e->ratio[c] > 0))
            r->worst[c] = (finding){e->ratio[c], e->err[c], e->bound[c], e->psi, e->pixel[c], *in, 1, c};
        violated |= e->ratio[c] > 1.0;
    }
    if (violated) {
        if (r->violations < SHOW) {
            int c = 0;
            for (int k = 1; k < C_COUNT; k++)
                if (e->ratio[k] > e->ratio[c]) c = k;
            r->shown[r->violations] = (finding){e->bad ? INFINITY : e->ratio[c], e->err[c], e->bound[c], e->psi,
                                                e->pixel[c], *in, 1, e->bad ? -1 : c};
        }
        r->violations++;
    }
}

/* ---- inputs ---- */

/* --psi LO,HI (degrees) and --m LO,HI narrow the draw (for reproducing a finding) */
static double g_psi_lo = -1, g_psi_hi = -1;
static size_t g_m_lo = 0, g_m_hi = 0;

static lv rand_unit(uint64_t *rng)
{
    double u = 2 * rnd(rng) - 1, ph = 2 * M_PI * rnd(rng), s = sqrt(1 - u * u);
    return lv3(s * cos(ph), s * sin(ph), u);
}

/* A unit vector on or near an axis: its other components zero or 1e-9 to 1e-1. */
static lv near_axis(uint64_t *rng, int *axis)
{
    ld v[3];
    int j = (int)(next64(rng) % 3);
    for (int c = 0; c < 3; c++) {
        double r = rnd(rng);
        v[c] = c == j ? 1 : r < 0.33 ? 0 : (r < 0.66 ? 1 : -1) * pow(10, uni(rng, -9, -1));
    }
    if (next64(rng) & 1) v[j] = -1;
    *axis = j;
    return lunit(lv3(v[0], v[1], v[2]));
}

static double pick_psi(uint64_t *rng)
{
    double r = rnd(rng);
    if (r < 0.03) return 0;
    if (r < 0.06) return M_PI;
    if (r < 0.18) return pow(10, uni(rng, -9, -1));                               /* near 0 */
    if (r < 0.30) return M_PI / 2 + (rnd(rng) < 0.5 ? -1 : 1) * pow(10, uni(rng, -9, -1)); /* near pi/2 */
    if (r < 0.52) return M_PI - pow(10, uni(rng, -9, -3));                        /* 1e-3 to 1e-9 short of pi */
    if (r < 0.62) return M_PI - pow(10, uni(rng, -3, 0));                         /* nearing pi */
    if (r < 0.70) {                                                               /* at the table's psi edges */
        size_t e = 1 + (size_t)(rnd(rng) * (double)(NRM_PSI_BINS - 1));
        return nrm_psi_edges_deg_[e] * (M_PI / 180) + (rnd(rng) < 0.5 ? -1 : 1) * pow(10, uni(rng, -9, -3));
    }
    return uni(rng, 0, M_PI);
}

static size_t pick_m(uint64_t *rng)
{
    if (g_m_lo)
        return (size_t)exp2(uni(rng, log2((double)g_m_lo), log2((double)g_m_hi + 0.999)));
    double r = rnd(rng);
    if (r < 0.25) { /* a power of two or a neighbour */
        int k = 1 + (int)(rnd(rng) * 13);
        long m = (1L << k) + (long)(next64(rng) % 3) - 1;
        return m < 2 ? 2 : m > MAX_M ? MAX_M : (size_t)m;
    }
    size_t m = (size_t)exp2(uni(rng, 1, 13.0001));
    return m < 2 ? 2 : m > MAX_M ? MAX_M : m;
}

/* nlerp's bounds are for unit endpoints (the slerp-type methods normalize theirs) */
static int near_unit_only(const job *j)
{
    return j->info->method.span == NRM_SPAN_NLERP;
}

static void gen_input_at(const job *j, uint64_t *rng, input *in, double psi_lo, double psi_hi)
{
    for (;;) {
        double psi = psi_lo < 0 ? pick_psi(rng) : uni(rng, psi_lo, psi_hi);
        psi = psi < 0 ? 0 : psi > M_PI ? M_PI : psi;
        int axis = -1;
        lv a = rnd(rng) < 0.5 ? rand_unit(rng) : near_axis(rng, &axis);
        lv r = rnd(rng) < 0.5 || axis < 0 ? rand_unit(rng) : lv3(0, 0, 0);
        if (llen(r) == 0) { /* toward another axis */
            int m = (axis + 1 + (int)(next64(rng) % 2)) % 3;
            r = lv3(m == 0, m == 1, m == 2);
        }
        lv k = lunit(lsub(r, lscale(a, ldot(a, r))));
        if (!(llen(k) > 0.5L))
            continue;
        lv b = ladd(lscale(a, cosl(psi)), lscale(k, sinl(psi)));
        in->M = pick_m(rng);
        if (j->f == NRM_FORMAT_F32) {
            const ld av[3] = {a.x, a.y, a.z}, bv[3] = {b.x, b.y, b.z};
            for (int c = 0; c < 3; c++) {
                in->a[c] = (float)av[c];
                in->b[c] = psi == 0 ? in->a[c] : psi == M_PI ? -in->a[c] : (float)bv[c];
            }
            return;
        }
        /* raw endpoints: unit, or (where the method normalizes them) of
         * other lengths, up to the format's range */
        int F = nrm_format_frac_bits(j->f);
        double top = ldexp(1.0, F == 13 ? 2 : 15) * 0.97, sa = 1, sb = 1;
        if (!near_unit_only(j) && rnd(rng) < 0.4) {
            sa = F == 13 ? uni(rng, 0.25, top) : exp2(uni(rng, -5, log2(top)));
            sb = rnd(rng) < 0.5 ? sa : F == 13 ? uni(rng, 0.25, top) : exp2(uni(rng, -5, log2(top)));
        }
        double one = ldexp(1.0, F);
        const ld av[3] = {a.x, a.y, a.z}, bv[3] = {b.x, b.y, b.z};
        int za = 1, zb = 1;
        for (int c = 0; c < 3; c++) {
            in->qa[c] = (int32_t)llrint((double)av[c] * sa * one);
            in->qb[c] = psi == 0 && sa == sb ? in->qa[c] : psi == M_PI && sa == sb ? -in->qa[c]
                                                          : (int32_t)llrint((double)bv[c] * sb * one);
            za &= in->qa[c] == 0;
            zb &= in->qb[c] == 0;
        }
        if (!za && !zb)
            return;
    }
}

static void gen_input(const job *j, uint64_t *rng, input *in)
{
    gen_input_at(j, rng, in, g_psi_lo < 0 ? -1 : g_psi_lo * M_PI / 180, g_psi_hi * M_PI / 180);
}

/* ---- the climb: coordinate ascent on the endpoints' components and M ---- */

static float step_float(float c, long s)
{
    float base = fabsf(c) > 0x1p-20f ? fabsf(c) : 0x1p-20f;
    int e;
    frexpf(base, &e);
    return c + (float)s * ldexpf(1.0f, e - 24);
}

static int32_t step_raw(nrm_format f, int32_t c, long s)
{
    long long v = (long long)c + s, lo = nrm_format_raw_min(f), hi = nrm_format_raw_max(f);
    return (int32_t)(v < lo ? lo : v > hi ? hi : v);
}

static int valid_input(const job *j, const input *in)
{
    if (in->M < 2 || in->M > MAX_M)
        return 0;
    if (j->f == NRM_FORMAT_F32) {
        int za = in->a[0] == 0 && in->a[1] == 0 && in->a[2] == 0, zb = in->b[0] == 0 && in->b[1] == 0 && in->b[2] == 0;
        if (za || zb)
            return 0;
        /* the error model's bounds are for unit endpoints: within u = 2^-24
         * of unit length, as a unit vector rounded to float is */
        for (int e = 0; e < 2; e++) {
            const float *v = e ? in->b : in->a;
            double l = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
            if (fabs(l - 1) > 0x1p-24)
                return 0;
        }
        return 1;
    }
    int za = in->qa[0] == 0 && in->qa[1] == 0 && in->qa[2] == 0, zb = in->qb[0] == 0 && in->qb[1] == 0 && in->qb[2] == 0;
    if (za || zb)
        return 0;
    if (near_unit_only(j)) { /* newton and taylor's bound is for unit endpoints */
        double one = ldexp(1.0, nrm_format_frac_bits(j->f));
        for (int e = 0; e < 2; e++) {
            const int32_t *v = e ? in->qb : in->qa;
            double l = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]) / one;
            if (fabs(l - 1) > NRM_FX_UNIT_SLACK / one)
                return 0;
        }
    }
    return 1;
}

/* Back to unit length (in long double, rounded to float) after a step: the
 * climb moves an endpoint on the sphere. */
static void renorm(float *v)
{
    lv u = lunit(lv3(v[0], v[1], v[2]));
    v[0] = (float)u.x; v[1] = (float)u.y; v[2] = (float)u.z;
}

static void climb(const job *j, const finding *start, uint64_t *rng, scratch *s, result *r)
{
    static const long fsteps[] = {1L << 20, 1L << 14, 1L << 8, 1L << 4, 4, 1};
    const int F = nrm_format_frac_bits(j->f);
    const long qsteps[] = {1L << (F ? F - 3 : 0), 1L << (F ? F - 6 : 0), 1L << (F ? F - 9 : 0), 16, 4, 1};
    input cur = start->in;
    span_eval e;
    eval_span(j, &cur, 1, rng, s, &e);
    r->evals++;
    record(r, &cur, &e);
    double best = span_ratio(&e);
    int evals = 1;
    for (int si = 0; si < 6 && evals < CLIMB_EVALS; si++) {
        int improved = 1;
        for (int pass = 0; improved && pass < 3 && evals < CLIMB_EVALS; pass++) {
            improved = 0;
            for (int c = 0; c < 7 && evals < CLIMB_EVALS; c++)
                for (int dir = -1; dir <= 1 && evals < CLIMB_EVALS; dir += 2) {
                    input cand = cur;
                    if (c == 6) {
                        long dm = si == 0 ? (long)cand.M / 2 : si == 1 ? (long)cand.M / 8 : si == 2 ? 64 : si == 3 ? 8
                                : si == 4 ? 2 : 1;
                        long m = (long)cand.M + dir * (dm > 0 ? dm : 1);
                        cand.M = m < 2 ? 2 : m > MAX_M ? MAX_M : (size_t)m;
                    } else if (j->f == NRM_FORMAT_F32) {
                        float *v = c < 3 ? cand.a : cand.b;
                        v[c % 3] = step_float(v[c % 3], dir * fsteps[si]);
                        renorm(v);
                    } else {
                        int32_t *v = c < 3 ? cand.qa : cand.qb;
                        v[c % 3] = step_raw(j->f, v[c % 3], dir * qsteps[si]);
                    }
                    if (!valid_input(j, &cand) || memcmp(&cand, &cur, sizeof cand) == 0)
                        continue;
                    eval_span(j, &cand, 1, rng, s, &e);
                    evals++;
                    r->evals++;
                    record(r, &cand, &e);
                    double v = span_ratio(&e);
                    if (v > best) {
                        best = v;
                        cur = cand;
                        improved = 1;
                    }
                }
        }
    }
}

/* ---- the work: (job, chunk) units, then a climb a job ---- */

typedef struct shared {
    const job *jobs;
    size_t njobs, spans, next, units;
    uint64_t seed;
    result *results; /* [job][CHUNKS + 1]: the chunks', then the climb's */
    mtx_t lock;
} shared;

static int take(shared *sh, size_t *u)
{
    mtx_lock(&sh->lock);
    int ok = sh->next < sh->units;
    if (ok) *u = sh->next++;
    mtx_unlock(&sh->lock);
    return ok;
}

static int random_phase(void *arg)
{
    shared *sh = arg;
    scratch *s = malloc(sizeof *s);
    if (!s) return 1;
    size_t u;
    while (take(sh, &u)) {
        size_t jn = u / CHUNKS, ch = u % CHUNKS;
        const job *j = &sh->jobs[jn];
        result *r = &sh->results[jn * (CHUNKS + 1) + ch];
        uint64_t rng = sh->seed ^ (0x9e3779b97f4a7c15u * (uint64_t)(u + 1));
        size_t lo = sh->spans * ch / CHUNKS, hi = sh->spans * (ch + 1) / CHUNKS;
        for (size_t k = lo; k < hi; k++) {
            input in;
            span_eval e;
            memset(&in, 0, sizeof in);
            gen_input(j, &rng, &in);
            eval_span(j, &in, 0, &rng, s, &e);
            record(r, &in, &e);
            keep_top(r->top, &in, span_ratio(&e), e.psi);
        }
    }
    free(s);
    return 0;
}

static int climb_phase(void *arg)
{
    shared *sh = arg;
    scratch *s = malloc(sizeof *s);
    if (!s) return 1;
    size_t jn;
    while (take(sh, &jn)) {
        const job *j = &sh->jobs[jn];
        result *r = &sh->results[jn * (CHUNKS + 1) + CHUNKS];
        finding top[TOPK];
        memset(top, 0, sizeof top);
        for (size_t ch = 0; ch < CHUNKS; ch++) /* the chunks' tops, in order: the same starts on any schedule */
            for (int k = 0; k < TOPK; k++)
                if (sh->results[jn * (CHUNKS + 1) + ch].top[k].set)
                    keep_top(top, &sh->results[jn * (CHUNKS + 1) + ch].top[k].in,
                             sh->results[jn * (CHUNKS + 1) + ch].top[k].ratio, 0);
        uint64_t rng = sh->seed ^ (0xd1b54a32d192ed03u * (uint64_t)(jn + 1));
        for (int k = 0; k < TOPK; k++)
            if (top[k].set)
                climb(j, &top[k], &rng, s, r);
    }
    free(s);
    return 0;
}

static void print_input(const job *j, const finding *w)
{
    const input *in = &w->in;
    if (j->f == NRM_FORMAT_F32)
        printf("      psi %a (%.9g deg) M %zu pixel %zu  a (%a, %a, %a)  b (%a, %a, %a)\n", w->psi, w->psi * 180 / M_PI,
               in->M, w->pixel, in->a[0], in->a[1], in->a[2], in->b[0], in->b[1], in->b[2]);
    else
        printf("      psi %a (%.9g deg) M %zu pixel %zu  raw a (%d, %d, %d)  raw b (%d, %d, %d)\n", w->psi,
               w->psi * 180 / M_PI, in->M, w->pixel, in->qa[0], in->qa[1], in->qa[2], in->qb[0], in->qb[1], in->qb[2]);
}

/* --replay "ax,ay,az,bx,by,bz,M" (floats in any strtod form, or raw values):
 * one span of the first matching method and format, every pixel's errors. */
static int replay_one(const job *j, const char *spec)
{
    double v[7];
    char *e = (char *)spec;
    for (int k = 0; k < 7; k++) {
        v[k] = strtod(e, &e);
        if (*e == ',') e++;
    }
    input in;
    memset(&in, 0, sizeof in);
    for (int c = 0; c < 3; c++) {
        in.a[c] = (float)v[c]; in.b[c] = (float)v[3 + c];
        in.qa[c] = (int32_t)v[c]; in.qb[c] = (int32_t)v[3 + c];
    }
    in.M = (size_t)v[6];
    static scratch s;
    span_eval ev;
    uint64_t rng = 1;
    eval_span(j, &in, 1, &rng, &s, &ev);
    printf("%s %s psi %.17g bad %d\n", nrm_format_name(j->f), j->info->name, ev.psi, ev.bad);
    for (int c = 0; c < C_COUNT; c++)
        printf("  %-15s err %.17g bound %.17g ratio %.17g pixel %zu\n", crit_name[c], ev.err[c], ev.bound[c], ev.ratio[c],
               ev.pixel[c]);
    model md;
    double one = j->f == NRM_FORMAT_F32 ? 1 : ldexp(1.0, nrm_format_frac_bits(j->f));
    if (j->f == NRM_FORMAT_F32)
        model_setup(lv3(in.a[0], in.a[1], in.a[2]), lv3(in.b[0], in.b[1], in.b[2]), &md);
    else
        model_setup(lscale(lv3(in.qa[0], in.qa[1], in.qa[2]), 1 / (ld)one), lscale(lv3(in.qb[0], in.qb[1], in.qb[2]), 1 / (ld)one), &md);
    size_t show[] = {0, 1, in.M / 2 - 1, in.M / 2, in.M - 2, in.M - 1, ev.pixel[C_LENGTH], ev.pixel[C_MODEL], ev.pixel[C_NLERP], ev.pixel[C_LSB]};
    for (size_t q = 0; q < sizeof show / sizeof show[0]; q++) {
        size_t i = show[q];
        if (i >= in.M) continue;
        lv nl, r = model_pixel(&md, j->info->model, i, in.M, &nl);
        if (j->f == NRM_FORMAT_F32) printf("  %zu: %a %a %a   model %.9Lg %.9Lg %.9Lg\n", i, s.x[i], s.y[i], s.z[i], r.x, r.y, r.z);
        else printf("  %zu: %d %d %d   model %.9Lg %.9Lg %.9Lg\n", i, s.X[i], s.Y[i], s.Z[i], r.x * one, r.y * one, r.z * one);
    }
    return ev.bad;
}

/* --bands: the worst angle to nlerp and component error of an f32 method
 * by 10 deg band of psi, in ulp of 1 (2^-23), over 20000 spans a band
 * drawn as the search draws them; the numbers the registry quotes. */
static int bands(const job *j)
{
    static scratch s;
    uint64_t rng = 0xba4d5u;
    printf("%s %s: worst over 20000 spans a band (M as the search), in ulp of 1 = 2^-23\n", nrm_format_name(j->f),
           j->info->name);
    printf("%-12s %14s %14s %14s\n", "psi (deg)", "angle", "component", "length");
    for (int b = 0; b < 18; b++) {
        double ang = 0, comp = 0, len = 0;
        for (int k = 0; k < 20000; k++) {
            input in;
            memset(&in, 0, sizeof in);
            gen_input_at(j, &rng, &in, b * 10 * M_PI / 180, (b + 1) * 10 * M_PI / 180);
            nrm_vec3 a = nrm_v3(in.a[0], in.a[1], in.a[2]), bb = nrm_v3(in.b[0], in.b[1], in.b[2]);
            if (nrm_span(j->info->method, a, bb, in.M, s.x, s.y, s.z) != NRM_OK)
                return 1;
            model md;
            model_setup(lv3(a.x, a.y, a.z), lv3(bb.x, bb.y, bb.z), &md);
            for (size_t i = 0; i < in.M; i++) {
                lv nl;
                dv r = dvof(model_pixel(&md, j->info->model, i, in.M, &nl)), q = dvof(nl), v = {s.x[i], s.y[i], s.z[i]};
                double L = dlen(v), lq = dlen(q);
                if (!(L > 0 && lq > 0))
                    continue;
                ang = fmax(ang, dangle(v, L, q, lq));
                comp = fmax(comp, fmax(fabs(v.x - q.x / lq), fmax(fabs(v.y - q.y / lq), fabs(v.z - q.z / lq))));
                len = fmax(len, fabs(L - 1));
                (void)r;
            }
        }
        printf("%3d-%-8d %14.3g %14.3g %14.3g\n", b * 10, (b + 1) * 10, ang * 0x1p23, comp * 0x1p23, len * 0x1p23);
    }
    return 0;
}

int main(int argc, char **argv)
{
    long threads = sysconf(_SC_NPROCESSORS_ONLN), stride = 1;
    const char *only_m = NULL, *only_f = NULL, *replay = NULL;
    int do_bands = 0;
    uint64_t seed = 0x5ba7b0d5u; /* "span bounds" */
    int bad = argc % 2 == 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--threads") == 0) threads = strtol(argv[i + 1], NULL, 10);
        else if (strcmp(argv[i], "--stride") == 0) stride = strtol(argv[i + 1], NULL, 10);
        else if (strcmp(argv[i], "--method") == 0) only_m = argv[i + 1];
        else if (strcmp(argv[i], "--format") == 0) only_f = argv[i + 1];
        else if (strcmp(argv[i], "--seed") == 0) seed = strtoull(argv[i + 1], NULL, 0);
        else if (strcmp(argv[i], "--replay") == 0) replay = argv[i + 1];
        else if (strcmp(argv[i], "--psi") == 0) bad |= sscanf(argv[i + 1], "%lf,%lf", &g_psi_lo, &g_psi_hi) != 2;
        else if (strcmp(argv[i], "--m") == 0) bad |= sscanf(argv[i + 1], "%zu,%zu", &g_m_lo, &g_m_hi) != 2 || g_m_lo < 2;
        else if (strcmp(argv[i], "--bands") == 0) only_m = argv[i + 1], do_bands = 1, only_f = "f32";
        else bad = 1;
    }
    if (bad || threads < 1 || threads > 256 || stride < 1 || stride > 1 << 20) {
        fprintf(stderr, "span_bounds: usage: span_bounds [--threads 1..256] [--stride 1..1048576] [--method NAME] "
                        "[--format f32|q2.13|q16.16] [--seed S] [--psi LO,HI] [--m LO,HI] [--replay SPAN] [--bands NAME]\n");
        return 64;
    }
    job jobs[64];
    size_t nj = 0;
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        for (size_t i = 0; i < nrm_method_count() && nj < 64; i++) {
            const nrm_method_info *in = nrm_method_at(i);
            if (!nrm_format_supports((nrm_format)f, in->method)) continue;
            if (only_m && strcmp(only_m, in->name) != 0) continue;
            if (only_f && strcmp(only_f, nrm_format_name((nrm_format)f)) != 0) continue;
            jobs[nj++] = (job){in, (nrm_format)f};
        }
    if (nj == 0) {
        fprintf(stderr, "span_bounds: no method and format matches\n");
        return 64;
    }
    if (replay)
        return replay_one(&jobs[0], replay);
    if (do_bands)
        return bands(&jobs[0]);
    shared sh;
    memset(&sh, 0, sizeof sh);
    sh.jobs = jobs;
    sh.njobs = nj;
    sh.spans = SPANS / (size_t)stride;
    sh.seed = seed;
    if (sh.spans < CHUNKS) sh.spans = CHUNKS;
    sh.results = calloc(nj * (CHUNKS + 1), sizeof *sh.results);
    thrd_t *t = calloc((size_t)threads, sizeof *t);
    if (!sh.results || !t || mtx_init(&sh.lock, mtx_plain) != thrd_success)
        return 70;
    for (int phase = 0; phase < 2; phase++) {
        sh.next = 0;
        sh.units = phase ? nj : nj * CHUNKS;
        for (long i = 0; i < threads; i++)
            if (thrd_create(&t[i], phase ? climb_phase : random_phase, &sh) != thrd_success)
                return 70;
        for (long i = 0; i < threads; i++)
            thrd_join(t[i], NULL);
    }
    printf("span bounds: %zu methods and formats, %zu random spans each (every %ld-th of 10^6), then a climb from "
           "the %d worst;\nworst error / bound (1 is the bound):\n",
           nj, sh.spans, stride, TOPK);
    printf("%-7s %-19s %10s %10s %10s %10s %10s %8s %s\n", "format", "method", "length", "to model", "to nlerp", "LSB",
           "<=170 deg", "climbed", "violations");
    unsigned long total = 0;
    for (size_t jn = 0; jn < nj; jn++) {
        const job *j = &jobs[jn];
        result all;
        memset(&all, 0, sizeof all);
        for (size_t ch = 0; ch <= CHUNKS; ch++) { /* merge in order: the same report on any schedule */
            const result *r = &sh.results[jn * (CHUNKS + 1) + ch];
            all.spans += r->spans;
            all.evals += r->evals;
            all.worst170 = fmax(all.worst170, r->worst170);
            for (int c = 0; c < C_COUNT; c++)
                if (r->worst[c].set && (!all.worst[c].set || r->worst[c].ratio > all.worst[c].ratio))
                    all.worst[c] = r->worst[c];
            for (unsigned long v = 0; v < r->violations && v < SHOW; v++)
                if (all.violations + v < SHOW)
                    all.shown[all.violations + v] = r->shown[v];
            all.violations += r->violations;
        }
        total += all.violations;
        printf("%-7s %-19s", nrm_format_name(j->f), j->info->name);
        for (int c = 0; c < C_COUNT; c++)
            if (all.worst[c].set) printf(" %10.4g", all.worst[c].ratio);
            else printf(" %10s", "-");
        printf(" %10.4g %8lu %lu%s\n", all.worst170, all.evals, all.violations, all.violations ? "   FAILED" : "");
        /* the worst of the rounding's criteria (to nlerp, the slerp-type
         * models' exact gap makes most of the bound and most of the error) */
        int wc = -1;
        for (int c = 0; c < C_COUNT; c++)
            if (c != C_NLERP && all.worst[c].set && (wc < 0 || all.worst[c].ratio > all.worst[wc].ratio)) wc = c;
        if (wc >= 0) {
            printf("    worst: %s %.4g over %.4g\n", crit_name[wc], all.worst[wc].err, all.worst[wc].bound);
            print_input(j, &all.worst[wc]);
        }
        for (unsigned long v = 0; v < all.violations && v < SHOW; v++) {
            const finding *w = &all.shown[v];
            if (w->crit < 0)
                printf("    VIOLATION: refused or not finite\n");
            else
                printf("    VIOLATION: %s %.6g over its bound %.6g (%.4gx)\n", crit_name[w->crit], w->err, w->bound,
                       w->ratio);
            print_input(j, w);
        }
    }
    printf("span bounds: %lu violation%s\n", total, total == 1 ? "" : "s");
    free(sh.results);
    free(t);
    return total ? 1 : 0;
}
