/* fixed_format.c - the number formats: names, ranges, and which methods the
 * fixed-point core has kernels for (the registry states the same, by row). */
#include <stdint.h>
#include "nrm/fixed.h"

static const char *const names[NRM_FORMAT_COUNT] = {"f32", "q2.13", "q16.16"};

int nrm_format_frac_bits(nrm_format f) { return f == NRM_FORMAT_Q2_13 ? 13 : f == NRM_FORMAT_Q16_16 ? 16 : 0; }

const char *nrm_format_name(nrm_format f) { return (unsigned)f < NRM_FORMAT_COUNT ? names[f] : NULL; }

static int same(const char *a, const char *b) /* strcmp() == 0, without libc: this file runs freestanding */
{
    while (*a && *a == *b) { a++; b++; }
    return *a == *b;
}

nrm_status nrm_format_parse(const char *name, nrm_format *out)
{
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        if (name && same(name, names[f])) { *out = (nrm_format)f; return NRM_OK; }
    return NRM_E_UNKNOWN;
}

int32_t nrm_format_raw_min(nrm_format f) { return f == NRM_FORMAT_Q2_13 ? INT16_MIN : INT32_MIN; }
int32_t nrm_format_raw_max(nrm_format f) { return f == NRM_FORMAT_Q2_13 ? INT16_MAX : INT32_MAX; }

static int has_normalizer(nrm_normalizer n)
{
    switch (n) {
    case NRM_CLASSICAL: case NRM_ROBUST: case NRM_NEWTON: case NRM_TAYLOR: return 1;
    case NRM_CLASSICAL_3DIV: case NRM_FASTINV: case NRM_FASTINV_WM: case NRM_RSQRT: case NRM_NORMALIZER_COUNT: break;
    }
    return 0;
}

int nrm_fx_has_kernel_(nrm_method m)
{
    switch (m.span) {
    case NRM_SPAN_NLERP: return has_normalizer(m.norm);
    case NRM_SPAN_DICHOTOMY: case NRM_SPAN_DICHOTOMY_CHEB1: case NRM_SPAN_DICHOTOMY_CHEB2:
    case NRM_SPAN_DICHOTOMY_PAPER: case NRM_SPAN_QUADRATIC: case NRM_SPAN_QUADRATIC_HORNER:
    case NRM_SPAN_ANGULAR: case NRM_SPAN_ANGULAR_RECURRENCE: case NRM_SPAN_ANGULAR_STABLE:
        return (unsigned)m.norm < NRM_NORMALIZER_COUNT;
    case NRM_SPAN_SLERP: case NRM_SPAN_KIND_COUNT: break;
    }
    return 0;
}
