/* gl_context_osmesa.c - the OSMesa backend of gl_context.h: a GL 4.5 (or
 * 3.3) core context on Mesa's software rasterizer, current on a 1x1
 * off-screen buffer (the reference draws into its own framebuffer object).
 * GALLIUM_DRIVER=softpipe selects softpipe instead of llvmpipe. */
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/glcorearb.h>
#include <stdio.h>
#include <stdlib.h>
#include "gl_context.h"

struct gl_context {
    OSMesaContext ctx;
    unsigned char pixel[4];
    char description[256];
};

gl_context *gl_context_create(char *err, size_t errlen)
{
    gl_context *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    static const int versions[2][2] = {{4, 5}, {3, 3}};
    for (int v = 0; v < 2 && !c->ctx; v++) {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, versions[v][0], OSMESA_CONTEXT_MINOR_VERSION, versions[v][1], 0};
        c->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    }
    if (!c->ctx || !OSMesaMakeCurrent(c->ctx, c->pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        snprintf(err, errlen, "OSMesa could not create a core-profile GL 3.3 context");
        gl_context_destroy(c);
        return NULL;
    }
    snprintf(c->description, sizeof c->description, "OSMesa: %s, %s", (const char *)glGetString(GL_VERSION),
             (const char *)glGetString(GL_RENDERER));
    return c;
}

void gl_context_destroy(gl_context *c)
{
    if (!c)
        return;
    if (c->ctx)
        OSMesaDestroyContext(c->ctx);
    free(c);
}

const char *gl_context_describe(const gl_context *c) { return c->description; }

int gl_context_make_current(gl_context *c)
{
    return c && OSMesaMakeCurrent(c->ctx, c->pixel, GL_UNSIGNED_BYTE, 1, 1);
}

void gl_context_release(void)
{
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
}
