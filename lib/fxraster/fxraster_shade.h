/* fxraster_shade.h - internal: the integer pipeline's Blinn-Phong (nrm/fixed_raster.h). */
#ifndef NRM_FIXED_SHADE_H
#define NRM_FIXED_SHADE_H

#include "fixed/fixed_internal.h"
#include "nrm/fixed_raster.h"
#include "fxraster/srgb565.h"

/* One light for one material and span: L and H unit in Q13, colour times
 * diffuse and specular in Q12; spec = 0 when the material has none. */
typedef struct nrm_fxr_light_term_ {
    int32_t l[3], h[3];
    uint32_t kd[3], ks[3];
} nrm_fxr_light_term_;

typedef struct nrm_fxr_shader_ {
    uint32_t ambient[3]; /* Q27 (Q16 shifted up by 11), plus the half that rounds to Q16 */
    const uint16_t *pow; /* NULL: no specular */
    uint32_t pow_zero;   /* N.H (Q16) below which pow's term is 0 (nrm_fxr_pow_zero_) */
    uint32_t n;
    nrm_fxr_light_term_ light[NRM_FXR_MAX_LIGHTS];
} nrm_fxr_shader_;

/* x^s for x = nh / 2^16 in (0, 1], Q16, from a material's table
 * (NRM_FXR_POW_N = 2^10 intervals, linear between). */
NRM_FX_INLINE_ uint32_t nrm_fxr_pow_lookup_(const uint16_t *T, uint32_t nh)
{
    if (nh >= 65536)
        return T[NRM_FXR_POW_N];
    uint32_t i = nh >> 6, f = nh & 63;
    return T[i] + (((uint32_t)(T[i + 1] - T[i]) * f + 32) >> 6);
}

/* The N.H (Q16) below which a pixel's power, nrm_fxr_pow_lookup_() >> 1,
 * is 0: 64 (j - 1) for the first j where T[j] > 1 (below it the lookup
 * interpolates between entries of at most 1), 0 where T[0] > 1, 65536 where
 * no entry is over 1.  T ascends, as x^s does: a binary search. */
NRM_FX_INLINE_ uint32_t nrm_fxr_pow_zero_(const uint16_t *T)
{
    uint32_t lo = 0, hi = NRM_FXR_POW_N + 1; /* the first j in [lo, hi) with T[j] > 1, or hi */
    while (lo < hi) {
        uint32_t mid = (lo + hi) >> 1;
        if (T[mid] > 1)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo > NRM_FXR_POW_N ? 65536 : lo ? 64 * (lo - 1) : 0;
}

/* acc (Q27: nrm_fxr_shader_'s ambient, then the lights' terms) plus one
 * light's diffuse and specular for one channel: kd (N.L) for N.L as nl in
 * Q15, ks pow for the specular's power pw in Q15 (0 for none), kd and ks
 * Q12.  A pixel's Q16 channel is the sum's >> 11, rounded once. */
NRM_FX_INLINE_ uint32_t nrm_fxr_lit_(uint32_t acc, uint32_t kd, uint32_t ks, uint32_t nl, uint32_t pw)
{
    return acc + kd * nl + ks * pw;
}

/* One light's pixel for N.L as nl (Q15, clamped to 1; 0 where the light
 * does not reach) and the specular's power pw (Q15, 0 for none): ambient +
 * the light's term a channel, clamped to 65535, into RGB565 (and into
 * linear[0..2] where linear is not NULL), a channel at a time, so that the
 * M0 keeps its registers.  nrm_fxr_shade_pixel_()'s bits for one light:
 * its terms are 0 for nl = 0 and pw = 0. */
NRM_FX_INLINE_ uint16_t nrm_fxr_light565_(const nrm_fxr_shader_ *sh, const nrm_fxr_light_term_ *t, uint32_t nl,
                                          uint32_t pw, uint16_t *linear)
{
    if (nl > 32768)
        nl = 32768;
    uint32_t r = nrm_fxr_lit_(sh->ambient[0], t->kd[0], t->ks[0], nl, pw) >> 11;
    r = nrm_fx_min16_((int32_t)r);
    uint32_t c = nrm_fxr_srgb_level_(nrm_fxr_srgb5_cell_, r) << 11;
    uint32_t g = nrm_fxr_lit_(sh->ambient[1], t->kd[1], t->ks[1], nl, pw) >> 11;
    g = nrm_fx_min16_((int32_t)g);
    c |= nrm_fxr_srgb_level_(nrm_fxr_srgb6_cell_, g) << 5;
    uint32_t b = nrm_fxr_lit_(sh->ambient[2], t->kd[2], t->ks[2], nl, pw) >> 11;
    b = nrm_fx_min16_((int32_t)b);
    c |= nrm_fxr_srgb_level_(nrm_fxr_srgb5_cell_, b);
    if (linear) { /* the host's error measures */
        linear[0] = (uint16_t)r; linear[1] = (uint16_t)g; linear[2] = (uint16_t)b;
    }
    return (uint16_t)c;
}

/* Depth along a span of M <= NRM_FXR_SPAN_MAX pixels, z_a + (z_b - z_a) i /
 * (M - 1) truncated toward zero: the high half of z after i steps of dz
 * (nrm_fxr_zdda_start_). */
typedef struct nrm_fxr_zdda_ {
    uint32_t z, dz;
} nrm_fxr_zdda_;
/* The depth z stands at. */
NRM_FX_INLINE_ int32_t nrm_fxr_zdda_depth_(nrm_fxr_zdda_ z) { return (int32_t)(z.z >> 16); }

/* The depth DDA from z_a to z_b (each below 2^16) over M pixels, in 16.16:
 * with den = M - 1 <= 255 and D = |z_b - z_a| < 2^16, the step is f =
 * floor(2^16 D / den) + 1, its excess d over 2^16 D / den in (0, 1].  After
 * i <= den steps the excess i d <= den < 2^16 / den is below the distance from
 * 2^16 i D / den up to the next multiple of 2^16 (at least 2^16 / den), so
 * the high half is z_a + floor(i D / den), exactly.  A descent starts at
 * 2^16 z_a + 2^16 - 1 and subtracts: z_a - floor(i D / den).  Neither
 * leaves [0, 2^32). */
NRM_FX_INLINE_ nrm_fxr_zdda_ nrm_fxr_zdda_start_(int32_t za, int32_t zb, int32_t M)
{
    uint32_t den = M > 1 ? (uint32_t)(M - 1) : 1, mag = nrm_fx_mag32_(zb - za);
    uint32_t q = nrm_fx_div_small_(mag, den), r = mag - q * den;
    /* floor(2^16 r / den) from floor(2^24 / den), at most 1 short (r < 2^8), and its remainder */
    uint32_t g = (r * (nrm_fx_recip30_[den] >> 6)) >> 8;
    g += (r << 16) - g * den >= den;
    nrm_fxr_zdda_ d = {(uint32_t)za << 16, (q << 16) + g + 1};
    if (zb < za) {
        d.z |= 0xffffu;
        d.dz = 0 - d.dz;
    }
    return d;
}

/* An nlerp span's dots at pixel i, stepped mod 2^32 (shade_dots.c): N.L is
 * l + i dl, N.H h + i dh (Q29), |N|^2 s + i ds + i (i - 1) / 2 dds (Q29). */
typedef struct nrm_fxr_dots_ {
    uint32_t l, dl, h, dh, s, ds, dds;
} nrm_fxr_dots_;

/* A span's pixels from its first: the kernel's normals (shifted up by up
 * to Q16; bounded: its kernel keeps them within 1.125), or the dots where
 * the span is shaded in dot-product space; depth, outputs (lin and nrm may
 * be NULL). */
typedef struct nrm_fxr_span_ {
    int32_t *X, *Y, *Z;
    int up, bounded;
    uint16_t *depth, *color, *lin;
    int32_t *nrm;
    nrm_fxr_dots_ dots;
} nrm_fxr_span_;

/* The span's loop for one light and no outputs but colour: pixel i's colour
 * from pixel() where it passes the depth test; how many did.  pixel() is
 * out of line, so that the loop keeps its registers. */
NRM_FX_INLINE_ uint32_t nrm_fxr_span_loop_(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, nrm_fxr_zdda_ z,
                                           int32_t M,
                                           uint16_t (*pixel)(const nrm_fxr_shader_ *, const nrm_fxr_span_ *, int32_t))
{
    uint32_t shaded = 0;
    uint16_t *depth = px->depth;
    for (int32_t i = 0; i < M; i++, z.z += z.dz) {
        int32_t zi = nrm_fxr_zdda_depth_(z);
        if (zi >= depth[i])
            continue;
        depth[i] = (uint16_t)zi;
        px->color[i] = pixel(sh, px, i);
        shaded++;
    }
    return shaded;
}

/* The material's terms, once a triangle: colours and, for directional
 * lights, L (and H once the span's V is known). */
void nrm_fxr_shader_material_(nrm_fxr_shader_ *sh, const nrm_fxr_scene *s, const nrm_fxr_material *mt);
/* V = unit(vd) (vd toward the eye, components below 2^28), each point
 * light's L at world point p (Q12; read only for those), and H = unit(L +
 * V): unit vectors within 0.7 of a unit of Q13 (nrm_fx_unit13_near_), once
 * a span. */
void nrm_fxr_shader_at_(nrm_fxr_shader_ *sh, const nrm_fxr_scene *s, const int32_t vd[3], const int32_t p[3]);
/* The pixel with normal n (Q16, components within 1.125): RGB565; its linear colour (Q16, each
 * channel clamped to 65535) into linear[0..2] when linear is not NULL. */
uint16_t nrm_fxr_shade_pixel_(const nrm_fxr_shader_ *sh, int32_t nx, int32_t ny, int32_t nz, uint16_t *linear);
/* The span's M pixels in front of the depth: each one's depth, colour (and
 * linear colour and normal where asked); how many. */
uint32_t nrm_fxr_shade_span_(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z, int32_t M);
/* Whether nrm_fxr_shade_dots_() shades nlerp spans of normalizer m: newton,
 * newton-2, newton-3 and taylor. */
static inline int nrm_fxr_dots_normalizer_(nrm_normalizer m)
{
    return m == NRM_NEWTON || m == NRM_NEWTON2 || m == NRM_NEWTON3 || m == NRM_TAYLOR;
}
/* nrm_fxr_shade_span_() for an nlerp span of such a normalizer with one
 * light and q2.13 ends whose components and lengths lie within 1.5 (so
 * every |N|^2 along it is below 2.25), its normals not computed but shaded
 * in dot-product space (shade_dots.c); px's X, Y, Z, up and bounded are not
 * read, its dots written. */
uint32_t nrm_fxr_shade_dots_(const nrm_fxr_shader_ *sh, nrm_normalizer m, const nrm_fx3 *A, const nrm_fx3 *B,
                             nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z, int32_t M);

#endif
