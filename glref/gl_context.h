/* gl_context.h - the seam where an OpenGL context is made.  The reference
 * renders into its own framebuffer object, so a context needs no window:
 * OSMesa (gl_context_osmesa.c, Mesa's llvmpipe, the default) today; an EGL
 * surfaceless or device context can sit beside it (OSMesa is gone from Mesa
 * 25.1 on) by implementing these five functions. */
#ifndef GLREF_GL_CONTEXT_H
#define GLREF_GL_CONTEXT_H

#include <stddef.h>

typedef struct gl_context gl_context;

/* A current core-profile context of GL 3.3 or later; NULL with a one-line
 * message in err. */
gl_context *gl_context_create(char *err, size_t errlen);
void gl_context_destroy(gl_context *c);
/* Make c current again on this thread (after another API, such as the
 * viewer's window, made its own context current); 0 on failure. */
int gl_context_make_current(gl_context *c);
/* Leave no context of this API current on this thread.  Mesa's GLX and
 * OSMesa share one current-context slot (libglapi): a window's context must
 * not be made current while an OSMesa one still is. */
void gl_context_release(void);
/* "OSMesa: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)" and the like. */
const char *gl_context_describe(const gl_context *c);

#endif
