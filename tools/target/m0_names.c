/* m0_names.c - the methods' names on the target (m0_names.h). */
#include "m0_names.h"

const char *const m0_span_names[NRM_SPAN_KIND_COUNT] = {"nlerp", "slerp", "dichotomy", "dichotomy-cheb1", "dichotomy-cheb2",
                                                        "dichotomy-paper", "quadratic", "quadratic-horner", "angular",
                                                        "angular-recurrence", "angular-stable"};
const char *const m0_norm_names[NRM_NORMALIZER_COUNT] = {"classical", "classical-3div", "robust", "newton", "taylor",
                                                         "fastinv", "fastinv-wm", "rsqrt"};

const char *m0_method_name(nrm_method m)
{
    return m.span == NRM_SPAN_NLERP ? m0_norm_names[m.norm] : m0_span_names[m.span];
}
