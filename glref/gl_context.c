/* gl_context.c - gl_context.h over the backends of gl_backend.h: the context
 * made, its entry points fetched, its description. */
#include <stdio.h>
#include <stdlib.h>
#include "gl_backend.h"
#include "gl_context.h"

struct gl_context {
    const gl_backend_ops *ops;
    void *state;
    gl_api api;
    char description[256];
};

static const gl_backend_ops *backend_ops(glref_backend b)
{
    switch (b) {
    case GLREF_OSMESA: return &gl_backend_osmesa;
    case GLREF_EGL: return &gl_backend_egl;
    }
    return NULL;
}

/* Every entry point of gl_api.h; 0, naming the first one missing, if any is. */
static int load_api(gl_context *c, char *err, size_t errlen)
{
#define GLREF_GL_LOAD_(type_, fn_)                                                                \
    if (!(c->api.fn_ = (type_)c->ops->getproc(c->state, "gl" #fn_))) {                            \
        snprintf(err, errlen, "%s: the GL context has no gl%s", c->ops->name, #fn_);             \
        return 0;                                                                                 \
    }
    GLREF_GL_FUNCTIONS(GLREF_GL_LOAD_)
#undef GLREF_GL_LOAD_
    return 1;
}

gl_context *gl_context_create(glref_backend b, char *err, size_t errlen)
{
    gl_context *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    c->ops = backend_ops(b);
    if (!c->ops || !(c->state = c->ops->create(err, errlen)) || !load_api(c, err, errlen)) {
        if (!c->ops)
            snprintf(err, errlen, "unknown GL backend %d", (int)b);
        gl_context_destroy(c);
        return NULL;
    }
    snprintf(c->description, sizeof c->description, "%s: %s, %s", c->ops->name,
             (const char *)c->api.GetString(GL_VERSION), (const char *)c->api.GetString(GL_RENDERER));
    return c;
}

void gl_context_destroy(gl_context *c)
{
    if (!c)
        return;
    if (c->state)
        c->ops->destroy(c->state);
    free(c);
}

const gl_api *gl_context_api(const gl_context *c) { return &c->api; }
const char *gl_context_describe(const gl_context *c) { return c->description; }
int gl_context_make_current(gl_context *c) { return c && c->ops->make_current(c->state); }

void gl_context_release(gl_context *c)
{
    if (c)
        c->ops->release(c->state);
}
