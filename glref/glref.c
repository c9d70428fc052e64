/* glref.c - the reference renderer (see glref.h): a framebuffer object with
 * float colour and normal attachments, one program per interpolation, the
 * scene's meshes in vertex buffers. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "gl_context.h"
#include "glref.h"
#include "glref_internal.h"
#include "nrm/mat4.h"
#include "nrm/raster.h"

#define MAX_LIGHTS 8

typedef struct gl_mesh { GLuint vao, vbo[2], ibo; GLsizei count; const nrm_mesh *m; } gl_mesh;

struct glref {
    gl_context *ctx;
    int w, h;
    GLuint fbo, tex[2], depth;
    GLuint prog[2];      /* nlerp, [perspective] */
    GLuint span_prog[2]; /* the span models, [perspective]; 0 where GLSL 4.00 is missing */
    gl_mesh *meshes;
    size_t nmeshes;
    const nrm_scene *scene;
    float vp[16];
    nrm_vec3 eye;
    glref_timing t;
    char description[512];
};

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

/* Compile src followed by src2 (NULL: nothing) with INTERP replaced by interp. */
static GLuint shader(GLenum type, const char *src, const char *src2, const char *interp, char *err, size_t errlen)
{
    size_t n = strlen(src) + (src2 ? strlen(src2) : 0) + 64;
    char *text = malloc(n * 2), *o = text;
    if (!text) {
        snprintf(err, errlen, "out of memory");
        return 0;
    }
    for (int part = 0; part < 2; part++)
        for (const char *p = part ? src2 : src; p && *p;) { /* replace each "INTERP" */
            if (strncmp(p, "INTERP", 6) == 0) { o += sprintf(o, "%s", interp); p += 6; }
            else *o++ = *p++;
        }
    *o = '\0';
    GLuint s = glCreateShader(type);
    const GLchar *srcs[1] = {text};
    glShaderSource(s, 1, srcs, NULL);
    glCompileShader(s);
    free(text);
    GLint ok;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        for (char *c = log; *c; c++) if (*c == '\n') *c = ' ';
        snprintf(err, errlen, "GLSL: %s", log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

/* Link vertex (and geometry) and fragment sources with INTERP = interp. */
static GLuint program(const char *vsrc, const char *gsrc, const char *fsrc, const char *fsrc2, const char *interp,
                      char *err, size_t errlen)
{
    GLuint sh[3] = {shader(GL_VERTEX_SHADER, vsrc, NULL, interp, err, errlen), 0, 0};
    if (sh[0] && gsrc) sh[1] = shader(GL_GEOMETRY_SHADER, gsrc, NULL, interp, err, errlen);
    if (sh[0] && (sh[1] || !gsrc)) sh[2] = shader(GL_FRAGMENT_SHADER, fsrc, fsrc2, interp, err, errlen);
    GLuint p = 0;
    if (sh[2]) {
        p = glCreateProgram();
        for (int i = 0; i < 3; i++) if (sh[i]) glAttachShader(p, sh[i]);
        glLinkProgram(p);
        GLint ok;
        glGetProgramiv(p, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[400];
            glGetProgramInfoLog(p, sizeof log, NULL, log);
            for (char *c = log; *c; c++) if (*c == '\n') *c = ' ';
            snprintf(err, errlen, "GLSL: the program does not link: %s", log);
            glDeleteProgram(p);
            p = 0;
        }
    }
    for (int i = 0; i < 3; i++) if (sh[i]) glDeleteShader(sh[i]);
    return p;
}

glref *glref_create(int w, int h, char *err, size_t errlen)
{
    if (w < 1 || h < 1 || w > NRM_RASTER_MAX_SIZE || h > NRM_RASTER_MAX_SIZE) {
        snprintf(err, errlen, "image size %dx%d out of range", w, h);
        return NULL;
    }
    glref *g = calloc(1, sizeof *g);
    if (!g) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    double t0 = now_ms();
    g->ctx = gl_context_create(err, errlen);
    if (!g->ctx) {
        free(g);
        return NULL;
    }
    g->t.context_ms = now_ms() - t0;
    g->w = w;
    g->h = h;
    glGenFramebuffers(1, &g->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo);
    glGenTextures(2, g->tex);
    for (int i = 0; i < 2; i++) {
        glBindTexture(GL_TEXTURE_2D, g->tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, NULL);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, g->tex[i], 0);
    }
    glGenRenderbuffers(1, &g->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, g->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g->depth);
    const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, bufs);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        snprintf(err, errlen, "GL: the float framebuffer is incomplete (out of memory?)");
        glref_destroy(g);
        return NULL;
    }
    t0 = now_ms();
    g->prog[0] = program(glref_vertex_src, NULL, glref_fragment_nlerp_src, NULL, "noperspective", err, errlen);
    g->prog[1] = g->prog[0] ? program(glref_vertex_src, NULL, glref_fragment_nlerp_src, NULL, "smooth", err, errlen) : 0;
    char e2[300] = "";
    if (g->prog[1]) { /* optional: the span models need GLSL 4.00 */
        g->span_prog[0] = program(glref_vertex_span_src, glref_geometry_span_src, glref_fragment_span_src, glref_fragment_span_main_src,
                                  "noperspective", e2, sizeof e2);
        g->span_prog[1] = program(glref_vertex_span_src, glref_geometry_span_src, glref_fragment_span_src, glref_fragment_span_main_src,
                                  "smooth", e2, sizeof e2);
    }
    glFinish();
    g->t.compile_ms = now_ms() - t0;
    if (!g->prog[1]) {
        glref_destroy(g);
        return NULL;
    }
    glViewport(0, 0, w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    snprintf(g->description, sizeof g->description, "%s%s%.180s", gl_context_describe(g->ctx),
             g->span_prog[1] ? "" : "; span models unavailable: ", g->span_prog[1] ? "" : e2);
    return g;
}

static void unload(glref *g)
{
    for (size_t i = 0; i < g->nmeshes; i++) {
        glDeleteVertexArrays(1, &g->meshes[i].vao);
        glDeleteBuffers(2, g->meshes[i].vbo);
        glDeleteBuffers(1, &g->meshes[i].ibo);
    }
    free(g->meshes);
    g->meshes = NULL;
    g->nmeshes = 0;
}

void glref_destroy(glref *g)
{
    if (!g)
        return;
    if (g->ctx)
        gl_context_make_current(g->ctx);
    unload(g);
    for (int i = 0; i < 2; i++) {
        if (g->prog[i]) glDeleteProgram(g->prog[i]);
        if (g->span_prog[i]) glDeleteProgram(g->span_prog[i]);
    }
    glDeleteTextures(2, g->tex);
    glDeleteRenderbuffers(1, &g->depth);
    glDeleteFramebuffers(1, &g->fbo);
    gl_context_destroy(g->ctx);
    free(g);
}

const char *glref_describe(const glref *g) { return g->description; }
const glref_timing *glref_timings(const glref *g) { return &g->t; }

void glref_release(glref *g)
{
    (void)g;
    gl_context_release();
}

void glref_camera_changed(glref *g)
{
    float proj[16], inv[16];
    const nrm_scene *s = g->scene;
    if (!s)
        return;
    nrm_render_projection(s, g->w, g->h, proj);
    nrm_mat4_mul(g->vp, proj, s->camera.view);
    nrm_mat4_invert(inv, s->camera.view);
    g->eye = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
}

nrm_status glref_load(glref *g, const nrm_scene *s)
{
    if (!s || !s->has_camera || s->light_count > MAX_LIGHTS)
        return NRM_E_ARG;
    if (!gl_context_make_current(g->ctx))
        return NRM_E_UNSUPPORTED;
    double t0 = now_ms();
    unload(g);
    g->meshes = calloc(s->mesh_count ? s->mesh_count : 1, sizeof *g->meshes);
    if (!g->meshes)
        return NRM_E_NOMEM;
    for (size_t i = 0; i < s->mesh_count; i++) {
        const nrm_mesh *m = &s->meshes[i];
        gl_mesh *gm = &g->meshes[g->nmeshes++];
        gm->m = m;
        gm->count = (GLsizei)(3 * m->triangle_count);
        glGenVertexArrays(1, &gm->vao);
        glBindVertexArray(gm->vao);
        glGenBuffers(2, gm->vbo);
        const float *attr[2] = {m->positions, m->normals};
        for (int k = 0; k < 2; k++) {
            glBindBuffer(GL_ARRAY_BUFFER, gm->vbo[k]);
            glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(12 * m->vertex_count), attr[k], GL_STATIC_DRAW);
            glVertexAttribPointer((GLuint)k, 3, GL_FLOAT, GL_FALSE, 12, NULL);
            glEnableVertexAttribArray((GLuint)k);
        }
        glGenBuffers(1, &gm->ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gm->ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(12 * m->triangle_count), m->indices, GL_STATIC_DRAW);
    }
    g->scene = s;
    glref_camera_changed(g);
    glFinish();
    g->t.upload_ms = now_ms() - t0;
    return NRM_OK;
}

static void set_uniforms(GLuint p, const glref *g)
{
    const nrm_scene *s = g->scene;
    glUniformMatrix4fv(glGetUniformLocation(p, "u_vp"), 1, GL_FALSE, g->vp);
    glUniform3f(glGetUniformLocation(p, "u_eye"), g->eye.x, g->eye.y, g->eye.z);
    glUniform1i(glGetUniformLocation(p, "u_nlights"), (GLint)s->light_count);
    for (size_t i = 0; i < s->light_count; i++) {
        char name[32];
        const nrm_light *l = &s->lights[i];
        nrm_vec3 v = l->type == NRM_LIGHT_DIRECTIONAL ? l->direction : l->position;
        snprintf(name, sizeof name, "u_ltype[%zu]", i);
        glUniform1i(glGetUniformLocation(p, name), l->type == NRM_LIGHT_DIRECTIONAL ? 0 : 1);
        snprintf(name, sizeof name, "u_lvec[%zu]", i);
        glUniform3f(glGetUniformLocation(p, name), v.x, v.y, v.z);
        snprintf(name, sizeof name, "u_lcolor[%zu]", i);
        glUniform3fv(glGetUniformLocation(p, name), 1, l->color);
    }
}

nrm_status glref_draw(glref *g, nrm_model model, int perspective, double *ms)
{
    if (!g->scene)
        return NRM_E_ARG;
    if ((unsigned)model >= NRM_MODEL_COUNT)
        return NRM_E_ARG;
    if (!gl_context_make_current(g->ctx))
        return NRM_E_UNSUPPORTED;
    GLuint p = model == NRM_MODEL_NLERP ? g->prog[perspective ? 1 : 0] : g->span_prog[perspective ? 1 : 0];
    if (!p)
        return NRM_E_UNSUPPORTED;
    double t0 = now_ms();
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(p);
    set_uniforms(p, g);
    if (model != NRM_MODEL_NLERP) {
        glUniform1i(glGetUniformLocation(p, "u_span_model"), (GLint)model);
        glUniform1i(glGetUniformLocation(p, "u_persp"), perspective ? 1 : 0);
        glUniform2f(glGetUniformLocation(p, "u_size"), (float)g->w, (float)g->h);
    }
    for (size_t i = 0; i < g->nmeshes; i++) {
        const gl_mesh *gm = &g->meshes[i];
        const nrm_material *mt = &g->scene->materials[gm->m->material];
        float nm[9];
        if (!nrm_mat4_normal_matrix(nm, gm->m->model))
            continue; /* as the software rasterizer: a singular transform draws nothing */
        glUniformMatrix4fv(glGetUniformLocation(p, "u_model"), 1, GL_FALSE, gm->m->model);
        glUniformMatrix3fv(glGetUniformLocation(p, "u_nmat"), 1, GL_FALSE, nm);
        glUniform3fv(glGetUniformLocation(p, "u_ambient"), 1, mt->ambient);
        glUniform3fv(glGetUniformLocation(p, "u_diffuse"), 1, mt->diffuse);
        glUniform3fv(glGetUniformLocation(p, "u_specular"), 1, mt->specular);
        glUniform1f(glGetUniformLocation(p, "u_shininess"), mt->shininess);
        glBindVertexArray(gm->vao);
        glDrawElements(GL_TRIANGLES, gm->count, GL_UNSIGNED_INT, NULL);
    }
    glFinish();
    if (ms)
        *ms = now_ms() - t0;
    return glGetError() == GL_NO_ERROR ? NRM_OK : NRM_E_NOMEM;
}

void glref_read(glref *g, float *rgb, float *normals)
{
    float *row = malloc(4 * sizeof(float) * (size_t)g->w * (size_t)g->h);
    if (!row || !gl_context_make_current(g->ctx)) {
        free(row);
        return;
    }
    float *dst[2] = {rgb, normals};
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo);
    for (int k = 0; k < 2; k++) {
        if (!dst[k])
            continue;
        glReadBuffer(GL_COLOR_ATTACHMENT0 + (GLenum)k);
        glReadPixels(0, 0, g->w, g->h, GL_RGBA, GL_FLOAT, row);
        for (int y = 0; y < g->h; y++) /* GL's rows are bottom-up */
            for (int x = 0; x < g->w; x++)
                for (int c = 0; c < 3; c++)
                    dst[k][3 * ((size_t)y * g->w + x) + c] = row[4 * ((size_t)(g->h - 1 - y) * g->w + x) + c];
    }
    free(row);
}
