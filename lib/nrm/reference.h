/* nrm/reference.h - the exact models, in double precision: the oracles that
 * every method's error is measured against, written independently of the
 * float kernels.  Endpoints are taken exactly (float -> double) and
 * normalized in double.  Degenerate pairs follow nrm/span.h's rules. */
#ifndef NRM_REFERENCE_H
#define NRM_REFERENCE_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/span.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nrm_dvec3 { double x, y, z; } nrm_dvec3;

typedef enum nrm_model {
    NRM_MODEL_NLERP,    /* normalize((1-t)a + t b) */
    NRM_MODEL_SLERP,    /* rotation by t psi in the plane of a, b */
    NRM_MODEL_DYADIC,   /* slerp at the dyadic fraction bisection gives pixel i */
    NRM_MODEL_PARABOLA, /* the parabola through a, the arc midpoint, b (unnormalized) */
    NRM_MODEL_COUNT
} nrm_model;

/* The model a method approximates. */
nrm_model nrm_method_model(nrm_method m);
/* "nlerp", "slerp", "dyadic-slerp", "parabola"; NULL if unknown. */
const char *nrm_model_name(nrm_model md);

/* Pixel i of an M-pixel span (i < M, 1 <= M) under model md, in double. */
nrm_dvec3 nrm_ref_pixel(nrm_model md, nrm_vec3 na, nrm_vec3 nb, size_t i, size_t M);

/* The dyadic fraction recursive bisection assigns to pixel i of M (= i/(M-1)
 * when M-1 is a power of two). */
double nrm_dyadic_fraction(size_t i, size_t M);

/* Angle between two non-zero vectors, radians, accurate for all angles
 * (Kahan's 2 atan2(|u/|u| - v/|v||, |u/|u| + v/|v||)); pi if either is zero. */
double nrm_dangle(nrm_dvec3 u, nrm_dvec3 v);
double nrm_dlen(nrm_dvec3 u);

/* Test and benchmark inputs: a random unit pair (float) psi radians apart,
 * b = -a exactly for psi >= pi and b = a for psi <= 0.  rng is splitmix64 state. */
void nrm_ref_pair(double psi, uint64_t *rng, nrm_vec3 *na, nrm_vec3 *nb);
/* Uniform in [0, 1) from splitmix64 state *s. */
double nrm_rand01(uint64_t *s);
/* The angle between two float vectors, computed in double. */
double nrm_pair_angle(nrm_vec3 na, nrm_vec3 nb);

/* Worst errors of a float span against the exact models. */
typedef struct nrm_span_error {
    double length;      /* max | |N_i| - 1 | */
    double angle_model; /* max angle to the method's own exact model, radians */
    double angle_nlerp; /* max angle to nlerp, radians */
} nrm_span_error;

/* Measure a span x, y, z already computed by method m (any format, converted
 * to float) from the endpoints na, nb. */
void nrm_span_measure_output(nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, const float *x, const float *y,
                             const float *z, nrm_span_error *out);

/* Run method m on (na, nb, M) and measure it.  NRM_E_NOMEM, or nrm_span()'s errors. */
nrm_status nrm_span_measure(nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, nrm_span_error *out);

#ifdef __cplusplus
}
#endif

#endif
