/* highlight_bound.h - internal: where the integer pipeline's specular term
 * is 0 for a whole triangle or span, so that it skips V, H and the pow
 * there (fxraster.c), with every pixel as it would be: the bound of a
 * triangle's cone of normals about its half vector (highlight_bound.c). */
#ifndef NRM_FXR_HIGHLIGHT_BOUND_H
#define NRM_FXR_HIGHLIGHT_BOUND_H

#include "fixed/fixed_internal.h"
#include "nrm/fixed_raster.h"

/* A triangle's half vector h = H_t (Q13) and x (Q16): a pixel whose
 * normal n has n.H_t / |n| < x takes no specular term; x <= 0: none is
 * known to.  len2: the longest span ends (|n|^2, Q26) the bound holds for. */
typedef struct nrm_fxr_hbound_ { int32_t h[3], x, len2; } nrm_fxr_hbound_;

/* How long kernel k's normals may be, for the bound: 1 for at most 1 +
 * 2^-10 (nlerp by the exact normalizer or newton's steps, which approach
 * 1 / sqrt(s) from below: y (3 - s y^2) / 2 <= 1 / sqrt(s)), 2 for at most
 * 1 + 2^-8 where the span's ends are within 1.1 (taylor in dot-product
 * space), 0 where the bound does not hold (every other method: no
 * skipping). */
int nrm_fxr_culls_(nrm_fxr_kernel k);

/* The bound for the triangle of vertices v seen from eye (Q12) and lit by
 * one directional light l (unit, Q13), whose material's power is 0 below
 * N.H = pow_zero (Q16, nrm_fxr_pow_zero_), for normals of kind `lengths`
 * (nrm_fxr_culls_, 1 or 2) into *hl; 1 where no pixel of the triangle can
 * take a specular term.  hl->x is 0 for a triangle too large for its
 * distance (2 r >= d below) or whose normals spread over 60 degrees. */
int nrm_fxr_tri_highlight_(const int16_t eye[3], const nrm_fxr_vertex *const v[3], const int32_t l[3],
                           uint32_t pow_zero, int lengths, nrm_fxr_hbound_ *hl);

/* Whether no pixel of the span from A to B (format f, the ends within 1.5)
 * of hl's triangle can take a specular term (hl->x > 0), once a span.  In
 * q2.13 (q16.16 taken down to it), n = A + t (B - A) has n.H_t at most m =
 * max(A.H_t, B.H_t) and |n| at least n.U for U = unit(A + B), so at least
 * mn / sqrt(S) for mn = min(|A|^2, |B|^2) + A.B, S = |A + B|^2:
 * dark where m^2 S < x^2 mn^2, in Q13 pieces rounded toward the bound, and
 * where |n| >= 1/2 (so that the ends' roundings hold within 2^-8). */
NRM_FX_INLINE_ int nrm_fxr_span_dark_(const nrm_fxr_hbound_ *hl, nrm_format f, nrm_fx3 A, nrm_fx3 B)
{
    if (f != NRM_FORMAT_Q2_13) { /* q16.16 to q2.13, down: within 2^-13 a component */
        A = (nrm_fx3){A.x >> 3, A.y >> 3, A.z >> 3};
        B = (nrm_fx3){B.x >> 3, B.y >> 3, B.z >> 3};
    }
    int32_t ah = A.x * hl->h[0] + A.y * hl->h[1] + A.z * hl->h[2], bh = B.x * hl->h[0] + B.y * hl->h[1] + B.z * hl->h[2];
    int32_t m = ah > bh ? ah : bh; /* Q26 */
    int32_t aa = A.x * A.x + A.y * A.y + A.z * A.z, bb = B.x * B.x + B.y * B.y + B.z * B.z;
    if (aa > hl->len2 || bb > hl->len2)
        return 0;
    if (m <= 0) /* n.H_t <= 0 all along: n.H <= g */
        return 1;
    int32_t ab = A.x * B.x + A.y * B.y + A.z * B.z, mn = (aa < bb ? aa : bb) + ab;
    if (mn <= 0)
        return 0;
    uint32_t S = (uint32_t)aa + (uint32_t)bb + 2u * (uint32_t)ab; /* below 9 2^26 */
    uint32_t m13 = ((uint32_t)m >> 13) + 1, s13 = (S >> 13) + 1, n13 = (uint32_t)mn >> 13, x13 = (uint32_t)hl->x >> 3;
    uint32_t n2 = (n13 * n13) >> 13;
    return 4 * n2 >= s13 && (((m13 * m13) >> 13) + 1) * s13 < ((x13 * x13) >> 13) * n2;
}

#endif
