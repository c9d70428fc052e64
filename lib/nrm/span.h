/* nrm/span.h - span interpolators: M normals between two endpoint normals.
 *
 * A span of M pixels has t_i = i/(M-1), i = 0..M-1, endpoints included;
 * M = 1 writes Na alone.  Output is structure-of-arrays (x[], y[], z[]).
 * Each method approximates one exact *model* (nrm/reference.h):
 *   nlerp                  normalize((1-t)Na + t Nb)        Phong's model
 *   slerp, angular*        rotation by t*psi in the plane of Na, Nb   (seed 6, 12, 13)
 *   dichotomy*             slerp at the dyadic fraction that recursive
 *                          bisection assigns to each pixel (seed 7); equals
 *                          slerp when M-1 is a power of two
 *   quadratic*             the parabola through Na, the arc midpoint, Nb (seed 10, 11)
 * None of the slerp-type models equals nlerp, even in exact arithmetic.
 *
 * Endpoints: nlerp takes any finite endpoints (so that edge-interpolated,
 * unnormalized normals give GL's smooth shading; where no component reaches
 * 2^-101 both are first scaled by 2^37, exactly, so that their lerp keeps its
 * bits).  The other methods first
 * normalize both endpoints with nrm_normalize_robust().  Degenerate pairs:
 *   identical (Na = Nb)      every pixel is Na: exactly Na normalized, in
 *                            every format, for every method but nlerp; nlerp
 *                            normalizes its lerp, within 1e-6 rad of Na;
 *   antiparallel (Na+Nb = 0) the plane of rotation is taken through the fixed
 *                            perpendicular nrm_perpendicular(Na); every
 *                            slerp-type method gives a finite path from Na
 *                            to Nb, unit where the method is unit by design
 *                            (the parabola's length is off by up to 0.134,
 *                            the paper's dichotomy's by 0.011; in q2.13 the
 *                            angular recurrence's accumulated error can
 *                            saturate its components).  nlerp's lerp goes through
 *                            the zero vector (its normalizer returns it as
 *                            zero at t = 1/2) and is short near it, |1 - 2t|:
 *                            each normalizer keeps its own error there, which
 *                            for the near-unit ones (newton, taylor; see
 *                            nrm/normalize.h) is large: newton's length is
 *                            0.6875 at t = 1/4.  In a fixed format the short
 *                            lerp also keeps few bits, so near t = 1/2 its
 *                            direction is a few LSB's (tens of degrees);
 *   nearly antiparallel      the plane comes from Nb's part orthogonal to Na,
 *                            which the endpoints' own rounding tilts by up to
 *                            2u/sin psi (u = 2^-24; nrm/error_model.h): every
 *                            slerp-type method stays finite and, where it is
 *                            unit by design, unit (slerp rotates beyond
 *                            120 deg; dichotomy takes its midpoint from the
 *                            plane once |Na + Nb| < 2^-4).
 * Errors: NRM_E_ARG for M = 0 or M > NRM_SPAN_MAX, NULL outputs, a non-finite
 * endpoint, or a zero endpoint for a method other than nlerp; the outputs are
 * then untouched. */
#ifndef NRM_SPAN_H
#define NRM_SPAN_H

#include <stddef.h>
#include "nrm/normalize.h"
#include "nrm/simd.h"
#include "nrm/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NRM_SPAN_MAX ((size_t)1 << 20)

/* Pixels between exact re-anchorings in angular-stable: with the offset form
 * (lib/span/span_angular_stable.c) 256 keeps the error at angular's up to M = 16384. */
#define NRM_ANGULAR_ANCHOR 256

/* Interpolate a span of M pixels from na to nb with method m (see above). */
nrm_status nrm_span(nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z);

/* The same on SIMD path p (nrm/simd.h): nlerp with the classical or rsqrt
 * normalizer runs fused (lerp and normalization in registers), quadratic and
 * angular-recurrence run lane-parallel (W = 16 interleaved recurrences);
 * every other method, and NRM_SIMD_PORTABLE, run the portable C twins.
 * NRM_E_UNSUPPORTED if this CPU lacks p.  nrm_span() is nrm_span_on() with
 * nrm_simd_best(). */
nrm_status nrm_span_on(nrm_simd p, nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z);

/* The fixed unit perpendicular used for antiparallel endpoints: n x e, where e
 * is the axis of n's smallest-magnitude component (the first on ties), normalized.
 * n must be unit; the result is exactly orthogonal to within 1 ulp.  A zero n
 * gives zero, a NaN or infinite component NaN; a tiny one still a unit
 * vector. */
nrm_vec3 nrm_perpendicular(nrm_vec3 n);

#ifdef __cplusplus
}
#endif

#endif
