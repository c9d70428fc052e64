/* testing.h - what the cmocka tests share: the cmocka includes, ulp
 * measurement, a check that prints the values it compares, and random floats. */
#ifndef NRM_TESTING_H
#define NRM_TESTING_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include "nrm/reference.h"

/* Distance in ulps of the float grid at `exact` between a float and an exact value. */
static inline double ulps_off(float got, double exact)
{
    double mag = fabs(exact) < FLT_MIN ? FLT_MIN : fabs(exact);
    int e;
    frexp(mag, &e);
    double ulp = ldexp(1.0, e - 24);
    if (ulp < 0x1.0p-149) ulp = 0x1.0p-149; /* the subnormal grid */
    return fabs((double)got - exact) / ulp;
}

/* Fail with both numbers shown when got > bound (NaN fails too). */
#define assert_le(got, bound, what)                                                     \
    do {                                                                                \
        double g_ = (got), b_ = (bound);                                                \
        if (!(g_ <= b_)) fail_msg("%s: %.6g exceeds %.6g", what, g_, b_);                 \
    } while (0)

/* A uniform float in [lo, hi) from the fixed-seed generator r. */
static inline float rand_range(uint64_t *r, float lo, float hi) { return lo + (hi - lo) * (float)nrm_rand01(r); }

/* A uniform random unit vector (rejection from the cube) from the fixed-seed generator r. */
static inline void rand_unit3(uint64_t *r, double v[3])
{
    double n;
    do {
        for (int k = 0; k < 3; k++)
            v[k] = 2 * nrm_rand01(r) - 1;
        n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    } while (n < 0.1 || n > 1);
    for (int k = 0; k < 3; k++)
        v[k] /= n;
}

static inline int has_nan3(nrm_vec3 v) { return isnan(v.x) || isnan(v.y) || isnan(v.z); }
static inline double len3(nrm_vec3 v) { return sqrt((double)v.x * v.x + (double)v.y * v.y + (double)v.z * v.z); }

#endif
