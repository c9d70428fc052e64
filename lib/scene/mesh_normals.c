/* mesh_normals.c - face and vertex normals (see nrm/mesh_normals.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nrm/mesh_normals.h"
#include "nrm/normalize.h"

nrm_vec3 nrm_face_normal(nrm_vec3 v1, nrm_vec3 v2, nrm_vec3 v3)
{
    return nrm_v3_cross(nrm_v3_sub(v1, v2), nrm_v3_sub(v2, v3)); /* seed eq. (3) */
}

static nrm_vec3 vertex(const nrm_mesh *m, uint32_t i)
{
    return nrm_v3(m->positions[3 * i], m->positions[3 * i + 1], m->positions[3 * i + 2]);
}

/* Rebuild the mesh from per-corner positions and normals (3 per triangle),
 * welding corners whose position and normal are bit-identical. */
typedef struct corner { float p[3], n[3]; uint32_t id; } corner;

static int corner_cmp(const void *a, const void *b)
{
    const corner *x = a, *y = b;
    int c = memcmp(x->p, y->p, sizeof x->p);
    return c ? c : memcmp(x->n, y->n, sizeof x->n);
}

static nrm_status rebuild(nrm_mesh *m, corner *c)
{
    size_t n = 3 * m->triangle_count;
    for (size_t i = 0; i < n; i++) {
        c[i].id = (uint32_t)i;
        for (int k = 0; k < 3; k++) { /* -0 + 0 = +0: weld by value, not by the sign of zero */
            c[i].p[k] += 0.0f;
            c[i].n[k] += 0.0f;
        }
    }
    qsort(c, n, sizeof *c, corner_cmp);
    size_t distinct = 0; /* the vertices, counted first: no more memory than they take */
    for (size_t i = 0; i < n; i++)
        distinct += i == 0 || corner_cmp(&c[i - 1], &c[i]) != 0;
    float *pos = malloc(3 * distinct * sizeof *pos), *nrm = malloc(3 * distinct * sizeof *nrm);
    uint32_t *idx = malloc(n * sizeof *idx);
    if (!pos || !nrm || !idx) {
        free(pos); free(nrm); free(idx);
        return NRM_E_NOMEM;
    }
    size_t v = 0;
    for (size_t i = 0; i < n; i++) {
        if (i == 0 || corner_cmp(&c[i - 1], &c[i]) != 0) {
            memcpy(pos + 3 * v, c[i].p, sizeof c[i].p);
            memcpy(nrm + 3 * v, c[i].n, sizeof c[i].n);
            v++;
        }
        idx[c[i].id] = (uint32_t)(v - 1);
    }
    free(m->positions); free(m->normals); free(m->indices);
    m->positions = pos; /* v == distinct <= 3 T */
    m->normals = nrm;
    m->indices = idx;
    m->vertex_count = v;
    return NRM_OK;
}

/* Unit face normals and whether each face has an area. */
static void face_normals(const nrm_mesh *m, nrm_vec3 *fn, double *area)
{
    for (size_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *ix = m->indices + 3 * t;
        nrm_vec3 a = vertex(m, ix[0]), b = vertex(m, ix[1]), c = vertex(m, ix[2]);
        nrm_vec3 n = nrm_face_normal(a, b, c);
        double l = sqrt((double)n.x * n.x + (double)n.y * n.y + (double)n.z * n.z);
        nrm_vec3 e1 = nrm_v3_sub(a, b), e2 = nrm_v3_sub(b, c);
        double scale = sqrt((double)nrm_v3_dot(e1, e1) * nrm_v3_dot(e2, e2));
        int degenerate = !(l > 1e-6 * scale) || !isfinite(l);
        area[t] = degenerate ? 0.0 : 0.5 * l;
        fn[t] = degenerate ? nrm_v3(0, 0, 0) : nrm_normalize_robust(n);
    }
}

nrm_status nrm_mesh_flat_normals(nrm_mesh *m)
{
    if (!m)
        return NRM_E_ARG;
    size_t n = 3 * m->triangle_count;
    corner *c = malloc(n * sizeof *c);
    nrm_vec3 *fn = malloc(m->triangle_count * sizeof *fn);
    double *area = malloc(m->triangle_count * sizeof *area);
    nrm_status st = NRM_E_NOMEM;
    if (c && fn && area) {
        face_normals(m, fn, area);
        for (size_t t = 0; t < m->triangle_count; t++)
            for (int k = 0; k < 3; k++) {
                nrm_vec3 p = vertex(m, m->indices[3 * t + k]), q = area[t] > 0 ? fn[t] : nrm_v3(0, 0, 1);
                corner *cc = &c[3 * t + k];
                cc->p[0] = p.x; cc->p[1] = p.y; cc->p[2] = p.z;
                cc->n[0] = q.x; cc->n[1] = q.y; cc->n[2] = q.z;
            }
        free(fn); free(area); /* before rebuild() allocates */
        fn = NULL;
        area = NULL;
        st = rebuild(m, c);
    }
    free(c); free(fn); free(area);
    return st;
}

/* Position classes: vertices with bit-identical positions share a class. */
typedef struct posref { float p[3]; uint32_t v; } posref;
static int posref_cmp(const void *a, const void *b) { return memcmp(((const posref *)a)->p, ((const posref *)b)->p, 12); }

static double corner_weight(nrm_normal_weight w, const nrm_mesh *m, size_t t, int k, double area)
{
    if (w == NRM_WEIGHT_UNIFORM) return 1.0;
    if (w == NRM_WEIGHT_AREA) return area;
    const uint32_t *ix = m->indices + 3 * t;
    nrm_vec3 p = vertex(m, ix[k]), e1 = nrm_v3_sub(vertex(m, ix[(k + 1) % 3]), p), e2 = nrm_v3_sub(vertex(m, ix[(k + 2) % 3]), p);
    double l1 = sqrt(nrm_v3_dot(e1, e1)), l2 = sqrt(nrm_v3_dot(e2, e2));
    if (!(l1 > 0 && l2 > 0)) return 0.0;
    nrm_vec3 cr = nrm_v3_cross(e1, e2);
    double s = sqrt(nrm_v3_dot(cr, cr)), c = nrm_v3_dot(e1, e2);
    double angle = atan2(s, c);
    return w == NRM_WEIGHT_ANGLE ? angle : sin(angle) / (l1 * l2);
}

nrm_status nrm_mesh_smooth_normals(nrm_mesh *m, nrm_normal_weight w, double crease_rad)
{
    if (!m || (unsigned)w > NRM_WEIGHT_MAX || !(crease_rad >= 0)) /* NaN too */
        return NRM_E_ARG;
    size_t T = m->triangle_count, V = m->vertex_count, n = 3 * T;
    nrm_vec3 *fn = malloc(T * sizeof *fn);
    double *area = malloc(T * sizeof *area);
    posref *pr = malloc(V * sizeof *pr);
    uint32_t *cls = malloc(V * sizeof *cls), *start = calloc(V + 1, sizeof *start), *inc = malloc(n * sizeof *inc);
    corner *c = malloc(n * sizeof *c);
    nrm_status st = NRM_E_NOMEM;
    if (!fn || !area || !pr || !cls || !start || !inc || !c)
        goto done;
    face_normals(m, fn, area);
    for (size_t v = 0; v < V; v++) {
        for (int k = 0; k < 3; k++)
            pr[v].p[k] = m->positions[3 * v + k] + 0.0f; /* -0 and +0 are one position */
        pr[v].v = (uint32_t)v;
    }
    qsort(pr, V, sizeof *pr, posref_cmp);
    uint32_t nc = 0;
    for (size_t i = 0; i < V; i++) {
        if (i > 0 && posref_cmp(&pr[i - 1], &pr[i]) != 0) nc++;
        cls[pr[i].v] = nc;
    }
    nc++;
    /* corners by class (CSR) */
    for (size_t i = 0; i < n; i++) start[cls[m->indices[i]] + 1]++;
    for (uint32_t k = 0; k < nc; k++) start[k + 1] += start[k];
    uint32_t *fill = malloc((nc + 1) * sizeof *fill);
    if (!fill) goto done;
    memcpy(fill, start, (nc + 1) * sizeof *fill);
    for (size_t i = 0; i < n; i++) inc[fill[cls[m->indices[i]]]++] = (uint32_t)i;
    free(fill);
    double cos_crease = cos(crease_rad);
    for (size_t t = 0; t < T; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t v = m->indices[3 * t + k], cl = cls[v];
            double sx = 0, sy = 0, sz = 0;
            for (int pass = 0; pass < 2 && sx == 0 && sy == 0 && sz == 0; pass++)
                for (uint32_t j = start[cl]; j < start[cl + 1]; j++) {
                    size_t t2 = inc[j] / 3;
                    if (area[t2] == 0) continue;
                    /* pass 0: faces within the crease of this one; pass 1 (this one degenerate): all */
                    if (pass == 0 && (area[t] == 0 || nrm_v3_dot(fn[t], fn[t2]) < cos_crease)) continue;
                    double wt = corner_weight(w, m, t2, (int)(inc[j] % 3), area[t2]);
                    sx += wt * fn[t2].x; sy += wt * fn[t2].y; sz += wt * fn[t2].z;
                }
            nrm_vec3 nn = (sx == 0 && sy == 0 && sz == 0) ? nrm_v3(0, 0, 1)
                          : nrm_normalize_robust(nrm_v3((float)sx, (float)sy, (float)sz));
            corner *cc = &c[3 * t + k];
            memcpy(cc->p, m->positions + 3 * v, 12);
            cc->n[0] = nn.x; cc->n[1] = nn.y; cc->n[2] = nn.z;
        }
    st = rebuild(m, c);
done:
    free(fn); free(area); free(pr); free(cls); free(start); free(inc); free(c);
    return st;
}
