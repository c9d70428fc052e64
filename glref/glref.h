/* glref.h - the OpenGL reference renderer: the project's scene drawn by GL
 * (OSMesa's llvmpipe by default, gl_context.h), with the software
 * rasterizer's matrices (nrm/mat4.h, nrm_render_projection) and the same
 * Blinn-Phong equation, the normal normalized exactly per pixel by GLSL's
 * normalize(): Phong's nlerp model.  Colour comes back as linear RGB floats,
 * normals as floats, rows top-down like the software framebuffer, for the
 * same transfer function (nrm/color.h) to encode.
 *
 * Timing: glref_create() reports context creation and shader compilation,
 * glref_load() the geometry upload, glref_draw() one frame from clear to
 * glFinish(); the caller runs warm-up frames and takes medians. */
#ifndef GLREF_H
#define GLREF_H

#include <stddef.h>
#include "nrm/reference.h"
#include "nrm/scene.h"

typedef struct glref glref;

typedef struct glref_timing { double context_ms, compile_ms, upload_ms; } glref_timing;

/* A reference renderer for w x h images (1 <= w, h <= 8192); NULL with a
 * one-line message in err. */
glref *glref_create(int w, int h, char *err, size_t errlen);
void glref_destroy(glref *g);
const char *glref_describe(const glref *g);
const glref_timing *glref_timings(const glref *g);

/* Upload the scene's geometry, lights and camera (it must have a camera). */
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

#endif
