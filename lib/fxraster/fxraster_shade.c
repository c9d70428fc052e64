/* fxraster_shade.c - Blinn-Phong in integers for the integer pipeline: ambient
 * + sum over lights of colour (diffuse max(N.L, 0) + specular (N.H)^s), the
 * specular only where N.L > 0, as the float shader (lib/raster/shade).  N
 * comes in Q16 (q2.13 normals shifted up, exactly), L and H in Q13, so N.L
 * and N.H keep 16 bits: a normal that moves by 2^-16 moves a highlight by
 * at most 64 s 2^-16 of its colour, not the 8 times that of a Q13 step.
 * The pow comes from the material's table of x^s at NRM_FXR_POW_N + 1
 * points, linear between: for x in [0, 1] the interpolation error is at
 * most h^2 / 8 max |f''| <= s (s - 1) / (8 NRM_FXR_POW_N^2), 4.8e-4 for
 * s = 64, plus 2^-16 from the table's rounding (nrm/bake.h builds the
 * table; test_fixed_raster measures it as the shader reads it). */
#include "fixed/fixed_internal.h"
#include "fxraster/fxraster_shade.h"

static int32_t q14_to_q13(int32_t v) { return (int32_t)nrm_fx_round_shift_(v, 1); }

/* A light's colour times a material's (Q12 each, below 16) in Q12, at most
 * 15: then a light's two terms (kd, ks at most 15 times N.L, pow at most
 * 1) and the ambient (clamped to 1) sum below 2^32 in Q27 (nrm_fxr_lit_).
 * The cap moves a channel only where a product above 15 lights a pixel by
 * less than 1 (N.L or the pow below 1/15); from 1 the channel clamps. */
#define KCAP 61440u
static uint32_t term_q12(uint32_t a, uint32_t b)
{
    uint32_t p = (a * b + 2048) >> 12;
    return p > KCAP ? KCAP : p;
}

void nrm_fxr_shader_material_(nrm_fxr_shader_ *sh, const nrm_fxr_scene *s, const nrm_fxr_material *mt)
{
    int spec = mt->pow && (mt->specular[0] | mt->specular[1] | mt->specular[2]);
    sh->pow = spec ? mt->pow : NULL;
    sh->pow_zero = spec ? nrm_fxr_pow_zero_(mt->pow) : 0;
    sh->n = s->light_count; /* at most NRM_FXR_MAX_LIGHTS: nrm_fxr_draw_strip() checks */
    for (int k = 0; k < 3; k++) /* Q12 to Q27, at most 1: above it the channel clamps */
        sh->ambient[k] = ((mt->ambient[k] < 4096 ? (uint32_t)mt->ambient[k] : 4096u) << 15) + 1024;
    for (uint32_t i = 0; i < sh->n; i++) {
        const nrm_fxr_light *L = &s->lights[i];
        nrm_fxr_light_term_ *t = &sh->light[i];
        for (int k = 0; k < 3; k++) {
            t->kd[k] = term_q12(L->color[k], mt->diffuse[k]);
            t->ks[k] = term_q12(L->color[k], mt->specular[k]);
            if (!L->point)
                t->l[k] = q14_to_q13(L->v[k]);
        }
    }
}

void nrm_fxr_shader_at_(nrm_fxr_shader_ *sh, const nrm_fxr_scene *s, const int32_t vd[3], const int32_t p[3])
{
    int32_t v[3] = {0, 0, 0};
    if (sh->pow)
        nrm_fx_unit13_near_(vd[0], vd[1], vd[2], v);
    for (uint32_t i = 0; i < sh->n; i++) {
        const nrm_fxr_light *L = &s->lights[i];
        nrm_fxr_light_term_ *t = &sh->light[i];
        if (L->point)
            nrm_fx_unit13_near_(L->v[0] - p[0], L->v[1] - p[1], L->v[2] - p[2], t->l);
        if (sh->pow)
            nrm_fx_unit13_near_(t->l[0] + v[0], t->l[1] + v[1], t->l[2] + v[2], t->h);
    }
}

/* Q29: |n| < 2 (Q16), |a| <= 1 (Q13) */
#define DOT29(a, nx, ny, nz) ((a)[0] * (nx) + (a)[1] * (ny) + (a)[2] * (nz))

/* The body for `lights` lights (a constant 1 where the scene has one light). */
NRM_FX_INLINE_ uint16_t shade(const nrm_fxr_shader_ *sh, uint32_t lights, int32_t nx, int32_t ny, int32_t nz,
                              uint16_t *linear)
{
    uint32_t rgb[3] = {sh->ambient[0], sh->ambient[1], sh->ambient[2]};
    for (uint32_t i = 0; i < lights; i++) {
        const nrm_fxr_light_term_ *t = &sh->light[i];
        int32_t d = DOT29(t->l, nx, ny, nz);
        if (d <= 0)
            continue;
        int32_t e = sh->pow ? DOT29(t->h, nx, ny, nz) : 0;
        uint32_t nl = ((uint32_t)d + 8192) >> 14; /* Q15, clamped to 1 */
        nl = nl > 32768 ? 32768 : nl;
        uint32_t pw = e > 0 ? nrm_fxr_pow_lookup_(sh->pow, ((uint32_t)e + 4096) >> 13) >> 1 : 0; /* Q15 */
        for (int k = 0; k < 3; k++) { /* at 2^27 a channel has clamped: then the next light's terms stay within 2^32 */
            rgb[k] = nrm_fxr_lit_(rgb[k], t->kd[k], t->ks[k], nl, pw);
            rgb[k] = rgb[k] > 1u << 27 ? 1u << 27 : rgb[k];
        }
    }
    for (int k = 0; k < 3; k++)
        rgb[k] = nrm_fx_min16_((int32_t)(rgb[k] >> 11));
    if (linear) {
        linear[0] = (uint16_t)rgb[0]; linear[1] = (uint16_t)rgb[1]; linear[2] = (uint16_t)rgb[2];
    }
    return nrm_fxr_rgb565_(rgb[0], rgb[1], rgb[2]);
}

uint16_t nrm_fxr_shade_pixel_(const nrm_fxr_shader_ *sh, int32_t nx, int32_t ny, int32_t nz, uint16_t *linear)
{
    return sh->n == 1 ? shade(sh, 1, nx, ny, nz, linear) : shade(sh, sh->n, nx, ny, nz, linear);
}

/* A normal within 1.125 (Q16 after the shift up), else halved until it is
 * (a method's overshoot: its direction); Q16. */
NRM_FX_INLINE_ int fits(int32_t v, int up) { return (uint32_t)v + (73728u >> up) <= (147456u >> up); }
static void tame(int32_t *nx, int32_t *ny, int32_t *nz)
{
    while ((uint32_t)*nx + 73728u > 147456u || (uint32_t)*ny + 73728u > 147456u || (uint32_t)*nz + 73728u > 147456u) {
        *nx /= 2; *ny /= 2; *nz /= 2;
    }
}

/* Pixel i of a span for one light, no linear colour or normals out: shade()
 * on the kernel's normal in Q(16 - up) as it is, where it lies within 1.125
 * (with N16 = 2^up N, (l . N16 + 2^13) >> 14 = (l . N + 2^(13-up)) >> (14 - up),
 * and likewise for H: the same bits); else through tame().  Out of line: the
 * span's loop keeps its registers. */
NRM_FX_INLINE_ uint16_t pixel1(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, int32_t i, int up, int bounded)
{
    int32_t nx = px->X[i], ny = px->Y[i], nz = px->Z[i];
    if (!bounded && !(fits(nx, up) && fits(ny, up) && fits(nz, up))) {
        nx *= 1 << up; ny *= 1 << up; nz *= 1 << up;
        tame(&nx, &ny, &nz);
        return shade(sh, 1, nx, ny, nz, NULL);
    }
    const nrm_fxr_light_term_ *t = &sh->light[0];
    int32_t d = DOT29(t->l, nx, ny, nz);
    uint32_t nl = 0, pw = 0;
    if (d > 0) {
        int32_t e = sh->pow ? DOT29(t->h, nx, ny, nz) : 0;
        nl = ((uint32_t)d + (8192u >> up)) >> (14 - up); /* Q15 */
        if (e > 0) /* N.H in Q16 */
            pw = nrm_fxr_pow_lookup_(sh->pow, ((uint32_t)e + (4096u >> up)) >> (13 - up)) >> 1;
    }
    return nrm_fxr_light565_(sh, t, nl, pw, NULL);
}
#define PIXEL1_(name, up, bounded)                                                                    \
    NRM_FX_NOINLINE_ static uint16_t name(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, int32_t i) \
    {                                                                                                 \
        return pixel1(sh, px, i, up, bounded);                                                        \
    }
PIXEL1_(pixel1_q13, 3, 0)
PIXEL1_(pixel1_q16, 0, 0)
PIXEL1_(pixel1_q13_bounded, 3, 1)
PIXEL1_(pixel1_q16_bounded, 0, 1)
#undef PIXEL1_

uint32_t nrm_fxr_shade_span_(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z0, int32_t M)
{
    nrm_fxr_zdda_ z = *z0;
    if (sh->n == 1 && !px->lin && !px->nrm && (px->up == 3 || px->up == 0))
    {
        if (px->up == 3 && px->bounded)
            return nrm_fxr_span_loop_(sh, px, z, M, pixel1_q13_bounded);
        if (px->up == 3)
            return nrm_fxr_span_loop_(sh, px, z, M, pixel1_q13);
        if (px->bounded)
            return nrm_fxr_span_loop_(sh, px, z, M, pixel1_q16_bounded);
        return nrm_fxr_span_loop_(sh, px, z, M, pixel1_q16);
    }
    uint32_t shaded = 0;
    int up = px->up;
    for (int32_t i = 0; i < M; i++, z.z += z.dz) {
        int32_t zi = nrm_fxr_zdda_depth_(z);
        if (zi >= px->depth[i])
            continue;
        px->depth[i] = (uint16_t)zi;
        int32_t nx = px->X[i] * (1 << up), ny = px->Y[i] * (1 << up), nz = px->Z[i] * (1 << up);
        tame(&nx, &ny, &nz);
        px->color[i] = nrm_fxr_shade_pixel_(sh, nx, ny, nz, px->lin ? px->lin + 3 * i : NULL);
        if (px->nrm) {
            px->nrm[3 * i] = nx; px->nrm[3 * i + 1] = ny; px->nrm[3 * i + 2] = nz;
        }
        shaded++;
    }
    return shaded;
}
