/* nrm/fixed_error_model.h - the stated error bound of every fixed-point
 * method, in LSBs of its format: the largest difference of any output
 * component from the method's exact model (nrm/reference.h) evaluated on the
 * same quantized endpoints, for every psi in [0, pi] and M <= 2^20; nlerp's
 * for unit endpoints rounded to the format (within NRM_FX_UNIT_SLACK LSB of
 * unit length: a unit vector's three roundings), the slerp-type methods' for any
 * non-zero ones (they normalize them first).  lib/error/error_model_fixed.c
 * derives each; tests/fixed/test_fixed.c enforces them on a grid, `make
 * verify` (tools/verify/span_bounds.c) searches for inputs that break them.
 *
 *   classical, robust (nlerp)                       0.51 + lerp(psi, M)
 *   angular, quadratic-horner                       0.51 + plane(psi)
 *   angular-stable                                  1 + plane(psi)
 *   newton, newton-2, -3, taylor                    2 + their closed-form length error at the
 *                                                   shortest midpoint, cos(psi/2) - the slack
 *   dichotomy, -cheb1/-cheb2/-paper                 per bisection level e_L <= 2 r_L e_(L-1)
 *                                                   + |r_L/rho_L - 1| 2^F + 0.5, from the kernel's own
 *                                                   r_L (exact or polynomial) at this psi; + plane(psi)
 *   quadratic (forward differences)                 0.51 + M^2 / 2^32 + plane(psi): usable to M ~ 2^17
 *   angular-recurrence (13 as printed)              0.5 + M^2 / 2 until it saturates, + plane(psi):
 *                                                   unusable past M ~ 4
 * lerp: 2^F (2^-31 sin psi/Lmin^2 + sqrt 3 2^-(F+15)/Lmin), Lmin the shortest
 * lerp (cos(psi/2) for odd M), below 0.002 to 170 deg; plane: 0 to 90 deg,
 * then 5.6 2^(F-30) (1/sin psi - 1), and 2^(F+1) (any plane) where the Q30
 * plane is lost in rounding (sin psi <= 40 2^-30).  The bound is computed in
 * double: this file is not part of the FPU-free core. */
#ifndef NRM_FIXED_ERROR_MODEL_H
#define NRM_FIXED_ERROR_MODEL_H

#include <stddef.h>
#include "nrm/fixed.h"

/* How far, in LSB, a unit endpoint rounded to a format may be from unit
 * length: sqrt(3)/2 (each component within half an LSB), rounded up. */
#define NRM_FX_UNIT_SLACK 0.87

#ifdef __cplusplus
extern "C" {
#endif

/* Per-level relative error of a dichotomy polynomial as quantized to format f
 * (exhaustive over every z of the format in its domain); 0 for exact
 * dichotomy, and for a kind that is not a dichotomy or a format that is not
 * fixed (no polynomial: nothing to add). */
double nrm_fx_dichotomy_level_error(nrm_format f, nrm_span_kind kind);

/* The bound above, in LSBs; a negative value if m does not run in f, or
 * for M = 0, M > 2^20, or psi outside [0, pi] (NaN included). */
double nrm_fx_error_bound(nrm_format f, nrm_method m, double psi, size_t M);

#ifdef __cplusplus
}
#endif

#endif
