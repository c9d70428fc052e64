/* target_plan.c - the integer pipeline's plan from the target's costs (instructions or a model's cycles). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "fixed/target_costs.h"
#include "fixed/target_plan.h"
#include "nrm/auto.h"
#include "nrm/methods.h"

static const double psi_edge_deg[TARGET_PSI_BINS + 1] = {0,  0.5, 2,  5,  10, 15, 20, 25, 30, 35, 40,
                                                         45, 50,  55, 60, 65, 70, 75, 80, 85, 90};
#define D_MARGIN (1.0 / 4096) /* the target's D is computed from Q15 endpoints (plan_pick() in lib/fxraster/fxraster.c) */

/* The plan's costs a pixel, [candidate][cost span]: each fixed kernel's
 * records in c, in the model's cycles where c has a model, else in
 * instructions; a float kernel never (the integer pipeline runs none). */
static void plan_costs(const target_costs *c, nrm_auto_costs *costs, const nrm_kernel *cand)
{
    for (size_t i = 0; i < costs->n; i++) {
        for (int k = 0; k < NRM_AUTO_COST_SPANS; k++)
            costs->ns[i][k] = INFINITY;
        for (size_t r = 0; r < c->n && cand[i].format != NRM_FORMAT_F32; r++) {
            const target_cost_row *row = &c->row[r];
            if (row->format != cand[i].format || nrm_method_index(row->method) != nrm_method_index(cand[i].method))
                continue;
            const double *px = c->model ? row->cycles : row->instructions;
            for (int k = 0; k < NRM_AUTO_COST_SPANS; k++) /* 64-pixel spans stand for longer ones */
                if (!isnan(px[k < TARGET_PX_64 ? k : TARGET_PX_64]))
                    costs->ns[i][k] = px[k < TARGET_PX_64 ? k : TARGET_PX_64];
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
