/* gl_dlsym.h - dlsym() as a function pointer, for the libraries loaded at run
 * time (OSMesa, EGL, GLFW): POSIX guarantees the conversion; ISO C has no
 * cast for it. */
#ifndef GLREF_GL_DLSYM_H
#define GLREF_GL_DLSYM_H

#include <dlfcn.h>
#include <string.h>

typedef void (*gl_proc)(void);

static inline gl_proc gl_dlsym(void *lib, const char *name)
{
    void *p = dlsym(lib, name);
    gl_proc f;
    memcpy(&f, &p, sizeof f);
    return f;
}

#endif
