/* auto_plan.c - per-span method choice under an error budget (nrm/auto.h). */
#include <math.h>
#include <stdlib.h>
#include <time.h>
#include "error/error_bins.h"
#include "nrm/auto.h"
#include "nrm/error_model.h"
#include "nrm/fixed_convert.h"
#include "nrm/fixed_error_model.h"
#include "nrm/methods.h"
#include "nrm/normalize.h"

struct nrm_auto_plan {
    nrm_kernel cand[NRM_AUTO_MAX_CANDIDATES];
    size_t ncand;
    /* [endpoints unit][any candidate, nlerp only, f32 nlerp only]: see nrm_auto_pick() and
     * nrm_auto_pick_quantized(); the bounds of the first two */
    unsigned char pick[2][3][NRM_PSI_BINS][NRM_M_BINS];
    float bound[2][2][NRM_PSI_BINS][NRM_M_BINS];
    double tol, w;
    size_t unmet;
};

size_t nrm_auto_candidates(nrm_kernel *out, size_t cap)
{
    size_t n = 0;
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        for (size_t i = 0; i < nrm_method_count() && n < cap; i++)
            if (nrm_format_supports((nrm_format)f, nrm_method_at(i)->method))
                out[n++] = (nrm_kernel){nrm_method_at(i)->method, (nrm_format)f};
    return n;
}

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

nrm_status nrm_auto_measure_costs(nrm_auto_costs *costs)
{
    nrm_kernel c[NRM_AUTO_MAX_CANDIDATES];
    size_t n = nrm_auto_candidates(c, NRM_AUTO_MAX_CANDIDATES);
    enum { MAXM = 4096 };
    float *buf = malloc(3 * MAXM * sizeof *buf);
    int32_t *raw = malloc(3 * MAXM * sizeof *raw);
    if (!buf || !raw) {
        free(buf); free(raw);
        return NRM_E_NOMEM;
    }
    nrm_vec3 a = nrm_v3(0.8f, 0.6f, 0.0f), b = nrm_v3(0.5f, 0.75f, 0.4330127f); /* 30 deg apart */

    costs->n = n;
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < NRM_AUTO_COST_SPANS; k++) {
            size_t M = (size_t)4 << (2 * k), reps = 1 + 20000 / M;
            double best = INFINITY;
            for (int round = 0; round < 3; round++) { /* the fastest of 3: the least disturbed */
                double t0 = now_ns();
                for (size_t r = 0; r < reps; r++)
                    nrm_span_any(c[i], a, b, M, buf, buf + M, buf + 2 * M, raw);
                best = fmin(best, (now_ns() - t0) / (double)(reps * M));
            }
            costs->ns[i][k] = best;
        }
    free(buf);
    free(raw);
    return NRM_OK;
}

/* A candidate's bound over a cell: angle to nlerp plus w times the length
 * error, radians.  gap[model] holds the cell's exact model gaps, computed once a cell. */
static double cell_bound(const nrm_kernel *c, size_t pb, size_t mb, const double *gap, double w)
{
    if (c->format == NRM_FORMAT_F32) {
        nrm_span_error e;
        if (nrm_error_table_cell_(c->method, pb, mb, &e) != NRM_OK)
            return INFINITY;
        e.angle_nlerp = e.angle_model + gap[nrm_method_model(c->method)];
        /* the table saw lerps of unit endpoints, d near 1; the rasterizer's span
         * endpoints are N/w: the bit tricks' error depends on d's mantissa, so
         * take their bound over every d */
        if (c->method.span == NRM_SPAN_NLERP) {
            double all_d = c->method.norm == NRM_FASTINV ? NRM_FASTINV_REL_ERR
                         : c->method.norm == NRM_FASTINV_WM ? NRM_FASTINV_WM_REL_ERR
                         : c->method.norm == NRM_RSQRT ? NRM_RSQRT_REL_ERR : 0.0;
            e.length = fmax(e.length, all_d);
        }
        return e.angle_nlerp + w * e.length;
    }
    double psi_hi = nrm_psi_edges_deg_[pb + 1];
    if (psi_hi > 170.0) /* the fixed bounds are stated up to 170 deg */
        return INFINITY;
    size_t M = (size_t)2 << mb;
    double lsb = nrm_fx_error_bound(c->format, c->method, psi_hi * (M_PI / 180.0), M);
    if (lsb < 0)
        return INFINITY;
    /* c = |N - model| on the quantized endpoints, plus rounding the endpoints (0.5 LSB a component).
     * Against a unit model, N = (1 + p) model + q, q across it, p^2 + q^2 <= c^2: the angle is at most
     * |q| / (1 - c) and the length error |p| + q^2 / (2 (1 - c)), so by Cauchy-Schwarz angle + w length
     * <= c sqrt(1 / (1 - c)^2 + w^2) + w c^2 / (2 (1 - c)); a c above 1/2 serves no budget */
    double comp = sqrt(3.0) * (lsb + 0.5) / (double)(1 << nrm_format_frac_bits(c->format));
    if (!(comp <= 0.5))
        return INFINITY;
    return comp * sqrt(1 / ((1 - comp) * (1 - comp)) + w * w) + w * comp * comp / (2 * (1 - comp)) +
           gap[nrm_method_model(c->method)];
}

/* newton and taylor assume near-unit lerps: their bounds hold for unit endpoints only */
static int near_unit_only(const nrm_kernel *c)
{
#define DOMAIN_any 0
#define DOMAIN_near_unit 1
#define NEAR_UNIT_(ID, token, name, formats, domain, ...) DOMAIN_##domain,
    static const unsigned char near_unit[NRM_NORMALIZER_COUNT] = {NRM_NORMALIZER_LIST(NEAR_UNIT_)};
#undef NEAR_UNIT_
    return c->method.span == NRM_SPAN_NLERP && (unsigned)c->method.norm < NRM_NORMALIZER_COUNT && near_unit[c->method.norm];
}

/* The cheapest candidate meeting tol in a cell (or the tightest), and its bound. */
static size_t choose(const nrm_auto_plan *p, const nrm_auto_costs *costs, double tol, size_t pb, size_t mb,
                     const double *gap, int unit, int only_nlerp, int only_f32, double *bound, int *met)
{
    int k = (int)mb / 2; /* the cost sample nearest the cell's spans: 4^(k+1) against 2^(mb+1) */
    if (k >= NRM_AUTO_COST_SPANS) k = NRM_AUTO_COST_SPANS - 1;
    size_t best = 0, tightest = 0;
    double best_cost = INFINITY, tight = INFINITY;
    for (size_t i = 0; i < p->ncand && i < costs->n; i++) {
        if ((!unit && near_unit_only(&p->cand[i])) || (only_nlerp && p->cand[i].method.span != NRM_SPAN_NLERP) ||
            (only_f32 && p->cand[i].format != NRM_FORMAT_F32))
            continue;
        double b = cell_bound(&p->cand[i], pb, mb, gap, p->w);
        if (b < tight) { tight = b; tightest = i; }
        if (b <= tol && costs->ns[i][k] < best_cost) { best_cost = costs->ns[i][k]; best = i; *bound = b; }
    }
    *met = best_cost < INFINITY;
    if (!*met) {
        best = tightest;
        *bound = tight;
    }
    return best;
}

nrm_auto_plan *nrm_auto_plan_create(const nrm_auto_costs *costs, double tol_rad, double w)
{
    if (!(tol_rad > 0) || !(w > 0 && w < INFINITY) || !costs)
        return NULL;
    nrm_auto_plan *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->ncand = nrm_auto_candidates(p->cand, NRM_AUTO_MAX_CANDIDATES);
    p->tol = tol_rad;
    p->w = w;
    for (size_t pb = 0; pb < NRM_PSI_BINS; pb++)
        for (size_t mb = 0; mb < NRM_M_BINS; mb++) {
            double gap[NRM_MODEL_COUNT];
            for (int md = 0; md < NRM_MODEL_COUNT; md++)
                gap[md] = nrm_error_cell_gap_((nrm_model)md, pb, mb);
            for (int unit = 0; unit < 2; unit++)
                for (int v = 0; v < 3; v++) { /* any candidate, nlerp only, f32 nlerp only */
                    double b = INFINITY;
                    int met;
                    size_t c = choose(p, costs, tol_rad, pb, mb, gap, unit, v > 0, v == 2, &b, &met);
                    p->pick[unit][v][pb][mb] = (unsigned char)c;
                    if (v < 2)
                        p->bound[unit][v][pb][mb] = (float)b;
                    p->unmet += unit && v == 0 && !met;
                }
        }
    return p;
}

void nrm_auto_plan_destroy(nrm_auto_plan *p) { free(p); }

/* The plan's cell for a span: a psi that is NaN or beyond pi in the last bin, as pi; M past the table in its last. */
static void cell_of(double psi, size_t M, size_t *pb, size_t *mb)
{
    if (!(psi <= M_PI))
        psi = M_PI;
    *mb = nrm_m_bin_(M < 2 ? 2 : M > NRM_ERROR_MODEL_MAX_M ? NRM_ERROR_MODEL_MAX_M : M);
    *pb = nrm_psi_bin_(psi * (180.0 / M_PI));
    if (*mb >= NRM_M_BINS) *mb = NRM_M_BINS - 1;
}

size_t nrm_auto_pick(const nrm_auto_plan *p, double psi, size_t M, int unit_endpoints, double length_ratio)
{
    size_t pb, mb;
    cell_of(psi, M, &pb, &mb);
    int u = unit_endpoints ? 1 : 0;
    size_t c = p->pick[u][0][pb][mb];
    if (p->cand[c].method.span == NRM_SPAN_NLERP)
        return c;
    /* Phong's lerp of endpoints of lengths 1 and r runs along the same arc as
     * the unit lerp at t' = t r / ((1-t) + t r); |t' - t| <= (sqrt r - 1)/(sqrt r + 1)
     * and nlerp turns at most 2 tan(psi/2) per unit of t: the slerp-type
     * models are that much further from it. */
    double r = length_ratio >= 1 ? length_ratio : 1 / length_ratio, q = sqrt(r);
    double extra = psi < 3.1 ? 2 * tan(0.5 * psi) * (q - 1) / (q + 1) : INFINITY;
    return p->bound[u][0][pb][mb] + extra <= p->tol ? c : p->pick[u][1][pb][mb];
}

size_t nrm_auto_pick_quantized(const nrm_auto_plan *p, double psi, size_t M, int unit_endpoints, double length_ratio)
{
    size_t c = nrm_auto_pick(p, psi, M, unit_endpoints, length_ratio), pb, mb;
    if (p->cand[c].format == NRM_FORMAT_F32 || p->cand[c].method.span != NRM_SPAN_NLERP)
        return c;
    cell_of(psi, M, &pb, &mb);
    int u = unit_endpoints ? 1 : 0;
    /* the fixed bound is for unit ends; ends of lengths a <= b (scaled to any common length) leave the lerp at least
     * a / b times as long as unit ones would (the segment from Na to Nb a/|Nb| lies between it and the origin), and
     * their rounding relative to it, and the turn of a rounded t, at most r = b/a times as large */
    double r = length_ratio >= 1 ? length_ratio : 1 / length_ratio;
    double b = c == p->pick[u][0][pb][mb] ? p->bound[u][0][pb][mb] : p->bound[u][1][pb][mb];
    return r < INFINITY && b * r <= p->tol ? c : p->pick[u][2][pb][mb];
}

const nrm_kernel *nrm_auto_plan_candidate(const nrm_auto_plan *p, size_t i) { return i < p->ncand ? &p->cand[i] : NULL; }
size_t nrm_auto_plan_unmet(const nrm_auto_plan *p) { return p->unmet; }
