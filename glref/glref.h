/* glref.h - the OpenGL reference renderer: the project's scene drawn by GL
 * (gl_context.h: OSMesa's or EGL's llvmpipe), with the software
 * rasterizer's matrices (nrm/mat4.h, nrm_render_projection) and the same
 * Blinn-Phong equation, the normal normalized exactly per pixel by GLSL's
 * normalize(): Phong's nlerp model.
 *
 * Two paths, each for its purpose, from the same shader source:
 * - the error path (glref_draw, glref_read): float colour and normal
 *   attachments and a float depth, one program for any scene (lights as
 *   uniforms), every model's exact evaluation; colour comes back as linear
 *   RGB floats, normals as floats, rows top-down like the software
 *   framebuffer, for the same transfer function (nrm/color.h) to encode;
 * - the timed path (glref_draw_timed, glref_read_timed): what a GL user
 *   draws a picture into, an sRGB RGBA8 colour target (GL encodes, under
 *   GL_FRAMEBUFFER_SRGB) and a 24-bit depth buffer, nlerp only, with the
 *   shader written for the loaded scene (its lights as constants, no
 *   specular term where a material has none).
 *
 * Timing: glref_create() reports context creation and the error path's
 * compilation, glref_load() the geometry upload, a draw one frame from its
 * clear to glFinish() (readback is outside it); the caller runs warm-up
 * frames and takes medians. */
#ifndef GLREF_H
#define GLREF_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/reference.h"
#include "nrm/scene.h"

typedef struct glref glref;

typedef enum glref_backend { GLREF_OSMESA, GLREF_EGL } glref_backend;
#define GLREF_BACKEND_COUNT 2
/* "osmesa", "egl"; and back (0 when s names neither). */
const char *glref_backend_name(glref_backend b);
int glref_backend_parse(const char *s, glref_backend *out);

typedef struct glref_config {
    glref_backend backend;
    /* llvmpipe's threads (LP_NUM_THREADS, set before the context is made;
     * Mesa reads it once a process, at its first context); 0 leaves the
     * environment as it is. */
    int threads;
} glref_config;

typedef struct glref_timing { double context_ms, compile_ms, upload_ms, timed_compile_ms; } glref_timing;

/* A reference renderer for w x h images (1 <= w, h <= 8192); NULL with a
 * one-line message in err. */
glref *glref_create(const glref_config *cfg, int w, int h, char *err, size_t errlen);
void glref_destroy(glref *g);
const char *glref_describe(const glref *g);
const glref_timing *glref_timings(const glref *g);

/* Upload the scene's geometry, lights and camera (it must have a camera,
 * and at most 8 lights). */
nrm_status glref_load(glref *g, const nrm_scene *s);
/* Release the reference's context (each call above makes it current again),
 * before another GL context is made current on this thread. */
void glref_release(glref *g);
/* Take the loaded scene's camera again, after the caller moved it. */
void glref_camera_changed(glref *g);
/* Draw one frame of the loaded scene under model, perspective-correct or
 * screen-linear (GL's noperspective); *ms is the time to glFinish().
 * NRM_E_UNSUPPORTED for a span model on a GL without GLSL 4.00. */
nrm_status glref_draw(glref *g, nrm_model model, int perspective, double *ms);
/* The last frame: 3 floats a pixel each, top row first; either may be NULL. */
void glref_read(glref *g, float *rgb, float *normals);

/* The timed path: one nlerp frame of the loaded scene (its shader is made on
 * the first call after a load, timed in timed_compile_ms). */
nrm_status glref_draw_timed(glref *g, int perspective, double *ms);
/* Its last frame: sRGB, 3 bytes a pixel, top row first. */
void glref_read_timed(glref *g, uint8_t *rgb);
/* "RGBA8 sRGB + depth 24, shader for 1 directional light" and the like;
 * empty until the first timed draw. */
const char *glref_timed_describe(const glref *g);

#endif
