/* nrm/simd.h - run-time choice of SIMD path, and the batch normalizers.
 *
 * Batch functions take structure-of-arrays components (x[], y[], z[]) and
 * normalize n vectors in place.  The path is the best one the running CPU
 * has, detected once (thread-safe, never by how the library was built);
 * nrm_normalize_soa_on() runs a named path so that tests and benchmarks can
 * hold every path to the same bounds.  Every path follows nrm/normalize.h's
 * rules for zero, NaN, Inf and out-of-domain inputs, lane by lane. */
#ifndef NRM_SIMD_H
#define NRM_SIMD_H

#include <stddef.h>
#include "nrm/normalize.h"
#include "nrm/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nrm_simd {
    NRM_SIMD_PORTABLE, /* plain C, the twin every SIMD kernel must match */
    NRM_SIMD_SSE2,
    NRM_SIMD_AVX2,     /* AVX2 + FMA */
    NRM_SIMD_AVX512,   /* AVX-512F */
    NRM_SIMD_COUNT
} nrm_simd;

/* The widest path this CPU runs. */
nrm_simd nrm_simd_best(void);
/* Non-zero when this CPU runs path p. */
int nrm_simd_supported(nrm_simd p);
/* "portable", "sse2", "avx2", "avx512"; NULL for an unknown value. */
const char *nrm_simd_name(nrm_simd p);
/* Parse one of the names above; NRM_E_UNKNOWN otherwise, NRM_E_ARG for a
 * NULL argument. */
nrm_status nrm_simd_parse(const char *name, nrm_simd *out);

/* Normalize n vectors in place with method m on the best path.
 * classical and rsqrt have SSE2/AVX2/AVX-512 kernels; the others run the
 * portable loop.  Each vector as nrm_normalize() takes it, zero, NaN, Inf
 * and extreme lengths included (nrm/normalize.h).  n = 0 does nothing; NULL
 * arrays with n > 0, or an unknown m, are NRM_E_ARG. */
nrm_status nrm_normalize_soa(nrm_normalizer m, float *x, float *y, float *z, size_t n);
/* The same on path p: NRM_E_UNSUPPORTED if this CPU lacks p. */
nrm_status nrm_normalize_soa_on(nrm_simd p, nrm_normalizer m, float *x, float *y, float *z, size_t n);

/* The 1/sqrt(d) kernel of method m on path p alone: out[i] = the scale that
 * m's normalizer applies to a vector with N.N = d[i].  Defined for the
 * methods with a 1/sqrt kernel: NRM_CLASSICAL and NRM_RSQRT (portable, SSE2,
 * AVX2, AVX-512), NRM_FASTINV and NRM_FASTINV_WM (portable); others are
 * NRM_E_ARG.  Valid for d in [FLT_MIN, FLT_MAX], the domain on which the
 * normalizers use the kernel; outside it, out[i] is what the kernel's
 * arithmetic gives (for zero, NaN and Inf: Inf, NaN or 0 as IEEE rules give
 * for classical, unspecified for the others), as the normalizers never use it there.
 * `make verify` checks every kernel on every float of the domain. */
nrm_status nrm_rsqrt_soa_on(nrm_simd p, nrm_normalizer m, const float *d, float *out, size_t n);

#ifdef __cplusplus
}
#endif

#endif
