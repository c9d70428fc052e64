/* race_portablegl.c - PortableGL's per-pixel Phong frame beside ours (issue
 * 38), one thread each, in interleaved rounds.  PortableGL
 * (github:rswinkle/PortableGL, one header) is given as a path to its source
 * by tools/bench/race_peers.sh, which compiles this file against it; none
 * of its code is committed here.
 *
 *   race_portablegl SCENE WxH [ROUNDS]
 *
 * PortableGL draws the scene's mesh with glDrawElements, back faces culled,
 * depth LESS, and the shaders a GLSL programmer would write, in C: the
 * vertex shader passes the world normal and position (smooth, perspective-
 * correct), the fragment shader normalizes N, V and H per pixel (local
 * viewer, the scene's one directional light as a constant), Blinn-Phong,
 * and encodes by pow(c, 1/2.2) into its RGBA8 buffer.  Ours is nrm_render's
 * classical frame into sRGB8 and depth, its clear included (race_peer.h:
 * the rounds and the line printed). */
#define PGL_PREFIX_TYPES
#define PGL_EXCLUDE_STUBS
#define PORTABLEGL_IMPLEMENTATION
#include "portablegl.h"
#include "bench/race_peer.h"
#include "exit_codes.h"
#include "nrm/mat4.h"
#include "nrm/raster.h"

typedef struct uniforms {
    float mvp[16], model[16], nm[9]; /* column-major */
    float eye[3], l[3], lc[3], ka[3], kd[3], ks[3], shininess;
} uniforms;

static void vs(float *out, pgl_vec4 *attr, Shader_Builtins *b, void *uni)
{
    const uniforms *u = uni;
    const float p[4] = {attr[0].x, attr[0].y, attr[0].z, 1.0f}, n[3] = {attr[1].x, attr[1].y, attr[1].z};
    float c[4];
    for (int r = 0; r < 4; r++)
        c[r] = u->mvp[r] * p[0] + u->mvp[4 + r] * p[1] + u->mvp[8 + r] * p[2] + u->mvp[12 + r];
    for (int r = 0; r < 3; r++) {
        out[r] = u->nm[r] * n[0] + u->nm[3 + r] * n[1] + u->nm[6 + r] * n[2];
        out[3 + r] = u->model[r] * p[0] + u->model[4 + r] * p[1] + u->model[8 + r] * p[2] + u->model[12 + r];
    }
    b->gl_Position = (pgl_vec4){c[0], c[1], c[2], c[3]};
}

static void unit(float v[3])
{
    float r = 1.0f / sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] *= r; v[1] *= r; v[2] *= r;
}

static void fs(float *in, Shader_Builtins *b, void *uni)
{
    const uniforms *u = uni;
    float n[3] = {in[0], in[1], in[2]}, v[3] = {u->eye[0] - in[3], u->eye[1] - in[4], u->eye[2] - in[5]}, h[3];
    unit(n);
    unit(v);
    for (int k = 0; k < 3; k++)
        h[k] = u->l[k] + v[k];
    unit(h);
    float d = n[0] * u->l[0] + n[1] * u->l[1] + n[2] * u->l[2], s = 0.0f, c[3];
    if (d > 0.0f) {
        float nh = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
        s = nh > 0.0f ? powf(nh, u->shininess) : 0.0f;
    } else {
        d = 0.0f;
    }
    for (int k = 0; k < 3; k++) {
        float x = u->ka[k] + u->lc[k] * (u->kd[k] * d + u->ks[k] * s);
        c[k] = powf(x < 0.0f ? 0.0f : x > 1.0f ? 1.0f : x, 1.0f / 2.2f);
    }
    b->gl_FragColor = (pgl_vec4){c[0], c[1], c[2], 1.0f};
}

typedef struct portablegl { const pix_t *back; size_t n, count; } portablegl;

static void draw(void *ctx)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, (GLsizei)((portablegl *)ctx)->count, GL_UNSIGNED_INT, 0);
}

/* RGBA in memory order: the clear's alpha is 1, its RGB 0 */
static size_t drawn(void *ctx) { return race_peer_lit32(((portablegl *)ctx)->back, ((portablegl *)ctx)->n); }

int main(int argc, char **argv)
{
    race_peer r;
    int rc = race_peer_open(&r, "portablegl", argc, argv);
    if (rc)
        return rc;
    glContext ctx;
    pix_t *back = NULL;
    if (!init_glContext(&ctx, &back, r.w, r.h))
        return EXIT_INTERNAL;
    uniforms u;
    float proj[16], vp[16], inv[16];
    nrm_render_projection(r.s, r.w, r.h, proj);
    nrm_mat4_mul(vp, proj, r.s->camera.view);
    nrm_mat4_mul(u.mvp, vp, r.m->model);
    memcpy(u.model, r.m->model, sizeof u.model);
    nrm_mat4_normal_matrix(u.nm, r.m->model);
    nrm_mat4_invert(inv, r.s->camera.view);
    nrm_vec3 eye = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
    const float e[3] = {eye.x, eye.y, eye.z}, ld[3] = {-r.l->direction.x, -r.l->direction.y, -r.l->direction.z};
    for (int k = 0; k < 3; k++) {
        u.eye[k] = e[k]; u.l[k] = ld[k]; u.lc[k] = r.l->color[k];
        u.ka[k] = r.mt->ambient[k]; u.kd[k] = r.mt->diffuse[k]; u.ks[k] = r.mt->specular[k];
    }
    u.shininess = r.mt->shininess;
    GLuint buf[3];
    glGenBuffers(3, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizei)(12 * r.m->vertex_count), r.m->positions, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, 0);
    glBindBuffer(GL_ARRAY_BUFFER, buf[1]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizei)(12 * r.m->vertex_count), r.m->normals, GL_STATIC_DRAW);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizei)(12 * r.m->triangle_count), r.m->indices, GL_STATIC_DRAW);
    GLenum smooth[6] = {PGL_SMOOTH3, PGL_SMOOTH3};
    GLuint prog = pglCreateProgram(vs, fs, 6, smooth, GL_FALSE);
    glUseProgram(prog);
    pglSetUniform(&u);
    glViewport(0, 0, r.w, r.h);
    glClearColor(0, 0, 0, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);

    portablegl p = {back, (size_t)r.w * (size_t)r.h, 3 * r.m->triangle_count};
    rc = race_peer_run(&r, draw, drawn, &p);
    free_glContext(&ctx);
    race_peer_close(&r);
    return rc;
}
