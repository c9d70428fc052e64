/* nrm/raster.h - the software rasterizer: per-pixel Phong shading with the
 * normals of every span from a libnormal method.  GL's conventions, so that
 * its images compare pixel for pixel with OpenGL's:
 *   - clip space from the scene's view and a gluPerspective projection
 *     (aspect = width/height); triangles are clipped against the view
 *     frustum as Mesa's draw module clips them (no guard band, its plane
 *     order, in float; never dropped);
 *   - clip coordinates computed in float as GL's vertex shader computes them
 *     (vp * (model * p)); window coordinates in float as llvmpipe's (a fused
 *     multiply-add for a mesh's vertex, none for one made by clipping),
 *     snapped to 1/256 pixel as llvmpipe snaps them; pixel centres at +0.5;
 *     rows top-down (row 0 is the top of the image); coverage from the
 *     snapped vertices, every attribute (depth included) from planes through
 *     the vertices before the snap, as llvmpipe's setup;
 *   - scanline edge walking with llvmpipe's tie rule for a GL framebuffer
 *     (whose rows run bottom-up): a centre on a left edge, or on a
 *     horizontal edge with the triangle above it, is inside; on a right
 *     edge, or a horizontal edge with the triangle below, outside; depth
 *     test LESS; a single-sided material's back faces culled (GL_CULL_FACE,
 *     GL_BACK; counter-clockwise is the front, clockwise under a mirroring
 *     model transform), a double-sided one's both faces drawn;
 *   - span endpoints: the vertex normals (normal matrix, then normalized per
 *     vertex) interpolated perspective-correctly (or screen-linearly with
 *     perspective = 0, GL's noperspective) at the span's first and last pixel
 *     centres, exactly as GL's smooth interpolation there.  nlerp methods
 *     take them as N/w, so that their screen-linear lerp across the span is
 *     perspective-correct and, normalized, equals GL's normalize() per pixel;
 *     the other methods take them normalized and interpolate across the span
 *     in screen space (their model);
 *   - Blinn-Phong: ambient + sum over lights of colour * (diffuse max(N.L, 0)
 *     + specular max(N.H, 0)^shininess when N.L > 0), with L, V and H
 *     normalized exactly; point lights are not attenuated.
 * The colour buffer holds linear RGB; nrm/color.h encodes it.  Rendering runs
 * in strips of rows, each thread its own (every n-th) and then those the
 * others have not taken; the result is bit-identical whatever the thread
 * count.  Up to 8 threads, each sets up (transforms, clips, bins) the
 * frame's triangles itself, in memory of its own, while those copies of the
 * vertex stage (73 bytes a vertex of the largest mesh) take at most
 * 256 MiB; beyond, one does.  A framebuffer keeps the threads a render
 * asked for (asleep) and their memory until it is destroyed, and a
 * framebuffer is drawn by one nrm_render() at a time. */
#ifndef NRM_RASTER_H
#define NRM_RASTER_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/auto.h"
#include "nrm/fixed.h"
#include "nrm/kernel.h"
#include "nrm/scene.h"
#include "nrm/span.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NRM_RASTER_MAX_SIZE 8192 /* width and height */

typedef struct nrm_framebuffer nrm_framebuffer;

/* What a framebuffer stores besides depth (a float a pixel, always). */
enum {
    NRM_FB_COLOR_FLOAT = 1, /* linear RGB, 3 floats a pixel (for EXR, and for measuring) */
    NRM_FB_COLOR_SRGB8 = 2, /* sRGB, 3 bytes a pixel, encoded as nrm_srgb8() does (for PNG) */
    NRM_FB_NORMALS = 4      /* the unit normals the pixels were shaded with, 3 floats a pixel */
};

/* A w x h framebuffer with the buffers in flags (NRM_FB_*, at least one
 * colour), cleared to black, depth 1 and zero normals; NULL when out of
 * memory, for bad flags, or unless 1 <= w, h <= NRM_RASTER_MAX_SIZE. */
nrm_framebuffer *nrm_framebuffer_create_with(int w, int h, unsigned flags);
/* The same with float colour and normals: what measuring needs. */
nrm_framebuffer *nrm_framebuffer_create(int w, int h);
void nrm_framebuffer_destroy(nrm_framebuffer *fb);
/* Back to black, depth 1 and zero normals.  nrm_render() draws over what the
 * framebuffer holds (depth test LESS against it): clear it between frames. */
void nrm_framebuffer_clear(nrm_framebuffer *fb);
int nrm_framebuffer_width(const nrm_framebuffer *fb);
int nrm_framebuffer_height(const nrm_framebuffer *fb);
/* Row-major, top row first: 3 floats a pixel (linear RGB; unit normals, zero
 * where nothing was drawn), 3 bytes a pixel (sRGB) and 1 float (window
 * depth, 1 = far).  NULL for a buffer the framebuffer does not store. */
const float *nrm_framebuffer_color(const nrm_framebuffer *fb);
const uint8_t *nrm_framebuffer_srgb8(const nrm_framebuffer *fb);
const float *nrm_framebuffer_normals(const nrm_framebuffer *fb);
const float *nrm_framebuffer_depth(const nrm_framebuffer *fb);
/* The colour buffer for writing, for an image made elsewhere (the GL
 * reference fills one so that it is written as a render is); NULL as above. */
float *nrm_framebuffer_color_for_writing(nrm_framebuffer *fb);

/* Told of every span the pixel loop shades, from the thread that draws it:
 * its row, first pixel, length, and the kernel and endpoints its normals
 * come from.  Pixel x0 + i of it is shaded with pixel i of
 * nrm_span_any(k, ea, eb, M, ...), bit for bit (tests/raster/test_frame_invariance.c). */
typedef void nrm_span_probe(void *ctx, int row, int x0, size_t M, nrm_kernel k, nrm_vec3 ea, nrm_vec3 eb);

/* How a frame is drawn where that changes no pixel of it (tests show so by
 * drawing with other values); NULL in nrm_raster_options.tuning means
 * nrm_raster_tuning_default(). */
typedef struct nrm_raster_tuning {
    nrm_simd simd;             /* the pixel pipeline's path; NRM_SIMD_COUNT (the default), or one this CPU lacks: the best */
    size_t setup_chunk;        /* triangles set up at a time, >= 1 (0 is taken as 1); default 65536 */
    size_t setup_copies_bytes; /* the most that the threads' own setups may take (each sets up the frame itself,
                                  up to 8 threads); default 256 MiB; 0: one setup for every thread */
    size_t defer_spans;        /* spans pass 2 takes at a time, 1 to 32768 (clamped); default 32768; 1 shades
                                  every pixel that passes the depth test, as a forward renderer */
    uint32_t defer_ids;        /* span ids before the owner array is cleared, >= 1; default UINT32_MAX */
} nrm_raster_tuning;
nrm_raster_tuning nrm_raster_tuning_default(void);

typedef struct nrm_raster_options {
    nrm_kernel kernel;  /* the span method for the normals, in f32 or a fixed format it runs in */
    int perspective;    /* 1: perspective-correct (GL smooth); 0: screen-linear */
    int threads;        /* >= 1 */
    const nrm_auto_plan *plan; /* non-NULL: choose the kernel per span (nrm/auto.h) instead */
    nrm_span_probe *probe;     /* non-NULL: called for every span (slows the frame; for tests) */
    void *probe_ctx;
    int unnormalized;          /* 1: shade with nlerp's lerp left unnormalized (kernel classical f32, no plan):
                                  the frame without its normalization, which benchmarks subtract;
                                  2: the eye and half vectors V and H unnormalized too, the frame
                                  without any normalization (wrong colours: for benchmarks only) */
    int clear;                 /* 1: clear fb first, as nrm_framebuffer_clear(), each thread the strips it
                                  draws (in parallel, and each strip still in cache when drawn) */
    const nrm_raster_tuning *tuning; /* NULL: nrm_raster_tuning_default() */
} nrm_raster_options;

/* classical nlerp in f32, perspective-correct, one thread, no plan, no probe, no clear, default tuning. */
static inline nrm_raster_options nrm_raster_defaults(void)
{
    nrm_raster_options o = {{{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}, 1, 1, NULL, NULL, NULL, 0, 0, NULL};
    return o;
}

typedef struct nrm_render_stats {
    size_t triangles_drawn; /* after clipping, with at least one row of pixels */
    size_t pixels_passed;   /* pixels that passed the depth test */
    size_t pixels_shaded;   /* pixels shaded: those passed that no later triangle of their strip covered
                               nearer (deferred shading), so each covered pixel at least once */
    /* with a plan: spans and pixels (in spans) per candidate of nrm_auto_candidates() */
    size_t auto_spans[NRM_AUTO_MAX_CANDIDATES], auto_pixels[NRM_AUTO_MAX_CANDIDATES];
} nrm_render_stats;

/* Draw s into fb.  NRM_E_ARG for a scene without a camera, bad options, a
 * method the format lacks, or unnormalized with another kernel or a plan;
 * NRM_E_NOMEM. */
nrm_status nrm_render(const nrm_scene *s, const nrm_raster_options *o, nrm_framebuffer *fb, nrm_render_stats *stats);

/* The projection nrm_render() uses for a w x h target (glref uses it too). */
void nrm_render_projection(const nrm_scene *s, int w, int h, float proj[16]);

#ifdef __cplusplus
}
#endif

#endif
