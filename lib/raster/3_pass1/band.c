/* band.c - pass 1 for one band (strips of rows): edge walking with
 * llvmpipe's tie rule (raster_internal.h), the depth test (a lane mask a
 * block on SIMD paths: 3_pass1/depth_kernels.h), and a record of
 * each span with a pixel in front, or of each group of a small triangle's
 * spans (3_pass1/group.h), whose pixels pass 2 shades (4_pass2/defer.c);
 * the span stage's normals (3_pass1/span_stage.c) for the methods the
 * shading kernel does not fuse. */
#include <math.h>
#include "raster/3_pass1/planes.h"
#include "span/span_internal.h"

/* An edge a->b (a above b) walked down the rows: at each row centre yc the
 * first pixel whose centre is at or right of it, x = ceil(num / dd) with
 * num = a.x D + (b.x - a.x)(yc - a.y) - 128 D, dd = 256 D, D = b.y - a.y > 0
 * (1/256 units).  Exact: one division at the start, then per row the
 * quotient and the remainder e = x dd - num in [0, dd) step by integers. */
typedef struct edge_walk { int64_t x, e, dd, k, rem; } edge_walk;

/* Inline, as edge_step(): a walk's state stays in registers from its start
 * (stored out of line, a row's paired load of x and e would wait for the
 * separate stores to reach the cache). */
static inline __attribute__((always_inline)) void edge_start(edge_walk *w, const nrm_rvert_ *a, const nrm_rvert_ *b,
                                                             int64_t yc)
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

/* One row's span of a triangle: pixels x0 .. x0 + M - 1, each attribute at
 * the first pixel centre and its step a pixel. */
typedef struct row_span {
    int64_t x0;
    size_t M;
    double dx, dy;      /* its first pixel centre from the planes' anchor */
    double at[A_COUNT]; /* depth at once (row_extent); the rest once a pixel is in front (nrm_planes_at_) */
    const double *step; /* the triangle's (nrm_planes_) */
    float *depth;       /* the depth buffer at x0 */
} row_span;

/* The row's covered pixels x0 .. x1, from the first pixels of its short edge
 * (xs) and long edge (xl), clipped to the screen; 0 if none. */
static int row_pixels(const nrm_band_ *b, const nrm_rtri_ *t, int64_t xs, int64_t xl, int64_t *x0, int64_t *x1)
{
    int W = b->fb->w;
    *x0 = t->left_short ? xs : xl;
    *x1 = (t->left_short ? xl : xs) - 1; /* right edge excluded */
    if (*x0 < 0) *x0 = 0;
    if (*x1 > W - 1) *x1 = W - 1;
    return *x1 >= *x0;
}

/* The row's span, and its depth; 0 if it has no pixel. */
static int row_extent(const nrm_band_ *b, const nrm_rtri_ *t, const nrm_planes_ *pl, int row, int64_t xs, int64_t xl,
                      row_span *s)
{
    int64_t x0, x1;
    if (!row_pixels(b, t, xs, xl, &x0, &x1))
        return 0;
    s->x0 = x0;
    s->M = (size_t)(x1 - x0 + 1);
    s->at[A_Z] = nrm_planes_start_(pl, x0, row, &s->dx, &s->dy);
    s->step = pl->step;
    s->depth = b->fb->depth + (size_t)row * (size_t)b->fb->w + (size_t)x0;
    return 1;
}

/* The first pixel in front of what is drawn (M if none): a span hidden behind
 * the depth buffer needs no normals. */
static size_t first_visible(const nrm_band_ *b, const row_span *s)
{
    return b->depth.first((float)s->at[A_Z], (float)s->step[A_Z], s->M, s->depth);
}

/* Pass 1 for span s: each pixel in front of the depth buffer takes its
 * depth and becomes the span's (rec), which is given back if none did.  The record keeps
 * what pass 2 queues its pixels with: their perspective numerators P/w and
 * 1/w (P and 1 screen-linearly) and their normals, the span stage's (in the
 * record's pool) or, with ends, nlerp's lerp of ends[0], ends[1] exactly as
 * nrm_span() computes it (span_internal.h), which the kernel normalizes. */
static void defer_span(nrm_band_ *b, const nrm_rtri_ *t, const row_span *s, nrm_span_rec_ *rec,
                       const nrm_vec3 *ends, uint32_t flag)
{
    size_t M = s->M;
    uint32_t *owner = b->owner + (size_t)(b->row - b->strip_top) * (size_t)b->fb->w + (size_t)s->x0;
    nrm_queue_span_ *q = &rec->q;
    q->M = M;
    q->owner = owner;
    q->px0 = (uint32_t)(s->depth - b->fb->depth) | flag; /* flag: NRM_PX_BLOCK_ or 0 */
    q->fma_end = flag ? (uint32_t)nrm_rsqrt_fma_end_(b->path, M) : 0;
    if (!rec->tri)
        nrm_planes_queue_span_(q, s->at, s->step, ends);
    rec->mat = t->mat;
    rec->normalize = (ends != NULL || rec->tri != NULL) && !b->opt->unnormalized;
    size_t passed = b->depth.write((float)s->at[A_Z], (float)s->step[A_Z], M, s->depth, owner, q->id, &rec->first);
    if (passed == 0) { /* hidden: the record given back, its id unused */
        b->nspans--;
        b->next_id--;
    }
    b->passed += passed;
}

/* One row's span of t: deferred to pass 2 with its triangle where the kernel
 * fuses it, else its ends or the span stage's normals made now, from the
 * full planes (made here if pl has only its depth's: *full). */
static nrm_status draw_row(nrm_band_ *b, const nrm_rtri_ *t, nrm_planes_ *pl, int *full, int row, int64_t xs, int64_t xl,
                           int32_t *raw)
{
    row_span s;
    if (!row_extent(b, t, pl, row, xs, xl, &s))
        return NRM_OK;
    b->row = row;
    b->x0 = s.x0;
    int how = nrm_span_route_(b, s.M);
    uint32_t flag = how == NRM_FUSE_BLOCK_ ? NRM_PX_BLOCK_ : 0;
    if (how != NRM_FUSE_NONE_ && pl->finite_normals) { /* its numerators and ends in pass 2, if it still owns a pixel */
        nrm_span_rec_ *rec = nrm_defer_span_(b, s.M, 0);
        rec->tri = t;
        rec->dx = s.dx;
        rec->dy = s.dy;
        defer_span(b, t, &s, rec, NULL, flag); /* the depth test first: a hidden span's record is dropped */
        return NRM_OK;
    }
    if (first_visible(b, &s) == s.M)
        return NRM_OK; /* hidden: no normals to make */
    if (!*full) {
        nrm_planes_make_(t, b->opt->perspective, pl); /* its depth's plane with the same bits */
        *full = 1;
    }
    nrm_planes_at_(pl, s.dx, s.dy, s.at);
    nrm_vec3 ends[2];
    nrm_planes_ends_(s.at, s.step, s.M, ends);
    if (how != NRM_FUSE_NONE_ && nrm_v3_finite(ends[0]) && nrm_v3_finite(ends[1])) {
        nrm_planes_fused_scale_(b, ends);
        if (b->opt->probe)
            b->opt->probe(b->opt->probe_ctx, row, (int)s.x0, s.M, b->opt->kernel, ends[0], ends[1]);
        defer_span(b, t, &s, nrm_defer_span_(b, s.M, 0), ends, flag);
        return NRM_OK;
    }
    nrm_span_rec_ *rec = nrm_defer_span_(b, s.M, 1);
    nrm_status st = nrm_raster_span_normals_(b, ends[0], ends[1], s.M, (float *)rec->q.nx, (float *)rec->q.ny,
                                             (float *)rec->q.nz, raw);
    if (st != NRM_OK) {
        b->nspans--; /* its id stays unused */
        return st;
    }
    defer_span(b, t, &s, rec, NULL, 0);
    return NRM_OK;
}

/* The group pass 1 is filling for a triangle: its record, and its lanes
 * and spans so far, kept in registers from row to row. */
typedef struct group_fill { nrm_group_ *g; uint32_t n, spans; } group_fill;

/* Pass 1 for the group being filled (f), of its triangle's planes pl: its
 * pixels depth-tested, and the group dropped, its id unused, if none was in
 * front. */
static void group_close(nrm_band_ *b, const nrm_planes_ *pl, group_fill *f)
{
    nrm_group_ *g = f->g;
    if (!g)
        return;
    f->g = NULL;
    g->n = f->n;
    g->spans = f->spans;
    uint32_t W = (uint32_t)b->fb->w;
    size_t passed = b->group_kernels.depth(g, pl, W, b->fb->depth, b->owner, (uint32_t)b->strip_top * W);
    if (passed == 0) { /* the last record made: no span is made while a group fills */
        b->ngroups--;
        b->next_id--;
    }
    b->passed += passed;
}

/* One row's span of t into the group being filled, a new one when it does
 * not fit (its pixels at most NRM_GROUP_LANES_: grouped()). */
static inline void group_row(nrm_band_ *b, const nrm_rtri_ *t, const nrm_planes_ *pl, group_fill *f, int row,
                             int64_t xs, int64_t xl)
{
    int64_t x0, x1;
    if (!row_pixels(b, t, xs, xl, &x0, &x1))
        return;
    uint32_t M = (uint32_t)(x1 - x0 + 1);
    if (f->g && f->n + M > NRM_GROUP_LANES_)
        group_close(b, pl, f);
    if (!f->g) {
        f->g = nrm_defer_group_(b);
        f->g->tri = t;
        f->g->normalize = !b->opt->unnormalized;
        f->n = f->spans = 0;
    }
    nrm_group_ *g = f->g;
    uint32_t r = f->spans++;
    g->x0[r] = (int32_t)x0;
    g->row[r] = row;
    g->first[r] = (uint8_t)f->n;
    g->M[r] = (uint8_t)M;
    f->n += M;
}

/* Whether t's spans go in groups: where this path has the kernels, no
 * probe watches the spans, and its spans are nlerp's fused in the shading
 * kernel alone (NRM_FUSE_ALL_: not rsqrt's) and at most NRM_GROUP_LANES_
 * pixels (its vertices within 15 pixels across). */
static int grouped(const nrm_band_ *b, const nrm_rtri_ *t, const nrm_planes_ *pl)
{
    if (!b->group_kernels.depth || b->opt->probe || !b->fused || !pl->finite_normals || b->fused_norm == NRM_RSQRT)
        return 0;
    int64_t lo = t->v[0].x, hi = lo;
    for (int k = 1; k < 3; k++) {
        lo = t->v[k].x < lo ? t->v[k].x : lo;
        hi = t->v[k].x > hi ? t->v[k].x : hi;
    }
    return hi - lo < 15 * 256;
}

/* Rows r0 .. r1 of triangle t (one strip's share). */
static nrm_status draw_rows(nrm_band_ *b, const nrm_rtri_ *t, int64_t r0, int64_t r1, int32_t *raw)
{
    const nrm_rvert_ *v = t->v;
    nrm_planes_ pl;
    int full = 0; /* pl has every plane, not just its depth's */
    if (b->fused)
        nrm_planes_make_depth_(t, b->opt->perspective, &pl);
    if (!b->fused || !pl.finite_normals) { /* the span stage's spans, made in pass 1 */
        nrm_planes_make_(t, b->opt->perspective, &pl);
        full = 1;
    }
    group_fill fill = {NULL, 0, 0};
    int group = grouped(b, t, &pl);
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
        if (group)
            group_row(b, t, &pl, &fill, (int)r, es.x, el.x);
        else
            st = draw_row(b, t, &pl, &full, (int)r, es.x, el.x, raw);
        edge_step(&el);
        edge_step(&es);
    }
    group_close(b, &pl, &fill);
    return st;
}

/* The next strip the band draws, or -1: its own (band w's are w, w + n, w +
 * 2n, ... of n bands), so that from frame to frame a strip's rows stay in
 * one core's cache, then those the other bands have not taken yet.  Each
 * band takes from every list until it finds the list empty, so that a
 * list's count ends a chunk at its strips + n, where the next chunk's
 * starts. */
static int take_strip(nrm_band_ *b, int strips)
{
    int n = b->workers;
    for (; b->tried < n; b->tried++) {
        int v = (b->index + b->tried) % n, count = (strips - v + n - 1) / n;
        int k = atomic_fetch_add_explicit(&b->lists[v].taken, 1, memory_order_relaxed) - b->chunk_no * (count + n);
        if (k < count)
            return v + k * n;
    }
    return -1;
}

/* The strips this band takes (take_strip()), each with the triangles binned
 * to it in scene order, pass 2 at its end: a strip's depth and colour rows
 * stay in cache while it is drawn. */
int nrm_raster_band_(void *arg)
{
    nrm_band_ *b = arg;
    int W = b->fb->w, H = b->fb->h, R = b->strip_rows;
    int32_t *raw = nrm_scratch_reserve_(&b->fb->band_scratch[b->index][NRM_BAND_SCR_RAW_], 3 * (size_t)W * sizeof *raw);
    b->status = raw ? nrm_defer_begin_(b) : NRM_E_NOMEM;
    int strips = (H + R - 1) / R;
    for (int strip; b->status == NRM_OK && (strip = take_strip(b, strips)) >= 0;) {
        int64_t top = (int64_t)strip * R, bottom = top + R - 1 < H - 1 ? top + R - 1 : H - 1;
        b->strip_top = (int)top;
        if (b->clear)
            nrm_framebuffer_clear_rows_(b->fb, (int)top, (int)bottom);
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
