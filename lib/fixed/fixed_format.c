/* fixed_format.c - the number formats: names, ranges, which methods run in each. */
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

static int fixed_normalizer(nrm_normalizer n)
{
    return n == NRM_CLASSICAL || n == NRM_ROBUST || n == NRM_NEWTON || n == NRM_TAYLOR;
}

int nrm_format_supports(nrm_format f, nrm_method m)
{
    if ((unsigned)f >= NRM_FORMAT_COUNT || (unsigned)m.span >= NRM_SPAN_KIND_COUNT ||
        (unsigned)m.norm >= NRM_NORMALIZER_COUNT)
        return 0;
    if (f == NRM_FORMAT_F32)
        return 1;
    if (m.span == NRM_SPAN_NLERP)
        return fixed_normalizer(m.norm);
    return m.span != NRM_SPAN_SLERP;
}
