/* target_plan.c - the integer pipeline's plan from the target's costs (instructions or a model's cycles). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "fixed/fixed_compare.h"
#include "fixed/target_costs.h"
#include "fixed/target_plan.h"
#include "nrm/auto.h"
#include "nrm/methods.h"

static const double psi_edge_deg[TARGET_PSI_BINS + 1] = {0,  0.5, 2,  5,  10, 15, 20, 25, 30, 35, 40,
                                                         45, 50,  55, 60, 65, 70, 75, 80, 85, 90};
#define D_MARGIN (1.0 / 4096) /* the target's D is computed from Q15 endpoints (plan_pick() in lib/fxraster/fxraster.c) */

/* A row's cost a pixel on spans of target_span_pixels[k]: the pipeline's
 * normals and shading where c has them (shade records: every kernel as the
 * pipeline runs it, some in dot-product space), else the kernel's; in the
 * model's cycles where c has a model, else in instructions. */
static double pixel_cost(const target_costs *c, const target_cost_row *row, int k)
{
    const double *shade = c->model ? row->shade_cycles : row->shade_instructions;
    const double *span = c->model ? row->cycles : row->instructions;
    return isnan(shade[TARGET_PX_4]) ? span[k] : shade[k];
}

/* The plan's costs a pixel, [candidate][cost span]: each fixed kernel's
 * records in c (pixel_cost()); a float kernel never (the integer pipeline
 * runs none). */
static void plan_costs(const target_costs *c, nrm_auto_costs *costs, const nrm_kernel *cand)
{
    for (size_t i = 0; i < costs->n; i++) {
        for (int k = 0; k < NRM_AUTO_COST_SPANS; k++)
            costs->ns[i][k] = INFINITY;
        const target_cost_row *row = cand[i].format != NRM_FORMAT_F32 ? target_cost_find(c, cand[i].format, cand[i].method) : NULL;
        for (int k = 0; row && k < NRM_AUTO_COST_SPANS; k++) { /* 64-pixel spans stand for longer ones */
            double v = pixel_cost(c, row, k < TARGET_PX_64 ? k : TARGET_PX_64);
            if (!isnan(v))
                costs->ns[i][k] = v;
        }
    }
}

/* Highlight bins' upper edges on N.H (nrm/fixed_raster.h); the last bin any. */
static const double highlight_edge[TARGET_HIGHLIGHT_BINS - 1] = {0.5, 0.8, 0.9, 0.95, 0.98, 0.99};

/* The budget of the spans whose exact nlerp normals have N.H <= h_up: the
 * shader sees the kernel's normal instead, up to tol away in angle and
 * tol / w in length, so the slopes are taken up to (h_up + tol)(1 + tol / w)
 * (the mean value theorem along the way from one to the other), a few
 * rounds until that holds, else the whole scene's budget (N.H up to 1,
 * which holds for every span); 2^-12 more for H's and the ends' rounding. */
static int bin_budget(const char *cmd, const char *tolerance, const nrm_scene *s, double h_up, double *tol, double *w)
{
    double reach = h_up;
    for (int round = 0;; round++) {
        int rc = cli_auto_tolerance_below(cmd, tolerance, s, reach, tol, w);
        if (rc)
            return rc;
        double need = (h_up + *tol + 1.0 / 4096) * (1 + *tol / *w);
        if (need <= reach || reach >= 1)
            return 0;
        reach = round < 3 ? need * 1.01 : 1;
    }
}

/* One highlight bin's cells from its plan: table t by the ends' length ratio
 * (within 1.0003, 1.055, any); D stands for every length error, so every
 * table treats the ends as unit. */
static void fill_cells(const nrm_auto_plan *p, nrm_fxr_kernel *cell)
{
    static const double ratio[NRM_FXR_PLAN_RATIOS] = {1.0003, 1.055, 1e9};
    for (int t = 0; t < NRM_FXR_PLAN_RATIOS; t++)
        for (int i = 0; i <= TARGET_PSI_BINS; i++)
            for (int j = 0; j < TARGET_LENGTH_BINS; j++) {
                double psi = i < TARGET_PSI_BINS ? psi_edge_deg[i + 1] * M_PI / 180 : M_PI;
                size_t M = j + 1 < TARGET_LENGTH_BINS ? (size_t)2 << j : 16384;
                const nrm_kernel *k = nrm_auto_plan_candidate(p, nrm_auto_pick(p, psi, M, 1, ratio[t]));
                nrm_fxr_kernel fk = {(uint8_t)k->format, (uint8_t)k->method.span, (uint8_t)k->method.norm};
                if (k->format == NRM_FORMAT_F32) /* where no fixed method meets the bound: the exact one */
                    fk = (nrm_fxr_kernel){NRM_FORMAT_Q16_16, NRM_SPAN_NLERP, NRM_CLASSICAL};
                cell[(t * (TARGET_PSI_BINS + 1) + i) * TARGET_LENGTH_BINS + j] = fk;
            }
}

int target_plan_build(const char *cmd, const target_costs *tc, const char *tolerance, const nrm_scene *s, target_plan *out)
{
    nrm_kernel cand[NRM_AUTO_MAX_CANDIDATES];
    nrm_auto_costs costs;
    costs.n = nrm_auto_candidates(cand, NRM_AUTO_MAX_CANDIDATES);
    plan_costs(tc, &costs, cand);
    int rc = cli_auto_tolerance(cmd, tolerance, s, &out->tol_rad, &out->length_weight);
    if (rc)
        return rc;
    for (int i = 0; i < TARGET_PSI_BINS; i++) { /* D <= sin^2(psi / 2) at the bin's upper edge, less the margin */
        double h = sin(0.5 * psi_edge_deg[i + 1] * M_PI / 180);
        out->d_upper[i] = (uint32_t)fmax(0.0, (h * h - D_MARGIN) * 1073741824.0);
    }
    for (int hb = 0; hb < TARGET_HIGHLIGHT_BINS; hb++) {
        double h_up = hb + 1 < TARGET_HIGHLIGHT_BINS ? highlight_edge[hb] : 1, tol, w;
        if ((rc = bin_budget(cmd, tolerance, s, h_up, &tol, &w)))
            return rc;
        if (hb + 1 < TARGET_HIGHLIGHT_BINS)
            out->h_upper[hb] = (uint16_t)floor(h_up * 32768);
        nrm_auto_plan *p = nrm_auto_plan_create(&costs, tol, w);
        if (!p)
            return cli_fail(EXIT_INTERNAL, cmd, "out of memory for the method plan");
        fill_cells(p, out->cell + hb * NRM_FXR_PLAN_RATIOS * (TARGET_PSI_BINS + 1) * TARGET_LENGTH_BINS);
        nrm_auto_plan_destroy(p);
    }
    out->plan = (nrm_fxr_plan){TARGET_PSI_BINS, TARGET_LENGTH_BINS, TARGET_HIGHLIGHT_BINS, out->d_upper, out->h_upper,
                               out->cell};
    return 0;
}

/* Row r's span of M pixels as alpha + beta M (pixel_cost() at 4 and 64); 0 where it has none. */
static int span_line(const target_costs *c, const target_cost_row *r, double *alpha, double *beta)
{
    double c4 = 4 * pixel_cost(c, r, TARGET_PX_4), c64 = 64 * pixel_cost(c, r, TARGET_PX_64);
    if (isnan(c4) || isnan(c64))
        return 0;
    *beta = (c64 - c4) / 60;
    *alpha = c4 - 4 * *beta;
    return 1;
}

/* The plan frame's modelled cost: each kernel's spans and pixels on its line, and a pick a span. */
static int plan_frame_cost(const target_costs *c, const nrm_fxr_stats *st, double pick, double *cost)
{
    *cost = pick * st->spans;
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        for (int j = 0; j < NRM_SPAN_KIND_COUNT + NRM_NORMALIZER_COUNT; j++) {
            if (!st->kernel_spans[f][j])
                continue;
            const target_cost_row *r = target_cost_find(c, (nrm_format)f, fixed_stats_method(j));
            double alpha, beta;
            if (!r || !span_line(c, r, &alpha, &beta))
                return 0;
            *cost += alpha * st->kernel_spans[f][j] + beta * st->kernel_pixels[f][j];
        }
    return 1;
}

int target_plan_settle(const char *cmd, const target_costs *costs, const char *tolerance, const nrm_baked *b,
                       target_plan *tp, target_choice *out)
{
    *out = (target_choice){0, {0, 0, 0}, 0, 0};
    double levels, pick = costs->model ? costs->pick_cycles : costs->pick_instructions;
    if (!cli_tolerance_levels(tolerance, &levels) || isnan(pick))
        return 0;
    fixed_frame plan, exact;
    if (fixed_frame_draw(b, FIXED_EXACT_KERNEL, &tp->plan, 0, &plan) != NRM_OK) /* the kernel: unread beside a plan */
        return cli_fail(EXIT_INTERNAL, cmd, "the integer pipeline failed on the plan");
    int known = plan_frame_cost(costs, &plan.stats, pick, &out->plan_cost);
    nrm_fxr_stats st = plan.stats;
    fixed_frame_free(&plan);
    if (!known || fixed_frame_draw(b, FIXED_EXACT_KERNEL, NULL, 1, &exact) != NRM_OK)
        return known ? cli_fail(EXIT_INTERNAL, cmd, "the exact model failed") : 0;
    /* the single kernels that would cost less, cheapest first, until one keeps the budget */
    int rc = 0;
    unsigned char tried[TARGET_MAX_ROWS] = {0};
    for (;;) {
        size_t best = costs->n;
        double best_cost = out->plan_cost;
        for (size_t r = 0; r < costs->n; r++) {
            double alpha, beta;
            const target_cost_row *row = &costs->row[r];
            if (tried[r] || row->format == NRM_FORMAT_F32 || !span_line(costs, row, &alpha, &beta))
                continue;
            double c = alpha * st.spans + beta * st.pixels;
            if (c < best_cost) {
                best = r;
                best_cost = c;
            }
        }
        if (best == costs->n)
            break;
        tried[best] = 1;
        const target_cost_row *row = &costs->row[best];
        nrm_fxr_kernel k = {(uint8_t)row->format, (uint8_t)row->method.span, (uint8_t)row->method.norm};
        fixed_frame f;
        if (fixed_frame_draw(b, k, NULL, 1, &f) != NRM_OK) {
            rc = cli_fail(EXIT_INTERNAL, cmd, "the integer pipeline failed on %s", nrm_method_name(row->method));
            break;
        }
        fixed_error e;
        fixed_frame_error(&f, &exact, levels, &e);
        fixed_frame_free(&f);
        if (e.over == 0) {
            *out = (target_choice){1, k, out->plan_cost, best_cost};
            for (int i = 0; i < NRM_FXR_PLAN_RATIOS * 2; i++) /* 1 highlight, 3 ratios, 2 angle bins, 1 length */
                tp->cell[i] = k;
            tp->d_upper[0] = UINT32_MAX;
            tp->plan = (nrm_fxr_plan){1, 1, 1, tp->d_upper, tp->h_upper, tp->cell};
            break;
        }
    }
    fixed_frame_free(&exact);
    return rc;
}
