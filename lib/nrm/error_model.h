/* nrm/error_model.h - the worst-case error of every method, as a function of
 * the endpoint angle psi and the span length M, for unit endpoints (within
 * u = 2^-24 of unit length, as a unit vector rounded to float is).
 *
 * Each bound is the calibrated table's cell plus the terms derived in
 * lib/error/error_model.c, where each derivation is written out:
 *   table  the worst length error and angle to the method's own model seen
 *          over random endpoint pairs, psi and M across each cell
 *          (tools/gen/calibrate_error_model.c, which writes
 *          lib/error/error_table.c), times the margin 2 (4 where rounding
 *          accumulates), plus 2^-24: the rounding of the non-recursive kernels;
 *   nlerp  its angle (every normalizer): a first-order rounding analysis of
 *          the lerp, u (2.5 sin psi/Lmin^2 + 2.1/Lmin + 1.01), Lmin the
 *          shortest lerp, cos(psi/2) (when the table is below it);
 *   plane  the slerp-type methods beyond psi = pi/2: the float endpoints'
 *          rounding tilts the plane by up to 2u/sin psi, 3.2u (1/sin psi - 1)
 *          more than the table saw; dichotomy's shared denominators also
 *          lose the length there, 2u (min(1/sin psi, 16) - 1) (past 16 it
 *          takes its midpoint from the plane);
 *   recurrences  quadratic (forward differences), angular-recurrence and
 *          angular-stable: worst-case bounds on the accumulated rounding,
 *          instead of the table;
 *   parabola  the model's own length error, at most psi^4/512 (its leading
 *          term), added to the rounding of quadratic and quadratic-horner.
 * angle_nlerp adds, by the triangle inequality, the exact-arithmetic distance
 * from the method's model to nlerp (closed form for slerp, plus the dyadic
 * fraction offsets, plus the parabola's deviation) and u tan(psi/2) for float
 * endpoints' lengths.  Every bound is at most pi.  `make verify`
 * (tools/verify/span_bounds.c) searches for inputs that break them;
 * tests/error/test_error_model.c re-measures on other random pairs and checks
 * that each holds and is not loose. */
#ifndef NRM_ERROR_MODEL_H
#define NRM_ERROR_MODEL_H

#include "nrm/reference.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Longest span the table covers. */
#define NRM_ERROR_MODEL_MAX_M 16384

/* Bound the errors of method m on a span of M pixels whose unit endpoints are
 * psi radians apart (0 <= psi <= pi).  NRM_E_ARG for NaN or out-of-range psi,
 * M = 0 or an unknown method; NRM_E_RANGE for M > NRM_ERROR_MODEL_MAX_M. */
nrm_status nrm_error_model(nrm_method m, double psi, size_t M, nrm_span_error *bound);

/* The exact-arithmetic part alone: max over the M pixels of the angle between
 * model md and nlerp (radians; an upper bound, tight as M grows), for
 * 0 <= psi <= pi; NaN for a psi outside that (NaN included), and for the
 * dyadic model on more than NRM_MODEL_GAP_MAX_DYADIC_M pixels (its offset
 * is found pixel by pixel).  An unknown md is taken as slerp. */
#define NRM_MODEL_GAP_MAX_DYADIC_M ((size_t)1 << 20)
double nrm_model_gap(nrm_model md, double psi, size_t M);

#ifdef __cplusplus
}
#endif

#endif
