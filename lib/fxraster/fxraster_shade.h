/* fxraster_shade.h - internal: the integer pipeline's Blinn-Phong (nrm/fixed_raster.h). */
#ifndef NRM_FIXED_SHADE_H
#define NRM_FIXED_SHADE_H

#include "fixed/fixed_internal.h"
#include "nrm/fixed_raster.h"

/* One light for one material and span: L and H unit in Q13, colour times
 * diffuse and specular in Q12; spec = 0 when the material has none. */
typedef struct nrm_fxr_light_term_ {
    int32_t l[3], h[3];
    uint32_t kd[3], ks[3];
} nrm_fxr_light_term_;

typedef struct nrm_fxr_shader_ {
    uint32_t ambient[3]; /* Q16 */
    const uint16_t *pow; /* NULL: no specular */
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

/* Depth along a span of M pixels, z_a + (z_b - z_a) i / (M - 1) truncated
 * toward zero: the high word of z after i steps of dz (mod 2^64). */
typedef struct nrm_fxr_zdda_ {
    uint64_t z, dz;
} nrm_fxr_zdda_;

/* A span's pixels from its first: the kernel's normals (shifted up by up
 * to Q16; bounded: its kernel keeps them within 1.125), depth, outputs (lin
 * and nrm may be NULL). */
typedef struct nrm_fxr_span_ {
    const int32_t *X, *Y, *Z;
    int up, bounded;
    uint16_t *depth, *color, *lin;
    int32_t *nrm;
} nrm_fxr_span_;

/* The material's terms, once a triangle: colours and, for directional
 * lights, L (and H once the span's V is known). */
void nrm_fxr_shader_material_(nrm_fxr_shader_ *sh, const nrm_fxr_scene *s, const nrm_fxr_material *mt);
/* V, and each point light's L, at world point p (Q12), and H = unit(L + V):
 * exact unit vectors (nrm_fx_unit_), once a span. */
void nrm_fxr_shader_at_(nrm_fxr_shader_ *sh, const nrm_fxr_scene *s, const int32_t p[3]);
/* The pixel with normal n (Q16, components within 1.125): RGB565; its linear colour (Q16, each
 * channel clamped to 65535) into linear[0..2] when linear is not NULL. */
uint16_t nrm_fxr_shade_pixel_(const nrm_fxr_shader_ *sh, int32_t nx, int32_t ny, int32_t nz, uint16_t *linear);
/* The span's M pixels in front of the depth: each one's depth, colour (and
 * linear colour and normal where asked); how many. */
uint32_t nrm_fxr_shade_span_(const nrm_fxr_shader_ *sh, const nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z, int32_t M);

#endif
