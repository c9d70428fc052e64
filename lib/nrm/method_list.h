/* nrm/method_list.h - every method, one row each: the one list from which the
 * enums (nrm/method_id.h), the names (the target's too), the registry
 * (nrm/methods.h), the formats each method runs in and every dispatch
 * switch are generated.  Free of floating-point code: the fixed-point core
 * and the firmware read it too.
 *
 * A normalizer row, X(ID, token, name, formats, domain, bound, source, cost, error):
 *   ID      NRM_<ID> in nrm_normalizer;
 *   token   the kernels' names: nrm_normalize_<token>() (nrm/normalize.h),
 *           v_norm_<token>() (normalize/normalize_vector.h) and, where
 *           formats is ALL, nrm_fx_norm_<token>_() (fixed/fixed_normalize.c);
 *   name    the command line's, and its error-table row's key;
 *   formats F32 (float only) or ALL (f32, q2.13 and q16.16);
 *   domain  any (every finite non-zero vector) or near_unit (its formula for
 *           FLT_MIN <= N.N < 3, its error growing with |1 - N.N|: inputs
 *           near unit length only, nrm/normalize.h);
 *   bound   the fixed-point bound (error/fixed_bounds.h: nrm_fx_bound_<bound>_), none for F32;
 *   source, cost, error: the registry's text (nrm/methods.h).
 * Its method is nlerp normalized by it, stated against the nlerp model.
 *
 * A span row (every span kind but nlerp, which the normalizers' rows give),
 * X(ID, token, name, kernel, fixed_kernel, formats, model, bound, accumulates, source, cost, error):
 *   ID      NRM_SPAN_<ID> in nrm_span_kind;
 *   kernel  the float kernel, nrm_span_<kernel>_() (span/span_internal.h);
 *   fixed_kernel  nrm_fx_span_<fixed_kernel>_() (fixed/fixed_span_internal.h), none for F32;
 *   model   the exact model its error is stated against (NRM_MODEL_<model>, nrm/reference.h);
 *   accumulates  1 where rounding grows along the span.
 *
 * Adding a float normalizer (docs/architecture.md says the same):
 *   1. its row in NRM_NORMALIZER_LIST, below (lib/nrm/method_list.h);
 *   2. nrm_normalize_<token>() in lib/nrm/normalize.h;
 *   3. v_norm_<token>() in lib/normalize/normalize_vector.h;
 *   4. `make calibrate`, which writes its error-table row (lib/error/error_table.c).
 * With formats ALL, also nrm_fx_norm_<token>_() in lib/fixed/fixed_normalize.c
 * and a bound.  A missing kernel is a compile error naming it
 * (tests/build/check_add_method.sh proves the list is complete). */
#ifndef NRM_METHOD_LIST_H
#define NRM_METHOD_LIST_H

#define NRM_NORMALIZER_LIST(X)                                                                                         \
    X(CLASSICAL, classical, "classical", ALL, any, rounded, "nlerp (Phong 1975), 1/sqrt(d) then 3 multiplies",         \
      "lerp + 1 sqrt, 1 div, 3 mul", "within 2 ulp of exact nlerp to psi ~110 deg")                                    \
    X(CLASSICAL_3DIV, classical_3div, "classical-3div", F32, any, none,                                                \
      "nlerp, the seed paper's count (eq. 2): sqrt, 3 divides", "lerp + 1 sqrt, 3 div",                                \
      "within 2 ulp of exact nlerp to psi ~110 deg")                                                                   \
    X(ROBUST, robust, "robust", ALL, any, rounded, "nlerp, double-width N.N (no overflow or underflow)",               \
      "lerp + double sqrt, 3 div", "within 1 ulp per component, any input")                                            \
    X(NEWTON, newton, "newton", ALL, near_unit, newton1,                                                               \
      "nlerp, seed eq. (4) corrected: N(3-N.N)/2 (Barrera et al. 2006)", "lerp + 5 mul, 3 add",                        \
      "length error ~3/8 (1-d)^2, d = N.N: 0.85% at the midpoint of a 45 deg span")                                    \
    X(NEWTON2, newton2, "newton-2", ALL, near_unit, newton2, "nlerp, 2 Newton steps for 1/sqrt(d) from 1 (eq. 4 twice)", \
      "lerp + 9 mul, 4 add", "length error ~27/128 (1-d)^4: 1.1e-4 at the midpoint of a 45 deg span")                  \
    X(NEWTON3, newton3, "newton-3", ALL, near_unit, newton3, "nlerp, 3 Newton steps for 1/sqrt(d) from 1",             \
      "lerp + 13 mul, 5 add", "length error ~(3/2)^7 ((1-d)/2)^8: 1.7e-8 at the midpoint of a 45 deg span, then rounding")              \
    X(TAYLOR, taylor, "taylor", ALL, near_unit, taylor, "nlerp, seed eq. (5): 3-term Taylor series of 1/sqrt (Lyon 1993)", \
      "lerp + 6 mul, 4 add", "length error ~5/16 |1-d|^3, d = N.N: 0.1% at the midpoint of a 45 deg span")            \
    X(FASTINV, fastinv, "fastinv", F32, any, none, "nlerp, 0x5f3759df + 1 Newton step (Lomont 2003)",                  \
      "lerp + int sub, 7 mul", "relative length error <= 1.76e-3, direction exact")                                    \
    X(FASTINV_WM, fastinv_wm, "fastinv-wm", F32, any, none, "nlerp, Walczyk, Moroz & Cieslinski 2019 InvSqrt1",        \
      "lerp + int sub, 7 mul", "relative length error <= 6.6e-4, direction exact")                                     \
    X(RSQRT, rsqrt, "rsqrt", F32, any, none, "nlerp, SIMD rsqrt estimate + 1 Newton step (portable: 3 steps)",         \
      "lerp + rsqrt, 7 mul", "relative length error <= 6e-7, direction exact")

#define NRM_SPAN_LIST(X)                                                                                               \
    X(SLERP, slerp, "slerp", slerp, none, F32, SLERP, none, 0, "seed eq. (6), direct (Hast 2004)",                     \
      "2 sinf, 8 mul, 3 add", "slerp model; accurate until psi nears 180 deg, where the weights blow up")              \
    X(DICHOTOMY, dichotomy, "dichotomy", dichotomy, dichotomy, ALL, DYADIC, dichotomy, 0,                              \
      "seed eq. (7), exact shared denominators", "3 add, 3 mul", "dyadic-slerp model; a few ulp per bisection level")  \
    X(DICHOTOMY_CHEB1, dichotomy_cheb1, "dichotomy-cheb1", dichotomy, dichotomy, ALL, DYADIC, dichotomy, 0,            \
      "seed eqs. (7), (8); our minimax degree 1 on z in [sqrt2, 2]", "3 add, 3 mul",                                   \
      "length error up to 1.2e-3 per level, compounding")                                                              \
    X(DICHOTOMY_CHEB2, dichotomy_cheb2, "dichotomy-cheb2", dichotomy, dichotomy, ALL, DYADIC, dichotomy, 0,            \
      "seed eqs. (7), (9); our minimax degree 2 on z in [sqrt2, 2]", "3 add, 3 mul",                                   \
      "length error up to 3.9e-5 per level, compounding")                                                              \
    X(DICHOTOMY_PAPER, dichotomy_paper, "dichotomy-paper", dichotomy, dichotomy, ALL, DYADIC, dichotomy, 0,            \
      "seed eqs. (7), (9) with the printed coefficients", "3 add, 3 mul",                                              \
      "length error up to 2.0e-3 per level (not the 0.004% claimed)")                                                  \
    X(QUADRATIC, quadratic, "quadratic", lanes, quadratic, ALL, PARABOLA, forward_differences, 1,                      \
      "seed eqs. (10), (11) by forward differences", "6 add",                                                          \
      "parabola model: length error ~ psi^4/512; rounding grows along the span")                                       \
    X(QUADRATIC_HORNER, quadratic_horner, "quadratic-horner", quadratic_horner, quadratic, ALL, PARABOLA, rounded, 0,  \
      "seed eqs. (10), (11), Horner per pixel", "6 mul, 6 add",                                                        \
      "parabola model: length error ~ psi^4/512; a few ulp of rounding")                                               \
    X(ANGULAR, angular, "angular", angular, angular, ALL, SLERP, rounded, 0, "seed eq. (12), direct sinf/cosf",        \
      "sinf, cosf, 6 mul, 3 add", "slerp model; a few ulp at every psi")                                               \
    X(ANGULAR_RECURRENCE, angular_recurrence, "angular-recurrence", lanes, angular_recurrence, ALL, SLERP, recurrence, \
      1, "seed eq. (13) as printed", "3 mul, 3 add",                                                                   \
      "slerp model; error grows like M^2: unusable beyond a few hundred pixels")                                       \
    X(ANGULAR_STABLE, angular_stable, "angular-stable", angular_stable, angular_stable, ALL, SLERP, re_anchored, 0,    \
      "seed eq. (13) in Reinsch's form, re-anchored every 256 pixels", "6 add, 3 mul",                                 \
      "slerp model; bounded error at every psi and span length")

#endif
