/* gl_dlsym.h - the libraries loaded at run time (OSMesa, EGL, GLFW): opening
 * one, and dlsym() as a function pointer (POSIX guarantees the conversion;
 * ISO C has no cast for it). */
#ifndef GLREF_GL_DLSYM_H
#define GLREF_GL_DLSYM_H

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef void (*gl_proc)(void);

static inline gl_proc gl_dlsym(void *lib, const char *name)
{
    void *p = dlsym(lib, name);
    gl_proc f;
    memcpy(&f, &p, sizeof f);
    return f;
}

/* dlopen(soname), kept for the process; NULL with "WHAT is not available
 * (dlerror's reason)HINT" in err. */
static inline void *gl_dlopen(const char *soname, const char *what, const char *hint, char *err, size_t errlen)
{
    void *h = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
    if (!h)
        snprintf(err, errlen, "%s is not available (%s)%s", what, dlerror(), hint);
    return h;
}

#endif
