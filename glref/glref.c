/* glref.c - the reference renderer (see glref.h): the error path's
 * framebuffer object with float colour and normal attachments, the timed
 * path's with an sRGB RGBA8 colour and a 24-bit depth, the programs
 * (glref_program.c), the scene's meshes in vertex buffers. */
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

/* A framebuffer object: its colour attachments (textures), its depth (a renderbuffer). */
typedef struct gl_target { GLuint fbo, color[2], depth; } gl_target;

struct glref {
    gl_context *ctx;
    const gl_api *gl;
    int w, h;
    gl_target error;              /* RGBA32F colour, RGBA32F normal, D32F */
    gl_target timed;              /* SRGB8_ALPHA8 colour, D24; made on the first timed draw */
    glref_program prog[2];        /* nlerp, [perspective] */
    glref_program span_prog[2];   /* the span models, [perspective]; id 0 where GLSL 4.00 is missing */
    glref_program timed_prog[2][2]; /* [perspective][specular], for the loaded scene; made on demand */
    gl_mesh *meshes;
    size_t nmeshes;
    const nrm_scene *scene;
    float vp[16];
    nrm_vec3 eye;
    glref_timing t;
    char description[512];
    char timed_description[160];
};

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

const char *glref_backend_name(glref_backend b) { return b == GLREF_EGL ? "egl" : "osmesa"; }

int glref_backend_parse(const char *s, glref_backend *out)
{
    for (int b = 0; b < GLREF_BACKEND_COUNT; b++)
        if (strcmp(s, glref_backend_name((glref_backend)b)) == 0) { *out = (glref_backend)b; return 1; }
    return 0;
}

/* A framebuffer of ncolor colour textures of colour_format and a depth of
 * depth_format; 0 when GL cannot complete it. */
static int target_create(glref *g, gl_target *t, int ncolor, GLenum color_format, GLenum depth_format)
{
    const gl_api *gl = g->gl;
    gl->GenFramebuffers(1, &t->fbo);
    gl->BindFramebuffer(GL_FRAMEBUFFER, t->fbo);
    gl->GenTextures(ncolor, t->color);
    for (int i = 0; i < ncolor; i++) {
        gl->BindTexture(GL_TEXTURE_2D, t->color[i]);
        gl->TexImage2D(GL_TEXTURE_2D, 0, (GLint)color_format, g->w, g->h, 0, GL_RGBA,
                       color_format == GL_RGBA32F ? GL_FLOAT : GL_UNSIGNED_BYTE, NULL);
        gl->FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + (GLenum)i, GL_TEXTURE_2D, t->color[i], 0);
    }
    gl->GenRenderbuffers(1, &t->depth);
    gl->BindRenderbuffer(GL_RENDERBUFFER, t->depth);
    gl->RenderbufferStorage(GL_RENDERBUFFER, depth_format, g->w, g->h);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t->depth);
    const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    gl->DrawBuffers(ncolor, bufs);
    return gl->CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

static void target_destroy(glref *g, gl_target *t)
{
    if (!t->fbo)
        return;
    g->gl->DeleteTextures(2, t->color);
    g->gl->DeleteRenderbuffers(1, &t->depth);
    g->gl->DeleteFramebuffers(1, &t->fbo);
    *t = (gl_target){0};
}

/* The error path's programs: nlerp (required) and the span models (GLSL 4.00, optional). */
static int error_programs(glref *g, char *err, size_t errlen)
{
    static const char *const interp[2] = {"noperspective", "smooth"};
    char e2[300] = "";
    for (int p = 0; p < 2; p++) {
        /* the fragment's parts in order: the shading, the lights, the inputs (and helpers) and main */
        const glref_program_src nlerp = {330, 1, glref_vertex_src, NULL,
                                         {glref_shading_src, glref_lights_uniform_src, glref_fragment_nlerp_src, NULL},
                                         interp[p]};
        const glref_program_src span = {400, 1, glref_vertex_span_src, glref_geometry_span_src,
                                        {glref_fragment_span_src, glref_shading_src, glref_lights_uniform_src,
                                         glref_fragment_span_main_src, NULL}, interp[p]};
        if (!glref_program_build(g->gl, &nlerp, &g->prog[p], err, errlen))
            return 0;
        if (p == 0 || g->span_prog[0].id)
            glref_program_build(g->gl, &span, &g->span_prog[p], e2, sizeof e2);
    }
    if (!g->span_prog[1].id && g->span_prog[0].id) {
        g->gl->DeleteProgram(g->span_prog[0].id);
        g->span_prog[0].id = 0;
    }
    snprintf(g->description, sizeof g->description, "%s%s%.180s", gl_context_describe(g->ctx),
             g->span_prog[1].id ? "" : "; span models unavailable: ", g->span_prog[1].id ? "" : e2);
    return 1;
}

glref *glref_create(const glref_config *cfg, int w, int h, char *err, size_t errlen)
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
    if (cfg->threads > 0) {
        char n[16];
        snprintf(n, sizeof n, "%d", cfg->threads);
        setenv("LP_NUM_THREADS", n, 1);
    }
    double t0 = now_ms();
    g->ctx = gl_context_create(cfg->backend, err, errlen);
    if (!g->ctx) {
        free(g);
        return NULL;
    }
    g->gl = gl_context_api(g->ctx);
    g->t.context_ms = now_ms() - t0;
    g->w = w;
    g->h = h;
    if (!target_create(g, &g->error, 2, GL_RGBA32F, GL_DEPTH_COMPONENT32F)) {
        snprintf(err, errlen, "GL: the float framebuffer is incomplete (out of memory?)");
        glref_destroy(g);
        return NULL;
    }
    t0 = now_ms();
    int ok = error_programs(g, err, errlen);
    g->gl->Finish();
    g->t.compile_ms = now_ms() - t0;
    if (!ok) {
        glref_destroy(g);
        return NULL;
    }
    g->gl->Viewport(0, 0, w, h);
    g->gl->Enable(GL_DEPTH_TEST);
    g->gl->DepthFunc(GL_LESS);
    g->gl->Disable(GL_CULL_FACE);
    return g;
}

static void delete_programs(glref *g, glref_program *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (p[i].id) {
            g->gl->DeleteProgram(p[i].id);
            p[i].id = 0;
        }
}

static void unload(glref *g)
{
    for (size_t i = 0; i < g->nmeshes; i++) {
        g->gl->DeleteVertexArrays(1, &g->meshes[i].vao);
        g->gl->DeleteBuffers(2, g->meshes[i].vbo);
        g->gl->DeleteBuffers(1, &g->meshes[i].ibo);
    }
    free(g->meshes);
    g->meshes = NULL;
    g->nmeshes = 0;
    delete_programs(g, &g->timed_prog[0][0], 4);
    g->timed_description[0] = '\0';
}

void glref_destroy(glref *g)
{
    if (!g)
        return;
    if (g->ctx && gl_context_make_current(g->ctx)) {
        unload(g);
        delete_programs(g, g->prog, 2);
        delete_programs(g, g->span_prog, 2);
        target_destroy(g, &g->error);
        target_destroy(g, &g->timed);
    }
    gl_context_destroy(g->ctx);
    free(g);
}

const char *glref_describe(const glref *g) { return g->description; }
const glref_timing *glref_timings(const glref *g) { return &g->t; }
const char *glref_timed_describe(const glref *g) { return g->timed_description; }
void glref_release(glref *g) { gl_context_release(g->ctx); }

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
    const gl_api *gl = g->gl;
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
        gl->GenVertexArrays(1, &gm->vao);
        gl->BindVertexArray(gm->vao);
        gl->GenBuffers(2, gm->vbo);
        const float *attr[2] = {m->positions, m->normals};
        for (int k = 0; k < 2; k++) {
            gl->BindBuffer(GL_ARRAY_BUFFER, gm->vbo[k]);
            gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(12 * m->vertex_count), attr[k], GL_STATIC_DRAW);
            gl->VertexAttribPointer((GLuint)k, 3, GL_FLOAT, GL_FALSE, 12, NULL);
            gl->EnableVertexAttribArray((GLuint)k);
        }
        gl->GenBuffers(1, &gm->ibo);
        gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, gm->ibo);
        gl->BufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(12 * m->triangle_count), m->indices, GL_STATIC_DRAW);
    }
    g->scene = s;
    glref_camera_changed(g);
    gl->Finish();
    g->t.upload_ms = now_ms() - t0;
    return NRM_OK;
}

/* The error path's lights, as uniforms. */
static void set_lights(const glref *g, GLuint p)
{
    const gl_api *gl = g->gl;
    const nrm_scene *s = g->scene;
    gl->Uniform1i(gl->GetUniformLocation(p, "u_nlights"), (GLint)s->light_count);
    for (size_t i = 0; i < s->light_count; i++) {
        char name[32];
        const nrm_light *l = &s->lights[i];
        nrm_vec3 v = l->type == NRM_LIGHT_DIRECTIONAL ? l->direction : l->position;
        snprintf(name, sizeof name, "u_ltype[%zu]", i);
        gl->Uniform1i(gl->GetUniformLocation(p, name), l->type == NRM_LIGHT_DIRECTIONAL ? 0 : 1);
        snprintf(name, sizeof name, "u_lvec[%zu]", i);
        gl->Uniform3f(gl->GetUniformLocation(p, name), v.x, v.y, v.z);
        snprintf(name, sizeof name, "u_lcolor[%zu]", i);
        gl->Uniform3fv(gl->GetUniformLocation(p, name), 1, l->color);
    }
}

/* Clear target t and draw every mesh, each with progs[has_specular] (both
 * the same program on the error path); *ms from the clear to glFinish(). */
static nrm_status draw_meshes(glref *g, const gl_target *t, const glref_program *progs[2], double *ms)
{
    const gl_api *gl = g->gl;
    double t0 = now_ms();
    gl->BindFramebuffer(GL_FRAMEBUFFER, t->fbo);
    gl->ClearColor(0, 0, 0, 0);
    gl->ClearDepth(1.0);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const glref_program *cur = NULL;
    for (size_t i = 0; i < g->nmeshes; i++) {
        const gl_mesh *gm = &g->meshes[i];
        const nrm_material *mt = &g->scene->materials[gm->m->material];
        float nm[9];
        if (!nrm_mat4_normal_matrix(nm, gm->m->model))
            continue; /* as the software rasterizer: a singular transform draws nothing */
        const glref_program *p = progs[nrm_material_has_specular(mt)];
        if (p != cur) {
            gl->UseProgram(p->id);
            gl->UniformMatrix4fv(p->vp, 1, GL_FALSE, g->vp);
            gl->Uniform3f(p->eye, g->eye.x, g->eye.y, g->eye.z);
            cur = p;
        }
        int back = nrm_mesh_back_sign(g->scene, gm->m);
        if (back) { /* back faces culled, as the software rasterizer culls them (nrm/raster.h) */
            gl->Enable(GL_CULL_FACE);
            gl->CullFace(GL_BACK);
            gl->FrontFace(back < 0 ? GL_CW : GL_CCW);
        } else {
            gl->Disable(GL_CULL_FACE);
        }
        gl->UniformMatrix4fv(p->model, 1, GL_FALSE, gm->m->model);
        gl->UniformMatrix3fv(p->nmat, 1, GL_FALSE, nm);
        gl->Uniform3fv(p->ambient, 1, mt->ambient);
        gl->Uniform3fv(p->diffuse, 1, mt->diffuse);
        gl->Uniform3fv(p->specular, 1, mt->specular);
        gl->Uniform1f(p->shininess, mt->shininess);
        gl->BindVertexArray(gm->vao);
        gl->DrawElements(GL_TRIANGLES, gm->count, GL_UNSIGNED_INT, NULL);
    }
    gl->Finish();
    if (ms)
        *ms = now_ms() - t0;
    return gl->GetError() == GL_NO_ERROR ? NRM_OK : NRM_E_NOMEM;
}

nrm_status glref_draw(glref *g, nrm_model model, int perspective, double *ms)
{
    if (!g->scene || (unsigned)model >= NRM_MODEL_COUNT)
        return NRM_E_ARG;
    if (!gl_context_make_current(g->ctx))
        return NRM_E_UNSUPPORTED;
    const glref_program *p = model == NRM_MODEL_NLERP ? &g->prog[perspective ? 1 : 0] : &g->span_prog[perspective ? 1 : 0];
    if (!p->id)
        return NRM_E_UNSUPPORTED;
    const gl_api *gl = g->gl;
    gl->UseProgram(p->id); /* the uniforms that draw_meshes does not set */
    set_lights(g, p->id);
    if (model != NRM_MODEL_NLERP) {
        gl->Uniform1i(gl->GetUniformLocation(p->id, "u_span_model"), (GLint)model);
        gl->Uniform1i(gl->GetUniformLocation(p->id, "u_persp"), perspective ? 1 : 0);
        gl->Uniform2f(gl->GetUniformLocation(p->id, "u_size"), (float)g->w, (float)g->h);
    }
    gl->Disable(GL_FRAMEBUFFER_SRGB);
    const glref_program *progs[2] = {p, p};
    return draw_meshes(g, &g->error, progs, ms);
}

/* The timed path's target and the loaded scene's programs, on first use. */
static nrm_status timed_prepare(glref *g, int perspective)
{
    if (!g->timed.fbo && !target_create(g, &g->timed, 1, GL_SRGB8_ALPHA8, GL_DEPTH_COMPONENT24)) {
        target_destroy(g, &g->timed);
        return NRM_E_NOMEM;
    }
    glref_program *tp = g->timed_prog[perspective ? 1 : 0];
    if (tp[0].id || tp[1].id)
        return NRM_OK;
    double t0 = now_ms();
    char *lights = glref_lights_constant_src(g->scene), err[300];
    if (!lights)
        return NRM_E_NOMEM;
    int need[2] = {0, 0};
    for (size_t i = 0; i < g->nmeshes; i++)
        need[nrm_material_has_specular(&g->scene->materials[g->meshes[i].m->material])] = 1;
    int ok = 1;
    for (int spec = 0; spec < 2 && ok; spec++) {
        const glref_program_src src = {330, spec, glref_vertex_src, NULL,
                                       {glref_shading_src, lights, glref_fragment_timed_src, NULL},
                                       perspective ? "smooth" : "noperspective"};
        if (need[spec])
            ok = glref_program_build(g->gl, &src, &tp[spec], err, sizeof err);
    }
    free(lights);
    g->gl->Finish();
    g->t.timed_compile_ms = now_ms() - t0;
    size_t dir = 0, n = g->scene->light_count;
    for (size_t i = 0; i < n; i++)
        dir += g->scene->lights[i].type == NRM_LIGHT_DIRECTIONAL;
    snprintf(g->timed_description, sizeof g->timed_description,
             "RGBA8 sRGB + depth 24, the scene's %zu light%s (%zu directional, %zu point) as shader constants%s", n,
             n == 1 ? "" : "s", dir, n - dir, need[1] ? "" : ", no specular term");
    return ok ? NRM_OK : NRM_E_UNSUPPORTED;
}

nrm_status glref_draw_timed(glref *g, int perspective, double *ms)
{
    if (!g->scene)
        return NRM_E_ARG;
    if (!gl_context_make_current(g->ctx))
        return NRM_E_UNSUPPORTED;
    nrm_status st = timed_prepare(g, perspective);
    if (st != NRM_OK)
        return st;
    const glref_program *tp = g->timed_prog[perspective ? 1 : 0];
    const glref_program *progs[2] = {&tp[0], &tp[1]};
    g->gl->Enable(GL_FRAMEBUFFER_SRGB); /* GL encodes linear colour to sRGB as it writes */
    return draw_meshes(g, &g->timed, progs, ms);
}

/* Rows bottom-up from GL into top-down dst, 3 of the 4 channels of each pixel (of elem bytes each). */
static void flip_rgb(const unsigned char *src, unsigned char *dst, int w, int h, size_t elem)
{
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            memcpy(dst + 3 * elem * ((size_t)y * w + x), src + 4 * elem * ((size_t)(h - 1 - y) * w + x), 3 * elem);
}

void glref_read(glref *g, float *rgb, float *normals)
{
    float *all = malloc(4 * sizeof(float) * (size_t)g->w * (size_t)g->h);
    if (!all || !gl_context_make_current(g->ctx)) {
        free(all);
        return;
    }
    float *dst[2] = {rgb, normals};
    g->gl->BindFramebuffer(GL_FRAMEBUFFER, g->error.fbo);
    for (int k = 0; k < 2; k++) {
        if (!dst[k])
            continue;
        g->gl->ReadBuffer(GL_COLOR_ATTACHMENT0 + (GLenum)k);
        g->gl->ReadPixels(0, 0, g->w, g->h, GL_RGBA, GL_FLOAT, all);
        flip_rgb((const unsigned char *)all, (unsigned char *)dst[k], g->w, g->h, sizeof(float));
    }
    free(all);
}

void glref_read_timed(glref *g, uint8_t *rgb)
{
    uint8_t *all = malloc(4 * (size_t)g->w * (size_t)g->h);
    if (!all || !g->timed.fbo || !gl_context_make_current(g->ctx)) {
        free(all);
        return;
    }
    g->gl->BindFramebuffer(GL_FRAMEBUFFER, g->timed.fbo);
    g->gl->ReadBuffer(GL_COLOR_ATTACHMENT0);
    g->gl->ReadPixels(0, 0, g->w, g->h, GL_RGBA, GL_UNSIGNED_BYTE, all);
    flip_rgb(all, rgb, g->w, g->h, 1);
    free(all);
}
