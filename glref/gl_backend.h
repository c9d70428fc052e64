/* gl_backend.h - internal to glref/: what a backend of gl_context.h provides. */
#ifndef GLREF_GL_BACKEND_H
#define GLREF_GL_BACKEND_H

#include <stddef.h>
#include "gl_dlsym.h"

typedef struct gl_backend_ops {
    const char *name; /* "OSMesa", "EGL surfaceless" */
    /* Load the library, make a context current; its state, or NULL with a message in err. */
    void *(*create)(char *err, size_t errlen);
    void (*destroy)(void *state);
    int (*make_current)(void *state);
    void (*release)(void *state);
    gl_proc (*getproc)(void *state, const char *name);
} gl_backend_ops;

extern const gl_backend_ops gl_backend_osmesa, gl_backend_egl;

#endif
