/* target_plan.h - --method auto for the integer pipeline: a plan (nrm_fxr_plan)
 * from the costs measured on a target (target_costs.h). */
#ifndef SHELLRENDER_TARGET_PLAN_H
#define SHELLRENDER_TARGET_PLAN_H

#include "fixed/target_costs.h"
#include "nrm/bake.h"
#include "nrm/fixed_raster.h"
#include "nrm/scene.h"

/* edges 0, 0.5, 2, 5, then every 5 deg to 90 (the error model's cells, lib/error/error_bins.h); then beyond */
#define TARGET_PSI_BINS 20
#define TARGET_LENGTH_BINS 9 /* M <= 2, 4, ..., 256, then longer */
#define TARGET_HIGHLIGHT_BINS 7 /* N.H <= 0.5, 0.8, 0.9, 0.95, 0.98, 0.99, then any */

typedef struct target_plan {
    nrm_fxr_plan plan; /* its pointers are into the arrays below */
    uint32_t d_upper[TARGET_PSI_BINS];
    uint16_t h_upper[TARGET_HIGHLIGHT_BINS - 1];
    nrm_fxr_kernel cell[TARGET_HIGHLIGHT_BINS * NRM_FXR_PLAN_RATIOS * (TARGET_PSI_BINS + 1) * TARGET_LENGTH_BINS];
    double tol_rad, length_weight; /* cli_auto_tolerance(): the whole scene's, the last highlight bin's */
} target_plan;

/* costs: a target's records (target_costs_read()), a span's cost a pixel by
 * method, format and length, in costs->model's cycles where it names one,
 * else in instructions; tolerance as render's --tolerance
 * (cli_auto_tolerance(): a budget in levels bounds the angle and the length
 * error, each by the scene's own level slope).  Costs of 64-pixel spans
 * stand for longer ones.  0, or the exit code after the error. */
int target_plan_build(const char *cmd, const target_costs *costs, const char *tolerance, const nrm_scene *s, target_plan *out);

/* What target_plan_settle() chose, and the frame's modelled costs (the
 * target's shade and pick records over the frame's spans and pixels). */
typedef struct target_choice {
    int single;            /* the plan became one kernel */
    nrm_fxr_kernel kernel; /* that kernel */
    double plan_cost, single_cost; /* the frame's, with the plan's picks; with the kernel alone (0: none cheaper) */
} target_choice;

/* The plan for the view b bakes, where the budget is in levels and the
 * costs have shade and pick records: the frame's cost with the plan (each
 * span's kernel, and a pick a span) against each single kernel's; where
 * one costs less and keeps every pixel of b within the budget against the
 * exact model (fixed_compare.h), the plan becomes that kernel alone
 * (nrm_fxr_plan: a plan of one kernel draws with no pick).  Else, and for
 * an angle budget, the plan stays.  0, or the exit code after the error. */
int target_plan_settle(const char *cmd, const target_costs *costs, const char *tolerance, const nrm_baked *b,
                       target_plan *tp, target_choice *out);

#endif
