/* nrm/float_raster.h - the float pixel pipeline, for a microcontroller with
 * a single-precision FPU (a Cortex-M4F): the integer pipeline's scene, frame
 * and image (nrm/fixed_raster.h), with its per-pixel work in float so that
 * the FPU carries it, and every float normalizer of nrm/normalize.h as the
 * per-pixel method.  Depends on no libm but sqrtf (the hardware square root
 * under -fno-math-errno); no malloc.
 *
 * Shared with the integer pipeline, so that the two draw the same pixels:
 *   vertices   nrm_fxr_transform()'s window positions and depth; this
 *              pipeline adds, once a frame, each vertex's 1/w, N/w and P/w
 *              in float (nrm_flr_vertices);
 *   coverage   the same edge functions and tie rule, row by row;
 *   shading    the same Blinn-Phong terms, the material's pow table (linear
 *              between entries), V, H and a point light's L at each span's
 *              middle pixel, and the same sRGB thresholds to RGB565.
 * Its own:
 *   spans      N/w, N.L/w and N.H/w are linear on screen, so each steps by one
 *              add a pixel; the span is scaled by w at its middle and then
 *              toward unit length (one Newton step on the mean square of its
 *              ends, as the integer pipeline), so that the lerp is Phong's
 *              perspective-correct one near unit length;
 *   normalize  per pixel only the scalar r = 1/|N| by the chosen normalizer
 *              (nrm/normalize.h's formulas): diffuse (N.L) r, specular (N.H) r;
 *   depth      16 bits, the plane of the vertices' depths in float, truncated.
 * A pixel whose N.N is below FLT_MIN (a zero normal) gets the ambient term
 * alone; a near-unit method (newton, taylor) whose N.N reaches 3 takes
 * classical's 1/sqrt there, as nrm_normalize_<token>() falls back.
 * Triangles are drawn from both sides unless the mesh culls (nrm_fxr_mesh). */
#ifndef NRM_FLOAT_RASTER_H
#define NRM_FLOAT_RASTER_H

#include "nrm/fixed_raster.h"
#include "nrm/method_id.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A vertex's float terms: 1/w, N/w (N the unit normal) and P/w (P the world
 * position in the bake's units, Q12 / 4096); all zero when not drawable. */
typedef struct nrm_flr_vertex { float iw, nw[3], pw[3]; } nrm_flr_vertex;

/* Each vertex's float terms from the scene and its screen vertices
 * (nrm_fxr_transform) into fv[vertex_count].  NRM_E_ARG for NULL pointers. */
nrm_status nrm_flr_vertices(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, nrm_flr_vertex *fv);

/* Rows [y0, y0 + rows) of the frame into buf (cleared here to the background
 * and far depth; buf->x, y and z unused), every pixel's 1/|N| by normalizer
 * norm.  buf->linear and buf->normal as nrm_fxr_draw_strip() fills them
 * (normal: N r in Q16).  NRM_E_ARG for a bad strip, NULL buffers or an
 * unknown normalizer, NRM_E_RANGE for over NRM_FXR_MAX_LIGHTS lights.  Adds
 * to *st when st is not NULL (kernel_spans and kernel_pixels at
 * [NRM_FORMAT_F32][NRM_SPAN_KIND_COUNT + norm]). */
nrm_status nrm_flr_draw_strip(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, const nrm_flr_vertex *fv,
                              nrm_normalizer norm, int y0, int rows, const nrm_fxr_strip *buf, nrm_fxr_stats *st);

#ifdef __cplusplus
}
#endif

#endif
