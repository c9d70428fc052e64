/* gl_backend.h - internal to glref/: what a backend of gl_context.h provides. */
#ifndef GLREF_GL_BACKEND_H
#define GLREF_GL_BACKEND_H

#include <dlfcn.h>
#include <stddef.h>
#include <string.h>

typedef void (*gl_proc)(void);

/* dlsym() as a function pointer (POSIX guarantees the conversion; ISO C
 * has no cast for it). */
static inline gl_proc gl_dlsym(void *lib, const char *name)
{
    void *p = dlsym(lib, name);
    gl_proc f;
    memcpy(&f, &p, sizeof f);
    return f;
}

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
