/* nrm/kernel.h - a kernel: a method in a number format, and the one call
 * that runs any of them on float endpoints.  The rasterizer, --method auto,
 * the benchmarks and the command line all compute spans through it. */
#ifndef NRM_KERNEL_H
#define NRM_KERNEL_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/fixed.h"
#include "nrm/span.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nrm_kernel {
    nrm_method method;
    nrm_format format; /* f32, or a fixed format the method runs in (nrm_format_supports()) */
} nrm_kernel;

/* A span of M pixels from na to nb with kernel k, outputs as float.  f32 is
 * nrm_span(); a fixed format quantizes the endpoints (nrm/fixed_convert.h:
 * rounded, saturated, NaN to 0), runs nrm_fx_span() into scratch (3M int32_t)
 * and converts back exactly.  Errors as nrm_span() / nrm_fx_span(): NRM_E_ARG
 * (M = 0 or too long, NULL outputs or scratch for a fixed format, a zero or
 * non-finite endpoint where the method refuses one), NRM_E_UNSUPPORTED (the
 * method does not run in the format); the outputs are then untouched. */
nrm_status nrm_span_any(nrm_kernel k, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z,
                        int32_t *scratch);

#ifdef __cplusplus
}
#endif

#endif
