/* span_lanes_portable.c - the scalar twin, plain C; see span_lanes_body.h. */
#include "span/span_internal.h"
#define NRM_LANES_ 16u
#define LANES_QUADRATIC quadratic_lanes_
#define LANES_RECURRENCE recurrence_lanes_
#define LANES_ENTRY nrm_span_lanes_portable_
#include "span/lanes/span_lanes_body.h"
