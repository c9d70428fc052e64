/* defer.c - pass 2, deferred shading for one band (raster_internal.h): the
 * batch of pass 1's spans and groups of spans (3_pass1/group.h) and pass
 * 2's replay of them into the queue, which the output stage shades and
 * stores (6_output/flush.c). */
#include <string.h>
#include "raster/3_pass1/planes.h"

nrm_status nrm_defer_begin_(nrm_band_ *b)
{
    int W = b->fb->w;
    size_t cells = (size_t)b->strip_rows * (size_t)W;
    nrm_scratch_ *scr = b->fb->band_scratch[b->index];
    b->queue = nrm_scratch_reserve64_(&scr[NRM_BAND_SCR_QUEUE_], sizeof *b->queue);
    b->spans = nrm_scratch_reserve_(&scr[NRM_BAND_SCR_SPANS_], NRM_DEFER_SPANS_ * sizeof *b->spans);
    b->owner = nrm_scratch_reserve_(&scr[NRM_BAND_SCR_OWNER_], cells * sizeof *b->owner);
    b->pool_cap = NRM_DEFER_POOL_ROWS_ * (size_t)W;
    b->pool = nrm_scratch_reserve_(&scr[NRM_BAND_SCR_POOL_], 3 * b->pool_cap * sizeof *b->pool);
    b->groups = NULL;
    if (b->group_kernels.depth)
        b->groups = nrm_scratch_reserve64_(&scr[NRM_BAND_SCR_GROUPS_], NRM_DEFER_GROUPS_ * sizeof *b->groups);
    if (!b->queue || !b->spans || !b->owner || !b->pool || (b->group_kernels.depth && !b->groups))
        return NRM_E_NOMEM;
    b->queue->n = 0;
    b->queue->norm = b->fused_norm; /* the shading kernel's, for fused spans */
    memset(b->owner, 0xff, cells * sizeof *b->owner); /* UINT32_MAX: an id never given */
    b->nspans = 0;
    size_t spans = b->tuning->defer_spans;
    b->span_limit = spans < 1 ? 1 : spans > NRM_DEFER_SPANS_ ? NRM_DEFER_SPANS_ : spans;
    b->ngroups = 0;
    b->group_limit = b->span_limit < NRM_DEFER_GROUPS_ ? b->span_limit : NRM_DEFER_GROUPS_;
    b->next_id = 0;
    b->id_limit = b->tuning->defer_ids > 0 ? b->tuning->defer_ids : 1;
    b->pool_used = 0;
    return NRM_OK;
}

/* Room for the next record: the batch resolved where full, and where ids
 * would repeat, every pixel back to no owner. */
static void make_room(nrm_band_ *b, int full)
{
    if (full || b->next_id == b->id_limit)
        nrm_defer_resolve_(b);
    if (b->next_id == b->id_limit) {
        memset(b->owner, 0xff, (size_t)b->strip_rows * (size_t)b->fb->w * sizeof *b->owner);
        b->next_id = 0;
    }
}

nrm_span_rec_ *nrm_defer_span_full_(nrm_band_ *b, size_t M, int pooled)
{
    make_room(b, b->nspans == b->span_limit || (pooled && b->pool_used + M > b->pool_cap));
    return nrm_defer_span_(b, M, pooled);
}

nrm_group_ *nrm_defer_group_full_(nrm_band_ *b)
{
    make_room(b, b->ngroups == b->group_limit);
    return nrm_defer_group_(b);
}

/* The queue shades one material at a time, its normals normalized by the
 * kernel (normalize) or as the span stage gave them. */
static void use_material(nrm_band_ *b, const nrm_material *mt, int normalize)
{
    if (b->prm.mat == mt && b->queue->normalize == normalize)
        return;
    nrm_defer_flush_(b);
    b->queue->normalize = normalize;
    b->prm.mat = mt;
    b->prm.specular = nrm_material_has_specular(mt);
}

/* Non-zero when span r still owns one of its pixels: most often its first
 * in front, which no later span took. */
static int owns_a_pixel(const nrm_span_rec_ *r)
{
    for (size_t i = r->first; i < r->q.M; i++)
        if (r->q.owner[i] == r->q.id)
            return 1;
    return 0;
}

/* A fused span's numerators and ends, from its triangle's planes (made
 * again, once for a run of its spans: the batch has a triangle's rows in
 * turn) by the path's kernels (nrm_planes_kernels_on_()); the ends as they
 * come, N/w, which scale_ends() then scales. */
static void complete(nrm_band_ *b, nrm_span_rec_ *r, const nrm_rtri_ **made, nrm_planes_ *pl)
{
    if (*made != r->tri) {
        b->planes.make(r->tri, b->opt->perspective, pl);
        *made = r->tri;
    }
    b->planes.span(pl, r->dx, r->dy, &r->q);
}

/* Span r's lerp ends (q.a, and q.e: ends[1], or ends[0] for one pixel,
 * the same bits) scaled as nrm_planes_fused_scale_() scales ends[0] and
 * ends[1]; the probe told. */
static void scale_ends(const nrm_band_ *b, nrm_span_rec_ *r)
{
    nrm_vec3 ends[2] = {nrm_v3(r->q.a[0], r->q.a[1], r->q.a[2]), nrm_v3(r->q.e[0], r->q.e[1], r->q.e[2])};
    nrm_planes_fused_scale_(b, ends);
    r->q.a[0] = ends[0].x; r->q.a[1] = ends[0].y; r->q.a[2] = ends[0].z;
    r->q.e[0] = ends[1].x; r->q.e[1] = ends[1].y; r->q.e[2] = ends[1].z;
    if (b->opt->probe) { /* pixel 0's row and column from its index */
        uint32_t W = (uint32_t)b->fb->w;
        uint32_t px0 = r->q.px0 & NRM_PX_INDEX_;
        b->opt->probe(b->opt->probe_ctx, (int)(px0 / W), (int)(px0 % W), r->q.M, b->opt->kernel, ends[0], ends[1]);
    }
}

/* Pass 2 for the batch's groups: the owned pixels of each, queued. */
static void resolve_groups(nrm_band_ *b, const nrm_rtri_ **made, nrm_planes_ *pl)
{
    nrm_shade_batch_ *q = b->queue;
    uint32_t W = (uint32_t)b->fb->w, off = (uint32_t)b->strip_top * W;
    for (size_t j = 0; j < b->ngroups; j++) {
        const nrm_group_ *g = &b->groups[j];
        uint32_t own = b->group_kernels.owned(g, W, b->owner, off);
        if (!own)
            continue;
        use_material(b, g->tri->mat, g->normalize);
        if (*made != g->tri) {
            b->planes.make(g->tri, b->opt->perspective, pl);
            *made = g->tri;
        }
        if (nrm_queue_room_(q->n) < NRM_GROUP_LANES_)
            nrm_defer_flush_(b);
        size_t n = q->n;
        b->group_kernels.queue(g, pl, W, b->scale_fused_ends, own, q);
        b->shaded += q->n - n;
    }
    b->ngroups = 0;
}

/* Pass 2 runs a batch's spans in runs of RUN: each span of a run
 * that still owns a pixel completed, then their ends scaled, then their
 * pixels queued, so that the scales' square roots and divide, a chain of
 * latency a span, overlap from span to span (out-of-order cores run the
 * run's chains side by side; in vectors across the run they gain no
 * more). */
#define RUN 32

void nrm_defer_resolve_(nrm_band_ *b)
{
    nrm_shade_batch_ *q = b->queue;
    const nrm_rtri_ *made = NULL;
    nrm_planes_ pl;
    int scaled = b->scale_fused_ends;
    for (size_t j0 = 0; j0 < b->nspans; j0 += RUN) {
        size_t j1 = b->nspans - j0 < RUN ? b->nspans : j0 + RUN;
        unsigned char live[RUN]; /* owns a pixel */
        for (size_t j = j0; j < j1; j++) {
            nrm_span_rec_ *r = &b->spans[j];
            live[j - j0] = !r->tri || owns_a_pixel(r);
            if (r->tri && live[j - j0])
                complete(b, r, &made, &pl);
        }
        if (scaled || b->opt->probe)
            for (size_t j = j0; j < j1; j++)
                if (b->spans[j].tri && live[j - j0])
                    scale_ends(b, &b->spans[j]);
        for (size_t j = j0; j < j1; j++) {
            nrm_span_rec_ *r = &b->spans[j];
            if (!live[j - j0])
                continue;
            use_material(b, r->mat, r->normalize);
            for (size_t i = r->first, M = r->q.M; i < M;) {
                size_t room = nrm_queue_room_(q->n);
                if (room == 0) {
                    nrm_defer_flush_(b);
                    continue;
                }
                size_t to = M - i <= room ? M : i + room;
                size_t n = q->n;
                b->queue_kernel(&r->q, i, to, q);
                b->shaded += q->n - n;
                i = to;
            }
        }
    }
    resolve_groups(b, &made, &pl);
    b->nspans = 0;
    b->pool_used = 0;
}
