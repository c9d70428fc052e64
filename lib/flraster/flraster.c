/* flraster.c - the float pipeline (nrm/float_raster.h): each vertex's 1/w,
 * N/w and P/w, the integer pipeline's coverage (fxraster/edges.h), and spans whose N/w and dot products step by one add
 * a pixel, normalized per pixel by the chosen normalizer's 1/sqrt. */
#include <float.h>
#include <math.h>
#include "fxraster/edges.h"
#include "fxraster/strip_clear.h"
#include "fxraster/srgb565.h"
#include "nrm/float_raster.h"
#include "nrm/normalize.h"

#define Q12 (1.0f / 4096.0f)
#define Q14 (1.0f / 16384.0f)

nrm_status nrm_flr_vertices(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, nrm_flr_vertex *fv)
{
    if (!s || !sv || !fv)
        return NRM_E_ARG;
    for (uint32_t i = 0; i < s->vertex_count; i++) {
        const nrm_fxr_vertex *v = &s->vertices[i];
        float iw = sv[i].drawable ? (float)sv[i].iw * (1.0f / 1073741824.0f) : 0.0f; /* iw = 2^30 / w */
        nrm_flr_vertex o = {iw, {0, 0, 0}, {0, 0, 0}};
        for (int k = 0; k < 3; k++) {
            o.nw[k] = (float)v->n[k] * Q14 * iw;
            o.pw[k] = (float)v->p[k] * Q12 * iw;
        }
        fv[i] = o;
    }
    return NRM_OK;
}

/* x / |x|, or x where |x| = 0: the span's V, L and H (classical's formula). */
NRM_FX_INLINE_ void unit3(float x[3])
{
    float d = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    if (!(d >= FLT_MIN))
        return;
    float r = 1.0f / sqrtf(d);
    x[0] *= r; x[1] *= r; x[2] *= r;
}

/* A light's terms for a material: colour times diffuse and specular, in Q16
 * units of linear light; L (directional) or its position (point). */
typedef struct light_term {
    float kd[3], ks[3], v[3];
    int point;
} light_term;

typedef struct shader {
    float eye[3];     /* the scene's, in world units */
    float ambient[3]; /* Q16 units, plus the 1/2 that rounds */
    const uint16_t *pow; /* NULL: no specular */
    float pow_cut;       /* N.H at or below which the table reads 0: no specular work */
    uint32_t n;
    light_term light[NRM_FXR_MAX_LIGHTS];
} shader;

static void shader_material(shader *sh, const nrm_fxr_scene *s, const nrm_fxr_material *mt)
{
    int spec = mt->pow && (mt->specular[0] | mt->specular[1] | mt->specular[2]);
    sh->pow = spec ? mt->pow : NULL;
    uint32_t i0 = 0; /* the first entry that is not 0: below entry i0 - 1 the lerp reads 0 */
    while (sh->pow && i0 < NRM_FXR_POW_N && sh->pow[i0] == 0)
        i0++;
    sh->pow_cut = i0 > 1 ? (float)(i0 - 1) / (float)NRM_FXR_POW_N : 0.0f;
    sh->n = s->light_count;
    for (int k = 0; k < 3; k++) {
        sh->eye[k] = (float)s->eye[k] * Q12;
        sh->ambient[k] = (float)mt->ambient[k] * 16.0f + 0.5f;
    }
    for (uint32_t i = 0; i < sh->n; i++) {
        const nrm_fxr_light *L = &s->lights[i];
        light_term *t = &sh->light[i];
        t->point = L->point != 0;
        for (int k = 0; k < 3; k++) {
            /* Q12 x Q12 colours in Q16 units: / 2^8; the pow table's Q16 once more for ks */
            t->kd[k] = (float)L->color[k] * (float)mt->diffuse[k] * (1.0f / 256.0f);
            t->ks[k] = (float)L->color[k] * (float)mt->specular[k] * (1.0f / 256.0f / 65536.0f);
            t->v[k] = (float)L->v[k] * (L->point ? Q12 : Q14); /* a directional light's L */
        }
    }
}

/* Each light's L (a point light's from p, a directional light's as it is)
 * and H = unit(L + V) at world point p into l and h, for the shader's
 * `lights` lights (a constant 1 where the caller makes it one), as
 * unit(L |V| + V): one square root for V, none of its divides.  Where p is
 * the eye (|V| = 0), H = L. */
NRM_FX_INLINE_ void shader_at(const shader *sh, const float p[3], uint32_t lights, float l[][3], float h[][3])
{
    float v[3] = {sh->eye[0] - p[0], sh->eye[1] - p[1], sh->eye[2] - p[2]};
    float vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2], lv = vv >= FLT_MIN ? sqrtf(vv) : 0.0f;
    for (uint32_t i = 0; i < lights; i++) {
        const light_term *t = &sh->light[i];
        NRM_FX_UNROLL3_
        for (int k = 0; k < 3; k++)
            l[i][k] = t->point ? t->v[k] - p[k] : t->v[k];
        if (t->point)
            unit3(l[i]);
        NRM_FX_UNROLL3_
        for (int k = 0; k < 3; k++)
            h[i][k] = lv > 0.0f ? l[i][k] * lv + v[k] : l[i][k];
        unit3(h[i]);
    }
}

/* One directional light's H at a span's middle from V/w there (vw =
 * eye/w - P/w: V's direction, without w) into h, and w = 1/iw, by two
 * square roots and one divide where shader_at() and 1/iw take two and two:
 * H's direction is hw = L |vw| + vw (shader_at()'s L |V| + V over w), and
 * q = 1/(iw |hw|) gives w = q |hw| and 1/|hw| = q iw, for iw at least
 * 2^-40.  0 where |V| or |H| is below float's normal range: the caller
 * takes shader_at(). */
NRM_FX_INLINE_ int view_directional(const light_term *t, float iw, const float vw[3], float *w, float h[3])
{
    float vv = vw[0] * vw[0] + vw[1] * vw[1] + vw[2] * vw[2];
    if (NRM_FX_RARELY_(!(vv >= FLT_MIN)))
        return 0;
    float lv = sqrtf(vv);
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++)
        h[k] = t->v[k] * lv + vw[k];
    float hh = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    if (NRM_FX_RARELY_(!(hh >= FLT_MIN)))
        return 0;
    /* iw in [2^-40, 2] (the caller's test; nrm_flr_vertices()'s, interpolated) and |hw| in [2^-63,
     * 2^23): iw |hw| is normal */
    float sh = sqrtf(hh), q = 1.0f / (iw * sh), rh = q * iw;
    *w = q * sh;
    NRM_FX_UNROLL3_
    for (int k = 0; k < 3; k++)
        h[k] *= rh;
    return 1;
}

/* x^s for x = nh in (0, 1] from the material's Q16 table (NRM_FXR_POW_N
 * intervals, linear between), in Q16 units. */
NRM_FX_INLINE_ float pow_lookup(const uint16_t *T, float nh)
{
    if (nh >= 1.0f)
        return (float)T[NRM_FXR_POW_N];
    float x = nh * (float)NRM_FXR_POW_N;
    int i = (int)x;
    float a = (float)T[i];
    return a + (x - (float)i) * ((float)T[i + 1] - a);
}

/* c in [0, 2^31): its Q16 channel, truncated, then clamped in integers (one USAT on ARMv7E-M) */
NRM_FX_INLINE_ uint32_t q16(float c) { return nrm_fx_min16_((int32_t)c); }

/* 1/|N| for d = N.N by normalizer m (nrm/normalize.h's formulas; classical's
 * where a near-unit method leaves its domain, 0 for a zero normal).  A
 * normalizer without a case here (a row added to nrm/method_list.h) runs its
 * vector form, nrm_normalize(), which scales N: its scale is read back from
 * N's largest component. */
NRM_FX_INLINE_ float rsqrt_by(nrm_normalizer m, float d, float nx, float ny, float nz)
{
    if (NRM_FX_RARELY_(!(d >= FLT_MIN)))
        return 0.0f;
    int near = !NRM_FX_RARELY_(!(d < 3.0f)); /* a near-unit method's domain */
    switch (m) {
    case NRM_NEWTON: return near ? nrm_rsqrt_newton(d) : 1.0f / sqrtf(d);
    case NRM_NEWTON2: return near ? nrm_rsqrt_newton2(d) : 1.0f / sqrtf(d);
    case NRM_NEWTON3: return near ? nrm_rsqrt_newton3(d) : 1.0f / sqrtf(d);
    case NRM_TAYLOR: return near ? nrm_rsqrt_taylor(d) : 1.0f / sqrtf(d);
    case NRM_FASTINV: return nrm_rsqrt_fastinv(d);
    case NRM_FASTINV_WM: return nrm_rsqrt_fastinv_wm(d);
    case NRM_RSQRT: return nrm_rsqrt_portable(d);
    case NRM_ROBUST: return (float)(1.0 / sqrt((double)d));
    case NRM_CLASSICAL_3DIV: /* the seed's eq. (2): a square root, then divides (diffuse and specular below) */
    case NRM_CLASSICAL: return 1.0f / sqrtf(d);
    default: break;
    }
    nrm_vec3 u = nrm_normalize(m, nrm_v3(nx, ny, nz));
    float ax = fabsf(nx), ay = fabsf(ny), az = fabsf(nz);
    return ax >= ay && ax >= az ? u.x / nx : ay >= az ? u.y / ny : u.z / nz;
}

/* A span's pixels from its first: N/w scaled (n, dn a pixel), each light's
 * N.L and N.H before the 1/|N| (nl, dnl, nh, dnh), depth (z, dz). */
typedef struct span {
    float n[3], dn[3], nl[NRM_FXR_MAX_LIGHTS], dnl[NRM_FXR_MAX_LIGHTS], nh[NRM_FXR_MAX_LIGHTS], dnh[NRM_FXR_MAX_LIGHTS];
    float z, dz;
    int32_t M;
    uint16_t *depth, *color, *lin;
    int32_t *nrm;
} span;

/* The span's M pixels for `lights` lights by normalizer m, with the linear
 * colours and normals out where `outputs` (each a constant in the calls
 * span_draw() makes); how many were shaded. */
NRM_FX_INLINE_ uint32_t span_pixels(const shader *sh, span *q, nrm_normalizer m, uint32_t lights, int outputs)
{
    uint32_t shaded = 0;
    float nx = q->n[0], ny = q->n[1], nz = q->n[2], z = q->z, dx = q->dn[0], dy = q->dn[1], dzn = q->dn[2];
    float nl0 = q->nl[0], nh0 = q->nh[0], dnl0 = q->dnl[0], dnh0 = q->dnh[0], dz = q->dz;
    const uint16_t *pw_table = sh->pow;
    /* the material's terms, and one light's, in locals that the loop keeps in registers */
    const float a0 = sh->ambient[0], a1 = sh->ambient[1], a2 = sh->ambient[2], cut = sh->pow_cut;
    float kd1[3] = {0, 0, 0}, ks1[3] = {0, 0, 0};
    if (lights == 1) {
        NRM_FX_UNROLL3_
        for (int k = 0; k < 3; k++) {
            kd1[k] = sh->light[0].kd[k];
            ks1[k] = sh->light[0].ks[k];
        }
    }
    for (int32_t i = 0; i < q->M; i++) {
        int32_t zi = (int32_t)z;
        if (zi < q->depth[i]) {
            q->depth[i] = (uint16_t)zi;
            float d = nx * nx + ny * ny + nz * nz, r = rsqrt_by(m, d, nx, ny, nz), len = 0.0f;
            if (m == NRM_CLASSICAL_3DIV && r != 0.0f)
                len = sqrtf(d);
            float c[3] = {a0, a1, a2};
            for (uint32_t j = 0; j < lights; j++) {
                const float *kd = lights == 1 ? kd1 : sh->light[j].kd, *ks = lights == 1 ? ks1 : sh->light[j].ks;
                float nl = lights == 1 ? nl0 : q->nl[j], nh = lights == 1 ? nh0 : q->nh[j];
                nl = m == NRM_CLASSICAL_3DIV ? (r != 0.0f ? nl / len : 0.0f) : nl * r;
                if (!(nl > 0.0f))
                    continue;
                if (NRM_FX_RARELY_(nl > 1.0f))
                    nl = 1.0f;
                c[0] += kd[0] * nl; c[1] += kd[1] * nl; c[2] += kd[2] * nl;
                if (!pw_table)
                    continue;
                nh = m == NRM_CLASSICAL_3DIV ? nh / len : nh * r;
                if (nh > cut) {
                    float pw = pow_lookup(pw_table, nh);
                    c[0] += ks[0] * pw; c[1] += ks[1] * pw; c[2] += ks[2] * pw;
                }
            }
            uint32_t r16 = q16(c[0]), g16 = q16(c[1]), b16 = q16(c[2]);
            q->color[i] = nrm_fxr_rgb565_(r16, g16, b16);
            if (outputs && q->lin) {
                q->lin[3 * i] = (uint16_t)r16; q->lin[3 * i + 1] = (uint16_t)g16; q->lin[3 * i + 2] = (uint16_t)b16;
            }
            if (outputs && q->nrm) {
                float sc = (m == NRM_CLASSICAL_3DIV && r != 0.0f ? 1.0f / len : r) * 65536.0f;
                q->nrm[3 * i] = (int32_t)(nx * sc); q->nrm[3 * i + 1] = (int32_t)(ny * sc); q->nrm[3 * i + 2] = (int32_t)(nz * sc);
            }
            shaded++;
        }
        nx += dx; ny += dy; nz += dzn; z += dz;
        if (lights == 1) {
            nl0 += dnl0; nh0 += dnh0;
        } else {
            for (uint32_t j = 0; j < lights; j++) { q->nl[j] += q->dnl[j]; q->nh[j] += q->dnh[j]; }
        }
    }
    return shaded;
}

/* A triangle on screen: the integer pipeline's edge functions (edges.h:
 * 1/16 pixel, relative to the frame's centre), and its float terms as
 * planes over the barycentrics
 * E_1 / E and E_2 / E (E twice the area): value at vertex 0 and the
 * differences to vertices 1 and 2. */
enum { A_IW, A_NW, A_PW = A_NW + 3, A_Z = A_PW + 3, A_COUNT };
typedef struct tri {
    nrm_fxr_edges_ e;
    float inv_area;
    float f0[A_COUNT], f1[A_COUNT], f2[A_COUNT]; /* at vertex 0; vertex 1, 2 less it */
    float fx[A_COUNT];                           /* a pixel to the right */
} tri;

/* Term k's plane from its values a, b, c at the vertices: a, then b - a and c - a, and its step a pixel
 * to the right (s1, s2: the barycentrics' steps). */
NRM_FX_INLINE_ void term_plane(tri *t, int k, float a, float b, float c, float s1, float s2)
{
    t->f0[k] = a;
    t->f1[k] = b - a;
    t->f2[k] = c - a;
    t->fx[k] = t->f1[k] * s1 + t->f2[k] * s2;
}

/* 0 for no area, or a back face where back (nrm_fxr_mesh) says which. */
static int tri_setup(tri *t, const nrm_fxr_screen_vertex *const v[3], const nrm_flr_vertex *const f[3], int32_t back)
{
    uint32_t area2 = nrm_fxr_edges_set_(&t->e, v, back);
    if (!area2)
        return 0;
    t->inv_area = 1.0f / (float)area2;
    float s1 = 16.0f * (float)t->e.a[1] * t->inv_area, s2 = 16.0f * (float)t->e.a[2] * t->inv_area;
    term_plane(t, A_IW, f[0]->iw, f[1]->iw, f[2]->iw, s1, s2);
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++) {
        term_plane(t, A_NW + j, f[0]->nw[j], f[1]->nw[j], f[2]->nw[j], s1, s2);
        term_plane(t, A_PW + j, f[0]->pw[j], f[1]->pw[j], f[2]->pw[j], s1, s2);
    }
    term_plane(t, A_Z, (float)v[0]->z, (float)v[1]->z, (float)v[2]->z, s1, s2);
    return 1;
}

NRM_FX_INLINE_ float plane(const tri *t, int k, float e1, float e2) { return t->f0[k] + t->f1[k] * e1 + t->f2[k] * e2; }

typedef struct strip {
    const nrm_fxr_scene *s;
    const nrm_fxr_strip *buf;
    nrm_normalizer m;
    shader sh;
    nrm_fxr_stats *st;
    int y0;
} strip;

/* Pixels x0..x1 of a row whose edge functions at pixel 0 are k: the span's
 * terms, then its pixels (span_pixels: m, lights and outputs as there). */
NRM_FX_INLINE_ uint32_t span_draw(strip *cx, const tri *t, const int32_t k[3], int row, int32_t x0, int32_t x1,
                                  nrm_normalizer m, uint32_t lights, int outputs)
{
    int32_t M = x1 - x0 + 1;
    float h = (float)((M - 1) / 2); /* the middle pixel, from the first */
    float e1 = (float)(k[1] + 16 * t->e.a[1] * x0) * t->inv_area, e2 = (float)(k[2] + 16 * t->e.a[2] * x0) * t->inv_area;
    float iw = plane(t, A_IW, e1, e2) + h * t->fx[A_IW];
    int directional = lights == 1 && !cx->sh.light[0].point;
    if (NRM_FX_RARELY_(!(iw >= 0x1p-40f))) { /* view_directional()'s domain */
        if (!(iw > 0.0f))
            return 0;
        directional = 0;
    }
    float w, pw[3], n[3], dn[3], l[NRM_FXR_MAX_LIGHTS][3], hv[NRM_FXR_MAX_LIGHTS][3];
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++)
        pw[j] = plane(t, A_PW + j, e1, e2) + h * t->fx[A_PW + j]; /* P/w at the middle */
    if (directional) {
        float vw[3] = {cx->sh.eye[0] * iw - pw[0], cx->sh.eye[1] * iw - pw[1], cx->sh.eye[2] * iw - pw[2]};
        directional = view_directional(&cx->sh.light[0], iw, vw, &w, hv[0]);
        NRM_FX_UNROLL3_
        for (int j = 0; j < 3; j++)
            l[0][j] = cx->sh.light[0].v[j];
    }
    if (!directional) {
        w = 1.0f / iw;
        float P[3] = {pw[0] * w, pw[1] * w, pw[2] * w};
        shader_at(&cx->sh, P, lights, l, hv);
    }
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++) {
        dn[j] = t->fx[A_NW + j] * w;
        n[j] = plane(t, A_NW + j, e1, e2) * w;
    }
    /* toward unit length: one Newton step for 1/sqrt of the ends' mean square (seed eq. (4) corrected) */
    float L1 = (float)(M - 1), nb[3] = {n[0] + L1 * dn[0], n[1] + L1 * dn[1], n[2] + L1 * dn[2]};
    float ms = 0.5f * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2] + nb[0] * nb[0] + nb[1] * nb[1] + nb[2] * nb[2]);
    float u = ms < 3.0f ? 0.5f * (3.0f - ms) : 1.0f;
    size_t at = (size_t)(row - cx->y0) * (size_t)cx->s->width + (size_t)x0;
    span q;
    NRM_FX_UNROLL3_
    for (int j = 0; j < 3; j++) { q.n[j] = n[j] * u; q.dn[j] = dn[j] * u; }
    for (uint32_t i = 0; i < lights; i++) {
        q.nl[i] = q.n[0] * l[i][0] + q.n[1] * l[i][1] + q.n[2] * l[i][2];
        q.dnl[i] = q.dn[0] * l[i][0] + q.dn[1] * l[i][1] + q.dn[2] * l[i][2];
        q.nh[i] = q.n[0] * hv[i][0] + q.n[1] * hv[i][1] + q.n[2] * hv[i][2];
        q.dnh[i] = q.dn[0] * hv[i][0] + q.dn[1] * hv[i][1] + q.dn[2] * hv[i][2];
    }
    q.z = plane(t, A_Z, e1, e2);
    q.dz = t->fx[A_Z];
    q.M = M;
    q.depth = cx->buf->depth + at;
    q.color = cx->buf->color + at;
    q.lin = outputs && cx->buf->linear ? cx->buf->linear + 3 * at : NULL;
    q.nrm = outputs && cx->buf->normal ? cx->buf->normal + 3 * at : NULL;
    return span_pixels(&cx->sh, &q, m, lights, outputs);
}

/* An edge's bound on a row's pixels, walked down the rows without a divide:
 * inside is 16 a x + k - t >= 0 for the row's k, so with n = k - t and
 * d = 16 |a|, x >= -floor(n / d) for a > 0 and x <= floor(n / d) for a < 0
 * (a = 0: every pixel where n >= 0, none else).  A row down adds 16 b to n:
 * q = floor(n / d) and its remainder step by floor(16 b / d) and its own. */
typedef struct edge_walk { int32_t n, q, rem, d, dq, drem, dn; int lo; } edge_walk;

NRM_FX_INLINE_ void walk_start(edge_walk *e, const tri *t, int i, int32_t k)
{
    e->n = k - t->e.t[i];
    e->dn = 16 * t->e.b[i];
    e->lo = t->e.a[i] > 0;
    e->d = 16 * (t->e.a[i] < 0 ? -t->e.a[i] : t->e.a[i]);
    e->q = e->rem = e->dq = e->drem = 0;
    if (e->d) {
        e->q = nrm_fxr_floor_div_(e->n, e->d);
        e->rem = e->n - e->q * e->d;
        e->dq = nrm_fxr_floor_div_(e->dn, e->d);
        e->drem = e->dn - e->dq * e->d;
    }
}

/* Rows ylo..yhi: on each, the pixels whose centres every edge keeps inside,
 * drawn by span_draw() (m, lights and outputs as there); the spans and the
 * pixels shaded added to the strip's stats at the end. */
NRM_FX_INLINE_ void rows_draw(strip *cx, const tri *t, int ylo, int yhi, nrm_normalizer m, uint32_t lights, int outputs)
{
    const nrm_fxr_scene *s = cx->s;
    int32_t Y = 16 * ylo + 8 - 8 * s->height, X0 = 8 - 8 * s->width; /* pixel 0's centre */
    int32_t k[3];
    edge_walk e[3];
    NRM_FX_UNROLL3_
    for (int i = 0; i < 3; i++) {
        k[i] = t->e.a[i] * X0 + t->e.b[i] * Y + t->e.c[i];
        walk_start(&e[i], t, i, k[i]);
    }
    uint32_t spans = 0, shaded = 0;
    for (int row = ylo; row <= yhi; row++) {
        int32_t lo = 0, hi = s->width - 1;
        NRM_FX_UNROLL3_
        for (int i = 0; i < 3; i++) {
            edge_walk *w = &e[i];
            if (!w->d) {
                hi = w->n < 0 ? -1 : hi;
                w->n += w->dn;
                continue;
            }
            if (w->lo)
                lo = -w->q > lo ? -w->q : lo;
            else
                hi = w->q < hi ? w->q : hi;
            w->q += w->dq;
            w->rem += w->drem;
            if (w->rem >= w->d) {
                w->rem -= w->d;
                w->q++;
            }
        }
        if (lo <= hi) {
            spans++;
            shaded += span_draw(cx, t, k, row, lo, hi, m, lights, outputs);
        }
        k[1] += 16 * t->e.b[1]; /* the span's barycentrics read k[1] and k[2] */
        k[2] += 16 * t->e.b[2];
    }
    if (cx->st) {
        cx->st->spans += spans;
        cx->st->pixels += shaded;
        cx->st->kernel_spans[NRM_FORMAT_F32][NRM_SPAN_KIND_COUNT + m] += spans;
        cx->st->kernel_pixels[NRM_FORMAT_F32][NRM_SPAN_KIND_COUNT + m] += shaded;
    }
}

/* One light and no outputs, a function a normalizer, its spans inline: the
 * firmware's triangles. */
#define ROWS_ONE_(ID, token, ...)                                                                                  \
    static void rows_one_##token(strip *cx, const tri *t, int ylo, int yhi)                                       \
    {                                                                                                              \
        rows_draw(cx, t, ylo, yhi, NRM_##ID, 1, 0);                                                                \
    }
NRM_NORMALIZER_LIST(ROWS_ONE_)
#undef ROWS_ONE_

static void draw_rows(strip *cx, const tri *t, int ylo, int yhi)
{
    if (cx->sh.n == 1 && !cx->buf->linear && !cx->buf->normal) {
        switch (cx->m) {
#define CASE_(ID, token, ...) case NRM_##ID: rows_one_##token(cx, t, ylo, yhi); break;
        NRM_NORMALIZER_LIST(CASE_)
#undef CASE_
        case NRM_NORMALIZER_COUNT: break;
        }
    } else {
        rows_draw(cx, t, ylo, yhi, cx->m, cx->sh.n, 1);
    }
}

nrm_status nrm_flr_draw_strip(const nrm_fxr_scene *s, const nrm_fxr_screen_vertex *sv, const nrm_flr_vertex *fv,
                              nrm_normalizer norm, int y0, int rows, const nrm_fxr_strip *buf, nrm_fxr_stats *st)
{
    if (!s || !sv || !fv || !buf || !buf->color || !buf->depth || s->width < 1 || s->height < 1 ||
        s->width > NRM_FXR_MAX_SIZE || s->height > NRM_FXR_MAX_SIZE || rows < 1 || y0 < 0 || y0 >= s->height ||
        (unsigned)norm >= NRM_NORMALIZER_COUNT)
        return NRM_E_ARG;
    if (s->light_count > NRM_FXR_MAX_LIGHTS)
        return NRM_E_RANGE;
    if (rows > s->height - y0)
        rows = s->height - y0;
    size_t n = (size_t)rows * (size_t)s->width;
    nrm_fxr_clear_strip_(buf, n);
    strip cx; /* the shader's terms are set by shader_material() before a triangle is drawn */
    cx.s = s; cx.buf = buf; cx.m = norm; cx.st = st; cx.y0 = y0;
    cx.sh.n = 0;
    cx.sh.pow = NULL;
    for (uint32_t mi = 0; mi < s->mesh_count; mi++) {
        const nrm_fxr_mesh *me = &s->meshes[mi];
        int ready = 0;
        for (uint32_t ti = me->first; ti < me->first + me->count; ti++) {
            const uint16_t *ix = s->indices + 3 * ti;
            const nrm_fxr_screen_vertex *v[3] = {&sv[ix[0]], &sv[ix[1]], &sv[ix[2]]};
            int ylo, yhi;
            if (!(v[0]->drawable && v[1]->drawable && v[2]->drawable) || !nrm_fxr_rows_(v, s->height, y0, rows, &ylo, &yhi))
                continue;
            const nrm_flr_vertex *f[3] = {&fv[ix[0]], &fv[ix[1]], &fv[ix[2]]};
            tri t;
            if (!tri_setup(&t, v, f, me->back))
                continue;
            if (!ready) {
                shader_material(&cx.sh, s, &s->materials[me->material]);
                ready = 1;
            }
            draw_rows(&cx, &t, ylo, yhi);
        }
    }
    return NRM_OK;
}
