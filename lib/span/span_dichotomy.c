/* span_dichotomy.c - seed eq. (7): recursive bisection of the angle.
 *
 * The pixel interval [lo, hi] is split at mid = lo + (hi-lo)/2 and
 * N(mid) = (N(lo) + N(hi)) / |N(lo) + N(hi)|.  Every interval at depth L spans
 * the angle psi/2^L, so all bisections at one depth share one denominator
 * 1/sqrt(2 + z_L), z_L = 2cos(psi/2^L), from z_{L+1} = sqrt(2 + z_L) (seed 7):
 * per pixel one vector add and one scale.  Depth 0 uses the arc midpoint
 * (a+b)/|a+b| directly, since 2 + 2cos(psi) cancels as psi -> pi.
 * Variants approximate 1/sqrt(2+z) by lib/span/dichotomy_coeffs.h's polynomials
 * on z >= NRM_CHEB_ZMIN, and z_{L+1} = (2 + z_L) r_L needs no sqrt.
 * Near antiparallel endpoints (|a + b| < 2^-4, psi > 176.4 deg) s = a + b
 * keeps mostly its endpoints' rounding (u/|s| of them), so s/|s| is no
 * longer equidistant from a and b and z_1 = |s| no longer the cosine the
 * shared denominators assume: the lengths came out up to 0.7 off.  There
 * the midpoint is taken from the plane, a cos(psi/2) + k sin(psi/2), and
 * z_1 = 2 cos(psi/2) (as angular's rotation: both within O(u) of the
 * geometry); at a = -b exactly, k itself (nrm/span.h's rule). */
#include "span/dichotomy_coeffs.h"
#include "span/span_internal.h"

#define NRM_DICHOTOMY_MAX_DEPTH 24

static float reciprocal(nrm_span_kind kind, float z)
{
    if (kind == NRM_SPAN_DICHOTOMY || z < NRM_CHEB_ZMIN)
        return 1.0f / sqrtf(2.0f + z);
    if (kind == NRM_SPAN_DICHOTOMY_CHEB1)
        return NRM_CHEB1_C0 + NRM_CHEB1_C1 * z;
    if (kind == NRM_SPAN_DICHOTOMY_CHEB2)
        return NRM_CHEB2_C0 + (NRM_CHEB2_C1 + NRM_CHEB2_C2 * z) * z;
    return NRM_PAPER2_C0 + (NRM_PAPER2_C1 + NRM_PAPER2_C2 * z) * z;
}

static void bisect(float *x, float *y, float *z, size_t lo, size_t hi, const float *r, int depth)
{
    while (hi - lo >= 2) {
        size_t mid = lo + (hi - lo) / 2;
        x[mid] = (x[lo] + x[hi]) * r[depth];
        y[mid] = (y[lo] + y[hi]) * r[depth];
        z[mid] = (z[lo] + z[hi]) * r[depth];
        bisect(x, y, z, lo, mid, r, depth + 1);
        lo = mid; /* the right half, without recursion */
        depth++;
    }
}

void nrm_span_dichotomy_(nrm_simd path, nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    (void)path;
    float r[NRM_DICHOTOMY_MAX_DEPTH + 1];
    float zl = arc->sum_len; /* z_1 = |a+b| = 2cos(psi/2) */
    nrm_vec3 mid = arc->mid;
    if (zl < 0x1p-4f && zl > 0.0f) {
        float c = cosf(0.5f * arc->psi), s = sinf(0.5f * arc->psi);
        mid = nrm_normalize_classical(nrm_v3_add(nrm_v3_scale(arc->a, c), nrm_v3_scale(arc->k, s)));
        zl = 2.0f * c;
    }
    int depth = 1; /* levels below the first that M - 1 intervals need */
    while (depth < NRM_DICHOTOMY_MAX_DEPTH && ((size_t)1 << depth) < M - 1)
        depth++;
    for (int L = 1; L <= depth; L++) {
        r[L] = reciprocal(kind, zl);
        zl = (2.0f + zl) * r[L];
    }
    nrm_put_(x, y, z, 0, arc->a);
    nrm_put_(x, y, z, M - 1, arc->b);
    if (M < 3)
        return;
    size_t m = (M - 1) / 2;
    nrm_put_(x, y, z, m, mid);
    bisect(x, y, z, 0, m, r, 1);
    bisect(x, y, z, m, M - 1, r, 1);
}
