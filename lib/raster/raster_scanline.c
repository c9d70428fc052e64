/* raster_scanline.c - the pixel stage, one band of rows: edge walking with
 * the top-left rule, span normals from the chosen method, depth test and
 * Blinn-Phong shading. */
#include <math.h>
#include <stdlib.h>
#include "nrm/fixed_convert.h"
#include "nrm/normalize.h"
#include "raster/raster_internal.h"

/* First pixel whose centre is at or right of edge a->b at row centre yc (1/256 units). */
static int64_t edge_first_pixel(const nrm_rvert_ *a, const nrm_rvert_ *b, int64_t yc)
{
    int64_t D = b->y - a->y, num = a->x * D + (b->x - a->x) * (yc - a->y);
    return nrm_ceil_div_(num - 128 * D, 256 * D);
}

/* The span method on endpoints ea, eb (see nrm/raster.h), M pixels, into x, y, z. */
static nrm_status span_normals(const nrm_raster_options *o, nrm_vec3 ea, nrm_vec3 eb, size_t M, float *x, float *y,
                               float *z, int32_t *raw)
{
    /* N/w endpoints have lengths near 1/w: one common scale brings them near
     * unit length for the near-unit normalizers without changing the lerp's
     * directions.  (1/w stays far from the float range's ends.) */
    float la = sqrtf(nrm_v3_dot(ea, ea)), lb = sqrtf(nrm_v3_dot(eb, eb));
    if (la + lb > 0.0f) {
        float k = 2.0f / (la + lb);
        ea = nrm_v3_scale(ea, k);
        eb = nrm_v3_scale(eb, k);
    }
    if (o->format == NRM_FORMAT_F32) {
        nrm_status st = nrm_span(o->method, ea, eb, M, x, y, z);
        if (st == NRM_E_ARG) /* a zero endpoint (normals cancelling exactly): Phong's value */
            st = nrm_span((nrm_method){NRM_SPAN_NLERP, NRM_ROBUST}, ea, eb, M, x, y, z);
        return st;
    }
    /* near unit already (the headroom of q2.13 holds nlerp's lerp); the other
     * methods normalize their endpoints anyway: quantize them unit, so that a
     * short N/w keeps its bits */
    if (o->method.span != NRM_SPAN_NLERP) {
        ea = nrm_normalize_robust(ea);
        eb = nrm_normalize_robust(eb);
    }
    nrm_fx3 qa = nrm_fx_from_vec3(o->format, ea), qb = nrm_fx_from_vec3(o->format, eb);
    nrm_status st = nrm_fx_span(o->format, o->method, qa, qb, M, raw, raw + M, raw + 2 * M);
    if (st == NRM_E_ARG)
        st = nrm_fx_span(o->format, (nrm_method){NRM_SPAN_NLERP, NRM_CLASSICAL}, qa, qb, M, raw, raw + M, raw + 2 * M);
    for (size_t i = 0; i < M && st == NRM_OK; i++) {
        nrm_vec3 v = nrm_fx_to_vec3(o->format, (nrm_fx3){raw[i], raw[M + i], raw[2 * M + i]});
        x[i] = v.x; y[i] = v.y; z[i] = v.z;
    }
    return st;
}

/* Blinn-Phong at world position p with surface normal n (as the method gave it). */
static void shade(const nrm_scene *s, const nrm_material *mt, nrm_vec3 eye, nrm_vec3 p, nrm_vec3 n, float *rgb)
{
    nrm_vec3 v = nrm_normalize_classical(nrm_v3_sub(eye, p));
    float c[3] = {mt->ambient[0], mt->ambient[1], mt->ambient[2]};
    for (size_t i = 0; i < s->light_count; i++) {
        const nrm_light *l = &s->lights[i];
        nrm_vec3 L = l->type == NRM_LIGHT_DIRECTIONAL ? nrm_v3_scale(l->direction, -1.0f)
                                                      : nrm_normalize_classical(nrm_v3_sub(l->position, p));
        float d = nrm_v3_dot(n, L);
        if (!(d > 0.0f))
            continue;
        nrm_vec3 h = nrm_normalize_classical(nrm_v3_add(L, v));
        float nh = nrm_v3_dot(n, h), sp = nh > 0.0f ? powf(nh, mt->shininess) : 0.0f;
        for (int k = 0; k < 3; k++)
            c[k] += l->color[k] * (mt->diffuse[k] * d + mt->specular[k] * sp);
    }
    rgb[0] = c[0]; rgb[1] = c[1]; rgb[2] = c[2];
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

static nrm_vec3 mix3(const nrm_rtri_ *t, const double l[3], const double w[3], int attr)
{
    double x = 0, y = 0, z = 0;
    for (int i = 0; i < 3; i++) {
        nrm_vec3 a = attr ? t->v[i].p : t->v[i].n;
        x += l[i] * w[i] * a.x; y += l[i] * w[i] * a.y; z += l[i] * w[i] * a.z;
    }
    return nrm_v3((float)x, (float)y, (float)z);
}

static nrm_status draw_row(nrm_band_ *b, const nrm_rtri_ *t, int row, float *nx, float *ny, float *nz, int32_t *raw)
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
        return NRM_OK;
    size_t M = (size_t)(x1 - x0 + 1);
    /* span endpoints at the first and last pixel centres */
    double la[3], lb[3], w1[3] = {1, 1, 1}, wp[3];
    barycentric(t, 256.0 * x0 + 128, (double)yc, la);
    barycentric(t, 256.0 * x1 + 128, (double)yc, lb);
    /* depth is screen-linear: a span hidden behind what is drawn needs no normals */
    double za = la[0] * v[0].z + la[1] * v[1].z + la[2] * v[2].z, zb = lb[0] * v[0].z + lb[1] * v[1].z + lb[2] * v[2].z;
    size_t row_off = (size_t)row * (size_t)W;
    double inv_m1 = M > 1 ? 1.0 / (double)(M - 1) : 0.0;
    size_t first = 0; /* the first pixel in front of what is drawn; the pixel loop starts there */
    while (first < M && !((float)(za + (zb - za) * ((double)first * inv_m1)) < b->fb->depth[row_off + (size_t)x0 + first]))
        first++;
    if (first == M)
        return NRM_OK;
    for (int i = 0; i < 3; i++) wp[i] = b->opt->perspective ? v[i].inv_w : 1.0;
    nrm_vec3 ea = mix3(t, la, wp, 0), eb = mix3(t, lb, wp, 0);
    nrm_raster_options o = *b->opt;
    if (o.plan) { /* the cheapest candidate whose bound meets the budget at this span's angle and length */
        /* as span_normals() scales them: are both within 1e-4 of unit length? */
        float la = sqrtf(nrm_v3_dot(ea, ea)), lb = sqrtf(nrm_v3_dot(eb, eb)), k = la + lb > 0 ? 2.0f / (la + lb) : 1.0f;
        /* psi from the chord of the unit endpoints, 2 asin(|ua - ub| / 2): accurate
         * at small angles, and cheap; the margin covers float rounding (<= 3e-7 rad) */
        double psi = M_PI;
        if (la > 0 && lb > 0) {
            nrm_vec3 d = nrm_v3_sub(nrm_v3_scale(ea, 1.0f / la), nrm_v3_scale(eb, 1.0f / lb));
            float half = 0.5f * sqrtf(nrm_v3_dot(d, d));
            psi = half < 1.0f ? fmin(M_PI, 2.0 * asinf(half) * (1 + 1e-6) + 1e-6) : M_PI;
        }
        int unit = fabsf(la * k - 1.0f) <= 1e-4f && fabsf(lb * k - 1.0f) <= 1e-4f;
        size_t c = nrm_auto_pick(o.plan, psi, M, unit, la > 0 && lb > 0 ? (double)lb / la : 1.0);
        const nrm_auto_candidate *cand = nrm_auto_plan_candidate(o.plan, c);
        o.method = cand->method;
        o.format = cand->format;
        b->auto_spans[c]++;
        b->auto_pixels[c] += M;
    }
    nrm_status st = span_normals(&o, ea, eb, M, nx, ny, nz, raw);
    if (st != NRM_OK)
        return st;
    /* position perspective-correct, for shading */
    double wa = la[0] * v[0].inv_w + la[1] * v[1].inv_w + la[2] * v[2].inv_w;
    double wb = lb[0] * v[0].inv_w + lb[1] * v[1].inv_w + lb[2] * v[2].inv_w;
    double iw[3] = {v[0].inv_w, v[1].inv_w, v[2].inv_w};
    nrm_vec3 pa = mix3(t, la, b->opt->perspective ? iw : w1, 1), pb = mix3(t, lb, b->opt->perspective ? iw : w1, 1);
    if (!b->opt->perspective) wa = wb = 1.0;
    for (size_t i = first; i < M; i++) {
        double f = (double)i * inv_m1;
        float z = (float)(za + (zb - za) * f);
        size_t px = row_off + (size_t)x0 + i;
        if (!(z < b->fb->depth[px]))
            continue;
        double inv_ww = 1.0 / (wa + (wb - wa) * f);
        nrm_vec3 p = nrm_v3((float)((pa.x + (pb.x - pa.x) * f) * inv_ww), (float)((pa.y + (pb.y - pa.y) * f) * inv_ww),
                            (float)((pa.z + (pb.z - pa.z) * f) * inv_ww));
        nrm_vec3 n = nrm_v3(nx[i], ny[i], nz[i]);
        b->fb->depth[px] = z;
        shade(b->scene, t->mat, b->eye, p, n, b->fb->color + 3 * px);
        float *no = b->fb->normals + 3 * px;
        no[0] = n.x; no[1] = n.y; no[2] = n.z;
        b->shaded++;
    }
    return NRM_OK;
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
