/* fixed_format.c - the number formats: names, ranges, and which methods the
 * fixed-point core has kernels for (nrm/method_list.h's formats column). */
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
    if (!name || !out)
        return NRM_E_ARG;
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        if (same(name, names[f])) { *out = (nrm_format)f; return NRM_OK; }
    return NRM_E_UNKNOWN;
}

int32_t nrm_format_raw_min(nrm_format f) { return f == NRM_FORMAT_Q2_13 ? INT16_MIN : INT32_MIN; }
int32_t nrm_format_raw_max(nrm_format f) { return f == NRM_FORMAT_Q2_13 ? INT16_MAX : INT32_MAX; }

/* Which methods the core has a kernel for: the list's rows whose formats are ALL. */
#define IN_FIXED_F32 0
#define IN_FIXED_ALL 1
#define NORMALIZER_IN_FIXED_(ID, token, name, formats, ...) IN_FIXED_##formats,
#define SPAN_IN_FIXED_(ID, token, name, kernel, fixed_kernel, formats, ...) IN_FIXED_##formats,
static const unsigned char normalizer_in_fixed[NRM_NORMALIZER_COUNT] = {NRM_NORMALIZER_LIST(NORMALIZER_IN_FIXED_)};
static const unsigned char span_in_fixed[NRM_SPAN_KIND_COUNT] = {1, NRM_SPAN_LIST(SPAN_IN_FIXED_)};

int nrm_fx_has_kernel_(nrm_method m)
{
    if ((unsigned)m.span >= NRM_SPAN_KIND_COUNT || (unsigned)m.norm >= NRM_NORMALIZER_COUNT)
        return 0;
    return m.span == NRM_SPAN_NLERP ? normalizer_in_fixed[m.norm] : span_in_fixed[m.span];
}
