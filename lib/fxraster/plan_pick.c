/* plan_pick.c - a span's kernel from --method auto's plan (nrm/fixed_raster.h:
 * the cells by highlight, length ratio, angle and length), and the pair's
 * rescale toward unit length that the plan and the kernels read. */
#include "fixed/fixed_internal.h"
#include "fxraster/fxraster_span.h"

NRM_FX_INLINE_ uint32_t sq30(const int32_t n[3]) /* |n|^2 in Q30 for Q28 n, |n| <= 1 */
{
    uint32_t s = 0;
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++) { int32_t q = n[k] >> 13; s += (uint32_t)(q * q); }
    return s;
}

/* One Newton step for 1/sqrt of the pair's mean square, s = (3 - m) / 2
 * (seed eq. (4) corrected), the same s for both ends. */
uint32_t nrm_fxr_pair_scale_(const int32_t na[3], const int32_t nb[3], uint32_t *sqa, uint32_t *sqb)
{
    *sqa = sq30(na);
    *sqb = sq30(nb);
    uint32_t m = (*sqa >> 1) + (*sqb >> 1) + (*sqa & *sqb & 1u), dm = (3u << 30) - m;
    return m <= 3u << 30 ? dm >> 1 : dm >> 1 | 1u << 31; /* the 64-bit halves' low words */
}

NRM_FX_INLINE_ uint32_t dist1(uint32_t l) { return l > (1u << 30) ? l - (1u << 30) : (1u << 30) - l; }

/* The highlight bin (nrm/fixed_raster.h) of a span with Q28 ends na, nb
 * scaled by s15 (Q15), for D (Q30). */
static uint32_t highlight_bin(const nrm_fxr_plan *p, const nrm_fxr_shader_ *sh, const int32_t na[3],
                              const int32_t nb[3], uint32_t s15, uint32_t D)
{
    if (D > (1u << 29))
        return p->highlight_bins - 1;
    int32_t top = 0; /* max over lights and ends of N.H before the scale, Q28 */
    for (const nrm_fxr_light_term_ *t = sh->light, *end = t + sh->n; t < end; t++) {
        int32_t da = (na[0] >> 13) * t->h[0], db = (nb[0] >> 13) * t->h[0];
        da += (na[1] >> 13) * t->h[1];
        db += (nb[1] >> 13) * t->h[1];
        da += (na[2] >> 13) * t->h[2];
        db += (nb[2] >> 13) * t->h[2];
        top = da > top ? da : top;
        top = db > top ? db : top;
    }
    uint32_t q = (((uint32_t)top >> 13) * s15) >> 15;        /* Q15 */
    uint32_t bound = q + ((q * (D >> 15)) >> 15) + 2;        /* rounded up past the truncations */
    uint32_t hb = 0, n = p->highlight_bins - 1;
    while (hb < n && bound > p->h_upper[hb])
        hb++;
    return hb;
}

/* v s^2 for a Q30 v below 2^31 and the scale s in Q15 (s15 < 1.5 2^15): Q30, by two rounded steps. */
static uint32_t scaled_sq(uint32_t v, uint32_t s15)
{
    return (((((v + (1u << 14)) >> 15) * s15 + (1u << 14)) >> 15) * s15);
}

/* The plan's cell for the span of M pixels with Q28 ends na, nb, |n|^2 in
 * Q30 sqa, sqb (sq30()), scaled by s (Q30) toward unit length.  D from
 * |a|^2 = s^2 sqa and |a - b|^2 / 4 = s^2 |(na - nb) / 2|^2: sq30()'s
 * truncations move |a|^2 by under 1.1e-4, the scale's roundings by under
 * 0.8e-4, within the plan's margin (cli/fixed/target_plan.c). */
nrm_fxr_kernel nrm_fxr_plan_pick_(const nrm_fxr_plan *p, const nrm_fxr_shader_ *sh, const int32_t na[3],
                                const int32_t nb[3], uint32_t sqa, uint32_t sqb, uint32_t s, uint32_t M, int halves)
{
    /* each bin as soon as its inputs are: la and lb, then D, die early (the M0's eight low registers) */
    uint32_t s15 = s >> 15, la = scaled_sq(sqa, s15), lb = scaled_sq(sqb, s15), half = 0;
    uint32_t gap = la > lb ? la - lb : lb - la, big = la > lb ? la : lb;
    uint32_t t = gap <= (1u << 19) ? 0 : gap <= 429496729u && gap * 10 <= big ? 1 : 2; /* gap <= big / 10: no divide, no 64 bits */
    uint32_t ea = dist1(la), eb = dist1(lb), e = ea > eb ? ea : eb;
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++) {
        int32_t d = (na[k] - nb[k] + (1 << 13)) >> 14; /* (a - b) / 2 before the scale, Q15 */
        half += (uint32_t)(d * d);
    }
    uint32_t D = half >= (1u << 30) ? UINT32_MAX : e + scaled_sq(half, s15); /* beyond 90 deg: the last bin */
    if (D < e)
        D = UINT32_MAX;
    uint32_t hb = p->highlight_bins < 2 || !sh->pow ? 0 : highlight_bin(p, sh, na, nb, s15, D);
    uint32_t i = 0, n = p->psi_bins;
    if (halves) { /* ascending and n <= 31: the count of edges below D, as the search below */
        i = n > 15 && D > p->d_upper[15] ? 16 : 0;
        i += i + 7 < n && D > p->d_upper[i + 7] ? 8 : 0;
        i += i + 3 < n && D > p->d_upper[i + 3] ? 4 : 0;
        i += i + 1 < n && D > p->d_upper[i + 1] ? 2 : 0;
        i += i < n && D > p->d_upper[i];
    } else {
        while (i < n && D > p->d_upper[i])
            i++;
    }
    uint32_t j = 0; /* the least j with M <= 2^(j+1): (M - 1) >> (j + 1) = 0 */
    for (uint32_t m = (M - 1) >> 1, L = p->length_bins - 1; m && j < L; m >>= 1)
        j++;
    return p->cell[((hb * NRM_FXR_PLAN_RATIOS + t) * (n + 1) + i) * p->length_bins + j];
}

/* Whether the angle bin's search may go by halves (nrm_fxr_plan_pick_()): d_upper
 * ascends, as nrm/fixed_raster.h has it, and psi_bins <= 31. */
int nrm_fxr_plan_halves_(const nrm_fxr_plan *p)
{
    int d = p->psi_bins <= 31;
    for (uint32_t i = 1; d && i < p->psi_bins; i++)
        d = p->d_upper[i - 1] <= p->d_upper[i];
    return d;
}

int nrm_fxr_plan_kernel(const nrm_fxr_plan *p, nrm_fxr_kernel *k)
{
    return p && k && p->cell && p->psi_bins && p->length_bins && p->highlight_bins && nrm_fxr_plan_single_(p, k);
}
