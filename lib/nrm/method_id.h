/* nrm/method_id.h - the identifiers of every method, float and fixed point.
 * Kept free of floating-point code so that the fixed-point headers can use it. */
#ifndef NRM_METHOD_ID_H
#define NRM_METHOD_ID_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nrm_normalizer {
    NRM_CLASSICAL,      /* 1 sqrt, 1 divide, 3 multiplies; domain FLT_MIN <= d <= FLT_MAX */
    NRM_CLASSICAL_3DIV, /* the paper's literal form: 1 sqrt, 3 divides; same domain */
    NRM_ROBUST,         /* any input; <= 1 ulp per component */
    NRM_NEWTON,         /* seed eq. (4) corrected: N(3 - N.N)/2; domain FLT_MIN <= d < 3 */
    NRM_TAYLOR,         /* seed eq. (5), Lyon's 3-term series; domain FLT_MIN <= d < 3 */
    NRM_FASTINV,        /* 0x5f3759df + 1 Newton step; domain FLT_MIN <= d <= FLT_MAX */
    NRM_FASTINV_WM,     /* Walczyk-Moroz improved constants; same domain */
    NRM_RSQRT,          /* hardware rsqrt estimate + 1 Newton step (portable twin: 3 steps) */
    NRM_NORMALIZER_COUNT
} nrm_normalizer;

typedef enum nrm_span_kind {
    NRM_SPAN_NLERP,              /* lerp, then the chosen normalizer per pixel */
    NRM_SPAN_SLERP,              /* seed (6), direct: 2 sinf per pixel */
    NRM_SPAN_DICHOTOMY,          /* seed (7), exact shared denominators */
    NRM_SPAN_DICHOTOMY_CHEB1,    /* seed (7)+(8), our degree-1 minimax denominators */
    NRM_SPAN_DICHOTOMY_CHEB2,    /* seed (7)+(9), our degree-2 minimax denominators */
    NRM_SPAN_DICHOTOMY_PAPER,    /* seed (7)+(9) with the paper's printed coefficients */
    NRM_SPAN_QUADRATIC,          /* seed (10)+(11) by forward differences */
    NRM_SPAN_QUADRATIC_HORNER,   /* the same parabola by Horner's rule per pixel */
    NRM_SPAN_ANGULAR,            /* seed (12), direct sinf/cosf per pixel */
    NRM_SPAN_ANGULAR_RECURRENCE, /* seed (13) exactly as printed */
    NRM_SPAN_ANGULAR_STABLE,     /* Reinsch's form of (13), re-anchored every NRM_ANGULAR_ANCHOR pixels */
    NRM_SPAN_KIND_COUNT
} nrm_span_kind;

/* A method: the span kind, and for nlerp the per-pixel normalizer. */
typedef struct nrm_method {
    nrm_span_kind span;
    nrm_normalizer norm; /* read only when span == NRM_SPAN_NLERP */
} nrm_method;

#ifdef __cplusplus
}
#endif

#endif
