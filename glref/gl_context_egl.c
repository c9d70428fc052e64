/* gl_context_egl.c - the EGL backend of gl_context.h: libEGL.so.1 loaded at
 * run time, Mesa's surfaceless platform (EGL_MESA_platform_surfaceless: no
 * display, no window, llvmpipe where there is no GPU), a GL 4.5 (or 3.3)
 * core context made current with no surface (EGL_KHR_surfaceless_context). */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gl_backend.h"

/* libEGL's entry points, loaded once and never unloaded. */
static struct egl_lib {
    PFNEGLGETPROCADDRESSPROC GetProcAddress;
    PFNEGLQUERYSTRINGPROC QueryString;
    PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplay;
    PFNEGLINITIALIZEPROC Initialize;
    PFNEGLBINDAPIPROC BindAPI;
    PFNEGLCHOOSECONFIGPROC ChooseConfig;
    PFNEGLCREATECONTEXTPROC CreateContext;
    PFNEGLDESTROYCONTEXTPROC DestroyContext;
    PFNEGLMAKECURRENTPROC MakeCurrent;
} lib;

/* Whether the space-separated list has the extension name. */
static int has_extension(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; p && (p = strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

static int load_lib(char *err, size_t errlen)
{
    if (lib.MakeCurrent)
        return 1;
    void *h = gl_dlopen("libEGL.so.1", "EGL", "", err, errlen);
    if (!h)
        return 0;
    struct egl_lib l = {.GetProcAddress = (PFNEGLGETPROCADDRESSPROC)gl_dlsym(h, "eglGetProcAddress")};
    if (!l.GetProcAddress) {
        snprintf(err, errlen, "libEGL.so.1 has no eglGetProcAddress");
        return 0;
    }
    l.QueryString = (PFNEGLQUERYSTRINGPROC)l.GetProcAddress("eglQueryString");
    const char *client = l.QueryString ? l.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS) : NULL;
    if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
        snprintf(err, errlen, "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)");
        return 0;
    }
    l.GetPlatformDisplay = (PFNEGLGETPLATFORMDISPLAYEXTPROC)l.GetProcAddress("eglGetPlatformDisplayEXT");
    l.Initialize = (PFNEGLINITIALIZEPROC)l.GetProcAddress("eglInitialize");
    l.BindAPI = (PFNEGLBINDAPIPROC)l.GetProcAddress("eglBindAPI");
    l.ChooseConfig = (PFNEGLCHOOSECONFIGPROC)l.GetProcAddress("eglChooseConfig");
    l.CreateContext = (PFNEGLCREATECONTEXTPROC)l.GetProcAddress("eglCreateContext");
    l.DestroyContext = (PFNEGLDESTROYCONTEXTPROC)l.GetProcAddress("eglDestroyContext");
    l.MakeCurrent = (PFNEGLMAKECURRENTPROC)l.GetProcAddress("eglMakeCurrent");
    if (!l.GetPlatformDisplay || !l.Initialize || !l.BindAPI || !l.ChooseConfig || !l.CreateContext || !l.DestroyContext ||
        !l.MakeCurrent) {
        snprintf(err, errlen, "libEGL.so.1 lacks EGL 1.4's entry points");
        return 0;
    }
    lib = l;
    return 1;
}

typedef struct egl_state {
    EGLDisplay dpy;
    EGLContext ctx;
} egl_state;

static int make_current(void *state)
{
    egl_state *s = state;
    return lib.MakeCurrent(s->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, s->ctx) == EGL_TRUE;
}

/* The display is the process's one surfaceless display, left initialized:
 * eglTerminate would end every other reference's context with it. */
static void destroy(void *state)
{
    egl_state *s = state;
    if (s->ctx != EGL_NO_CONTEXT) {
        lib.MakeCurrent(s->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        lib.DestroyContext(s->dpy, s->ctx);
    }
    free(s);
}

/* A core context of 4.5, else 3.3: with no config where the display allows it, else any GL config. */
static EGLContext core_context(EGLDisplay dpy)
{
    EGLConfig cfg = EGL_NO_CONFIG_KHR;
    if (!has_extension(lib.QueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLint n = 0;
        if (!lib.ChooseConfig(dpy, want, &cfg, 1, &n) || n < 1)
            return EGL_NO_CONTEXT;
    }
    static const int versions[2][2] = {{4, 5}, {3, 3}};
    EGLContext ctx = EGL_NO_CONTEXT;
    for (int v = 0; v < 2 && ctx == EGL_NO_CONTEXT; v++) {
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, versions[v][0], EGL_CONTEXT_MINOR_VERSION, versions[v][1],
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        ctx = lib.CreateContext(dpy, cfg, EGL_NO_CONTEXT, attribs);
    }
    return ctx;
}

static void *create(char *err, size_t errlen)
{
    if (!load_lib(err, errlen))
        return NULL;
    egl_state *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    s->ctx = EGL_NO_CONTEXT;
    EGLint major, minor;
    s->dpy = lib.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (s->dpy == EGL_NO_DISPLAY || !lib.Initialize(s->dpy, &major, &minor))
        snprintf(err, errlen, "EGL could not initialize the surfaceless platform");
    else if (!has_extension(lib.QueryString(s->dpy, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
        snprintf(err, errlen, "EGL's surfaceless display lacks EGL_KHR_surfaceless_context");
    else if (!lib.BindAPI(EGL_OPENGL_API) || (s->ctx = core_context(s->dpy)) == EGL_NO_CONTEXT)
        snprintf(err, errlen, "EGL could not create a core-profile GL 3.3 context");
    else if (make_current(s))
        return s;
    else
        snprintf(err, errlen, "EGL could not make its context current");
    destroy(s);
    return NULL;
}

static void release(void *state)
{
    egl_state *s = state;
    lib.MakeCurrent(s->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

static gl_proc getproc(void *state, const char *name)
{
    (void)state;
    return (gl_proc)lib.GetProcAddress(name);
}

const gl_backend_ops gl_backend_egl = {"EGL surfaceless", create, destroy, make_current, release, getproc};
