/* nrm/fixed_raster.h - the integer pixel pipeline: a scene baked to fixed
 * point (nrm/bake.h makes one from an nrm_scene) drawn in horizontal strips
 * of a few rows into the caller's RGB565 buffer, as a microcontroller with
 * little RAM drives a small display.  No floating point, no libm, no malloc
 * (it is part of the fixed-point core: make check builds it with
 * -mgeneral-regs-only and for a Cortex-M0).
 *
 * The frame, stage by stage:
 *   vertices   window position (1/16 pixel), 16-bit depth and 1/w, once a
 *              frame into the caller's array (nrm_fxr_transform);
 *   coverage   edge functions in integers, pixel centres, a tie rule that
 *              gives a pixel on a shared edge to exactly one triangle;
 *   spans      per row of a triangle (in pieces of at most 256 pixels,
 *              NRM_FXR_SPAN_MAX), the perspective-correct normal at both
 *              ends (N/w interpolates linearly on screen: the pair is scaled
 *              by the first end's 1/w, so the span's lerp is Phong's
 *              perspective-correct one), then nrm_fx_span() in the chosen
 *              method and format: the pixel loop's normals are its output,
 *              bit for bit;
 *   depth      16 bits, affine on screen, LESS against the strip's buffer;
 *   shading    Blinn-Phong per pixel in integers: N (Q16) . L, and (N.H)^s
 *              from the material's table (NRM_FXR_POW_N intervals, linear
 *              between);
 *              V, H and a point light's L are unit vectors (each
 *              component within 0.7 of a unit of Q13) at each span's
 *              middle pixel (not per pixel: a stated approximation, a
 *              small angle on the small screens this is for);
 *   output     linear Q16 colour, sRGB-encoded and rounded to RGB565 by
 *              exact thresholds (fxraster/srgb565.h).
 * Triangles are drawn from both sides, as the float rasterizer does. */
#ifndef NRM_FIXED_RASTER_H
#define NRM_FIXED_RASTER_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/fixed.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NRM_FXR_SUBPIXEL_BITS 4
/* Window coordinates, in 1/16 pixel, must stay within +-2^14 (+-1024 pixels):
 * the edge functions then fit 32 bits.  Frames are at most 512 pixels a side. */
#define NRM_FXR_GUARD (1 << 14)
#define NRM_FXR_MAX_SIZE 512
/* The most pixels a span holds: a longer row of a triangle is drawn as pieces. */
#define NRM_FXR_SPAN_MAX 256
#define NRM_FXR_POW_N 1024 /* intervals of a material's pow table */
#define NRM_FXR_MAX_LIGHTS 8

/* A vertex: world position in Q12 (the bake scales the world to |p| < 8)
 * and unit normal in Q14. */
typedef struct nrm_fxr_vertex { int16_t p[3], n[3]; } nrm_fxr_vertex;

/* Triangles [first, first + count) of the index array, one material. */
/* back: 0 when both faces are drawn; else the sign (1 or -1) of a back
 * face's doubled window area, E at a vertex of its opposite edge (the bake's,
 * from the material's single_sided and the model's winding, nrm/raster.h). */
typedef struct nrm_fxr_mesh { uint32_t first, count; uint32_t material; int32_t back; } nrm_fxr_mesh;

/* Linear colours in Q12 (0..16); pow: x^shininess in Q16 at x = i / NRM_FXR_POW_N,
 * NRM_FXR_POW_N + 1 entries, ascending as x^shininess is (a triangle whose
 * normals lie where the table is at most 1 gets no specular work);
 * specular 0 everywhere: no specular work.  A product of a light's and a
 * material's colour counts up to 15. */
typedef struct nrm_fxr_material {
    uint16_t ambient[3], diffuse[3], specular[3];
    const uint16_t *pow;
} nrm_fxr_material;

/* Directional (point = 0): v is the unit direction toward the light, Q14.
 * Point: v is its position, Q12.  Colour (times intensity) in Q12. */
typedef struct nrm_fxr_light { int32_t point; int16_t v[3]; uint16_t color[3]; } nrm_fxr_light;

typedef struct nrm_fxr_scene {
    int32_t width, height;
    /* Rows of world (Q12) to window: x = r0.p / r3.p pixels, y = r1.p / r3.p
     * (down), depth = r2.p / r3.p in [0, 1], w = r3.p; Q16 entries, scaled so
     * that every vertex has w >= 1. */
    int32_t m[4][4];
    int16_t eye[3]; /* Q12 */
    const nrm_fxr_vertex *vertices;
    uint32_t vertex_count;
    const uint16_t *indices; /* 3 a triangle */
    const nrm_fxr_mesh *meshes;
    uint32_t mesh_count;
    const nrm_fxr_material *materials;
    uint32_t material_count;
    const nrm_fxr_light *lights;
    uint32_t light_count;
} nrm_fxr_scene;

/* A vertex on screen: 1/16 pixel, depth in Q16 of [0, 1] (65535 = far),
 * iw = 2^30 / w; drawable = 0 when the vertex is behind the eye or beyond
 * the guard band (its triangles are not drawn, and counted). */
typedef struct nrm_fxr_screen_vertex { int16_t x, y; uint16_t z; uint16_t drawable; uint32_t iw; } nrm_fxr_screen_vertex;

/* Per span, which kernel: a plan's pick by the span's angle and length
 * (NULL plan: the fixed kernel for every span). */
typedef struct nrm_fxr_kernel { uint8_t format, span, norm; } nrm_fxr_kernel;
/* A plan (--method auto on the target): cells by how far the span's lerp
 * strays from unit length and by its length M.  The span's pair (after the
 * rescale in fxraster/fxraster.c) gives D = max over its ends of |1 - |N|^2| +
 * |Na - Nb|^2 / 4, which bounds |1 - |lerp|^2| along the span and is at
 * least sin^2(psi / 2): the plan treats the span as unit endpoints psi_eff
 * apart, sin^2(psi_eff / 2) = D.  Angle bin i < psi_bins holds D <=
 * d_upper[i] (ascending, Q30), bin psi_bins every larger D (psi_eff over 90
 * deg).  Length bin j holds M <= 2^(j+1), the last every longer span.
 * NRM_FXR_PLAN_RATIOS tables by |Nb| / |Na| (the slerp-type methods' extra
 * error, see nrm/auto.h): 0 within about 1.0003, 1 within 1.055, 2 any.
 * And by highlight, where the material has a specular term: the exact nlerp
 * normal's N.H along the span is at most max(Na.H, Nb.H) / sqrt(1 - D) for
 * every light's H, bounded by max(Na.H, Nb.H) (1 + D) for D <= 1/2;
 * highlight bin h < highlight_bins - 1 holds a bound at most h_upper[h] (Q15,
 * ascending), the last bin every larger one, and bin 0 every span of a
 * material without specular.  One highlight bin: h_upper unread.  A plan
 * whose cells all hold one kernel draws as that kernel alone, with no pick
 * a span (the plan bake makes where one method costs less than picking).
 * cell[((h * NRM_FXR_PLAN_RATIOS + t) * (psi_bins + 1) + i) * length_bins + j]. */
#define NRM_FXR_PLAN_RATIOS 3
typedef struct nrm_fxr_plan {
    uint32_t psi_bins, length_bins, highlight_bins;
    const uint32_t *d_upper;
    const uint16_t *h_upper;
    const nrm_fxr_kernel *cell;
} nrm_fxr_plan;

/* The caller's buffers for one strip: colour (RGB565) and depth, rows x
 * width each; span scratch x, y, z of width entries each; linear and
 * normal (NULL unless wanted): each shaded pixel's colour before encoding
 * (Q16 linear RGB) and the normal it was shaded with (Q16, the span
 * kernel's output as shading reads it), 3 a pixel. */
typedef struct nrm_fxr_strip {
    uint16_t *color, *depth;
    int32_t *x, *y, *z;
    uint16_t *linear;
    int32_t *normal;
} nrm_fxr_strip;

typedef struct nrm_fxr_stats {
    uint32_t triangles_undrawable; /* by nrm_fxr_transform: a vertex not drawable */
    uint32_t spans, pixels;        /* span pixels, and pixels shaded (won depth) */
    /* spans each kernel drew: [format][span kind], nlerp at [format][NRM_SPAN_KIND_COUNT + normalizer] */
    uint32_t kernel_spans[NRM_FORMAT_COUNT][NRM_SPAN_KIND_COUNT + NRM_NORMALIZER_COUNT];
    uint32_t kernel_pixels[NRM_FORMAT_COUNT][NRM_SPAN_KIND_COUNT + NRM_NORMALIZER_COUNT]; /* and the pixels it shaded */
    uint32_t specular_skipped; /* spans shiny but shaded without V, H and the pow: no pixel of theirs takes a highlight */
} nrm_fxr_stats;

/* The background, RGB565 of black. */
#define NRM_FXR_BACKGROUND 0u

/* The scene's vertices on screen, into sv[vertex_count].  NRM_E_ARG for
 * NULL pointers or a size outside [1, NRM_FXR_MAX_SIZE]. */
nrm_status nrm_fxr_transform(const nrm_fxr_scene *s, nrm_fxr_screen_vertex *sv);

/* Triangles with a vertex that nrm_fxr_transform() found undrawable. */
uint32_t nrm_fxr_undrawable(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv);

/* 1, and that kernel into *k, where every cell of plan holds one kernel (a
 * plan bake settled on one method: nrm_fxr_draw_strip() draws it as that
 * kernel, checking each strip; a caller that draws many strips can check
 * once, and draw the kernel); 0 where two cells differ, or for NULL. */
int nrm_fxr_plan_kernel(const nrm_fxr_plan *plan, nrm_fxr_kernel *k);

/* Rows [y0, y0 + rows) of the frame into buf (cleared here to the background
 * and far depth), normals from kernel k in every span, or from plan's pick
 * where plan is not NULL.  NRM_E_ARG for a bad strip or NULL buffers,
 * NRM_E_UNSUPPORTED for a kernel with no fixed-point kernel or f32 (a
 * plan's cell: when a span picks it, the strip then partly drawn),
 * NRM_E_RANGE for over NRM_FXR_MAX_LIGHTS lights.  Adds to *st when st is
 * not NULL. */
nrm_status nrm_fxr_draw_strip(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, nrm_fxr_kernel k,
                              const nrm_fxr_plan *plan, int y0, int rows, const nrm_fxr_strip *buf, nrm_fxr_stats *st);

#ifdef __cplusplus
}
#endif

#endif
