/* nrm/method_id.h - the identifiers of every method, float and fixed point,
 * from nrm/method_list.h; and their names without the registry, for the
 * fixed-point core and the firmware.  Free of floating-point code. */
#ifndef NRM_METHOD_ID_H
#define NRM_METHOD_ID_H

#include "nrm/method_list.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The normalizers and span kinds, in the order of nrm/method_list.h's rows. */
#define NRM_ENUM_NORMALIZER_(ID, ...) NRM_##ID,
typedef enum nrm_normalizer { NRM_NORMALIZER_LIST(NRM_ENUM_NORMALIZER_) NRM_NORMALIZER_COUNT } nrm_normalizer;
#undef NRM_ENUM_NORMALIZER_

/* NRM_SPAN_NLERP: lerp, then the chosen normalizer per pixel; the others are
 * NRM_SPAN_LIST's rows. */
#define NRM_ENUM_SPAN_(ID, ...) NRM_SPAN_##ID,
typedef enum nrm_span_kind { NRM_SPAN_NLERP, NRM_SPAN_LIST(NRM_ENUM_SPAN_) NRM_SPAN_KIND_COUNT } nrm_span_kind;
#undef NRM_ENUM_SPAN_

/* A method: the span kind, and for nlerp the per-pixel normalizer. */
typedef struct nrm_method {
    nrm_span_kind span;
    nrm_normalizer norm; /* used only when span == NRM_SPAN_NLERP, but every method must hold a
                          * normalizer here: one out of range makes the method unknown to the kernels
                          * (nrm_span(), nrm_fx_span(), nrm_format_supports()); the names ignore it */
} nrm_method;

/* The list's names: of a normalizer, of a span kind (nlerp's "nlerp"), and
 * of method m as the registry names it (nlerp by its normalizer's name);
 * NULL for an unknown value. */
const char *nrm_normalizer_name(nrm_normalizer n);
const char *nrm_span_kind_name(nrm_span_kind s);
const char *nrm_method_name(nrm_method m);

#ifdef __cplusplus
}
#endif

#endif
