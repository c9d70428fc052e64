/* fixed_raster.c - the integer pipeline (nrm/fixed_raster.h): the vertex
 * stage, coverage by edge functions (Pineda 1988) with a tie rule, and the
 * spans: perspective-correct endpoint normals, the kernel's normals
 * (nrm_fx_span), the depth test, and the pixel shader (fixed_shade.c). */
#include "fixed/fixed_internal.h"
#include "fixed/fixed_shade.h"
#include "nrm/fixed_raster.h"

#define ONE28 ((int64_t)1 << 28)

/* r . (p, 1) for a Q16 row and a Q12 point: Q28. */
static int64_t row_dot(const int32_t r[4], const int16_t p[3])
{
    return (int64_t)r[0] * p[0] + (int64_t)r[1] * p[1] + (int64_t)r[2] * p[2] + (int64_t)r[3] * 4096;
}

/* n / d rounded to nearest, d > 0. */
static int64_t div_round(int64_t n, int64_t d)
{
    return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
}

static int32_t floor_div(int32_t n, int32_t d) /* d > 0 */
{
    return n >= 0 ? n / d : -((-n + d - 1) / d);
}

static int32_t floor_div16(int32_t n) { return n >= 0 ? n >> 4 : -((-n + 15) >> 4); }

nrm_status nrm_fxr_transform(const nrm_fxr_scene *s, nrm_fxr_screen_vertex *sv)
{
    if (!s || !sv || s->width < 1 || s->height < 1 || s->width > NRM_FXR_MAX_SIZE || s->height > NRM_FXR_MAX_SIZE)
        return NRM_E_ARG;
    for (uint32_t i = 0; i < s->vertex_count; i++) {
        const int16_t *p = s->vertices[i].p;
        int64_t w = row_dot(s->m[3], p);
        nrm_fxr_screen_vertex o = {0, 0, 0, 0, 0};
        if (w >= ONE28) { /* w >= 1: the bake's scale keeps every visible vertex there */
            /* window position relative to the frame's centre, 1/16 pixel */
            int64_t x = div_round(16 * row_dot(s->m[0], p) - 8 * (int64_t)s->width * w, w);
            int64_t y = div_round(16 * row_dot(s->m[1], p) - 8 * (int64_t)s->height * w, w);
            int64_t z = div_round(row_dot(s->m[2], p) * 65535, w);
            if (x > -NRM_FXR_GUARD && x < NRM_FXR_GUARD && y > -NRM_FXR_GUARD && y < NRM_FXR_GUARD && z >= 0 && z <= 65535) {
                o.x = (int16_t)x;
                o.y = (int16_t)y;
                o.z = (uint16_t)z;
                o.iw = (uint32_t)(((int64_t)1 << 58) / w); /* 2^30 / w */
                o.drawable = 1;
            }
        }
        sv[i] = o;
    }
    return NRM_OK;
}

uint32_t nrm_fxr_undrawable(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv)
{
    uint32_t n = 0;
    for (uint32_t m = 0; m < s->mesh_count; m++)
        for (uint32_t t = s->meshes[m].first; t < s->meshes[m].first + s->meshes[m].count; t++) {
            const uint16_t *ix = s->indices + 3 * t;
            n += !(sv[ix[0]].drawable && sv[ix[1]].drawable && sv[ix[2]].drawable);
        }
    return n;
}

#define bits32 nrm_fx_bits32_

/* One triangle, set up for a strip. */
typedef struct tri {
    int32_t a[3], b[3], c[3], t[3]; /* E_i = a X + b Y + c >= t_i inside */
    int esh;                        /* e_i = E_i >> esh <= 2^15 */
    uint32_t area;                  /* 2 area >> esh */
    uint32_t wq[3];                 /* (1/w_i) / max (1/w), Q15 */
    const nrm_fxr_vertex *v[3];
    uint32_t z[3];
} tri;

/* The edge v1 -> v2, opposite v0: E(P) = (x2 - x1)(Py - y1) - (y2 - y1)(Px - x1). */
static void edge(tri *t, int i, const nrm_fxr_screen_vertex *v1, const nrm_fxr_screen_vertex *v2)
{
    t->a[i] = v1->y - v2->y;
    t->b[i] = v2->x - v1->x;
    t->c[i] = -t->b[i] * v1->y - t->a[i] * v1->x;
}

/* 0 for no area.  Window coordinates below 2^13 keep every E within 2^29. */
static int setup(tri *t, const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, const uint16_t *ix)
{
    const nrm_fxr_screen_vertex *v[3] = {&sv[ix[0]], &sv[ix[1]], &sv[ix[2]]};
    for (int i = 0; i < 3; i++)
        edge(t, i, v[(i + 1) % 3], v[(i + 2) % 3]);
    int32_t area2 = t->a[0] * v[0]->x + t->b[0] * v[0]->y + t->c[0];
    if (area2 == 0)
        return 0;
    int32_t sg = area2 < 0 ? -1 : 1; /* inside is E >= 0 for both windings */
    uint32_t iwmax = 0;
    for (int i = 0; i < 3; i++) {
        t->a[i] *= sg; t->b[i] *= sg; t->c[i] *= sg;
        /* a pixel centre on an edge belongs to one side: the edge's functions
         * on its two triangles are negatives of each other */
        t->t[i] = t->a[i] > 0 || (t->a[i] == 0 && t->b[i] > 0) ? 0 : 1;
        t->v[i] = &s->vertices[ix[i]];
        t->z[i] = v[i]->z;
        iwmax = v[i]->iw > iwmax ? v[i]->iw : iwmax;
    }
    uint32_t ar = (uint32_t)(area2 * sg);
    t->esh = bits32(ar) > 15 ? bits32(ar) - 15 : 0;
    t->area = ar >> t->esh;
    int wsh = bits32(iwmax) > 16 ? bits32(iwmax) - 16 : 0;
    uint32_t m = iwmax >> wsh;
    for (int i = 0; i < 3; i++)
        t->wq[i] = (uint32_t)(((v[i]->iw >> wsh) << 15) / m);
    return 1;
}

/* The edge functions at pixel x of a row whose E at x = 0 is k. */
static void at_pixel(const tri *t, const int32_t k[3], int32_t x, uint32_t e[3])
{
    NRM_FX_UNROLL3_
    for (int i = 0; i < 3; i++)
        e[i] = (uint32_t)(k[i] + 16 * t->a[i] * x) >> t->esh;
}

/* Perspective-correct weights: p_i = e_i (1/w_i), their sum. */
static uint32_t persp(const tri *t, const uint32_t e[3], uint32_t p[3])
{
    uint32_t S = 0;
    NRM_FX_UNROLL3_
    for (int i = 0; i < 3; i++) { p[i] = e[i] * t->wq[i]; S += p[i]; }
    return S;
}

/* Weights b_i = p_i / S in Q14 (S the reference sum): below 2^16 after sh, R = 2^30 / S. */
typedef struct wscale { int sh; uint32_t R; } wscale;
static wscale scale_of(uint32_t S)
{
    wscale w;
    w.sh = bits32(S) > 16 ? bits32(S) - 16 : 0;
    uint32_t Sp = S >> w.sh;
    w.R = (1u << 30) / (Sp ? Sp : 1);
    return w;
}

static void weights(const uint32_t p[3], wscale w, uint32_t b[3])
{
    NRM_FX_UNROLL3_
    for (int i = 0; i < 3; i++) b[i] = ((p[i] >> w.sh) * w.R) >> 16;
}

/* sum b_i N_i, Q28 (the normals are Q14). */
static void normal_at(const tri *t, const uint32_t b[3], int32_t n[3])
{
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++)
        n[k] = (int32_t)b[0] * t->v[0]->n[k] + (int32_t)b[1] * t->v[1]->n[k] + (int32_t)b[2] * t->v[2]->n[k];
}

static uint32_t sq30(const int32_t n[3]) /* |n|^2 in Q30 for Q28 n, |n| <= 1 */
{
    uint32_t s = 0;
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++) { int32_t q = n[k] >> 13; s += (uint32_t)(q * q); }
    return s;
}

/* The pair (Q28) scaled by s (Q30), in Q15: 32-bit products only (|n| <= 1, s < 1.5). */
static void scaled15(const int32_t n[3], uint32_t s, int32_t out[3])
{
    int32_t s15 = (int32_t)(s >> 15);
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++)
        out[k] = ((n[k] >> 13) * s15) >> 15;
}

static uint32_t dist1(uint32_t l) { return l > (1u << 30) ? l - (1u << 30) : (1u << 30) - l; }

static int supported(nrm_fxr_kernel k)
{
    nrm_method m = {(nrm_span_kind)k.span, (nrm_normalizer)k.norm};
    return k.format != NRM_FORMAT_F32 && k.format < NRM_FORMAT_COUNT && k.span < NRM_SPAN_KIND_COUNT &&
           k.norm < NRM_NORMALIZER_COUNT && nrm_fx_has_kernel_(m);
}

static nrm_fxr_kernel plan_pick(const nrm_fxr_plan *p, const int32_t na[3], const int32_t nb[3], uint32_t s, uint32_t M)
{
    int32_t a[3], b[3];
    scaled15(na, s, a);
    scaled15(nb, s, b);
    uint32_t la = 0, lb = 0, half = 0; /* |a|^2, |b|^2 and |a - b|^2 / 4, Q30 */
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++) {
        int32_t h = (a[k] - b[k]) / 2;
        la += (uint32_t)(a[k] * a[k]);
        lb += (uint32_t)(b[k] * b[k]);
        half += (uint32_t)(h * h);
    }
    uint32_t ea = dist1(la), eb = dist1(lb), D = (ea > eb ? ea : eb) + half;
    uint32_t i = 0;
    while (i < p->psi_bins && D > p->d_upper[i])
        i++;
    uint32_t j = 0;
    while (j + 1 < p->length_bins && M > (2u << j))
        j++;
    uint32_t gap = la > lb ? la - lb : lb - la, big = la > lb ? la : lb;
    uint32_t t = gap <= (1u << 19) ? 0 : gap <= 429496729u && gap * 10 <= big ? 1 : 2; /* gap <= big / 10: no divide, no 64 bits */
    return p->cell[(t * (p->psi_bins + 1) + i) * p->length_bins + j];
}

/* Q28 n scaled by s (Q30) into format f's raw value. */
static int32_t to_format(nrm_format f, int32_t n, uint32_t s)
{
    int64_t p = nrm_fx_smul32_(n, s); /* each format's shift (nrm_format_frac_bits(): 13, 16) a constant: inline, not libgcc's 64-bit shift */
    return nrm_fx_saturate_(f, f == NRM_FORMAT_Q2_13 ? nrm_fx_round_shift_(p, 58 - 13) : nrm_fx_round_shift_(p, 58 - 16));
}

typedef struct strip_ctx {
    const nrm_fxr_scene *s;
    const nrm_fxr_strip *buf;
    const nrm_fxr_plan *plan;
    nrm_fxr_kernel k;
    nrm_fxr_shader_ sh;
    nrm_fxr_stats *st;
    int y0;
} strip_ctx;

/* Depth along the span by a DDA: z_a + (z_b - z_a) i / (M - 1), truncated. */
typedef struct zstep { int32_t z, q, r, acc, den; } zstep;
static zstep zstep_start(int32_t za, int32_t zb, int32_t M)
{
    zstep d = {za, 0, 0, 0, M > 1 ? M - 1 : 1};
    int32_t q = (int32_t)nrm_fx_div_small_(nrm_fx_mag32_(zb - za), (uint32_t)d.den); /* |zb - za| < 2^16, M <= 512 */
    d.q = zb < za ? -q : q; /* C's division: toward zero */
    d.r = (zb - za) - d.q * d.den; /* the remainder, without a second divide */
    return d;
}
NRM_FX_INLINE_ void zstep_next(zstep *d)
{
    d->z += d->q;
    d->acc += d->r;
    if (d->acc >= d->den) { d->z++; d->acc -= d->den; }
    else if (d->acc <= -d->den) { d->z--; d->acc += d->den; }
}

static int32_t depth_at(const tri *t, const uint32_t e[3])
{
    return (int32_t)((e[0] * t->z[0] + e[1] * t->z[1] + e[2] * t->z[2]) / t->area);
}

static nrm_status draw_span(strip_ctx *cx, const tri *t, const int32_t k[3], int row, int32_t x0, int32_t x1)
{
    int32_t M = x1 - x0 + 1;
    uint32_t ea[3], eb[3], ec[3], pa[3], pb[3], pc[3];
    at_pixel(t, k, x0, ea);
    at_pixel(t, k, x1, eb);
    /* the depth test first: a span wholly behind costs no normals */
    uint16_t *depth = cx->buf->depth + (size_t)(row - cx->y0) * (size_t)cx->s->width;
    const zstep z0 = zstep_start(depth_at(t, ea), depth_at(t, eb), M);
    zstep z = z0;
    int any = 0;
    for (int32_t i = 0; i < M && !any; i++, zstep_next(&z))
        any = z.z < depth[x0 + i];
    if (!any)
        return NRM_OK;
    /* endpoint normals: both scaled by the larger sum, so N/w lerps on screen */
    uint32_t Sa = persp(t, ea, pa), Sb = persp(t, eb, pb);
    wscale ws = scale_of(Sa > Sb ? Sa : Sb);
    uint32_t ba[3], bb[3];
    weights(pa, ws, ba);
    weights(pb, ws, bb);
    int32_t na[3], nb[3];
    normal_at(t, ba, na);
    normal_at(t, bb, nb);
    /* the pair's rescale toward unit length: one Newton step for 1/sqrt of the
     * mean square, s = (3 - m) / 2 (seed eq. (4) corrected); the same s for both */
    uint32_t m = (uint32_t)(((uint64_t)sq30(na) + sq30(nb)) >> 1);
    uint32_t s = (uint32_t)(((3ull << 30) - m) >> 1);
    nrm_fxr_kernel kk = cx->k;
    if (cx->plan) {
        kk = plan_pick(cx->plan, na, nb, s, (uint32_t)M);
        if (kk.format != cx->k.format || kk.span != cx->k.span || kk.norm != cx->k.norm) {
            if (!supported(kk)) /* a plan's cells are checked where a span picks them */
                return NRM_E_UNSUPPORTED;
            cx->k = kk; /* the last cell checked */
        }
    }
    nrm_format f = (nrm_format)kk.format;
    nrm_fx3 A = {to_format(f, na[0], s), to_format(f, na[1], s), to_format(f, na[2], s)};
    nrm_fx3 B = {to_format(f, nb[0], s), to_format(f, nb[1], s), to_format(f, nb[2], s)};
    nrm_method mm = {(nrm_span_kind)kk.span, (nrm_normalizer)kk.norm};
    int32_t *X = cx->buf->x, *Y = cx->buf->y, *Z = cx->buf->z;
    nrm_status r = nrm_fx_span(f, mm, A, B, (size_t)M, X, Y, Z);
    if (r == NRM_E_ARG) { /* a zero endpoint: Phong's value, as the float rasterizer */
        mm = (nrm_method){NRM_SPAN_NLERP, NRM_CLASSICAL};
        r = nrm_fx_span(f, mm, A, B, (size_t)M, X, Y, Z);
    }
    if (r != NRM_OK)
        return r;
    /* V, L and H at the span's middle pixel */
    at_pixel(t, k, x0 + (M - 1) / 2, ec);
    uint32_t bc[3];
    weights(pc, scale_of(persp(t, ec, pc)), bc);
    int32_t P[3];
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++) /* Q14 weights summing to 2^14 times |p| < 2^15: within 2^29 */
        P[j] = (int32_t)nrm_fx_round_shift_((int32_t)bc[0] * t->v[0]->p[j] + (int32_t)bc[1] * t->v[1]->p[j] +
                                                (int32_t)bc[2] * t->v[2]->p[j], 14);
    nrm_fxr_shader_at_(&cx->sh, cx->s, P);
    uint16_t *color = cx->buf->color + (size_t)(row - cx->y0) * (size_t)cx->s->width;
    uint16_t *lin = cx->buf->linear ? cx->buf->linear + 3 * (size_t)(row - cx->y0) * (size_t)cx->s->width : NULL;
    int32_t *nrm = cx->buf->normal ? cx->buf->normal + 3 * (size_t)(row - cx->y0) * (size_t)cx->s->width : NULL;
    int up = 16 - nrm_format_frac_bits(f); /* to Q16 */
    z = z0;
    uint32_t shaded = 0;
    for (int32_t i = 0; i < M; i++, zstep_next(&z)) {
        int32_t x = x0 + i;
        if (z.z >= depth[x])
            continue;
        depth[x] = (uint16_t)z.z;
        int32_t nx = X[i] * (1 << up), ny = Y[i] * (1 << up), nz = Z[i] * (1 << up);
        while ((uint32_t)nx + 73728u > 147456u || (uint32_t)ny + 73728u > 147456u || (uint32_t)nz + 73728u > 147456u) {
            nx /= 2; ny /= 2; nz /= 2; /* a runaway normal (a method's overshoot): its direction, under 1.125 */
        }
        color[x] = nrm_fxr_shade_pixel_(&cx->sh, nx, ny, nz, lin ? lin + 3 * x : NULL);
        if (nrm) {
            nrm[3 * x] = nx; nrm[3 * x + 1] = ny; nrm[3 * x + 2] = nz;
        }
        shaded++;
    }
    if (cx->st) {
        cx->st->spans++;
        cx->st->pixels += shaded;
        cx->st->kernel_spans[f][mm.span == NRM_SPAN_NLERP ? NRM_SPAN_KIND_COUNT + mm.norm : mm.span]++;
    }
    return NRM_OK;
}

static nrm_status draw_triangle(strip_ctx *cx, const tri *t, int ylo, int yhi)
{
    const nrm_fxr_scene *s = cx->s;
    int32_t X0 = 8 - 8 * s->width; /* pixel 0's centre, relative to the frame's centre */
    for (int row = ylo; row <= yhi; row++) {
        int32_t Y = 16 * row + 8 - 8 * s->height, k[3];
        int32_t lo = 0, hi = s->width - 1;
        for (int i = 0; i < 3 && lo <= hi; i++) {
            k[i] = t->b[i] * Y + t->c[i] + t->a[i] * X0; /* E_i at pixel 0 */
            int32_t a16 = 16 * t->a[i];
            if (a16 > 0) { /* x >= (t - k) / 16a */
                int32_t x = -floor_div(k[i] - t->t[i], a16);
                lo = x > lo ? x : lo;
            } else if (a16 < 0) { /* x <= (k - t) / 16|a| */
                int32_t x = floor_div(k[i] - t->t[i], -a16);
                hi = x < hi ? x : hi;
            } else if (k[i] < t->t[i]) {
                lo = hi + 1;
            }
        }
        if (lo > hi)
            continue;
        nrm_status r = draw_span(cx, t, k, row, lo, hi);
        if (r != NRM_OK)
            return r;
    }
    return NRM_OK;
}


nrm_status nrm_fxr_draw_strip(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, nrm_fxr_kernel k,
                              const nrm_fxr_plan *plan, int y0, int rows, const nrm_fxr_strip *buf, nrm_fxr_stats *st)
{
    if (!s || !sv || !buf || !buf->color || !buf->depth || !buf->x || !buf->y || !buf->z || s->width < 1 ||
        s->height < 1 || s->width > NRM_FXR_MAX_SIZE || s->height > NRM_FXR_MAX_SIZE || rows < 1 || y0 < 0 ||
        y0 >= s->height)
        return NRM_E_ARG;
    if (s->light_count > NRM_FXR_MAX_LIGHTS)
        return NRM_E_RANGE;
    if (plan) {
        if (!plan->psi_bins || !plan->length_bins || !plan->d_upper || !plan->cell)
            return NRM_E_ARG;
    } else if (!supported(k)) {
        return NRM_E_UNSUPPORTED;
    }
    if (rows > s->height - y0)
        rows = s->height - y0;
    size_t n = (size_t)rows * (size_t)s->width;
    for (size_t i = 0; i < n; i++) {
        buf->color[i] = NRM_FXR_BACKGROUND;
        buf->depth[i] = 0xFFFF;
    }
    for (size_t i = 0; buf->linear && i < 3 * n; i++)
        buf->linear[i] = 0;
    for (size_t i = 0; buf->normal && i < 3 * n; i++)
        buf->normal[i] = 0;
    strip_ctx cx = {s, buf, plan, k, {{0, 0, 0}, NULL, 0, {{{0}, {0}, {0}, {0}}}}, st, y0};
    if (plan)
        cx.k = (nrm_fxr_kernel){255, 255, 255}; /* no cell checked yet */
    int32_t c0 = 16 * y0 + 8 - 8 * s->height, c1 = c0 + 16 * (rows - 1); /* the strip's row centres */
    for (uint32_t mi = 0; mi < s->mesh_count; mi++) {
        const nrm_fxr_mesh *me = &s->meshes[mi];
        int ready = 0;
        for (uint32_t ti = me->first; ti < me->first + me->count; ti++) {
            const uint16_t *ix = s->indices + 3 * ti;
            const nrm_fxr_screen_vertex *a = &sv[ix[0]], *b = &sv[ix[1]], *c = &sv[ix[2]];
            if ((a->y < c0 && b->y < c0 && c->y < c0) || (a->y > c1 && b->y > c1 && c->y > c1))
                continue; /* wholly above or below the strip: the usual case, rejected first */
            if (!(a->drawable && b->drawable && c->drawable))
                continue;
            int32_t ymin = a->y < b->y ? a->y : b->y, ymax = a->y > b->y ? a->y : b->y;
            ymin = c->y < ymin ? c->y : ymin;
            ymax = c->y > ymax ? c->y : ymax;
            /* rows whose centres 16 row + 8 - 8 H lie in [ymin, ymax] */
            int ylo = -floor_div16(-(ymin - 8 + 8 * s->height)), yhi = floor_div16(ymax - 8 + 8 * s->height);
            if (ylo < y0) ylo = y0;
            if (yhi > y0 + rows - 1) yhi = y0 + rows - 1;
            if (ylo > yhi)
                continue;
            tri t;
            if (!setup(&t, s, sv, ix))
                continue;
            if (!ready) {
                nrm_fxr_shader_material_(&cx.sh, s, &s->materials[me->material]);
                ready = 1;
            }
            nrm_status r = draw_triangle(&cx, &t, ylo, yhi);
            if (r != NRM_OK)
                return r;
        }
    }
    return NRM_OK;
}
