/* shade_dots.c - Blinn-Phong on a q2.13 nlerp span in dot-product space
 * (Bishop and Weimer 1986, "Fast Phong Shading"), for one light.  With
 * N_i = A + (B - A) i / (M - 1) and y ~ 1 / |N_i|, normalize(N_i) . L is
 * (N_i . L) y: N.L and N.H step linearly along the span, |N|^2 by second
 * differences, and the normalizer works on the scalar s = |N|^2 alone:
 * newton's y = (3 - s) / 2 (seed eq. (4) corrected), then y (3 - s y^2) / 2
 * a further step, or taylor's y = 1 - e/2 + 3e^2/8, e = s - 1 (seed eq.
 * (5)).  These are the kernels' scales (fixed_normalize.c) in exact
 * arithmetic; here the dots are Q29, the scale Q15, every product 32-bit
 * (the M0's multiply).  The pixel sees no normal vector and no rounding to
 * q2.13, so its error is the method's and Q15's, not q2.13's. */
#include "fixed/fixed_internal.h"
#include "fxraster/fxraster_shade.h"

/* round(v r / 2^S) with v's sign, |v| < 2^31, mod 2^32 (nrm_fx_mul_rs_). */
NRM_FX_INLINE_ uint32_t scaled_by(int32_t v, uint32_t r, int S)
{
    uint32_t q = nrm_fx_mul_rs_(nrm_fx_mag32_(v), r, S);
    return v < 0 ? 0u - q : q;
}

#define DOT26(a, b) ((a).x * (b)[0] + (a).y * (b)[1] + (a).z * (b)[2])

/* With h = 1/den from r = floor(2^30 / den) (0 for M = 1, which takes no
 * step): l = 8 A.L, dl = round(8 (B - A).L h), likewise H; s = 8 |A|^2 and,
 * for D = B - A, s_(i+1) - s_i = 8 (2 A.D h + (2i + 1) |D|^2 h^2): ds =
 * 8 h (2 A.D + |D|^2 h), dds = 16 |D|^2 h^2.  Each value is within 2^31
 * (the true s below 2.25 2^29, so its differences too) but dds, which wraps
 * where den <= 2 and then counts at most once: s mod 2^32 is exact.  The
 * steps' roundings move s by at most i^2 / 2 units of 2^-29 at pixel i
 * (2.4e-5 at 160), the dots by i. */
static void dots_start(const nrm_fxr_shader_ *sh, nrm_fx3 A, nrm_fx3 B, int32_t M, nrm_fxr_dots_ *d)
{
    const nrm_fxr_light_term_ *t = &sh->light[0];
    uint32_t r = nrm_fx_recip30_[M - 1]; /* M <= NRM_FXR_SPAN_MAX */
    nrm_fx3 D = {B.x - A.x, B.y - A.y, B.z - A.z};
    int32_t al = DOT26(A, t->l), bl = DOT26(B, t->l), ah = 0, bh = 0; /* H only with a specular */
    if (sh->pow) {
        ah = DOT26(A, t->h);
        bh = DOT26(B, t->h);
    }
    d->l = (uint32_t)al * 8;
    d->h = (uint32_t)ah * 8;
    d->dl = scaled_by((bl - al) * 8, r, 30);
    d->dh = scaled_by((bh - ah) * 8, r, 30);
    uint32_t aa = (uint32_t)(A.x * A.x + A.y * A.y + A.z * A.z), dd = (uint32_t)(D.x * D.x + D.y * D.y + D.z * D.z);
    int32_t ad = A.x * D.x + A.y * D.y + A.z * D.z;
    uint32_t ddh = nrm_fx_mul_rs_(dd, r, 30); /* |D|^2 h, Q26 */
    d->s = aa * 8;
    d->ds = scaled_by(2 * ad + (int32_t)ddh, r, 27);
    d->dds = nrm_fx_mul_rs_(ddh, r, 26);
}

/* The normalizer's scale for s (Q29, below 2.25): Q15, truncated at each
 * step (each truncation is 2^-15 of its value, a 0.01 level at most).  k:
 * newton's steps, 0 for taylor.  After a newton step s y^2 <= 1, so every
 * product is below 2^32; taylor's y is below 1.875. */
NRM_FX_INLINE_ uint32_t scale_of_s(int k, uint32_t s29)
{
    uint32_t s = (int32_t)s29 < 0 ? 0 : s29 >> 14; /* below 0 only by the steps' roundings */
    if (k == 0) {
        int32_t e = (int32_t)s - 32768;
        return (uint32_t)(32768 - (e >> 1)) + ((3 * ((uint32_t)(e * e) >> 15)) >> 3);
    }
    uint32_t y = ((3u << 15) - s) >> 1;
    for (int j = 1; j < k; j++) {
        uint32_t u = (((s * y) >> 15) * y) >> 15;
        y = (y * (((3u << 15) - u) >> 1)) >> 15;
    }
    return y;
}

/* Pixel i's colour from the span's dots (px->dots); its linear colour and
 * normal (Q16, the lerp's q2.13 components times the scale) where out is set.
 * spec 0: sh->pow is NULL (no specular, or none this span: the highlight
 * bound), known where the pixel is compiled, so that it reads no N.H and
 * no specular colour. */
NRM_FX_INLINE_ uint16_t dots_pixel(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, int32_t i, int k, int spec,
                                   int out, nrm_fx3 A, const int32_t ad[3], uint32_t t)
{
    const nrm_fxr_dots_ *d = &px->dots;
    uint32_t ui = (uint32_t)i, y = 0, nl = 0, pw = 0;
    int32_t l = (int32_t)(d->l + ui * d->dl) >> 14; /* Q15 */
    if (l > 0 || out) /* the normals out need the scale where the light does not reach too */
        y = scale_of_s(k, d->s + ui * d->ds + ((ui * (ui - 1)) >> 1) * d->dds);
    if (l > 0) {
        int32_t h = (int32_t)(d->h + ui * d->dh) >> 13; /* Q16 */
        nl = ((uint32_t)l * y) >> 15;
        if (spec && sh->pow && h > 0)
            pw = nrm_fxr_pow_lookup_(sh->pow, ((uint32_t)h * y) >> 15) >> 1;
    }
    if (out && px->nrm) {
        const int32_t a[3] = {A.x, A.y, A.z};
        for (int j = 0; j < 3; j++) {
            int32_t q = (int32_t)nrm_fx_mul_round_(nrm_fx_mag32_(ad[j]), t, 30), c = a[j] + (ad[j] < 0 ? -q : q);
            int32_t n = (int32_t)((nrm_fx_mag32_(c) * y + (1u << 11)) >> 12); /* Q16 */
            px->nrm[3 * i + j] = c < 0 ? -n : n;
        }
    }
    return nrm_fxr_light565_(sh, &sh->light[0], nl, pw, out && px->lin ? px->lin + 3 * i : NULL);
}

#define DOTS_PIXEL_(name, k, spec)                                                                  \
    NRM_FX_NOINLINE_ static uint16_t name(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, int32_t i) \
    {                                                                                               \
        return dots_pixel(sh, px, i, k, spec, 0, (nrm_fx3){0, 0, 0}, NULL, 0);                      \
    }
DOTS_PIXEL_(dots_taylor, 0, 1)
DOTS_PIXEL_(dots_newton1, 1, 1)
DOTS_PIXEL_(dots_newton2, 2, 1)
DOTS_PIXEL_(dots_newton3, 3, 1)
DOTS_PIXEL_(dots_taylor_matte, 0, 0)
DOTS_PIXEL_(dots_newton1_matte, 1, 0)
DOTS_PIXEL_(dots_newton2_matte, 2, 0)
DOTS_PIXEL_(dots_newton3_matte, 3, 0)
#undef DOTS_PIXEL_

/* With linear colours or normals out (the host's error measures): the same
 * colours, and t = i / (M - 1) stepped for the normals as the kernels step it.
 * Out of line, so that the firmware's loop keeps its registers. */
NRM_FX_NOINLINE_ static uint32_t dots_span_out(const nrm_fxr_shader_ *sh, int k, nrm_fx3 A, nrm_fx3 B,
                                               const nrm_fxr_span_ *px, nrm_fxr_zdda_ z, int32_t M)
{
    const int32_t ad[3] = {B.x - A.x, B.y - A.y, B.z - A.z};
    nrm_fx_tstep_ t = nrm_fx_tstep_start_((size_t)M);
    uint32_t shaded = 0;
    for (int32_t i = 0; i < M; i++, z.z += z.dz, nrm_fx_tstep_next_(&t)) {
        int32_t zi = nrm_fxr_zdda_depth_(z);
        if (zi >= px->depth[i])
            continue;
        px->depth[i] = (uint16_t)zi;
        px->color[i] = dots_pixel(sh, px, i, k, 1, 1, A, ad, t.t);
        shaded++;
    }
    return shaded;
}

uint32_t nrm_fxr_shade_dots_(const nrm_fxr_shader_ *sh, nrm_normalizer m, const nrm_fx3 *A, const nrm_fx3 *B,
                             nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z, int32_t M)
{
    int k = m == NRM_TAYLOR ? 0 : m == NRM_NEWTON ? 1 : m == NRM_NEWTON2 ? 2 : 3;
    dots_start(sh, *A, *B, M, &px->dots);
    if (px->lin || px->nrm)
        return dots_span_out(sh, k, *A, *B, px, *z, M);
    uint16_t (*const pixel[2][4])(const nrm_fxr_shader_ *, const nrm_fxr_span_ *, int32_t) = {
        {dots_taylor_matte, dots_newton1_matte, dots_newton2_matte, dots_newton3_matte},
        {dots_taylor, dots_newton1, dots_newton2, dots_newton3}};
    return nrm_fxr_span_loop_(sh, px, *z, M, pixel[sh->pow != NULL][k]);
}
