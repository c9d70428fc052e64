/* methods.c - the method registry (nrm/methods.h): one row a method. */
#include <string.h>
#include "model/fixed_bounds.h"
#include "nrm/methods.h"

#define NL(n) {NRM_SPAN_NLERP, n}
#define SP(s) {s, NRM_CLASSICAL}
#define F32 NRM_FORMAT_BIT(NRM_FORMAT_F32)
#define ALL (F32 | NRM_FORMAT_BIT(NRM_FORMAT_Q2_13) | NRM_FORMAT_BIT(NRM_FORMAT_Q16_16))

static const nrm_method_info registry[] = {
    {"classical", NL(NRM_CLASSICAL), "nlerp (Phong 1975), 1/sqrt(d) then 3 multiplies",
     "lerp + 1 sqrt, 1 div, 3 mul", "within 2 ulp of exact nlerp",
     NRM_MODEL_NLERP, ALL, nrm_fx_bound_rounded_, 0},
    {"classical-3div", NL(NRM_CLASSICAL_3DIV), "nlerp, the seed paper's count (eq. 2): sqrt, 3 divides",
     "lerp + 1 sqrt, 3 div", "within 2 ulp of exact nlerp",
     NRM_MODEL_NLERP, F32, NULL, 0},
    {"robust", NL(NRM_ROBUST), "nlerp, double-width N.N (no overflow or underflow)",
     "lerp + double sqrt, 3 div", "within 1 ulp per component, any input",
     NRM_MODEL_NLERP, ALL, nrm_fx_bound_rounded_, 0},
    {"newton", NL(NRM_NEWTON), "nlerp, seed eq. (4) corrected: N(3-N.N)/2 (Barrera et al. 2006)",
     "lerp + 5 mul, 3 add", "length error ~3/8 (1-d)^2, d = N.N: 0.85% at the midpoint of a 45 deg span",
     NRM_MODEL_NLERP, ALL, nrm_fx_bound_near_unit_, 0},
    {"taylor", NL(NRM_TAYLOR), "nlerp, seed eq. (5): 3-term Taylor series of 1/sqrt (Lyon 1993)",
     "lerp + 6 mul, 4 add", "length error ~5/16 |1-d|^3, d = N.N: 0.1% at the midpoint of a 45 deg span",
     NRM_MODEL_NLERP, ALL, nrm_fx_bound_near_unit_, 0},
    {"fastinv", NL(NRM_FASTINV), "nlerp, 0x5f3759df + 1 Newton step (Lomont 2003)",
     "lerp + int sub, 7 mul", "relative length error <= 1.76e-3, direction exact",
     NRM_MODEL_NLERP, F32, NULL, 0},
    {"fastinv-wm", NL(NRM_FASTINV_WM), "nlerp, Walczyk, Moroz & Cieslinski 2019 InvSqrt1",
     "lerp + int sub, 7 mul", "relative length error <= 6.6e-4, direction exact",
     NRM_MODEL_NLERP, F32, NULL, 0},
    {"rsqrt", NL(NRM_RSQRT), "nlerp, SIMD rsqrt estimate + 1 Newton step (portable: 3 steps)",
     "lerp + rsqrt, 7 mul", "relative length error <= 6e-7, direction exact",
     NRM_MODEL_NLERP, F32, NULL, 0},
    {"slerp", SP(NRM_SPAN_SLERP), "seed eq. (6), direct (Hast 2004)",
     "2 sinf, 8 mul, 3 add", "slerp model; accurate until psi nears 180 deg, where the weights blow up",
     NRM_MODEL_SLERP, F32, NULL, 0},
    {"dichotomy", SP(NRM_SPAN_DICHOTOMY), "seed eq. (7), exact shared denominators",
     "3 add, 3 mul", "dyadic-slerp model; a few ulp per bisection level",
     NRM_MODEL_DYADIC, ALL, nrm_fx_bound_dichotomy_, 0},
    {"dichotomy-cheb1", SP(NRM_SPAN_DICHOTOMY_CHEB1), "seed eqs. (7), (8); our minimax degree 1 on z in [sqrt2, 2]",
     "3 add, 3 mul", "length error up to 1.2e-3 per level, compounding",
     NRM_MODEL_DYADIC, ALL, nrm_fx_bound_dichotomy_, 0},
    {"dichotomy-cheb2", SP(NRM_SPAN_DICHOTOMY_CHEB2), "seed eqs. (7), (9); our minimax degree 2 on z in [sqrt2, 2]",
     "3 add, 3 mul", "length error up to 3.9e-5 per level, compounding",
     NRM_MODEL_DYADIC, ALL, nrm_fx_bound_dichotomy_, 0},
    {"dichotomy-paper", SP(NRM_SPAN_DICHOTOMY_PAPER), "seed eqs. (7), (9) with the printed coefficients",
     "3 add, 3 mul", "length error up to 2.0e-3 per level (not the 0.004% claimed)",
     NRM_MODEL_DYADIC, ALL, nrm_fx_bound_dichotomy_, 0},
    {"quadratic", SP(NRM_SPAN_QUADRATIC), "seed eqs. (10), (11) by forward differences",
     "6 add", "parabola model: length error ~ psi^4/1000; rounding grows along the span",
     NRM_MODEL_PARABOLA, ALL, nrm_fx_bound_forward_differences_, 1},
    {"quadratic-horner", SP(NRM_SPAN_QUADRATIC_HORNER), "seed eqs. (10), (11), Horner per pixel",
     "6 mul, 6 add", "parabola model: length error ~ psi^4/1000; a few ulp of rounding",
     NRM_MODEL_PARABOLA, ALL, nrm_fx_bound_rounded_, 0},
    {"angular", SP(NRM_SPAN_ANGULAR), "seed eq. (12), direct sinf/cosf",
     "sinf, cosf, 6 mul, 3 add", "slerp model; a few ulp at every psi",
     NRM_MODEL_SLERP, ALL, nrm_fx_bound_rounded_, 0},
    {"angular-recurrence", SP(NRM_SPAN_ANGULAR_RECURRENCE), "seed eq. (13) as printed",
     "3 mul, 3 add", "slerp model; error grows like M^2: unusable beyond a few hundred pixels",
     NRM_MODEL_SLERP, ALL, nrm_fx_bound_recurrence_, 1},
    {"angular-stable", SP(NRM_SPAN_ANGULAR_STABLE), "seed eq. (13) in Reinsch's form, re-anchored every 256 pixels",
     "6 add, 3 mul", "slerp model; bounded error at every psi and span length",
     NRM_MODEL_SLERP, ALL, nrm_fx_bound_re_anchored_, 0},
};

#define REGISTRY_N (sizeof registry / sizeof registry[0])

size_t nrm_method_count(void) { return REGISTRY_N; }

const nrm_method_info *nrm_method_at(size_t i) { return i < REGISTRY_N ? &registry[i] : NULL; }

int nrm_method_index(nrm_method m)
{
    for (size_t i = 0; i < REGISTRY_N; i++) {
        nrm_method r = registry[i].method;
        if (r.span == m.span && (m.span != NRM_SPAN_NLERP || r.norm == m.norm))
            return (int)i;
    }
    return -1;
}

const nrm_method_info *nrm_method_info_of(nrm_method m)
{
    int i = nrm_method_index(m);
    return i < 0 ? NULL : &registry[i];
}

nrm_status nrm_method_parse(const char *name, nrm_method *out)
{
    if (!name || !out)
        return NRM_E_ARG;
    if (strcmp(name, "nlerp") == 0)
        name = "classical";
    for (size_t i = 0; i < REGISTRY_N; i++)
        if (strcmp(name, registry[i].name) == 0) {
            *out = registry[i].method;
            return NRM_OK;
        }
    return NRM_E_UNKNOWN;
}

const char *nrm_method_name(nrm_method m)
{
    const nrm_method_info *r = nrm_method_info_of(m);
    return r ? r->name : NULL;
}

int nrm_format_supports(nrm_format f, nrm_method m)
{
    const nrm_method_info *r = nrm_method_info_of(m);
    return r && (unsigned)f < NRM_FORMAT_COUNT && (unsigned)m.norm < NRM_NORMALIZER_COUNT &&
           (r->formats & NRM_FORMAT_BIT(f)) != 0;
}

nrm_model nrm_method_model(nrm_method m)
{
    const nrm_method_info *r = nrm_method_info_of(m);
    return r ? r->model : NRM_MODEL_SLERP;
}
