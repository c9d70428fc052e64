/* fxraster.c - the integer pipeline (nrm/fixed_raster.h): the vertex
 * stage, coverage by edge functions (Pineda 1988) with a tie rule, and the
 * spans: perspective-correct endpoint normals, the kernel's normals
 * (nrm_fx_span), the depth test, and the pixel shader (fxraster_shade.c). */
#include "fixed/fixed_internal.h"
#include "fxraster/edges.h"
#include "fxraster/strip_clear.h"
#include "fxraster/fxraster_shade.h"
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
                iw = (uint32_t)(((uint64_t)1 << 58) / w32);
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
static wscale scale_of(uint32_t S)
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

static uint32_t sq30(const int32_t n[3]) /* |n|^2 in Q30 for Q28 n, |n| <= 1 */
{
    uint32_t s = 0;
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++) { int32_t q = n[k] >> 13; s += (uint32_t)(q * q); }
    return s;
}

static uint32_t dist1(uint32_t l) { return l > (1u << 30) ? l - (1u << 30) : (1u << 30) - l; }

/* The first triangle from ti on (or end) not wholly above row centre c0 or
 * below c1: most of a strip's triangles, skipped in a loop of their own (in
 * the strip's loop, its registers spill on the M0). */
NRM_FX_NOINLINE_ static uint32_t next_in_strip(const uint16_t *indices, const nrm_fxr_screen_vertex *sv, uint32_t ti,
                                               uint32_t end, int32_t c0, int32_t c1)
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

/* The highlight bin (nrm/fixed_raster.h) of a span with Q28 ends na, nb
 * scaled by s15 (Q15), for D (Q30). */
static uint32_t highlight_bin(const nrm_fxr_plan *p, const nrm_fxr_shader_ *sh, const int32_t na[3],
                              const int32_t nb[3], uint32_t s15, uint32_t D)
{
    if (D > (1u << 29))
        return p->highlight_bins - 1;
    int32_t top = 0; /* max over lights and ends of N.H before the scale, Q28 */
    for (const nrm_fxr_light_term_ *t = sh->light, *end = t + sh->n; t < end; t++) {
        int32_t da = (na[0] >> 13) * t->h[0], db = (nb[0] >> 13) * t->h[0];
        da += (na[1] >> 13) * t->h[1];
        db += (nb[1] >> 13) * t->h[1];
        da += (na[2] >> 13) * t->h[2];
        db += (nb[2] >> 13) * t->h[2];
        top = da > top ? da : top;
        top = db > top ? db : top;
    }
    uint32_t q = (((uint32_t)top >> 13) * s15) >> 15;        /* Q15 */
    uint32_t bound = q + ((q * (D >> 15)) >> 15) + 2;        /* rounded up past the truncations */
    uint32_t hb = 0, n = p->highlight_bins - 1;
    while (hb < n && bound > p->h_upper[hb])
        hb++;
    return hb;
}

/* v s^2 for a Q30 v below 2^31 and the scale s in Q15 (s15 < 1.5 2^15): Q30, by two rounded steps. */
static uint32_t scaled_sq(uint32_t v, uint32_t s15)
{
    return (((((v + (1u << 14)) >> 15) * s15 + (1u << 14)) >> 15) * s15);
}

/* The plan's cell for the span of M pixels with Q28 ends na, nb, |n|^2 in
 * Q30 sqa, sqb (sq30()), scaled by s (Q30) toward unit length.  D from
 * |a|^2 = s^2 sqa and |a - b|^2 / 4 = s^2 |(na - nb) / 2|^2: sq30()'s
 * truncations move |a|^2 by under 1.1e-4, the scale's roundings by under
 * 0.8e-4, within the plan's margin (cli/fixed/target_plan.c). */
static nrm_fxr_kernel plan_pick(const nrm_fxr_plan *p, const nrm_fxr_shader_ *sh, const int32_t na[3],
                                const int32_t nb[3], uint32_t sqa, uint32_t sqb, uint32_t s, uint32_t M, int halves)
{
    /* each bin as soon as its inputs are: la and lb, then D, die early (the M0's eight low registers) */
    uint32_t s15 = s >> 15, la = scaled_sq(sqa, s15), lb = scaled_sq(sqb, s15), half = 0;
    uint32_t gap = la > lb ? la - lb : lb - la, big = la > lb ? la : lb;
    uint32_t t = gap <= (1u << 19) ? 0 : gap <= 429496729u && gap * 10 <= big ? 1 : 2; /* gap <= big / 10: no divide, no 64 bits */
    uint32_t ea = dist1(la), eb = dist1(lb), e = ea > eb ? ea : eb;
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++) {
        int32_t d = (na[k] - nb[k] + (1 << 13)) >> 14; /* (a - b) / 2 before the scale, Q15 */
        half += (uint32_t)(d * d);
    }
    uint32_t D = half >= (1u << 30) ? UINT32_MAX : e + scaled_sq(half, s15); /* beyond 90 deg: the last bin */
    if (D < e)
        D = UINT32_MAX;
    uint32_t hb = p->highlight_bins < 2 || !sh->pow ? 0 : highlight_bin(p, sh, na, nb, s15, D);
    uint32_t i = 0, n = p->psi_bins;
    if (halves) { /* ascending and n <= 31: the count of edges below D, as the search below */
        i = n > 15 && D > p->d_upper[15] ? 16 : 0;
        i += i + 7 < n && D > p->d_upper[i + 7] ? 8 : 0;
        i += i + 3 < n && D > p->d_upper[i + 3] ? 4 : 0;
        i += i + 1 < n && D > p->d_upper[i + 1] ? 2 : 0;
        i += i < n && D > p->d_upper[i];
    } else {
        while (i < n && D > p->d_upper[i])
            i++;
    }
    uint32_t j = 0; /* the least j with M <= 2^(j+1): (M - 1) >> (j + 1) = 0 */
    for (uint32_t m = (M - 1) >> 1, L = p->length_bins - 1; m && j < L; m >>= 1)
        j++;
    return p->cell[((hb * NRM_FXR_PLAN_RATIOS + t) * (n + 1) + i) * p->length_bins + j];
}

/* Q28 n scaled by s (Q30) into format f's raw value, round(|n| s / 2^k)
 * with its sign, k = 58 - 13 or 58 - 16: from the product's high word h
 * alone, floor((h + 2^(k-33)) / 2^(k-32)) (the low word cannot carry past
 * the half).  |n| < 2^29 and s < 2^31 keep it below 2^16 (q2.13's range: the
 * clamp never binds on the rasterizer's endpoints, near unit). */
NRM_FX_INLINE_ int32_t to_format(nrm_format f, int32_t n, uint32_t s)
{
    uint32_t h = nrm_fx_umulhi32_(nrm_fx_mag32_(n), s);
    uint32_t q = f == NRM_FORMAT_Q2_13 ? (h + (1u << 12)) >> 13 : (h + (1u << 9)) >> 10;
    if (f == NRM_FORMAT_Q2_13 && q > 32767)
        q = n < 0 ? 32768 : 32767;
    return n < 0 ? -(int32_t)q : (int32_t)q;
}
/* Both ends into format f, one call a span. */
NRM_FX_NOINLINE_ static void ends_to_format(nrm_format f, const int32_t na[3], const int32_t nb[3], uint32_t s,
                                            nrm_fx3 *A, nrm_fx3 *B)
{
    if (f == NRM_FORMAT_Q2_13) {
        *A = (nrm_fx3){to_format(NRM_FORMAT_Q2_13, na[0], s), to_format(NRM_FORMAT_Q2_13, na[1], s),
                       to_format(NRM_FORMAT_Q2_13, na[2], s)};
        *B = (nrm_fx3){to_format(NRM_FORMAT_Q2_13, nb[0], s), to_format(NRM_FORMAT_Q2_13, nb[1], s),
                       to_format(NRM_FORMAT_Q2_13, nb[2], s)};
    } else {
        *A = (nrm_fx3){to_format(f, na[0], s), to_format(f, na[1], s), to_format(f, na[2], s)};
        *B = (nrm_fx3){to_format(f, nb[0], s), to_format(f, nb[1], s), to_format(f, nb[2], s)};
    }
}

/* Whether the angle bin's search may go by halves (plan_pick()): d_upper
 * ascends, as nrm/fixed_raster.h has it, and psi_bins <= 31. */
static int plan_halves(const nrm_fxr_plan *p)
{
    int d = p->psi_bins <= 31;
    for (uint32_t i = 1; d && i < p->psi_bins; i++)
        d = p->d_upper[i - 1] <= p->d_upper[i];
    return d;
}

typedef struct strip_ctx {
    const nrm_fxr_scene *s;
    const nrm_fxr_strip *buf;
    const nrm_fxr_plan *plan;
    nrm_fxr_kernel k;
    uint32_t checked[4]; /* the plan's kernels checked so far (packed; 0: none) */
    int halves;          /* plan_halves(plan) */
    nrm_fxr_shader_ sh;
    nrm_fxr_stats *st;
    int y0;
} strip_ctx;

/* The depth DDA (fxraster_shade.h) from z_a to z_b over M pixels: with
 * den = M - 1 and |z_b - z_a| = q den + r, the step is 2^32 q + r R, R =
 * 4 floor(2^30 / den) + 4 >= 2^32 / den; its excess over 2^32 |z_b - z_a| / den
 * is under 4 den / 2^32, so i steps stay below the next multiple of 2^32 / den
 * (i <= den < 2^10): the high word is z_a + floor(i |z_b - z_a| / den).  A
 * descent starts at 2^32 z_a + 2^32 - 1 and subtracts: z_a - floor(...). */
static nrm_fxr_zdda_ zdda_start(int32_t za, int32_t zb, int32_t M)
{
    uint32_t den = M > 1 ? (uint32_t)(M - 1) : 1, mag = nrm_fx_mag32_(zb - za);
    uint32_t q = nrm_fx_div_small_(mag, den), r = mag - q * den; /* |zb - za| < 2^16, M <= 512 */
    uint64_t step = (uint64_t)q << 32 | r * ((nrm_fx_recip30_[den] << 2) + 4); /* r = 0 for den = 1 */
    nrm_fxr_zdda_ d = {(uint64_t)(uint32_t)za << 32, step};
    if (zb < za) {
        d.z |= 0xffffffffu;
        d.dz = 0 - step;
    }
    return d;
}

static int32_t depth_at(const tri *t, const uint32_t e[3])
{
    return (int32_t)nrm_fx_div_recip_(e[0] * t->z[0] + e[1] * t->z[1] + e[2] * t->z[2], t->area, t->area_recip);
}

/* V, L and H at pixel x of the row whose edge functions at x = 0 are k.  Out
 * of line: in draw_span() its registers spill on the M0. */
NRM_FX_NOINLINE_ static void view_at(strip_ctx *cx, const tri *t, const int32_t k[3], int32_t x)
{
    uint32_t ec[3], pc[3], bc[3];
    at_pixel(t, k, x, ec);
    weights(pc, scale_of(persp(t, ec, pc)), bc);
    int32_t P[3];
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++) /* Q14 weights summing to 2^14 times |p| < 2^15: within 2^29 */
    {
        int32_t v = (int32_t)bc[0] * t->v[0]->p[j] + (int32_t)bc[1] * t->v[1]->p[j] + (int32_t)bc[2] * t->v[2]->p[j];
        P[j] = v >= 0 ? (v + (1 << 13)) >> 14 : -((-v + (1 << 13)) >> 14); /* nrm_fx_round_shift_ in 32 bits */
    }
    nrm_fxr_shader_at_(&cx->sh, cx->s, P);
}

static nrm_status draw_span(strip_ctx *cx, const tri *t, const int32_t k[3], int row, int32_t x0, int32_t x1)
{
    int32_t M = x1 - x0 + 1;
    uint32_t ea[3], eb[3], pa[3], pb[3];
    at_pixel(t, k, x0, ea);
    at_pixel(t, k, x1, eb);
    /* the depth test first: a span wholly behind costs no normals */
    uint16_t *depth = cx->buf->depth + (size_t)(row - cx->y0) * (size_t)cx->s->width;
    const nrm_fxr_zdda_ z0 = zdda_start(depth_at(t, ea), depth_at(t, eb), M);
    nrm_fxr_zdda_ z = z0;
    int any = 0;
    for (int32_t i = 0; i < M && !any; i++, z.z += z.dz)
        any = (int32_t)(z.z >> 32) < depth[x0 + i];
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
    /* the pair's rescale toward unit length: one Newton step for 1/sqrt of the
     * mean square, s = (3 - m) / 2 (seed eq. (4) corrected); the same s for both */
    uint32_t sqa = sq30(na), sqb = sq30(nb), m = (sqa >> 1) + (sqb >> 1) + (sqa & sqb & 1u);
    uint32_t dm = (3u << 30) - m, s = m <= 3u << 30 ? dm >> 1 : dm >> 1 | 1u << 31; /* the 64-bit halves' low words */
    view_at(cx, t, k, x0 + (M - 1) / 2); /* V, L, H: the shader's, and the plan's highlight */
    nrm_fxr_kernel kk = cx->k;
    if (cx->plan) {
        kk = plan_pick(cx->plan, &cx->sh, na, nb, sqa, sqb, s, (uint32_t)M, cx->halves);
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
    nrm_method mm = {(nrm_span_kind)kk.span, (nrm_normalizer)kk.norm};
    int32_t *X = cx->buf->x, *Y = cx->buf->y, *Z = cx->buf->z;
    /* kk is supported(), to_format() saturates into f, and 1 <= M <= NRM_FXR_MAX_SIZE */
    nrm_status r = nrm_fx_span_checked_(f, mm, A, B, (size_t)M, X, Y, Z);
    if (r == NRM_E_ARG) { /* a zero endpoint: Phong's value, as the float rasterizer */
        mm = (nrm_method){NRM_SPAN_NLERP, NRM_CLASSICAL};
        r = nrm_fx_span_checked_(f, mm, A, B, (size_t)M, X, Y, Z);
    }
    if (r != NRM_OK)
        return r;
    uint16_t *color = cx->buf->color + (size_t)(row - cx->y0) * (size_t)cx->s->width;
    uint16_t *lin = cx->buf->linear ? cx->buf->linear + 3 * (size_t)(row - cx->y0) * (size_t)cx->s->width : NULL;
    int32_t *nrm = cx->buf->normal ? cx->buf->normal + 3 * (size_t)(row - cx->y0) * (size_t)cx->s->width : NULL;
    /* nlerp by the exact normalizer or newton's steps: components within 2^F (1 + 2^-13), below 1.125 */
    int bounded = mm.span == NRM_SPAN_NLERP && (mm.norm == NRM_CLASSICAL || mm.norm == NRM_ROBUST ||
                                                mm.norm == NRM_NEWTON || mm.norm == NRM_NEWTON2 || mm.norm == NRM_NEWTON3);
    nrm_fxr_span_ px = {X, Y, Z, 16 - nrm_fx_frac_bits_(f), bounded, depth + x0, color + x0, lin ? lin + 3 * x0 : NULL,
                        nrm ? nrm + 3 * x0 : NULL};
    uint32_t shaded = nrm_fxr_shade_span_(&cx->sh, &px, &z0, M);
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
            k[i] = t->e.b[i] * Y + t->e.c[i] + t->e.a[i] * X0; /* E_i at pixel 0 */
            int32_t a16 = 16 * t->e.a[i];
            int32_t n = k[i] - t->e.t[i];
            if (a16 > 0) { /* x >= (t - k) / 16a; no divide where that is at most lo */
                if (n < -lo * a16) {
                    int32_t x = -nrm_fxr_floor_div_(n, a16);
                    lo = x > lo ? x : lo;
                }
            } else if (a16 < 0) { /* x <= (k - t) / 16|a|; no divide where that is at least hi */
                if (n < hi * -a16) {
                    int32_t x = nrm_fxr_floor_div_(n, -a16);
                    hi = x < hi ? x : hi;
                }
            } else if (k[i] < t->e.t[i]) {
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
        if (!plan->psi_bins || !plan->length_bins || !plan->highlight_bins || !plan->d_upper || !plan->cell ||
            (plan->highlight_bins > 1 && !plan->h_upper))
            return NRM_E_ARG;
    } else if (!supported(k)) {
        return NRM_E_UNSUPPORTED;
    }
    if (rows > s->height - y0)
        rows = s->height - y0;
    size_t n = (size_t)rows * (size_t)s->width;
    nrm_fxr_clear_strip_(buf, n);
    strip_ctx cx; /* the shader's terms are set by nrm_fxr_shader_material_ before a triangle is drawn */
    cx.s = s; cx.buf = buf; cx.plan = plan; cx.k = k; cx.st = st; cx.y0 = y0;
    cx.checked[0] = cx.checked[1] = cx.checked[2] = cx.checked[3] = 0;
    cx.halves = plan ? plan_halves(plan) : 0;
    cx.sh.n = 0;
    cx.sh.pow = NULL;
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
            nrm_status r = draw_triangle(&cx, &t, ylo, yhi);
            if (r != NRM_OK)
                return r;
        }
    }
    return NRM_OK;
}
