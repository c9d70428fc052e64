/* m0_names.h - the methods' names on the target (no registry there: it
 * holds floats), in nrm/method_id.h's order; the host's names are the same
 * (test_fixed_raster checks them against nrm_method_name()). */
#ifndef M0_NAMES_H
#define M0_NAMES_H

#include "nrm/method_id.h"

extern const char *const m0_span_names[NRM_SPAN_KIND_COUNT];
extern const char *const m0_norm_names[NRM_NORMALIZER_COUNT];

/* The name of method m as the registry spells it: an nlerp by its normalizer. */
const char *m0_method_name(nrm_method m);

#endif
