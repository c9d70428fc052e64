/* nrm/methods.h - the registry of methods by name: what the command line,
 * the benchmarks and the error model enumerate.
 *
 * A normalizer's name ("classical", "newton", ...) used as a span method
 * means nlerp normalized by it; "nlerp" alone is nlerp with classical. */
#ifndef NRM_METHODS_H
#define NRM_METHODS_H

#include <stddef.h>
#include "nrm/span.h"

typedef struct nrm_method_info {
    const char *name;   /* stable, used on the command line */
    nrm_method method;
    const char *source; /* the seed paper's equation or a named reference */
    const char *cost;   /* per pixel, after the per-span setup */
    const char *error;  /* one line on how its error behaves */
} nrm_method_info;

/* The number of methods, and the i-th (NULL past the end), in a fixed order. */
size_t nrm_method_count(void);
const nrm_method_info *nrm_method_at(size_t i);
/* Index of m in the registry, or -1. */
int nrm_method_index(nrm_method m);
/* By name (including the alias "nlerp"); NRM_E_UNKNOWN if there is none. */
nrm_status nrm_method_parse(const char *name, nrm_method *out);
/* The registry name of m; NULL if m is not a registered method. */
const char *nrm_method_name(nrm_method m);

#endif
