/* scene_shapes.c - procedural scenes: spheres, a torus, the paper's analytic
 * surface, a hard-edged cube, and the span stress tests. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nrm/mat4.h"
#include "nrm/mesh_normals.h"
#include "nrm/normalize.h"
#include "input/scene_shapes.h"
#include "input/surface_expr.h"

const char *const shape_scene_names[] = {"sphere-coarse", "sphere-fine", "sphere-16k", "torus", "paper-surface", "cube-hard",
                                         "big-triangles", "near-parallel", "near-antiparallel", "mixed-curvature", "torus-1k", NULL};

/* A growing triangle mesh under construction. */
typedef struct builder { float *p, *n; uint32_t *ix; size_t nv, nt, capv, capt; int oom; } builder;

static uint32_t vert(builder *b, nrm_vec3 p, nrm_vec3 n)
{
    if (b->nv == b->capv) {
        b->capv = b->capv ? 2 * b->capv : 256;
        float *np = realloc(b->p, 3 * b->capv * sizeof *np);
        if (np) b->p = np;
        float *nn = realloc(b->n, 3 * b->capv * sizeof *nn);
        if (nn) b->n = nn;
        if (!np || !nn) { b->oom = 1; b->capv = b->nv; return 0; }
    }
    float *q = b->p + 3 * b->nv, *m = b->n + 3 * b->nv;
    q[0] = p.x; q[1] = p.y; q[2] = p.z;
    m[0] = n.x; m[1] = n.y; m[2] = n.z;
    return (uint32_t)b->nv++;
}

static void tri(builder *b, uint32_t i, uint32_t j, uint32_t k)
{
    if (b->nt == b->capt) {
        b->capt = b->capt ? 2 * b->capt : 256;
        uint32_t *ni = realloc(b->ix, 3 * b->capt * sizeof *ni);
        if (!ni) { b->oom = 1; b->capt = b->nt; return; }
        b->ix = ni;
    }
    uint32_t *t = b->ix + 3 * b->nt++;
    t[0] = i; t[1] = j; t[2] = k;
}

/* A grid of (nu+1) x (nv+1) vertices from f(u, v) in [0,1]^2, two triangles a cell. */
typedef void (*grid_fn)(double u, double v, nrm_vec3 *p, nrm_vec3 *n, const void *ctx);

static void grid(builder *b, int nu, int nv, grid_fn f, const void *ctx)
{
    uint32_t base = (uint32_t)b->nv;
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i <= nu; i++) {
            nrm_vec3 p, n;
            f((double)i / nu, (double)j / nv, &p, &n, ctx);
            vert(b, p, n);
        }
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            uint32_t a = base + (uint32_t)(j * (nu + 1) + i), c = a + (uint32_t)(nu + 1);
            /* at a pole a row collapses to one point: one triangle, not two */
            int bottom = memcmp(b->p + 3 * a, b->p + 3 * (a + 1), 12) == 0;
            int top = memcmp(b->p + 3 * c, b->p + 3 * (c + 1), 12) == 0;
            if (!bottom) tri(b, a, a + 1, c + 1);
            if (!top) tri(b, a, c + 1, c);
        }
}

static void sphere_fn(double u, double v, nrm_vec3 *p, nrm_vec3 *n, const void *ctx)
{
    (void)ctx;
    double th = 2 * M_PI * u, ph = M_PI * (v - 0.5);
    /* the poles exactly at +-1 so that their triangles collapse to one */
    double c = v == 0 || v == 1 ? 0.0 : cos(ph), s = v == 0 ? -1.0 : v == 1 ? 1.0 : sin(ph);
    *n = c == 0.0 ? nrm_v3(0, (float)s, 0) : nrm_v3((float)(c * sin(th)), (float)s, (float)(c * cos(th)));
    *p = *n;
}

static void torus_fn(double u, double v, nrm_vec3 *p, nrm_vec3 *n, const void *ctx)
{
    (void)ctx;
    const double R = 1.0, r = 0.4;
    double a = 2 * M_PI * u, b = 2 * M_PI * v;
    *n = nrm_v3((float)(cos(b) * cos(a)), (float)sin(b), (float)(-cos(b) * sin(a)));
    *p = nrm_v3((float)((R + r * cos(b)) * cos(a)), (float)(r * sin(b)), (float)(-(R + r * cos(b)) * sin(a)));
}

/* The torus on nu x nv vertices with its seams shared (no column or row
 * repeated): 2 nu nv triangles, the most that a budget of vertices buys. */
static void torus_shared(builder *b, int nu, int nv)
{
    uint32_t base = (uint32_t)b->nv;
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            nrm_vec3 p, n;
            torus_fn((double)i / nu, (double)j / nv, &p, &n, NULL);
            vert(b, p, n);
        }
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) { /* grid()'s cell: (a, a+1, c+1), (a, c+1, c) */
            uint32_t a = base + (uint32_t)(j * nu + i), a1 = base + (uint32_t)(j * nu + (i + 1) % nu);
            uint32_t c = base + (uint32_t)((j + 1) % nv * nu + i), c1 = base + (uint32_t)((j + 1) % nv * nu + (i + 1) % nu);
            tri(b, a, a1, c1);
            tri(b, a, c1, c);
        }
}

/* A sphere of radius r about c: ctx is {cx, cy, cz, r}. */
static void placed_sphere_fn(double u, double v, nrm_vec3 *p, nrm_vec3 *n, const void *ctx)
{
    const double *c = ctx;
    sphere_fn(u, v, p, n, NULL);
    *p = nrm_v3((float)(c[0] + c[3] * p->x), (float)(c[1] + c[3] * p->y), (float)(c[2] + c[3] * p->z));
}

/* A gently curved floor, y = -1.3 + 0.04 (x^2 + z^2) over [-2.6, 2.6]^2. */
static void floor_fn(double u, double v, nrm_vec3 *p, nrm_vec3 *n, const void *ctx)
{
    (void)ctx;
    double x = 5.2 * u - 2.6, z = 5.2 * v - 2.6, k = 0.04;
    *p = nrm_v3((float)x, (float)(-1.3 + k * (x * x + z * z)), (float)z);
    *n = nrm_normalize_robust(nrm_v3((float)(-2 * k * x), 1.0f, (float)(-2 * k * z)));
}

typedef struct surface { surface_expr *e[3]; double s0, s1, t0, t1; } surface;

/* The seed paper's V(s,t) = (2s, t^2, 4 + 2st); true normals dV/ds x dV/dt. */
static void surface_fn(double u, double v, nrm_vec3 *p, nrm_vec3 *n, const void *ctx)
{
    const surface *sf = ctx;
    double s = sf->s0 + (sf->s1 - sf->s0) * u, t = sf->t0 + (sf->t1 - sf->t0) * v;
    dual2 x = surface_expr_eval(sf->e[0], s, t), y = surface_expr_eval(sf->e[1], s, t), z = surface_expr_eval(sf->e[2], s, t);
    *p = nrm_v3((float)x.v, (float)y.v, (float)z.v);
    nrm_vec3 c = nrm_v3((float)(y.ds * z.dt - y.dt * z.ds), (float)(z.ds * x.dt - z.dt * x.ds), (float)(x.ds * y.dt - x.dt * y.ds));
    *n = nrm_normalize_robust(c);
}

/* A unit quad in z = 0 facing +z with each corner's normal tilted from +z by
 * the given angle, toward -x on the left and +x on the right. */
static void tilted_quad(builder *b, double half_angle_deg)
{
    double a = half_angle_deg * M_PI / 180;
    nrm_vec3 l = nrm_v3((float)-sin(a), 0, (float)cos(a)), r = nrm_v3((float)sin(a), 0, (float)cos(a));
    uint32_t v0 = vert(b, nrm_v3(-1, -1, 0), l), v1 = vert(b, nrm_v3(1, -1, 0), r);
    uint32_t v2 = vert(b, nrm_v3(1, 1, 0), r), v3 = vert(b, nrm_v3(-1, 1, 0), l);
    tri(b, v0, v1, v2);
    tri(b, v0, v2, v3);
}

static int build(const char *name, builder *b, nrm_material *mat, int *crease)
{
    *crease = 0;
    if (strcmp(name, "sphere-coarse") == 0) grid(b, 8, 4, sphere_fn, NULL);
    else if (strcmp(name, "sphere-fine") == 0) grid(b, 96, 48, sphere_fn, NULL);
    else if (strcmp(name, "sphere-16k") == 0) grid(b, 128, 64, sphere_fn, NULL); /* the whole-frame benchmark's sphere */
    else if (strcmp(name, "torus") == 0) grid(b, 64, 32, torus_fn, NULL);
    else if (strcmp(name, "torus-1k") == 0) torus_shared(b, 32, 16); /* the race against tgx: 512 vertices, the firmware's most */
    else if (strcmp(name, "paper-surface") == 0) {
        static const char *const ex[3] = {"2*s", "t^2", "4+2*s*t"};
        surface sf = {{NULL, NULL, NULL}, 1.0, 3.0, 0.0, 2.0};
        char err[128];
        int ok = 1;
        for (int i = 0; i < 3; i++) ok = (sf.e[i] = surface_expr_parse(ex[i], err, sizeof err)) != NULL && ok;
        if (ok) grid(b, 32, 32, surface_fn, &sf);
        for (int i = 0; i < 3; i++) surface_expr_free(sf.e[i]);
        if (!ok) return 0;
    } else if (strcmp(name, "cube-hard") == 0) {
        for (int i = 0; i < 8; i++) /* shared corners; normals come from a 30 deg crease */
            vert(b, nrm_v3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f), nrm_v3(0, 0, 1));
        static const uint32_t f[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
        for (int i = 0; i < 6; i++) { tri(b, f[i][0], f[i][1], f[i][2]); tri(b, f[i][0], f[i][2], f[i][3]); }
        *crease = 1;
    } else if (strcmp(name, "big-triangles") == 0) tilted_quad(b, 40.0);   /* spans of 80 deg across the screen */
    else if (strcmp(name, "near-parallel") == 0) tilted_quad(b, 0.005);   /* 0.01 deg across */
    else if (strcmp(name, "near-antiparallel") == 0) tilted_quad(b, 89.95); /* 179.9 deg across */
    else if (strcmp(name, "mixed-curvature") == 0) {
        /* spans that want different methods (issue 20's auto scene): long gentle
         * spans on the floor, short ones on a fine sphere, wide angles on a
         * coarse one; 435 vertices, within the micro:bit firmware's 600 */
        static const double fine[4] = {-1.1, -0.55, 0.2, 0.75}, coarse[4] = {1.15, -0.65, -0.1, 0.65};
        grid(b, 12, 12, floor_fn, NULL);
        grid(b, 20, 10, placed_sphere_fn, fine);
        grid(b, 6, 4, placed_sphere_fn, coarse);
    }
    else return 0;
    /* the closed shapes single-sided: their far side is hidden; the open ones show both faces */
    int closed = strncmp(name, "sphere-", 7) == 0 || strncmp(name, "torus", 5) == 0 || strcmp(name, "cube-hard") == 0;
    nrm_material m = {{0.05f, 0.05f, 0.05f}, {0.7f, 0.35f, 0.25f}, {0.6f, 0.6f, 0.6f}, 64.0f, closed};
    if (strncmp(name, "torus", 5) == 0) m = (nrm_material){{0.05f, 0.05f, 0.05f}, {0.25f, 0.45f, 0.7f}, {0.5f, 0.5f, 0.5f}, 32.0f, 1};
    if (strcmp(name, "cube-hard") == 0) m = (nrm_material){{0.05f, 0.05f, 0.05f}, {0.6f, 0.6f, 0.55f}, {0.4f, 0.4f, 0.4f}, 16.0f, 1};
    *mat = m;
    return 1;
}

nrm_scene *shape_scene(const char *name)
{
    builder b = {0};
    nrm_material mat;
    int crease;
    nrm_scene *s = NULL;
    if (build(name, &b, &mat, &crease) && !b.oom && (s = nrm_scene_create()) != NULL) {
        float id[16];
        nrm_mat4_identity(id);
        int ok = nrm_scene_add_material(s, &mat) == NRM_OK &&
                 nrm_scene_add_mesh(s, b.p, b.n, b.nv, b.ix, b.nt, id, 0) == NRM_OK &&
                 (!crease || nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_ANGLE, 30 * M_PI / 180) == NRM_OK) &&
                 nrm_scene_frame_camera(s) == NRM_OK;
        if (ok && strcmp(name, "big-triangles") == 0) {
            /* face-on and close: the quad fills the height, spans run for thousands of pixels at 4K */
            ok = nrm_mat4_look_at(s->camera.view, nrm_v3(0, 0, 1.0f), nrm_v3(0, 0, 0), nrm_v3(0, 1, 0));
            s->camera.yfov = (float)(M_PI / 2);
            s->camera.znear = 0.1f;
            s->camera.zfar = 10.0f;
        }
        if (ok && strcmp(name, "mixed-curvature") == 0) { /* the three fill a small screen, the floor runs off it */
            ok = nrm_mat4_look_at(s->camera.view, nrm_v3(0, 1.4f, 5.2f), nrm_v3(0, -0.7f, 0), nrm_v3(0, 1, 0));
            s->camera.yfov = (float)(M_PI / 4);
            s->camera.znear = 0.5f;
            s->camera.zfar = 20.0f;
        }
        if (ok && strcmp(name, "torus-1k") == 0) { /* close, from above: the torus fills a small screen */
            ok = nrm_mat4_look_at(s->camera.view, nrm_v3(0, 1.8f, 2.6f), nrm_v3(0, -0.1f, 0), nrm_v3(0, 1, 0));
            s->camera.yfov = (float)(M_PI / 4);
            s->camera.znear = 0.5f;
            s->camera.zfar = 20.0f;
        }
        ok = ok && nrm_scene_add_default_light(s) == NRM_OK;
        if (!ok) {
            nrm_scene_destroy(s);
            s = NULL;
        }
    }
    free(b.p); free(b.n); free(b.ix);
    return s;
}
