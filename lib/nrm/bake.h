/* nrm/bake.h - a scene baked for the integer pipeline (nrm/fixed_raster.h):
 * every mesh in world space, the world moved and scaled so that vertices
 * and eye lie within |p| < 8 (Q12), normals unit in Q14 (the float
 * rasterizer's normal matrix, normalized), materials and lights in Q12, a
 * pow table a material (x^shininess, Q16), and the camera with the frame's
 * viewport as one Q16 matrix scaled so that the nearest vertex in front of
 * the eye has w = 1.  This half is host code (it reads floats); what it
 * makes is integers only, for flash. */
#ifndef NRM_BAKE_H
#define NRM_BAKE_H

#include "nrm/fixed_raster.h"
#include "nrm/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nrm_baked {
    nrm_fxr_scene scene; /* its pointers are into the arrays below */
    nrm_fxr_vertex *vertices;
    uint16_t *indices;
    nrm_fxr_mesh *meshes;
    nrm_fxr_material *materials;
    uint16_t *pow; /* material_count tables of NRM_FXR_POW_N + 1 */
    nrm_fxr_light *lights;
    double *shininess; /* a material, as its table holds it */
} nrm_baked;

/* Bake s for a w x h frame.  NRM_E_ARG for a NULL argument, an empty
 * scene or a size outside [1, NRM_FXR_MAX_SIZE]; NRM_E_RANGE when it does
 * not fit: over 65535 vertices, over NRM_FXR_MAX_LIGHTS lights, a colour
 * component of 16 or more, a point light beyond the scaled world, no
 * vertex in front of the eye or a matrix entry beyond Q16; NRM_E_NOMEM. */
nrm_status nrm_bake(const nrm_scene *s, int w, int h, nrm_baked **out);
void nrm_baked_destroy(nrm_baked *b); /* NULL is a no-op */

/* The worst error of material m's pow table against pow() in double, over
 * every Q16 input in (0, 1] as the pixel shader looks it up. */
double nrm_baked_pow_error(const nrm_baked *b, uint32_t m);

#ifdef __cplusplus
}
#endif

#endif
