/* nrm/auto.h - choose per span the cheapest method and format whose error
 * bound (nrm/error_model.h, nrm/fixed_error_model.h) meets a budget.
 *
 * The budget is an angle in radians that bounds, per pixel, the angle to
 * Phong's nlerp normal plus w times the length error |(|N| - 1)|.  A length
 * error of e moves N.L as much as a rotation by e, but (N.H)^s by s e (N.H)^s,
 * most at a highlight's peak, where a rotation moves it least: w = 1 weighs
 * the two alike; a budget in levels has its own w (cli_auto_tolerance()),
 * below 1 where only diffuse light can move a level.  A plan holds, for each cell of the
 * error model's table (psi, M), the cheapest candidate whose bound over the
 * whole cell meets the budget, by costs measured on this machine
 * (nrm_auto_measure_costs).  Where no candidate meets it the plan takes the
 * one with the smallest bound, and says so (nrm_auto_plan_unmet). */
#ifndef NRM_AUTO_H
#define NRM_AUTO_H

#include <stddef.h>
#include "nrm/kernel.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NRM_AUTO_MAX_CANDIDATES 64
#define NRM_AUTO_COST_SPANS 6 /* spans of 4, 16, 64, 256, 1024, 4096 pixels */

/* Every (method, format) the library runs, in registry order, f32 first. */
size_t nrm_auto_candidates(nrm_kernel *out, size_t cap);

/* ns per pixel of candidate i on spans of 4^(k+1) pixels: measured here by
 * timing spans at 30 deg (the fastest of 3 rounds, the least disturbed; about
 * 0.1 s in all), through nrm_span_any() as the rasterizer runs them. */
typedef struct nrm_auto_costs { size_t n; double ns[NRM_AUTO_MAX_CANDIDATES][NRM_AUTO_COST_SPANS]; } nrm_auto_costs;
nrm_status nrm_auto_measure_costs(nrm_auto_costs *costs);

typedef struct nrm_auto_plan nrm_auto_plan;
/* A plan for budget tol_rad > 0 with length weight w > 0 (finite); NULL
 * when out of memory or either is out of its range. */
nrm_auto_plan *nrm_auto_plan_create(const nrm_auto_costs *costs, double tol_rad, double w);
void nrm_auto_plan_destroy(nrm_auto_plan *p);
/* The candidate (index into nrm_auto_candidates()) for a span of M pixels
 * whose endpoints are psi radians apart (M <= 16384: the rasterizer's spans
 * are shorter; a longer one takes the 16384-pixel cell, whose bound does
 * not cover it), a NaN psi or one beyond pi taken as pi (the widest cell; a
 * negative psi is the first).  unit_endpoints = 0 when the nlerp endpoints are not unit
 * (perspective's N/w): then newton and taylor, whose bounds assume unit
 * endpoints, are not chosen.  length_ratio = |Nb| / |Na| of the endpoints as
 * nlerp sees them: the further from 1, the further Phong's lerp is from the
 * slerp-type models, which a non-nlerp pick must then still fit. */
size_t nrm_auto_pick(const nrm_auto_plan *p, double psi, size_t M, int unit_endpoints, double length_ratio);
/* The same for a caller that rounds the endpoints to a fixed format as they
 * are, unequal lengths and all (the software rasterizer's span stage): a
 * fixed-format nlerp pick, whose bound holds for unit endpoints, must then
 * meet the budget with that bound times the length ratio (or its inverse,
 * whichever is larger), else the cheapest f32 nlerp candidate that meets it
 * serves.  The integer pipeline's plans take nrm_auto_pick(): their
 * endpoints' lengths are bounded by the plan's own cells. */
size_t nrm_auto_pick_quantized(const nrm_auto_plan *p, double psi, size_t M, int unit_endpoints, double length_ratio);
const nrm_kernel *nrm_auto_plan_candidate(const nrm_auto_plan *p, size_t i);
/* The number of cells where no candidate met the budget. */
size_t nrm_auto_plan_unmet(const nrm_auto_plan *p);

#ifdef __cplusplus
}
#endif

#endif
