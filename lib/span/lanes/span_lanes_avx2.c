/* span_lanes_avx2.c - built with -mavx2, called only where the CPU has AVX2; see span_lanes_body.h. */
#include "span/span_internal.h"
#if defined(__AVX2__)
#define NRM_LANES_ 16u
#define LANES_QUADRATIC quadratic_lanes_
#define LANES_RECURRENCE recurrence_lanes_
#define LANES_ENTRY nrm_span_lanes_avx2_
#include "span/lanes/span_lanes_body.h"
#else
int nrm_span_lanes_avx2_(nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{ (void)kind; (void)arc; (void)M; (void)x; (void)y; (void)z; return 0; }
#endif
