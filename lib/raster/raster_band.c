/* raster_band.c - the pixel stage for one band of rows: edge walking with
 * the top-left rule, the early depth test, the span stage's normals
 * (raster_span.c), the perspective-correct position and Blinn-Phong
 * shading (raster_shade.h). */
#include <stdlib.h>
#include "raster/raster_internal.h"
#include "raster/raster_shade.h"

/* First pixel whose centre is at or right of edge a->b at row centre yc (1/256 units). */
static int64_t edge_first_pixel(const nrm_rvert_ *a, const nrm_rvert_ *b, int64_t yc)
{
    int64_t D = b->y - a->y, num = a->x * D + (b->x - a->x) * (yc - a->y);
    return nrm_ceil_div_(num - 128 * D, 256 * D);
}

/* Barycentric weights of pixel centre (px, py) (1/256 units) in t, in double:
 * every product of snapped coordinates is exact. */
static void barycentric(const nrm_rtri_ *t, double px, double py, double l[3])
{
    const nrm_rvert_ *v = t->v;
    double e0 = (double)(v[1].x - px) * (double)(v[2].y - py) - (double)(v[2].x - px) * (double)(v[1].y - py);
    double e1 = (double)(v[2].x - px) * (double)(v[0].y - py) - (double)(v[0].x - px) * (double)(v[2].y - py);
    double e2 = (double)(v[0].x - px) * (double)(v[1].y - py) - (double)(v[1].x - px) * (double)(v[0].y - py);
    l[0] = e0 * t->inv_area2; l[1] = e1 * t->inv_area2; l[2] = e2 * t->inv_area2;
}

/* sum_i l[i] w[i] a_i of the vertex normals (attr 0) or positions (attr 1). */
static nrm_vec3 mix3(const nrm_rtri_ *t, const double l[3], const double w[3], int attr)
{
    double x = 0, y = 0, z = 0;
    for (int i = 0; i < 3; i++) {
        nrm_vec3 a = attr ? t->v[i].p : t->v[i].n;
        x += l[i] * w[i] * a.x; y += l[i] * w[i] * a.y; z += l[i] * w[i] * a.z;
    }
    return nrm_v3((float)x, (float)y, (float)z);
}

static double mix1(const double l[3], double a, double b, double c) { return l[0] * a + l[1] * b + l[2] * c; }

/* One row's span of a triangle: pixels x0 .. x0 + M - 1, and its endpoints'
 * barycentric weights at the first and last pixel centres. */
typedef struct row_span {
    int64_t x0;
    size_t M;
    double bary_a[3], bary_b[3];
    double za, zb;  /* window depth at the endpoints: screen-linear */
    double inv_m1;  /* 1 / (M - 1), the step of t across the span */
    float *depth;   /* the depth buffer at x0 */
} row_span;

/* Walk the edges to the row's covered pixels, clipped to the screen; 0 if none. */
static int row_extent(const nrm_band_ *b, const nrm_rtri_ *t, int row, row_span *s)
{
    const nrm_rvert_ *v = t->v;
    int64_t yc = 256 * (int64_t)row + 128;
    const nrm_rvert_ *sa = yc < v[1].y ? &v[0] : &v[1], *sb = yc < v[1].y ? &v[1] : &v[2];
    int64_t xs = edge_first_pixel(sa, sb, yc), xl = edge_first_pixel(&v[0], &v[2], yc);
    int64_t x0 = t->left_short ? xs : xl, x1 = (t->left_short ? xl : xs) - 1; /* right edge excluded */
    int W = b->fb->w;
    if (x0 < 0) x0 = 0;
    if (x1 > W - 1) x1 = W - 1;
    if (x1 < x0)
        return 0;
    s->x0 = x0;
    s->M = (size_t)(x1 - x0 + 1);
    barycentric(t, 256.0 * x0 + 128, (double)yc, s->bary_a);
    barycentric(t, 256.0 * x1 + 128, (double)yc, s->bary_b);
    s->za = mix1(s->bary_a, v[0].z, v[1].z, v[2].z);
    s->zb = mix1(s->bary_b, v[0].z, v[1].z, v[2].z);
    s->inv_m1 = s->M > 1 ? 1.0 / (double)(s->M - 1) : 0.0;
    s->depth = b->fb->depth + (size_t)row * (size_t)W + (size_t)x0;
    return 1;
}

static float span_depth(const row_span *s, size_t i) { return (float)(s->za + (s->zb - s->za) * ((double)i * s->inv_m1)); }

/* The first pixel in front of what is drawn (M if none): a span hidden behind
 * the depth buffer needs no normals. */
static size_t first_visible(const row_span *s)
{
    size_t i = 0;
    while (i < s->M && !(span_depth(s, i) < s->depth[i]))
        i++;
    return i;
}

/* Depth-test, shade and store pixels first .. M-1 of span s with normals n{x,y,z}:
 * the world position perspective-correct (or screen-linear), per pixel. */
static void shade_span(nrm_band_ *b, const nrm_rtri_ *t, const row_span *s, size_t first, const float *nx,
                       const float *ny, const float *nz)
{
    const nrm_rvert_ *v = t->v;
    int persp = b->opt->perspective;
    double iw[3] = {v[0].inv_w, v[1].inv_w, v[2].inv_w}, w1[3] = {1, 1, 1};
    double wa = persp ? mix1(s->bary_a, iw[0], iw[1], iw[2]) : 1.0, wb = persp ? mix1(s->bary_b, iw[0], iw[1], iw[2]) : 1.0;
    nrm_vec3 pa = mix3(t, s->bary_a, persp ? iw : w1, 1), pb = mix3(t, s->bary_b, persp ? iw : w1, 1);
    size_t px0 = (size_t)(s->depth - b->fb->depth);
    for (size_t i = first; i < s->M; i++) {
        double f = (double)i * s->inv_m1;
        float z = (float)(s->za + (s->zb - s->za) * f);
        if (!(z < s->depth[i]))
            continue;
        double inv_ww = 1.0 / (wa + (wb - wa) * f);
        nrm_vec3 p = nrm_v3((float)((pa.x + (pb.x - pa.x) * f) * inv_ww), (float)((pa.y + (pb.y - pa.y) * f) * inv_ww),
                            (float)((pa.z + (pb.z - pa.z) * f) * inv_ww));
        nrm_vec3 n = nrm_v3(nx[i], ny[i], nz[i]);
        size_t px = px0 + i;
        s->depth[i] = z;
        nrm_raster_shade_(b->scene, t->mat, b->eye, p, n, b->fb->color + 3 * px);
        float *no = b->fb->normals + 3 * px;
        no[0] = n.x; no[1] = n.y; no[2] = n.z;
        b->shaded++;
    }
}

static nrm_status draw_row(nrm_band_ *b, const nrm_rtri_ *t, int row, float *nx, float *ny, float *nz, int32_t *raw)
{
    row_span s;
    if (!row_extent(b, t, row, &s))
        return NRM_OK;
    size_t first = first_visible(&s);
    if (first == s.M)
        return NRM_OK;
    /* the span's endpoint normals: N/w for perspective (see nrm/raster.h) */
    const nrm_rvert_ *v = t->v;
    double wp[3] = {1, 1, 1};
    if (b->opt->perspective)
        for (int i = 0; i < 3; i++) wp[i] = v[i].inv_w;
    nrm_vec3 ea = mix3(t, s.bary_a, wp, 0), eb = mix3(t, s.bary_b, wp, 0);
    nrm_status st = nrm_raster_span_normals_(b, ea, eb, s.M, nx, ny, nz, raw);
    if (st == NRM_OK)
        shade_span(b, t, &s, first, nx, ny, nz);
    return st;
}

int nrm_raster_band_(void *arg)
{
    nrm_band_ *b = arg;
    int W = b->fb->w;
    float *buf = malloc(3 * (size_t)W * sizeof *buf);
    int32_t *raw = malloc(3 * (size_t)W * sizeof *raw);
    b->status = buf && raw ? NRM_OK : NRM_E_NOMEM;
    for (size_t i = 0; i < b->ntris && b->status == NRM_OK; i++) {
        const nrm_rtri_ *t = &b->tris[i];
        int64_t r0 = nrm_tri_first_row_(t), r1 = nrm_tri_last_row_(t);
        if (r0 < b->row0) r0 = b->row0;
        if (r1 > b->row1 - 1) r1 = b->row1 - 1;
        for (int64_t r = r0; r <= r1 && b->status == NRM_OK; r++)
            b->status = draw_row(b, t, (int)r, buf, buf + W, buf + 2 * W, raw);
    }
    free(buf);
    free(raw);
    return 0;
}
