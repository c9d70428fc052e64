/* raster_band.c - the pixel stage for one band (interleaved strips of rows):
 * edge walking with llvmpipe's tie rule (raster_internal.h), the early depth test, the span
 * stage's normals (raster_span.c), the perspective numerators, and a queue
 * of the pixels in front, shaded in SIMD blocks (shade/shade_kernels.h). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include "raster/raster_internal.h"
#include "span/span_internal.h"

/* An edge a->b (a above b) walked down the rows: at each row centre yc the
 * first pixel whose centre is at or right of it, x = ceil(num / dd) with
 * num = a.x D + (b.x - a.x)(yc - a.y) - 128 D, dd = 256 D, D = b.y - a.y > 0
 * (1/256 units).  Exact: one division at the start, then per row the
 * quotient and the remainder e = x dd - num in [0, dd) step by integers. */
typedef struct edge_walk { int64_t x, e, dd, k, rem; } edge_walk;

static void edge_start(edge_walk *w, const nrm_rvert_ *a, const nrm_rvert_ *b, int64_t yc)
{
    int64_t D = b->y - a->y, num = a->x * D + (b->x - a->x) * (yc - a->y) - 128 * D, S = 256 * (b->x - a->x);
    w->dd = 256 * D;
    w->x = nrm_ceil_div_(num, w->dd);
    w->e = w->x * w->dd - num;
    w->k = -nrm_ceil_div_(-S, w->dd); /* floor(S / dd) */
    w->rem = S - w->k * w->dd;
}

static void edge_step(edge_walk *w)
{
    w->x += w->k;
    w->e -= w->rem;
    int64_t carry = -(int64_t)(w->e < 0); /* branch-free: the carry is as good as random */
    w->x -= carry;
    w->e += w->dd & carry;
}

/* The attributes a row needs, as planes over the window in 1/256-pixel
 * units anchored at vertex 0: value = c0[k] + c1[k] (x - x0) + c2[k] (y - y0).
 * N/w, 1/w and P/w under perspective (GL's smooth interpolation: linear in
 * the window), N, 1 and P without; z always.  In double, over the
 * vertices' positions before the snap, as llvmpipe's setup (make_tri).
 * Structure of arrays, so that the compiler's vectorizer takes the loops
 * over k (the same operations on each element: the same bits). */
enum { A_Z, A_W, A_NX, A_NY, A_NZ, A_PX, A_PY, A_PZ, A_COUNT };
typedef struct tri_planes {
    double x0, y0;
    double c0[A_COUNT], c1[A_COUNT], c2[A_COUNT];
    double step[A_COUNT]; /* each attribute's step a pixel, 256 c1[k] */
    int finite_normals;   /* the vertices' N/w are finite: so is every span's end (a convex combination) */
} tri_planes;

static void make_planes(const nrm_rtri_ *t, int persp, tri_planes *pl)
{
    const nrm_rvert_ *v = t->v;
    double dx1 = v[1].fx - v[0].fx, dy1 = v[1].fy - v[0].fy;
    double dx2 = v[2].fx - v[0].fx, dy2 = v[2].fy - v[0].fy;
    double a[3][A_COUNT];
    for (int i = 0; i < 3; i++) {
        double w = persp ? v[i].inv_w : 1.0;
        a[i][A_Z] = v[i].z;
        a[i][A_W] = w;
        a[i][A_NX] = v[i].n.x * w; a[i][A_NY] = v[i].n.y * w; a[i][A_NZ] = v[i].n.z * w;
        a[i][A_PX] = v[i].p.x * w; a[i][A_PY] = v[i].p.y * w; a[i][A_PZ] = v[i].p.z * w;
    }
    pl->x0 = v[0].fx;
    pl->y0 = v[0].fy;
    for (int k = 0; k < A_COUNT; k++) {
        double d1 = a[1][k] - a[0][k], d2 = a[2][k] - a[0][k];
        pl->c0[k] = a[0][k];
        pl->c1[k] = (d1 * dy2 - d2 * dy1) * t->inv_area2;
        pl->c2[k] = (dx1 * d2 - dx2 * d1) * t->inv_area2;
        pl->step[k] = 256.0 * pl->c1[k];
    }
    int finite = 1;
    for (int i = 0; i < 3; i++)
        for (int k = A_NX; k <= A_NZ; k++)
            finite &= fabs(a[i][k]) <= FLT_MAX; /* NaN compares false */
    pl->finite_normals = finite;
}

/* One row's span of a triangle: pixels x0 .. x0 + M - 1, each attribute at
 * the first pixel centre and its step a pixel. */
typedef struct row_span {
    int64_t x0;
    size_t M;
    double dx, dy;      /* its first pixel centre from the planes' anchor */
    double at[A_COUNT]; /* depth at once (row_extent); the rest once a pixel is in front (span_attributes) */
    const double *step; /* the triangle's (tri_planes) */
    float *depth;       /* the depth buffer at x0 */
} row_span;

/* The row's covered pixels, from the first pixels of its short edge (xs) and
 * long edge (xl), clipped to the screen, and their depth; 0 if none. */
static int row_extent(const nrm_band_ *b, const nrm_rtri_ *t, const tri_planes *pl, int row, int64_t xs, int64_t xl,
                      row_span *s)
{
    int64_t yc = 256 * (int64_t)row + 128;
    int64_t x0 = t->left_short ? xs : xl, x1 = (t->left_short ? xl : xs) - 1; /* right edge excluded */
    int W = b->fb->w;
    if (x0 < 0) x0 = 0;
    if (x1 > W - 1) x1 = W - 1;
    if (x1 < x0)
        return 0;
    s->x0 = x0;
    s->M = (size_t)(x1 - x0 + 1);
    s->dx = 256.0 * (double)x0 + 128 - pl->x0;
    s->dy = (double)yc - pl->y0;
    s->at[A_Z] = pl->c0[A_Z] + pl->c1[A_Z] * s->dx + pl->c2[A_Z] * s->dy;
    s->step = pl->step;
    s->depth = b->fb->depth + (size_t)row * (size_t)W + (size_t)x0;
    return 1;
}

/* The span's other attributes at its first pixel: a span hidden behind the
 * depth buffer (half of a closed mesh's) never needs them.  Depth again too
 * (the same value), so that the loop is whole vectors. */
static void span_attributes(const tri_planes *pl, row_span *s)
{
    for (int k = 0; k < A_COUNT; k++)
        s->at[k] = pl->c0[k] + pl->c1[k] * s->dx + pl->c2[k] * s->dy;
}

/* Depth at pixel i, as the queue computes it: in float. */
static float span_depth(const row_span *s, size_t i) { return (float)s->at[A_Z] + (float)s->step[A_Z] * (float)i; }

/* An attribute triple at pixel i of the span, as float. */
static nrm_vec3 span_vec(const row_span *s, int k, size_t i)
{
    double f = (double)i;
    return nrm_v3((float)(s->at[k] + s->step[k] * f), (float)(s->at[k + 1] + s->step[k + 1] * f),
                  (float)(s->at[k + 2] + s->step[k + 2] * f));
}

/* The first pixel in front of what is drawn (M if none): a span hidden behind
 * the depth buffer needs no normals. */
static size_t first_visible(const row_span *s)
{
    size_t i = 0;
    while (i < s->M && !(span_depth(s, i) < s->depth[i]))
        i++;
    return i;
}

/* Pass 1 for pixels first .. M-1 of span s: each in front of the depth
 * buffer takes its depth and becomes the span's (rec).  The record keeps
 * what pass 2 queues its pixels with: their perspective numerators P/w and
 * 1/w (P and 1 screen-linearly) and their normals, the span stage's (in the
 * record's pool) or, with ends, nlerp's lerp of ends[0], ends[1] exactly as
 * nrm_span() computes it (span_internal.h), which the kernel normalizes. */
static void defer_span(nrm_band_ *b, const nrm_rtri_ *t, const row_span *s, size_t first, nrm_span_rec_ *rec,
                       const nrm_vec3 *ends)
{
    size_t M = s->M;
    uint32_t *owner = b->owner + (size_t)(b->row - b->strip_top) * (size_t)b->fb->w + (size_t)s->x0;
    nrm_queue_span_ *q = &rec->q;
    q->M = M;
    q->owner = owner;
    q->px0 = (uint32_t)(s->depth - b->fb->depth);
    q->q0[0] = (float)s->at[A_PX]; q->q0[1] = (float)s->at[A_PY]; q->q0[2] = (float)s->at[A_PZ]; q->q0[3] = (float)s->at[A_W];
    q->dq[0] = (float)s->step[A_PX]; q->dq[1] = (float)s->step[A_PY]; q->dq[2] = (float)s->step[A_PZ];
    q->dq[3] = (float)s->step[A_W];
    if (ends) {
        nrm_vec3 a = ends[0], e = M > 1 ? ends[1] : a;
        q->a[0] = a.x; q->a[1] = a.y; q->a[2] = a.z;
        q->e[0] = e.x; q->e[1] = e.y; q->e[2] = e.z;
        q->h = 1.0f / (float)(M > 1 ? M - 1 : 1); /* unused for M = 1 (nrm_span_t_) */
    }
    rec->first = first;
    rec->mat = t->mat;
    rec->normalize = ends != NULL && !b->opt->unnormalized;
    const float z0 = (float)s->at[A_Z], dz = (float)s->step[A_Z];
    uint32_t id = q->id;
    size_t passed = 0;
    for (size_t i = first; i < M; i++) {
        float z = z0 + dz * (float)i;
        if (z < s->depth[i]) {
            s->depth[i] = z;
            owner[i] = id;
            passed++;
        }
    }
    b->passed += passed;
}

static nrm_status draw_row(nrm_band_ *b, const nrm_rtri_ *t, const tri_planes *pl, int row, int64_t xs, int64_t xl,
                           int32_t *raw)
{
    row_span s;
    if (!row_extent(b, t, pl, row, xs, xl, &s))
        return NRM_OK;
    size_t first = first_visible(&s);
    if (first == s.M)
        return NRM_OK;
    span_attributes(pl, &s);
    /* the span's endpoint normals at its first and last pixel centres: N/w for perspective (see nrm/raster.h) */
    nrm_vec3 ends[2] = {span_vec(&s, A_NX, 0), span_vec(&s, A_NX, s.M - 1)};
    b->row = row;
    b->x0 = s.x0;
    if (b->fused && (pl->finite_normals || (nrm_finite3_(ends[0]) && nrm_finite3_(ends[1])))) {
        /* classical unscaled: it normalizes each pixel whatever its length; the
         * others near unit length, as the span stage scales them (nrm_raster_span_scale_) */
        if (b->opt->kernel.method.norm != NRM_CLASSICAL)
            nrm_raster_span_scale_(&ends[0], &ends[1], sqrtf(nrm_v3_dot(ends[0], ends[0])),
                                   sqrtf(nrm_v3_dot(ends[1], ends[1])));
        if (b->opt->probe)
            b->opt->probe(b->opt->probe_ctx, row, (int)s.x0, s.M, b->opt->kernel, ends[0], ends[1]);
        defer_span(b, t, &s, first, nrm_defer_span_(b, s.M, 0), ends);
        return NRM_OK;
    }
    nrm_span_rec_ *rec = nrm_defer_span_(b, s.M, 1);
    nrm_status st = nrm_raster_span_normals_(b, ends[0], ends[1], s.M, (float *)rec->q.nx, (float *)rec->q.ny,
                                             (float *)rec->q.nz, raw);
    if (st != NRM_OK) {
        b->nspans--; /* its id stays unused */
        return st;
    }
    defer_span(b, t, &s, first, rec, NULL);
    return NRM_OK;
}

/* Rows r0 .. r1 of triangle t (one strip's share). */
static nrm_status draw_rows(nrm_band_ *b, const nrm_rtri_ *t, int64_t r0, int64_t r1, int32_t *raw)
{
    const nrm_rvert_ *v = t->v;
    tri_planes pl;
    make_planes(t, b->opt->perspective, &pl);
    int64_t yc = 256 * r0 + 128;
    int upper = yc <= v[1].y; /* the short edge is v0->v1 down to v1, v1->v2 below it (rows are (top, bottom]) */
    edge_walk el, es;
    edge_start(&el, &v[0], &v[2], yc);
    edge_start(&es, upper ? &v[0] : &v[1], upper ? &v[1] : &v[2], yc);
    nrm_status st = NRM_OK;
    for (int64_t r = r0; r <= r1 && st == NRM_OK; r++, yc += 256) {
        if (upper && yc > v[1].y) {
            upper = 0;
            edge_start(&es, &v[1], &v[2], yc);
        }
        st = draw_row(b, t, &pl, (int)r, es.x, el.x, raw);
        edge_step(&el);
        edge_step(&es);
    }
    return st;
}

/* The strips this band takes (the next one no band has taken, until none is
 * left), each with the triangles binned to it in scene order, pass 2 at
 * its end: a strip's depth and colour rows stay in cache while it is drawn. */
int nrm_raster_band_(void *arg)
{
    nrm_band_ *b = arg;
    int W = b->fb->w, H = b->fb->h, R = b->strip_rows;
    int32_t *raw = nrm_scratch_reserve_(&b->fb->band_scratch[b->index][NRM_BAND_SCR_RAW_], 3 * (size_t)W * sizeof *raw);
    b->status = raw ? nrm_defer_begin_(b) : NRM_E_NOMEM;
    for (int strip; b->status == NRM_OK && (strip = atomic_fetch_add(b->next_strip, 1)) * R < H;) {
        int64_t top = (int64_t)strip * R, bottom = top + R - 1 < H - 1 ? top + R - 1 : H - 1;
        b->strip_top = (int)top;
        for (size_t j = b->bin_start[strip]; j < b->bin_start[strip + 1] && b->status == NRM_OK; j++) {
            const nrm_rtri_ *t = &b->tris[b->bins[j]];
            int64_t r0 = t->row0, r1 = t->row1;
            b->status = draw_rows(b, t, r0 > top ? r0 : top, r1 < bottom ? r1 : bottom, raw);
        }
        if (b->status == NRM_OK)
            nrm_defer_resolve_(b);
    }
    if (b->status == NRM_OK)
        nrm_defer_flush_(b);
    b->queue = NULL;
    return 0;
}
