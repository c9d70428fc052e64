/* gl_context.h - the seam where an OpenGL context is made.  The reference
 * renders into its own framebuffer objects, so a context needs no window.
 * Two backends, each loading its library at run time (so that a command
 * which draws no GL loads none): OSMesa (gl_context_osmesa.c, Mesa's
 * llvmpipe, the default) and EGL on Mesa's surfaceless platform
 * (gl_context_egl.c; OSMesa is gone from Mesa 25.1 on, and EGL is how a
 * machine's GPU is reached).  Every GL call goes through the context's
 * gl_api, fetched from the backend's GetProcAddress. */
#ifndef GLREF_GL_CONTEXT_H
#define GLREF_GL_CONTEXT_H

#include <stddef.h>
#include "gl_api.h"
#include "glref.h"

typedef struct gl_context gl_context;

/* A current core-profile context of GL 3.3 or later from backend b, with
 * its entry points loaded; NULL with a one-line message in err (the
 * library missing, no such platform, no such context). */
gl_context *gl_context_create(glref_backend b, char *err, size_t errlen);
void gl_context_destroy(gl_context *c);
/* The entry points, valid while c is current. */
const gl_api *gl_context_api(const gl_context *c);
/* Make c current again on this thread (after another API, such as the
 * viewer's window, made its own context current); 0 on failure. */
int gl_context_make_current(gl_context *c);
/* Leave no context of c's API current on this thread.  Mesa's GLX, EGL and
 * OSMesa share one current-context slot (libglapi): a window's context must
 * not be made current while one of these still is. */
void gl_context_release(gl_context *c);
/* "OSMesa: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)" and the like. */
const char *gl_context_describe(const gl_context *c);

#endif
