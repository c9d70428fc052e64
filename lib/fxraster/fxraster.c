/* fxraster.c - the integer pipeline (nrm/fixed_raster.h): the vertex
 * stage, coverage by edge functions (Pineda 1988) with a tie rule, and the
 * spans: perspective-correct endpoint normals, the plan's pick
 * (plan_pick.c), whether the span can take a highlight (highlight_bound.c),
 * then the normals and shading (span_shade.c: in dot-product space, or the
 * kernel's normals and the pixel shader). */
#include "fixed/fixed_internal.h"
#include "fxraster/edges.h"
#include "fxraster/strip_clear.h"
#include "fxraster/fxraster_span.h"
#include "fxraster/highlight_bound.h"
#include "nrm/fixed_raster.h"

#define ONE28 ((int64_t)1 << 28)

/* r . (p, 1) for a Q16 row and a Q12 point: Q28.  With r = 2^16 h + l (h
 * signed, l < 2^16), each h p and l p fits 32 bits: their sums in 64. */
static int64_t row_dot(const int32_t r[4], const int16_t p[3])
{
    int64_t hi = 0, lo = 0;
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++) {
        hi += (r[j] >> 16) * p[j];
        lo += (int32_t)(r[j] & 0xffff) * p[j];
    }
    return hi * 65536 + lo + (int64_t)r[3] * 4096;
}

/* n / d rounded to nearest, d > 0. */
static int64_t div_round(int64_t n, int64_t d)
{
    return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
}

/* div_round(n, w) for 2^28 <= w < 2^32 from iw = floor(2^58 / w), or a
 * value of magnitude 2^16 where the quotient's is at least that (which the
 * caller refuses): for N = |n| + floor(w / 2) below 2^58,
 * q = floor((N >> 26) iw / 2^32) is at most floor(N / w) and at most 2
 * below it (N / 2^58 + 2^26 / w < 2), and the remainder corrects it. */
static int32_t div_w(int64_t n, uint32_t w, uint32_t iw)
{
    uint64_t N = nrm_fx_mag_(n) + (w >> 1);
    if (N >> 58)
        return n < 0 ? -(1 << 16) : 1 << 16;
    uint32_t q = nrm_fx_umulhi32_((uint32_t)(N >> 26), iw);
    if (q >= 1u << 16) /* below: q w by nrm_fx_umul16_ */
        return n < 0 ? -(1 << 16) : 1 << 16;
    uint64_t r = N - nrm_fx_umul16_(q, w);
    while (r >= w) {
        q++;
        r -= w;
    }
    return n < 0 ? -(int32_t)q : (int32_t)q;
}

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
            int64_t x, y, z, nz = row_dot(s->m[2], p) * 65536 - row_dot(s->m[2], p);
            uint32_t iw;
            if (w >> 32 == 0) { /* below 16: the divides by iw (div_w), 8 W w in 16 x 32-bit pieces */
                uint32_t w32 = (uint32_t)w;
                iw = nrm_fx_recip58_(w32);
                x = div_w(16 * row_dot(s->m[0], p) - (int64_t)nrm_fx_umul16_(8 * (uint32_t)s->width, w32), w32, iw);
                y = div_w(16 * row_dot(s->m[1], p) - (int64_t)nrm_fx_umul16_(8 * (uint32_t)s->height, w32), w32, iw);
                z = div_w(nz, w32, iw);
            } else {
                iw = (uint32_t)(((int64_t)1 << 58) / w);
                x = div_round(16 * row_dot(s->m[0], p) - 8 * (int64_t)s->width * w, w);
                y = div_round(16 * row_dot(s->m[1], p) - 8 * (int64_t)s->height * w, w);
                z = div_round(nz, w);
            }
            if (x > -NRM_FXR_GUARD && x < NRM_FXR_GUARD && y > -NRM_FXR_GUARD && y < NRM_FXR_GUARD && z >= 0 && z <= 65535) {
                o.x = (int16_t)x;
                o.y = (int16_t)y;
                o.z = (uint16_t)z;
                o.iw = iw; /* 2^30 / w */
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

/* One triangle, set up for a strip. */
typedef struct tri {
    nrm_fxr_edges_ e;               /* coverage: edges.h */
    int esh;                        /* e_i = E_i >> esh <= 2^15 */
    uint32_t area;                  /* 2 area >> esh */
    uint32_t area_recip;            /* floor((2^32 - 1) / area): depth without a divide a span end (nrm_fx_div_recip_) */
    uint32_t wq[3];                 /* (1/w_i) / max (1/w), Q15 */
    const nrm_fxr_vertex *v[3];
    uint32_t z[3];
    int32_t vc[3][3];               /* (1/w_i) (E - p_i) toward the eye, scaled below 2^15: view_plane() */
    int vsh;                        /* sum e_i vc_i >> vsh is below 2^15 */
} tri;

/* floor(2^15 a / m) for a < m, 2^15 <= m < 2^16, from R = floor(2^30 / m):
 * a R / 2^15 is at most 2 below it (a (2^30 / m - R) < 2^16), and the
 * remainder corrects. */
static uint32_t quotient15(uint32_t a, uint32_t m, uint32_t R)
{
    uint32_t q = (a * R) >> 15, rem = (a << 15) - q * m;
    while (rem >= m) { q++; rem -= m; }
    return q;
}

/* 0 for no area, or a back face where back (nrm_fxr_mesh) says which (edges.h).
 * Window coordinates below 2^13 keep every E within 2^29. */
static int setup(tri *t, const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, const uint16_t *ix, int32_t back)
{
    const nrm_fxr_screen_vertex *v[3] = {&sv[ix[0]], &sv[ix[1]], &sv[ix[2]]};
    uint32_t ar = nrm_fxr_edges_set_(&t->e, v, back);
    if (!ar)
        return 0;
    uint32_t iwmax = 0;
    for (int i = 0; i < 3; i++) {
        t->v[i] = &s->vertices[ix[i]];
        t->z[i] = v[i]->z;
        iwmax = v[i]->iw > iwmax ? v[i]->iw : iwmax;
    }
    t->esh = nrm_fx_bits32_(ar) > 15 ? nrm_fx_bits32_(ar) - 15 : 0;
    t->area = ar >> t->esh;
    t->area_recip = 0xffffffffu / t->area;
    int wsh = nrm_fx_bits32_(iwmax) > 16 ? nrm_fx_bits32_(iwmax) - 16 : 0;
    uint32_t m = iwmax >> wsh, R = m >> 15 ? nrm_fx_recip30_16_(m) : 0;
    for (int i = 0; i < 3; i++) { /* floor(2^15 a / m); the largest: m / m */
        uint32_t a = v[i]->iw >> wsh;
        t->wq[i] = v[i]->iw == iwmax ? 1u << 15 : R ? quotient15(a, m, R) : (a << 15) / m;
    }
    return 1;
}

/* The edge functions at pixel x of a row whose E at x = 0 is k. */
static void at_pixel(const tri *t, const int32_t k[3], int32_t x, uint32_t e[3])
{
    NRM_FX_UNROLL3_
    for (int i = 0; i < 3; i++)
        e[i] = (uint32_t)(k[i] + 16 * t->e.a[i] * x) >> t->esh;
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
NRM_FX_INLINE_ wscale scale_of(uint32_t S)
{
    wscale w;
    w.sh = nrm_fx_bits32_(S) > 16 ? nrm_fx_bits32_(S) - 16 : 0;
    uint32_t Sp = S >> w.sh;
    w.R = Sp >> 15 ? nrm_fx_recip30_16_(Sp) : (1u << 30) / (Sp ? Sp : 1); /* the usual case without a divide */
    return w;
}

static void weights(const uint32_t p[3], wscale w, uint32_t b[3])
{
    NRM_FX_UNROLL3_
    for (int i = 0; i < 3; i++) b[i] = ((p[i] >> w.sh) * w.R) >> 16;
}

/* sum b_i N_i at both ends, Q28 (the normals are Q14): each N_i read once. */
static void normals_at(const tri *t, const uint32_t ba[3], const uint32_t bb[3], int32_t na[3], int32_t nb[3])
{
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++) {
        int32_t n0 = t->v[0]->n[k], n1 = t->v[1]->n[k], n2 = t->v[2]->n[k];
        na[k] = (int32_t)ba[0] * n0 + (int32_t)ba[1] * n1 + (int32_t)ba[2] * n2;
        nb[k] = (int32_t)bb[0] * n0 + (int32_t)bb[1] * n1 + (int32_t)bb[2] * n2;
    }
}

/* The first triangle from ti on (or end) not wholly above row centre c0 or
 * below c1: most of a strip's triangles, skipped in a loop of their own. */
static uint32_t next_in_strip(const uint16_t *indices, const nrm_fxr_screen_vertex *sv, uint32_t ti, uint32_t end,
                              int32_t c0, int32_t c1)
{
    for (const uint16_t *ix = indices + 3 * ti; ti < end; ti++, ix += 3) {
        int32_t ya = sv[ix[0]].y, yb = sv[ix[1]].y, yc = sv[ix[2]].y;
        if (!((ya < c0 && yb < c0 && yc < c0) || (ya > c1 && yb > c1 && yc > c1)))
            break;
    }
    return ti;
}

static int supported(nrm_fxr_kernel k)
{
    nrm_method m = {(nrm_span_kind)k.span, (nrm_normalizer)k.norm};
    return k.format != NRM_FORMAT_F32 && k.format < NRM_FORMAT_COUNT && k.span < NRM_SPAN_KIND_COUNT &&
           k.norm < NRM_NORMALIZER_COUNT && nrm_fx_has_kernel_(m);
}

/* Q28 n scaled by s (Q30) into q16.16, round(|n| s / 2^42) with its sign,
 * from the product's high word h alone, floor((h + 2^9) / 2^10) (the low
 * word cannot carry past the half).  |n| < 2^29 and s < 2^31 keep it below
 * 2^16. */
NRM_FX_INLINE_ int32_t to_q16(int32_t n, uint32_t s)
{
    uint32_t q = (nrm_fx_umulhi32_(nrm_fx_mag32_(n), s) + (1u << 9)) >> 10;
    return n < 0 ? -(int32_t)q : (int32_t)q;
}
/* Both ends into format f. */
static void ends_to_format(nrm_format f, const int32_t na[3], const int32_t nb[3], uint32_t s, nrm_fx3 *A, nrm_fx3 *B)
{
    if (f == NRM_FORMAT_Q2_13) {
        uint32_t t = (s + (1u << 14)) >> 15;
        *A = (nrm_fx3){nrm_fxr_to_q13_(na[0], t), nrm_fxr_to_q13_(na[1], t), nrm_fxr_to_q13_(na[2], t)};
        *B = (nrm_fx3){nrm_fxr_to_q13_(nb[0], t), nrm_fxr_to_q13_(nb[1], t), nrm_fxr_to_q13_(nb[2], t)};
    } else {
        *A = (nrm_fx3){to_q16(na[0], s), to_q16(na[1], s), to_q16(na[2], s)};
        *B = (nrm_fx3){to_q16(nb[0], s), to_q16(nb[1], s), to_q16(nb[2], s)};
    }
}

#define CULL_ROWS 3

typedef struct strip_ctx {
    const nrm_fxr_scene *s;
    const nrm_fxr_strip *buf;
    const nrm_fxr_plan *plan;
    nrm_fxr_kernel k;
    uint32_t checked[4]; /* the plan's kernels checked so far (packed; 0: none) */
    int halves;          /* nrm_fxr_plan_halves_(plan) */
    int cull;            /* whether a triangle may skip its specular: nrm_fxr_culls_() */
    nrm_fxr_hbound_ hl;  /* the triangle's, where cull: hl.x > 0 lets its spans skip theirs */
    int dark;            /* whether no pixel of the triangle takes a specular term (nrm_fxr_tri_highlight_) */
    uint32_t bounds, skips; /* the strip's triangle bounds, and the spans they skipped */
    int points;          /* whether a light is a point (its L a span) */
    nrm_fxr_shader_ sh;
    nrm_fxr_stats *st;
    int y0;
} strip_ctx;

NRM_FX_INLINE_ int32_t depth_at(const tri *t, const uint32_t e[3])
{
    return (int32_t)nrm_fx_div_recip_(e[0] * t->z[0] + e[1] * t->z[1] + e[2] * t->z[2], t->area, t->area_recip);
}

/* The view direction's terms: E - P for the eye E and a pixel's world
 * point P = sum p_i w_i / sum w_i (w_i = e_i (1/w_i), perspective-correct)
 * is sum w_i (E - p_i) / sum w_i, so sum e_i c_i with c_i = wq_i (E - p_i)
 * points from P to the eye (a positive multiple): affine on the screen, no
 * divide a span.  Each c_i shifted below 2^15 (|E - p_i| < 2^16, wq_i <=
 * 2^15; within 2^-15 of the largest), and the sum by vsh below 2^15 too (at
 * a covered pixel sum e_i <= area, as the E_i sum to 2 area), so that
 * nrm_fx_unit13_near_ takes its short way. */
static void view_plane(const nrm_fxr_scene *s, tri *t)
{
    int32_t c[3][3];
    uint32_t m = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            c[i][j] = (int32_t)t->wq[i] * (s->eye[j] - t->v[i]->p[j]); /* |.| < 2^31 */
            m |= nrm_fx_mag32_(c[i][j]);
        }
    int sh = nrm_fx_bits32_(m) > 15 ? nrm_fx_bits32_(m) - 15 : 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t->vc[i][j] = c[i][j] >> sh;
    t->vsh = nrm_fx_bits32_(t->area); /* sum e_i vc_i < 2^(bits(area) + 15) */
}

/* V, L and H at pixel x of the row whose edge functions at x = 0 are k:
 * V from the view plane (view_plane(): sum e_i c_i below 2^30, as e_i,
 * c_i < 2^15 and sum e_i <= 2^15), P for point lights.  Out of line: in
 * draw_span() its registers spill on the M0. */
NRM_FX_NOINLINE_ static void view_at(strip_ctx *cx, const tri *t, const int32_t k[3], int32_t x)
{
    uint32_t ec[3];
    at_pixel(t, k, x, ec);
    int32_t v[3], P[3] = {0, 0, 0};
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++)
        v[j] = ((int32_t)ec[0] * t->vc[0][j] + (int32_t)ec[1] * t->vc[1][j] + (int32_t)ec[2] * t->vc[2][j]) >> t->vsh;
    if (cx->points) {
        uint32_t pc[3], bc[3];
        weights(pc, scale_of(persp(t, ec, pc)), bc);
        NRM_FX_UNROLL3_
        for (int j = 0; j < 3; j++) /* Q14 weights summing to 2^14 times |p| < 2^15: within 2^29 */
        {
            int32_t u = (int32_t)bc[0] * t->v[0]->p[j] + (int32_t)bc[1] * t->v[1]->p[j] + (int32_t)bc[2] * t->v[2]->p[j];
            P[j] = u >= 0 ? (u + (1 << 13)) >> 14 : -((-u + (1 << 13)) >> 14); /* nrm_fx_round_shift_ in 32 bits */
        }
    }
    nrm_fxr_shader_at_(&cx->sh, cx->s, v, P);
}

static nrm_status draw_span(strip_ctx *cx, const tri *t, const int32_t k[3], int row, int32_t x0, int32_t x1)
{
    int32_t M = x1 - x0 + 1;
    uint32_t ea[3], eb[3], pa[3], pb[3];
    at_pixel(t, k, x0, ea);
    at_pixel(t, k, x1, eb);
    /* the depth test first: a span wholly behind costs no normals */
    uint16_t *depth = cx->buf->depth + (size_t)(row - cx->y0) * (size_t)cx->s->width;
    const nrm_fxr_zdda_ z0 = nrm_fxr_zdda_start_(depth_at(t, ea), depth_at(t, eb), M);
    nrm_fxr_zdda_ z = z0;
    int any = 0;
    for (int32_t i = 0; i < M && !any; i++, z.z += z.dz)
        any = nrm_fxr_zdda_depth_(z) < depth[x0 + i];
    if (!any)
        return NRM_OK;
    /* endpoint normals: both scaled by the larger sum, so N/w lerps on screen */
    uint32_t Sa = persp(t, ea, pa), Sb = persp(t, eb, pb);
    wscale ws = scale_of(Sa > Sb ? Sa : Sb);
    uint32_t ba[3], bb[3];
    weights(pa, ws, ba);
    weights(pb, ws, bb);
    int32_t na[3], nb[3];
    normals_at(t, ba, bb, na, nb);
    uint32_t sqa, sqb, s = nrm_fxr_pair_scale_(na, nb, &sqa, &sqb); /* the pair's rescale toward unit length */
    nrm_fxr_kernel kk = cx->k;
    if (cx->plan) {
        view_at(cx, t, k, x0 + (M - 1) / 2); /* V, L, H: the shader's, and the plan's highlight */
        kk = nrm_fxr_plan_pick_(cx->plan, &cx->sh, na, nb, sqa, sqb, s, (uint32_t)M, cx->halves);
        uint32_t key = 1u << 24 | (uint32_t)kk.format << 16 | (uint32_t)kk.span << 8 | kk.norm;
        if (key != cx->checked[0] && key != cx->checked[1] && key != cx->checked[2] && key != cx->checked[3]) {
            if (!supported(kk)) /* a plan's cells are checked where a span picks them */
                return NRM_E_UNSUPPORTED;
            cx->checked[3] = cx->checked[2]; cx->checked[2] = cx->checked[1]; cx->checked[1] = cx->checked[0];
            cx->checked[0] = key;
        }
    }
    nrm_format f = (nrm_format)kk.format;
    nrm_fx3 A, B;
    ends_to_format(f, na, nb, s, &A, &B);
    const uint16_t *pow = cx->sh.pow;
    if (!cx->plan) {
        if (pow && (cx->dark || (cx->hl.x > 0 && nrm_fxr_span_dark_(&cx->hl, f, A, B)))) {
            cx->sh.pow = NULL; /* the span's pixels as they would be with its H */
            cx->skips++;
            if (cx->st)
                cx->st->specular_skipped++;
        }
        if (cx->sh.pow || cx->points)
            view_at(cx, t, k, x0 + (M - 1) / 2); /* V, L, H: the shader's */
    }
    nrm_method mm = {(nrm_span_kind)kk.span, (nrm_normalizer)kk.norm};
    int32_t *X = cx->buf->x, *Y = cx->buf->y, *Z = cx->buf->z;
    uint16_t *color = cx->buf->color + (size_t)(row - cx->y0) * (size_t)cx->s->width;
    uint16_t *lin = cx->buf->linear ? cx->buf->linear + 3 * (size_t)(row - cx->y0) * (size_t)cx->s->width : NULL;
    int32_t *nrm = cx->buf->normal ? cx->buf->normal + 3 * (size_t)(row - cx->y0) * (size_t)cx->s->width : NULL;
    nrm_fxr_span_ px = {X, Y, Z, 16 - nrm_fx_frac_bits_(f), 0, depth + x0, color + x0, lin ? lin + 3 * x0 : NULL,
                        nrm ? nrm + 3 * x0 : NULL, {0, 0, 0, 0, 0, 0, 0}};
    uint32_t shaded;
    /* kk is supported(), nrm_fxr_to_q13_() and to_q16() stay within f, and 1 <= M <= NRM_FXR_SPAN_MAX; the ends' components
     * and lengths lie within 1.5 (|na|, |nb| <= 1 and s^2 |na|^2 <= |na|^2 (3 - |na|^2 / 2)^2 / 4 <= 1.5625) */
    nrm_status r = nrm_fxr_span_shade_(&cx->sh, f, &mm, &A, &B, &px, &z0, M, &shaded);
    cx->sh.pow = pow;
    if (r != NRM_OK)
        return r;
    if (cx->st) {
        cx->st->spans++;
        cx->st->pixels += shaded;
        int j = mm.span == NRM_SPAN_NLERP ? NRM_SPAN_KIND_COUNT + mm.norm : mm.span;
        cx->st->kernel_spans[f][j]++;
        cx->st->kernel_pixels[f][j] += shaded;
    }
    return NRM_OK;
}

/* An edge's bound on pixel x in a row, q = floor((E_i at pixel 0 - t_i) / D)
 * for D = 16 |a_i| (x >= -q where a_i > 0, x <= q where a_i < 0), stepped
 * a row at a time without a divide: E_i - t_i = q D + r with 0 <= r < D,
 * and the row's step 16 b_i = dq D + dr likewise. */
typedef struct edge_walk { int32_t q, r, D, dq, dr; } edge_walk;

static edge_walk walk_start(int32_t n, int32_t a, int32_t b)
{
    edge_walk w = {0, 0, a ? 16 * (a < 0 ? -a : a) : 1, 0, 0}; /* a = 0: nothing to step (E's own sign decides) */
    if (a) {
        w.q = nrm_fxr_floor_div_(n, w.D);
        w.r = n - w.q * w.D;
        int32_t step = 16 * b; /* most edges step by less than D: no divide */
        w.dq = step >= 0 && step < w.D ? 0 : step < 0 && step >= -w.D ? -1 : nrm_fxr_floor_div_(step, w.D);
        w.dr = step - w.dq * w.D;
    }
    return w;
}

static nrm_status draw_triangle(strip_ctx *cx, const tri *t, int ylo, int yhi)
{
    const nrm_fxr_scene *s = cx->s;
    int32_t X0 = 8 - 8 * s->width, Y = 16 * ylo + 8 - 8 * s->height, k[3]; /* pixel 0's centre, relative to the frame's */
    edge_walk w[3];
    for (int i = 0; i < 3; i++) {
        k[i] = t->e.b[i] * Y + t->e.c[i] + t->e.a[i] * X0; /* E_i at pixel 0 of row ylo */
        w[i] = walk_start(k[i] - t->e.t[i], t->e.a[i], t->e.b[i]);
    }
    for (int row = ylo; row <= yhi; row++) {
        int32_t lo = 0, hi = s->width - 1;
        for (int i = 0; i < 3; i++) {
            if (t->e.a[i] > 0)
                lo = -w[i].q > lo ? -w[i].q : lo;
            else if (t->e.a[i] < 0)
                hi = w[i].q < hi ? w[i].q : hi;
            else if (k[i] < t->e.t[i])
                lo = hi + 1;
        }
        for (int32_t x = lo; x <= hi; x += NRM_FXR_SPAN_MAX) { /* pieces of at most NRM_FXR_SPAN_MAX */
            nrm_status r = draw_span(cx, t, k, row, x, hi - x < NRM_FXR_SPAN_MAX ? hi : x + NRM_FXR_SPAN_MAX - 1);
            if (r != NRM_OK)
                return r;
        }
        for (int i = 0; i < 3; i++) {
            k[i] += 16 * t->e.b[i];
            w[i].q += w[i].dq;
            w[i].r += w[i].dr;
            if (w[i].r >= w[i].D) {
                w[i].q++;
                w[i].r -= w[i].D;
            }
        }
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
        if (!plan->psi_bins || !plan->length_bins || !plan->highlight_bins || !plan->d_upper || !plan->cell ||
            (plan->highlight_bins > 1 && !plan->h_upper))
            return NRM_E_ARG;
        if (nrm_fxr_plan_single_(plan, &k))
            plan = NULL;
    }
    if (!plan && !supported(k))
        return NRM_E_UNSUPPORTED;
    if (rows > s->height - y0)
        rows = s->height - y0;
    size_t n = (size_t)rows * (size_t)s->width;
    nrm_fxr_clear_strip_(buf, n);
    strip_ctx cx; /* the shader's terms are set by nrm_fxr_shader_material_ before a triangle is drawn */
    cx.s = s; cx.buf = buf; cx.plan = plan; cx.k = k; cx.st = st; cx.y0 = y0;
    cx.checked[0] = cx.checked[1] = cx.checked[2] = cx.checked[3] = 0;
    cx.halves = plan ? nrm_fxr_plan_halves_(plan) : 0;
    cx.sh.n = 0;
    cx.sh.pow = NULL;
    cx.points = 0;
    for (uint32_t i = 0; i < s->light_count; i++)
        cx.points |= s->lights[i].point != 0;
    cx.dark = 0;
    cx.bounds = cx.skips = 0;
    cx.cull = !plan && s->light_count == 1 && !cx.points ? nrm_fxr_culls_(k) : 0;
    int32_t c0 = 16 * y0 + 8 - 8 * s->height, c1 = c0 + 16 * (rows - 1); /* the strip's row centres */
    for (uint32_t mi = 0; mi < s->mesh_count; mi++) {
        const nrm_fxr_mesh *me = &s->meshes[mi];
        int ready = 0;
        uint32_t end = me->first + me->count;
        for (uint32_t ti = me->first; (ti = next_in_strip(s->indices, sv, ti, end, c0, c1)) < end; ti++) {
            const uint16_t *ix = s->indices + 3 * ti;
            const nrm_fxr_screen_vertex *v[3] = {&sv[ix[0]], &sv[ix[1]], &sv[ix[2]]};
            int ylo, yhi;
            if (!(v[0]->drawable && v[1]->drawable && v[2]->drawable) || !nrm_fxr_rows_(v, s->height, y0, rows, &ylo, &yhi))
                continue;
            tri t;
            if (!setup(&t, s, sv, ix, me->back))
                continue;
            if (!ready) {
                nrm_fxr_shader_material_(&cx.sh, s, &s->materials[me->material]);
                ready = 1;
            }
            /* the bound, for a triangle of CULL_ROWS rows or more in the strip (below, it costs more than it saves),
             * while the strip's bounds skip two spans each (after the first 4): it costs about what two spans' V and H do */
            cx.hl.x = 0;
            int tried = cx.cull && cx.sh.pow && yhi - ylo + 1 >= CULL_ROWS && (cx.bounds < 4 || cx.skips >= 2 * cx.bounds);
            cx.bounds += (uint32_t)tried;
            cx.dark = tried &&
                      nrm_fxr_tri_highlight_(s->eye, t.v, cx.sh.light[0].l, cx.sh.pow_zero, cx.cull, &cx.hl);
            if ((cx.sh.pow && !cx.dark) || cx.points || plan)
                view_plane(s, &t);
            nrm_status r = draw_triangle(&cx, &t, ylo, yhi);
            if (r != NRM_OK)
                return r;
        }
    }
    return NRM_OK;
}
