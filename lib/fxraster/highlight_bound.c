/* highlight_bound.c - where no pixel of a triangle, or of a span, can take
 * the specular term (highlight_bound.h): its normals' cone about the
 * triangle's half vector, against the first nonzero step of the material's
 * pow table. */
#include "fxraster/highlight_bound.h"

/* 1.21 in Q26: ends within 1.1, where taylor's y = 1 - e/2 + 3e^2/8 (e =
 * |n|^2 - 1) makes y |n| at most 1.0027 (below 1 for |n| <= 1), within
 * 1 + 2^-8. */
#define TAYLOR_LEN2 81201725

int nrm_fxr_culls_(nrm_fxr_kernel k)
{
    if (k.span == NRM_SPAN_NLERP && k.norm == NRM_TAYLOR && k.format == NRM_FORMAT_Q2_13)
        return 2;
    nrm_normalizer n = (nrm_normalizer)k.norm;
    return k.span == NRM_SPAN_NLERP &&
           (n == NRM_CLASSICAL || n == NRM_ROBUST || n == NRM_NEWTON || n == NRM_NEWTON2 || n == NRM_NEWTON3);
}

/* An upper bound of |v| (Q12 components, each below 2^15): the largest
 * plus half the others (|v|^2 <= (a + (b + c) / 2)^2 for a >= b, c >= 0). */
static uint32_t length_above(int32_t x, int32_t y, int32_t z)
{
    uint32_t a = nrm_fx_mag32_(x), b = nrm_fx_mag32_(y), c = nrm_fx_mag32_(z), m = a > b ? a : b;
    m = c > m ? c : m;
    return m + ((a + b + c - m + 1) >> 1);
}

/* After the cone of normals (Shirman and Abi-Ezzi 1993, "The cone of
 * normals technique for fast processing of curved patches"):
 * - a pixel's world point P, a convex combination of the vertices p_i,
 *   lies within r = max_i |p_i - c| of their centre c, of d = |E - c| from
 *   the eye E, so V turns from V_c = unit(E - c) by theta, sin theta <= r /
 *   d, and H = unit(L + V) from H_c = unit(L + V_c) by phi, sin phi <=
 *   |V - V_c| / q <= theta / q for q = |L + V_c|; below 1/2, asin y <=
 *   1.05 y, so |H - H_c| <= phi <= g = 9/8 (r / d) / q, and n.H <= n.H_c +
 *   g for a unit n;
 * - a pixel's power is 0 where its normal's length times n.H, plus 2^-8,
 *   is below pow_zero / 2^16 (nrm_fxr_pow_zero_; 2^-8 holds the unit
 *   vectors' roundings), so x = (pow_zero / 2^16 - 2^-8) / (1 + 2^-10) - g,
 *   or / (1 + 2^-8) for lengths 2, whose spans must then have ends within
 *   1.1 (hl->len2);
 * - the pixel's n is sum b_i N_i (b_i >= 0, unit N_i), so n.H_c / |n| <=
 *   max_i N_i.H_c / c0 with c0 = min_i N_i.N_0 <= |n|: the whole triangle
 *   where that is below x (for lengths 2, whose ends may reach 1.25 there,
 *   x with 16/17 in place of the division: taylor's y |n| <= 1.047). */
int nrm_fxr_tri_highlight_(const int16_t eye[3], const nrm_fxr_vertex *const v[3], const int32_t l[3],
                           uint32_t pow_zero, int lengths, nrm_fxr_hbound_ *hl)
{
    hl->x = 0;
    int32_t c[3], e[3], vt[3], lv[3];
    for (int j = 0; j < 3; j++) { /* the centre, rounded: within 1 of (p_0 + p_1 + p_2) / 3 */
        c[j] = ((v[0]->p[j] + v[1]->p[j] + v[2]->p[j]) * 21845 + 32768) >> 16;
        e[j] = eye[j] - c[j];
    }
    nrm_fx_unit13_near_(e[0], e[1], e[2], vt);
    int32_t d = (e[0] * vt[0] + e[1] * vt[1] + e[2] * vt[2]) >> 13; /* |e|, Q12: |e_j| < 2^16 */
    uint32_t r = 0;
    for (int i = 0; i < 3; i++) {
        const int16_t *p = v[i]->p;
        uint32_t ri = length_above(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
        r = ri > r ? ri : r;
    }
    r += 3; /* c's and P's roundings (Q12) */
    if (d <= 0 || 2 * r >= (uint32_t)d)
        return 0;
    for (int j = 0; j < 3; j++)
        lv[j] = l[j] + vt[j];
    nrm_fx_unit13_near_(lv[0], lv[1], lv[2], hl->h);
    int32_t q = (lv[0] * hl->h[0] + lv[1] * hl->h[1] + lv[2] * hl->h[2]) >> 13; /* |L + V_c|, Q13 */
    if (q < 1 << 12)
        return 0;
    uint32_t dq = ((uint32_t)d * (uint32_t)q) >> 13; /* d q, Q12 (down: g up); d < 2^17, so below 2^31 */
    uint32_t g = (((r << 16) / dq) * 9 + 7) >> 3;    /* Q16, up; r << 16 < 2^32 */
    if (g >= 1u << 15)
        return 0;
    int32_t z = (int32_t)pow_zero - 256;
    hl->x = z - (z >> (lengths == 2 ? 8 : 10)) - (int32_t)g;
    hl->len2 = lengths == 2 ? TAYLOR_LEN2 : INT32_MAX;
    const int16_t *n0 = v[0]->n;
    int32_t m = INT32_MIN, c0 = INT32_MAX;
    for (int i = 0; i < 3; i++) {
        const int16_t *n = v[i]->n;
        int32_t nh = n[0] * hl->h[0] + n[1] * hl->h[1] + n[2] * hl->h[2], nn = n[0] * n0[0] + n[1] * n0[1] + n[2] * n0[2];
        m = nh > m ? nh : m;    /* Q27 */
        c0 = nn < c0 ? nn : c0; /* Q28 */
    }
    int32_t xt = lengths == 2 ? z * 16 / 17 - (int32_t)g : hl->x; /* the whole triangle's: taylor's ends within 1.25 */
    if (c0 < 1 << 27 || xt <= 0)
        return 0;
    return m <= 0 || (uint32_t)m * 2 < (uint32_t)(xt >> 4) * (uint32_t)(c0 >> 12);
}
