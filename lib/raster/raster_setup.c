/* raster_setup.c - vertex stage: model-view-projection, clipping against the
 * near and far planes and a guard band (Sutherland & Hodgman 1974, in clip
 * space, where attributes interpolate linearly), viewport transform and
 * snapping to 1/256 pixel. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include "nrm/mat4.h"
#include "nrm/normalize.h"
#include "raster/raster_internal.h"

#define GUARD 4.0 /* the guard band, in screen sizes */
#define MAXV 9    /* 3 vertices + one per clip plane */

typedef struct cvert { double c[4]; nrm_vec3 n, p; } cvert;

static double plane_dist(const cvert *v, int plane)
{
    const double *c = v->c;
    switch (plane) {
    case 0: return c[2] + c[3];          /* near: z >= -w */
    case 1: return c[3] - c[2];          /* far: z <= w */
    case 2: return c[0] + GUARD * c[3];
    case 3: return GUARD * c[3] - c[0];
    case 4: return c[1] + GUARD * c[3];
    default: return GUARD * c[3] - c[1];
    }
}

static cvert lerp(const cvert *a, const cvert *b, double t)
{
    cvert r;
    for (int k = 0; k < 4; k++) r.c[k] = a->c[k] + t * (b->c[k] - a->c[k]);
    float tf = (float)t;
    r.n = nrm_v3_add(a->n, nrm_v3_scale(nrm_v3_sub(b->n, a->n), tf));
    r.p = nrm_v3_add(a->p, nrm_v3_scale(nrm_v3_sub(b->p, a->p), tf));
    return r;
}

static int clip(cvert *poly, int n)
{
    cvert tmp[MAXV];
    for (int plane = 0; plane < 6 && n > 0; plane++) {
        int m = 0;
        for (int i = 0; i < n; i++) {
            const cvert *a = &poly[i], *b = &poly[(i + 1) % n];
            double da = plane_dist(a, plane), db = plane_dist(b, plane);
            if (da >= 0) tmp[m++] = *a;
            if ((da >= 0) != (db >= 0) && m < MAXV) tmp[m++] = lerp(a, b, da / (da - db));
        }
        for (int i = 0; i < m; i++) poly[i] = tmp[i];
        n = m;
    }
    return n;
}

/* The viewport transform and the snap to 1/256 pixel as llvmpipe does them,
 * in float, so that both snap every vertex alike: ndc = clip * (1/w), window
 * = ndc * size/2 + size/2, then (window - 1/2) * 256 rounded to nearest
 * (even on ties), the half being GL's pixel centre; GL's rows run bottom-up,
 * ours top-down.  Depth and 1/w stay in double. */
static nrm_rvert_ to_window(const cvert *v, int w, int h)
{
    nrm_rvert_ r;
    double iw = 1.0 / v->c[3];
    float fw = 1.0f / (float)v->c[3], hw = 0.5f * (float)w, hh = 0.5f * (float)h;
    float xw = (float)v->c[0] * fw * hw + hw, yw = (float)v->c[1] * fw * hh + hh;
    r.x = (int64_t)rintf((xw - 0.5f) * 256.0f) + 128;
    r.y = 256 * (int64_t)h - 128 - (int64_t)rintf((yw - 0.5f) * 256.0f);
    r.z = (v->c[2] * iw + 1.0) * 0.5;
    r.inv_w = iw;
    r.n = v->n;
    r.p = v->p;
    return r;
}

/* The triangle a, b, c with its vertices sorted top to bottom (a stable
 * sort on y), its orientation and its material; 0 if it has no area. */
static int make_tri(nrm_rtri_ *tr, const nrm_rvert_ *a, const nrm_rvert_ *b, const nrm_rvert_ *c,
                    const nrm_material *mat)
{
    const nrm_rvert_ *t;
    if (b->y < a->y) { t = a; a = b; b = t; }
    if (c->y < b->y) { t = b; b = c; c = t; }
    if (b->y < a->y) { t = a; a = b; b = t; }
    int64_t orient = (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
    if (orient == 0)
        return 0; /* no area */
    tr->v[0] = *a; tr->v[1] = *b; tr->v[2] = *c;
    tr->left_short = orient < 0;
    tr->inv_area2 = 1.0 / (double)orient; /* the barycentric edge functions sum to orient */
    tr->mat = mat;
    return 1;
}

/* Planes v is outside of, one bit each (Cohen & Sutherland's outcodes). */
static unsigned outcode(const cvert *v)
{
    unsigned oc = 0;
    for (int plane = 0; plane < 6; plane++)
        oc |= (unsigned)(plane_dist(v, plane) < 0) << plane;
    return oc;
}

/* Vertex vi of mesh m in clip space exactly as GL computes it from glref's
 * vertex shader (vp * (model * p), each product a column-order sum in
 * float, no fused multiply-add: llvmpipe's gl_Position, read back by
 * transform feedback, equals it bit for bit), its normal and world position. */
static cvert transform(const nrm_mesh *m, uint32_t vi, const float vp[16], const float nm[9])
{
    const float *p = m->positions + 3 * vi, *q = m->normals + 3 * vi, *M = m->model;
    cvert c;
    float wp[4];
    for (int r = 0; r < 4; r++)
        wp[r] = M[r] * p[0] + M[4 + r] * p[1] + M[8 + r] * p[2] + M[12 + r];
    for (int r = 0; r < 4; r++)
        c.c[r] = vp[r] * wp[0] + vp[4 + r] * wp[1] + vp[8 + r] * wp[2] + vp[12 + r] * wp[3];
    c.n = nrm_normalize_robust(nrm_mat3_apply(nm, q));
    c.p = nrm_mat4_point(m->model, nrm_v3(p[0], p[1], p[2]));
    return c;
}

/* w = 0 (the eye itself) or overflow: nothing to draw. */
static int drawable(const cvert *v)
{
    return v->c[3] > 1e-30 && isfinite(v->c[0]) && isfinite(v->c[1]) && isfinite(v->c[2]);
}

size_t nrm_setup_chunk_ = NRM_SETUP_CHUNK_;

void nrm_raster_setup_begin_(const nrm_scene *s, int w, int h, nrm_setup_cursor_ *c)
{
    float proj[16];
    nrm_render_projection(s, w, h, proj);
    nrm_mat4_mul(c->vp, proj, s->camera.view);
    c->mesh = 0;
    c->tri = 0;
    c->left = 0;
    c->max_vertices = 0;
    for (size_t i = 0; i < s->mesh_count; i++) {
        c->left += s->meshes[i].triangle_count;
        c->max_vertices = s->meshes[i].vertex_count > c->max_vertices ? s->meshes[i].vertex_count : c->max_vertices;
    }
    c->ready_mesh = SIZE_MAX;
}

int nrm_raster_setup_done_(const nrm_scene *s, const nrm_setup_cursor_ *c)
{
    (void)s;
    return c->left == 0;
}

#define NOT_DRAWABLE 0x40u /* beside the six outcode bits */

/* Mesh m's vertices: each one's outcode (and NOT_DRAWABLE), and its window
 * vertex where it is inside every plane; computed once, shared by every
 * triangle that uses it. */
static void transform_vertices(const nrm_mesh *m, const float vp[16], const float nm[9], int w, int h, uint8_t *oc,
                               nrm_rvert_ *wv)
{
    for (uint32_t vi = 0; vi < m->vertex_count; vi++) {
        cvert cv = transform(m, vi, vp, nm);
        oc[vi] = (uint8_t)(outcode(&cv) | (drawable(&cv) ? 0 : NOT_DRAWABLE));
        if (!oc[vi])
            wv[vi] = to_window(&cv, w, h);
    }
}

/* Triangle t of mesh m, clipped (some vertex is outside a plane): its fan into tris; how many. */
static size_t clipped_triangle(const nrm_mesh *m, const uint32_t *ix, const float vp[16], const float nm[9], int w, int h,
                               nrm_rtri_ *tris, const nrm_material *mat)
{
    cvert poly[MAXV] = {transform(m, ix[0], vp, nm), transform(m, ix[1], vp, nm), transform(m, ix[2], vp, nm)};
    int nv = clip(poly, 3);
    for (int k = 0; k < nv; k++)
        if (!drawable(&poly[k]))
            nv = 0;
    nrm_rvert_ pw[MAXV];
    for (int k = 0; k < nv; k++)
        pw[k] = to_window(&poly[k], w, h);
    size_t n = 0;
    for (int k = 1; k + 1 < nv; k++) /* fan */
        n += (size_t)make_tri(&tris[n], &pw[0], &pw[k], &pw[k + 1], mat);
    return n;
}

nrm_status nrm_raster_setup_(const nrm_scene *s, nrm_framebuffer *fb, nrm_setup_cursor_ *c, nrm_rtri_ **out, size_t *count)
{
    int w = fb->w, h = fb->h;
    nrm_scratch_ *scr = fb->scratch;
    size_t want = nrm_setup_chunk_ > 0 ? nrm_setup_chunk_ : 1, chunk = c->left < want ? c->left : want, n = 0;
    size_t maxv = c->max_vertices > 0 ? c->max_vertices : 1;
    nrm_rtri_ *tris = nrm_scratch_reserve_(&scr[NRM_SCR_TRIS_], (chunk + 8) * sizeof *tris); /* + one clipped fan */
    uint8_t *oc = nrm_scratch_reserve_(&scr[NRM_SCR_OUTCODE_], maxv * sizeof *oc);
    nrm_rvert_ *wv = nrm_scratch_reserve_(&scr[NRM_SCR_WVERT_], maxv * sizeof *wv);
    if (!tris || !oc || !wv)
        return NRM_E_NOMEM;
    for (; c->mesh < s->mesh_count && n < chunk; c->mesh++, c->tri = 0) {
        const nrm_mesh *m = &s->meshes[c->mesh];
        float nm[9];
        if (!nrm_mat4_normal_matrix(nm, m->model)) { /* a singular transform draws nothing */
            c->left -= m->triangle_count - c->tri;
            continue;
        }
        if (c->ready_mesh != c->mesh) {
            transform_vertices(m, c->vp, nm, w, h, oc, wv);
            c->ready_mesh = c->mesh;
        }
        const nrm_material *mat = &s->materials[m->material];
        for (; c->tri < m->triangle_count && n < chunk; c->tri++, c->left--) {
            const uint32_t *ix = m->indices + 3 * c->tri;
            unsigned o0 = oc[ix[0]], o1 = oc[ix[1]], o2 = oc[ix[2]];
            if (o0 & o1 & o2 & ~NOT_DRAWABLE)
                continue; /* wholly outside one plane */
            if (!((o0 | o1 | o2) & ~NOT_DRAWABLE)) { /* inside every plane: the shared window vertices */
                if (!((o0 | o1 | o2) & NOT_DRAWABLE))
                    n += (size_t)make_tri(&tris[n], &wv[ix[0]], &wv[ix[1]], &wv[ix[2]], mat);
                continue;
            }
            n += clipped_triangle(m, ix, c->vp, nm, w, h, tris + n, mat);
        }
        if (c->tri < m->triangle_count)
            break; /* the chunk is full: this mesh goes on next time */
    }
    *out = tris;
    *count = n;
    return NRM_OK;
}
