/* setup.c - the setup: each mesh's vertex stage (model-view-
 * projection, outcodes, viewport transform and snap to 1/256 pixel, on the
 * CPU's SIMD path: 1_setup/vertex_kernels.h), back faces culled, and the
 * triangles that cross the view frustum clipped against it (Sutherland &
 * Hodgman 1974, in clip space, where attributes interpolate linearly).
 * Every step that decides coverage is done as Mesa's draw module and
 * llvmpipe do it, in float and in the same order, so that both snap every
 * vertex alike (tests/raster/test_coverage.c): the frustum has no guard band, the
 * planes come in draw's order, and a vertex made by clipping gets its
 * window position without a fused multiply-add (draw_pipe_clip.c's C),
 * where a vertex of the mesh gets one (draw_llvm.c's llvm.fmuladd). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include "nrm/mat4.h"
#include "nrm/normalize.h"
#include "raster/raster_internal.h"
#include "raster/1_setup/vertex_kernels.h"

#define MAXV NRM_CLIP_MAXV_

/* out + t (in - out), every attribute, as draw_pipe_clip.c interpolates. */
static nrm_cvert_ lerp(const nrm_cvert_ *out, const nrm_cvert_ *in, float t)
{
    nrm_cvert_ r;
    for (int k = 0; k < 4; k++) r.c[k] = out->c[k] + t * (in->c[k] - out->c[k]);
    r.n = nrm_v3_add(out->n, nrm_v3_scale(nrm_v3_sub(in->n, out->n), t));
    r.p = nrm_v3_add(out->p, nrm_v3_scale(nrm_v3_sub(in->p, out->p), t));
    r.made = 1;
    return r;
}

/* The polygon clipped to the planes in mask, as draw_pipe_clip.c's
 * do_clip_tri: its vertex count, 0 if nothing is left or a distance is not
 * finite.  A new vertex is made wherever the two ends' distances differ in
 * sign, a zero counting as either, and interpolated from the end outside. */
static int clip(nrm_cvert_ *poly, int n, unsigned mask)
{
    nrm_cvert_ tmp[MAXV];
    for (int plane = 0; plane < 6 && n >= 3; plane++) {
        if (!(mask >> plane & 1u))
            continue;
        int m = 0;
        for (int i = 0; i < n; i++) {
            const nrm_cvert_ *a = &poly[i], *b = &poly[(i + 1) % n];
            float da = nrm_plane_dist_(a, plane), db = nrm_plane_dist_(b, plane);
            if (!isfinite(da) || !isfinite(db) || m + 2 > MAXV)
                return 0;
            if (!(da < 0))
                tmp[m++] = *a;
            if (da * db <= 0 && da - db != 0)
                tmp[m++] = db < 0 ? lerp(b, a, db / (db - da)) : lerp(a, b, da / (da - db));
        }
        for (int i = 0; i < m; i++) poly[i] = tmp[i];
        n = m;
    }
    return n >= 3 ? n : 0;
}

/* Whether a, b, c in this order is a back face, for back (nrm_mesh_back_sign()). */
static int is_back(const nrm_rvert_ *a, const nrm_rvert_ *b, const nrm_rvert_ *c, int back)
{
    return back && ((b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y)) * back > 0;
}

/* The triangle a, b, c with its vertices sorted top to bottom (a stable
 * sort on y), its orientation and its material; 0 if it has no area once
 * snapped, or is a back face for back.  Coverage comes from the snapped
 * positions; the attributes' planes, as llvmpipe's, from the positions
 * before the snap, unless their area is under half the snapped one or of
 * the other sign (a sliver, whose planes would then be steep where the
 * snapped triangle still covers pixels): then from the snapped ones. */
static int make_tri(nrm_rtri_ *tr, const nrm_rvert_ *a, const nrm_rvert_ *b, const nrm_rvert_ *c,
                    const nrm_material *mat, int back)
{
    const nrm_rvert_ *t;
    if (is_back(a, b, c, back))
        return 0; /* a back face of a single-sided material */
    if (b->y < a->y) { t = a; a = b; b = t; }
    if (c->y < b->y) { t = b; b = c; c = t; }
    if (b->y < a->y) { t = a; a = b; b = t; }
    int64_t orient = (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
    if (orient == 0)
        return 0; /* no area */
    tr->v[0] = *a; tr->v[1] = *b; tr->v[2] = *c;
    tr->row0 = (int32_t)nrm_tri_first_row_(tr);
    tr->row1 = (int32_t)nrm_tri_last_row_(tr);
    tr->left_short = orient < 0;
    double area = (b->fx - a->fx) * (c->fy - a->fy) - (c->fx - a->fx) * (b->fy - a->fy);
    if (!(area / (double)orient >= 0.5)) {
        for (int i = 0; i < 3; i++) {
            tr->v[i].fx = (double)tr->v[i].x;
            tr->v[i].fy = (double)tr->v[i].y;
        }
        area = (double)orient;
    }
    tr->inv_area2 = 1.0 / area; /* the barycentric edge functions sum to the area */
    tr->mat = mat;
    return 1;
}

/* Vertex vi's world normal, which shading needs: only for the vertices of
 * a triangle that is drawn (a closed mesh's far side is not). */
static nrm_vec3 vertex_normal(const nrm_mesh *m, uint32_t vi, const float nm[9])
{
    return nrm_normalize_robust(nrm_mat3_apply(nm, m->normals + 3 * (size_t)vi));
}

static nrm_cvert_ transform(const nrm_mesh *m, uint32_t vi, const float vp[16], const float nm[9])
{
    nrm_cvert_ c = nrm_transform_clip_(m, vi, vp);
    c.n = vertex_normal(m, vi, nm);
    return c;
}


void nrm_raster_setup_begin_(const nrm_scene *s, int w, int h, nrm_simd path, nrm_setup_cursor_ *c)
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
    c->path = path;
}

int nrm_raster_setup_done_(const nrm_scene *s, const nrm_setup_cursor_ *c)
{
    (void)s;
    return c->left == 0;
}

/* Beside a vertex's outcode (vertex_kernels.h): its window vertex has its
 * normal (vertex_normal()), made for the first triangle drawn with it. */
#define ATTRIBUTES 0x80u

/* Triangle t of mesh m clipped to the planes some vertex is outside of: its fan into tris; how many. */
static size_t clipped_triangle(const nrm_mesh *m, const uint32_t *ix, unsigned planes, const float vp[16],
                               const float nm[9], int w, int h, nrm_rtri_ *tris, const nrm_material *mat, int back)
{
    nrm_cvert_ poly[MAXV] = {transform(m, ix[0], vp, nm), transform(m, ix[1], vp, nm), transform(m, ix[2], vp, nm)};
    int nv = clip(poly, 3, planes);
    for (int k = 0; k < nv; k++)
        if (!nrm_drawable_(&poly[k]))
            nv = 0;
    nrm_rvert_ pw[MAXV];
    for (int k = 0; k < nv; k++)
        pw[k] = nrm_to_window_(&poly[k], w, h);
    size_t n = 0;
    for (int k = 1; k + 1 < nv; k++) /* fan */
        n += (size_t)make_tri(&tris[n], &pw[0], &pw[k], &pw[k + 1], mat, back);
    return n;
}


nrm_status nrm_raster_setup_in_(const nrm_scene *s, int w, int h, nrm_scratch_ *scr, size_t chunk_max,
                                nrm_setup_cursor_ *c, nrm_rtri_ **out, size_t *count)
{
    size_t want = chunk_max > 0 ? chunk_max : 1, chunk = c->left < want ? c->left : want, n = 0;
    size_t maxv = c->max_vertices > 0 ? c->max_vertices : 1;
    nrm_rtri_ *tris = nrm_scratch_reserve_(&scr[NRM_SCR_TRIS_], (chunk + MAXV) * sizeof *tris); /* + one clipped fan */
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
            nrm_vertex_kernel_(c->path)(m, c->vp, w, h, 0, oc, wv);
            c->ready_mesh = c->mesh;
        }
        const nrm_material *mat = &s->materials[m->material];
        int back = nrm_mesh_back_sign(s, m);
        for (; c->tri < m->triangle_count && n < chunk; c->tri++, c->left--) {
            const uint32_t *ix = m->indices + 3 * c->tri;
            unsigned o0 = oc[ix[0]], o1 = oc[ix[1]], o2 = oc[ix[2]];
            if (o0 & o1 & o2 & NRM_OUTCODES_)
                continue; /* wholly outside one plane */
            if (!((o0 | o1 | o2) & NRM_OUTCODES_)) { /* inside every plane: the shared window vertices */
                if (!((o0 | o1 | o2) & NRM_NOT_DRAWABLE_) && !is_back(&wv[ix[0]], &wv[ix[1]], &wv[ix[2]], back)) {
                    for (int k = 0; k < 3; k++)
                        if (!(oc[ix[k]] & ATTRIBUTES)) {
                            wv[ix[k]].n = vertex_normal(m, ix[k], nm);
                            oc[ix[k]] |= ATTRIBUTES;
                        }
                    n += (size_t)make_tri(&tris[n], &wv[ix[0]], &wv[ix[1]], &wv[ix[2]], mat, 0);
                }
                continue;
            }
            n += clipped_triangle(m, ix, (o0 | o1 | o2) & NRM_OUTCODES_, c->vp, nm, w, h, tris + n, mat, back);
        }
        if (c->tri < m->triangle_count)
            break; /* the chunk is full: this mesh goes on next time */
    }
    *out = tris;
    *count = n;
    return NRM_OK;
}
