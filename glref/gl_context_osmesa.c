/* gl_context_osmesa.c - the OSMesa backend of gl_context.h: libOSMesa.so.8
 * loaded at run time, a GL 4.5 (or 3.3) core context on Mesa's software
 * rasterizer, current on a 1x1 off-screen buffer (the reference draws into
 * its own framebuffer objects).  GALLIUM_DRIVER=softpipe selects softpipe
 * instead of llvmpipe. */
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include "gl_backend.h"

/* libOSMesa's entry points, loaded once and never unloaded (Mesa keeps
 * per-process state that outlives its contexts). */
static struct osmesa_lib {
    __typeof__(&OSMesaCreateContextAttribs) CreateContextAttribs;
    __typeof__(&OSMesaMakeCurrent) MakeCurrent;
    __typeof__(&OSMesaDestroyContext) DestroyContext;
    __typeof__(&OSMesaGetProcAddress) GetProcAddress;
} lib;

static int load_lib(char *err, size_t errlen)
{
    if (lib.GetProcAddress)
        return 1;
    void *h = gl_dlopen("libOSMesa.so.8", "OSMesa", "; try --gl egl", err, errlen);
    if (!h)
        return 0;
    struct osmesa_lib l = {
        (__typeof__(l.CreateContextAttribs))gl_dlsym(h, "OSMesaCreateContextAttribs"),
        (__typeof__(l.MakeCurrent))gl_dlsym(h, "OSMesaMakeCurrent"),
        (__typeof__(l.DestroyContext))gl_dlsym(h, "OSMesaDestroyContext"),
        (__typeof__(l.GetProcAddress))gl_dlsym(h, "OSMesaGetProcAddress")};
    if (!l.CreateContextAttribs || !l.MakeCurrent || !l.DestroyContext || !l.GetProcAddress) {
        snprintf(err, errlen, "libOSMesa.so.8 lacks OSMesaCreateContextAttribs (Mesa 11.2 or later needed)");
        return 0;
    }
    lib = l;
    return 1;
}

typedef struct osmesa_state {
    OSMesaContext ctx;
    unsigned char pixel[4];
} osmesa_state;

static int make_current(void *state)
{
    osmesa_state *s = state;
    return lib.MakeCurrent(s->ctx, s->pixel, GL_UNSIGNED_BYTE, 1, 1);
}

static void destroy(void *state)
{
    osmesa_state *s = state;
    if (s->ctx)
        lib.DestroyContext(s->ctx);
    free(s);
}

static void *create(char *err, size_t errlen)
{
    if (!load_lib(err, errlen))
        return NULL;
    osmesa_state *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    static const int versions[2][2] = {{4, 5}, {3, 3}};
    for (int v = 0; v < 2 && !s->ctx; v++) {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, versions[v][0], OSMESA_CONTEXT_MINOR_VERSION, versions[v][1], 0};
        s->ctx = lib.CreateContextAttribs(attribs, NULL);
    }
    if (!s->ctx || !make_current(s)) {
        snprintf(err, errlen, "OSMesa could not create a core-profile GL 3.3 context");
        destroy(s);
        return NULL;
    }
    return s;
}

static void release(void *state)
{
    (void)state;
    lib.MakeCurrent(NULL, NULL, 0, 0, 0);
}

static gl_proc getproc(void *state, const char *name)
{
    (void)state;
    return (gl_proc)lib.GetProcAddress(name);
}

const gl_backend_ops gl_backend_osmesa = {"OSMesa", create, destroy, make_current, release, getproc};
