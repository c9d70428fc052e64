/* shade_body.h - internal: the one shading body every path instantiates
 * (shade_kernels.h), in the vector vocabulary of simd/vec_*.h, which the
 * including file includes first, then defines SHADE_ENTRY, the kernel's
 * name, and SHADE_RETURN.  The normalizations are normalize_vector.h's. */
#include <float.h>
#include <string.h>
#include "normalize/normalize_vector.h"
#include "raster/5_shade/shade_kernels.h"

#define SHADE_SQRT2 1.41421356f
#define SHADE_2_OVER_LN2 2.88539008f /* 2 / ln 2 */
#define SHADE_LN2 0.693147181f

/* x[j]^s into r[j] for j < K, the K vectors' steps interleaved (each
 * vector's own operations in order: the same bits, its latency chain
 * overlapping the others'): see nrm_shade_pow_() in shade_kernels.h for the
 * method and its bound. */
#define SHADE_POW_MAX_K 2
/* Horner's steps acc[j] = acc[j] x[j] + c[i], i = 0 .. n - 1, for each of K vectors, step by step. */
static inline __attribute__((always_inline)) void horner_k(v_f *acc, const v_f *x, const float *c, int n, int K)
{
    for (int i = 0; i < n; i++)
#pragma GCC unroll 2
        for (int j = 0; j < K; j++)
            acc[j] = v_add(v_mul(acc[j], x[j]), v_set(c[i]));
}
static inline __attribute__((always_inline)) void v_pow01_k(const v_f *x, v_f *r, int K, float s)
{
    v_m zero[SHADE_POW_MAX_K], under[SHADE_POW_MAX_K];
    v_f e[SHADE_POW_MAX_K], u[SHADE_POW_MAX_K], u2[SHADE_POW_MAX_K], p[SHADE_POW_MAX_K], t[SHADE_POW_MAX_K];
    v_f y[SHADE_POW_MAX_K], q[SHADE_POW_MAX_K];
    v_i ni[SHADE_POW_MAX_K];
#pragma GCC unroll 2
    for (int j = 0; j < K; j++) {
        zero[j] = v_le(x[j], v_set(0.0f));
        v_m sub = v_lt(x[j], v_set(FLT_MIN)); /* subnormals: scaled by 2^24 first */
        v_i bits = v_as_i(v_sel(sub, v_mul(x[j], v_set(16777216.0f)), x[j]));
        e[j] = v_sub(v_i2f(v_i_sub(v_i_srl23(bits), 127)), v_sel(sub, v_set(24.0f), v_set(0.0f)));
        v_f m = v_as_f(v_i_or(v_i_and(bits, 0x007fffff), 0x3f800000)); /* [1, 2) */
        v_m big = v_gt(m, v_set(SHADE_SQRT2));
        m = v_sel(big, v_mul(m, v_set(0.5f)), m);
        e[j] = v_sel(big, v_add(e[j], v_set(1.0f)), e[j]);
        v_f f = v_sub(m, v_set(1.0f));
        u[j] = v_div(f, v_add(v_set(2.0f), f));
        u2[j] = v_mul(u[j], u[j]);
        p[j] = v_set(1.0f / 9);
    }
    static const float atanh_c[4] = {1.0f / 7, 1.0f / 5, 1.0f / 3, 1.0f};
    horner_k(p, u2, atanh_c, 4, K);
#pragma GCC unroll 2
    for (int j = 0; j < K; j++) {
        v_f l2 = v_add(e[j], v_mul(v_mul(u[j], p[j]), v_set(SHADE_2_OVER_LN2)));
        t[j] = v_mul(v_set(s), l2);
        under[j] = v_lt(t[j], v_set(-126.0f));
        t[j] = v_sel(under[j], v_set(-126.0f), t[j]);
        ni[j] = v_f2i(v_sub(t[j], v_set(0.5f))); /* round(t), toward +inf on ties; t - 0.5 < 0 unless t > 0.5 */
        y[j] = v_mul(v_sub(t[j], v_i2f(ni[j])), v_set(SHADE_LN2));
        q[j] = v_set(1.0f / 5040);
    }
    static const float exp_c[7] = {1.0f / 720, 1.0f / 120, 1.0f / 24, 1.0f / 6, 0.5f, 1.0f, 1.0f};
    horner_k(q, y, exp_c, 7, K);
#pragma GCC unroll 2
    for (int j = 0; j < K; j++) {
        v_f scale = v_as_f(v_i_sll23(v_i_add(ni[j], 127)));
        v_f v = v_sel(under[j], v_set(0.0f), v_mul(q[j], scale));
        r[j] = v_sel(zero[j], v_set(s == 0.0f ? 1.0f : 0.0f), v); /* 0^0 = 1, as C's pow */
    }
}

/* x^s for one vector (nrm_shade_pow_()). */
static inline v_f v_pow01(v_f x, float s)
{
    v_f r;
    v_pow01_k(&x, &r, 1, s);
    return r;
}

/* The normals of the block of V_W pixels at entry i, normalized in place. */
static inline void normalize_block(nrm_shade_batch_ *b, size_t i)
{
    v_f nx = v_load(b->nx + i), ny = v_load(b->ny + i), nz = v_load(b->nz + i);
    v_normalize_by(b->norm, b->px + i, &nx, &ny, &nz);
    v_store(b->nx + i, nx); v_store(b->ny + i, ny); v_store(b->nz + i, nz);
}

/* Block i's P = (P/w) / (1/w) and V = eye - P (normalized unless the frame leaves it). */
static inline __attribute__((always_inline)) void block_view(const nrm_shade_params_ *prm, const nrm_shade_batch_ *b,
                                                             size_t i, v_f p[3], v_f v[3])
{
    v_f rw = v_div(v_set(1.0f), v_load(b->qw + i));
    p[0] = v_mul(v_load(b->qx + i), rw); p[1] = v_mul(v_load(b->qy + i), rw); p[2] = v_mul(v_load(b->qz + i), rw);
    v[0] = v_sub(v_set(prm->eye[0]), p[0]); v[1] = v_sub(v_set(prm->eye[1]), p[1]); v[2] = v_sub(v_set(prm->eye[2]), p[2]);
    if (prm->normalize_vh)
        v_norm_classical(&v[0], &v[1], &v[2], NULL);
}

/* Light L's N.L into *d and, where the material has a specular term and a
 * lane is lit, N.H into *nh (else 0): L toward the light (a point light's
 * normalized from P), H = unit(L + V). */
static inline __attribute__((always_inline)) void light_terms(const nrm_shade_params_ *prm, const nrm_shade_light_ *L,
                                                              const v_f n[3], const v_f p[3], const v_f v[3], v_f *d,
                                                              v_f *nh)
{
    v_f lx = v_set(L->v[0]), ly = v_set(L->v[1]), lz = v_set(L->v[2]);
    if (L->point) {
        lx = v_sub(lx, p[0]); ly = v_sub(ly, p[1]); lz = v_sub(lz, p[2]);
        v_norm_classical(&lx, &ly, &lz, NULL);
    }
    *d = v_dot(n[0], n[1], n[2], lx, ly, lz);
    *nh = v_set(0.0f);
    if (prm->specular && v_any(v_gt(*d, v_set(0.0f)))) {
        v_f hx = v_add(lx, v[0]), hy = v_add(ly, v[1]), hz = v_add(lz, v[2]);
        if (prm->normalize_vh)
            v_norm_classical(&hx, &hy, &hz, NULL);
        *nh = v_dot(n[0], n[1], n[2], hx, hy, hz);
    }
}

/* Light L's colour from N.L = d[j] and N.H = nh[j] added to c[j] where
 * d[j] > 0, for K blocks (their pows interleaved: v_pow01_k()): its
 * diffuse, and its specular pow(nh, s) where nh > 0 too; a block with no
 * lit lane is left as it is. */
static inline __attribute__((always_inline)) void light_colour_k(const nrm_shade_params_ *prm, const nrm_material *mt,
                                                                 const nrm_shade_light_ *L, const v_f *d,
                                                                 const v_f *nh, v_f (*c)[3], int K)
{
    v_m lit[SHADE_POW_MAX_K], up[SHADE_POW_MAX_K];
    int any_lit = 0, any_up = 0;
    for (int j = 0; j < K; j++) {
        lit[j] = v_gt(d[j], v_set(0.0f));
        up[j] = v_and(lit[j], v_gt(nh[j], v_set(0.0f)));
        any_lit |= v_any(lit[j]);
        any_up |= v_any(up[j]);
    }
    if (!any_lit)
        return;
    v_f sp[SHADE_POW_MAX_K], x[SHADE_POW_MAX_K];
    for (int j = 0; j < K; j++) {
        sp[j] = v_set(0.0f);
        x[j] = v_sel(up[j], nh[j], v_set(0.0f));
    }
    if (prm->specular && any_up) {
        v_pow01_k(x, sp, K, mt->shininess);
        for (int j = 0; j < K; j++)
            sp[j] = v_sel(up[j], sp[j], v_set(0.0f));
    }
    for (int j = 0; j < K; j++) {
        if (!v_any(lit[j]))
            continue;
#pragma GCC unroll 3 /* the channels in registers, not a loop over an array in memory */
        for (int k = 0; k < 3; k++) {
            v_f term = v_mul(v_set(L->color[k]), v_add(v_mul(v_set(mt->diffuse[k]), d[j]), v_mul(v_set(mt->specular[k]), sp[j])));
            c[j][k] = v_add(c[j][k], v_sel(lit[j], term, v_set(0.0f)));
        }
    }
}

/* One block's. */
static inline __attribute__((always_inline)) void light_colour(const nrm_shade_params_ *prm, const nrm_material *mt,
                                                               const nrm_shade_light_ *L, v_f d, v_f nh, v_f c[3])
{
    light_colour_k(prm, mt, L, &d, &nh, (v_f(*)[3])c, 1);
}

static inline void store_colour(nrm_shade_batch_ *b, size_t i, const v_f c[3])
{
    v_store(b->r + i, c[0]);
    v_store(b->g + i, c[1]);
    v_store(b->b + i, c[2]);
}

/* One block of V_W pixels starting at entry i, lit by nl lights (a
 * constant where shade_blocks() specializes the loop to the count). */
static inline __attribute__((always_inline)) void shade_block(const nrm_shade_params_ *prm, const nrm_material *mt,
                                                              const nrm_shade_light_ *lights, size_t nl,
                                                              nrm_shade_batch_ *b, size_t i)
{
    const v_f n[3] = {v_load(b->nx + i), v_load(b->ny + i), v_load(b->nz + i)};
    v_f p[3], v[3], c[3] = {v_set(mt->ambient[0]), v_set(mt->ambient[1]), v_set(mt->ambient[2])};
    block_view(prm, b, i, p, v);
    for (size_t l = 0; l < nl; l++) {
        v_f d, nh;
        light_terms(prm, &lights[l], n, p, v, &d, &nh);
        light_colour(prm, mt, &lights[l], d, nh, c);
    }
    store_colour(b, i, c);
}

/* One light: shade_block()'s operations on each pixel in two passes over
 * the batch, the blocks' dot products N.L and N.H first (kept in b->r and
 * b->g), then their pow and colours, two blocks at a time with the pows'
 * steps interleaved.  Each pass is a short loop whose blocks the core
 * overlaps, where one pass would chain each block's latencies (the
 * normalizations, then the pow) block after block; the pow's chain is
 * long enough that the core overlaps two only when they are side by side. */
static inline __attribute__((always_inline)) void shade_one_light(const nrm_shade_params_ *prm, const nrm_material *mt,
                                                                  const nrm_shade_light_ *L, nrm_shade_batch_ *b)
{
    for (size_t i = 0; i < b->n; i += V_W) {
        const v_f n[3] = {v_load(b->nx + i), v_load(b->ny + i), v_load(b->nz + i)};
        v_f p[3], v[3], d, nh;
        block_view(prm, b, i, p, v);
        light_terms(prm, L, n, p, v, &d, &nh);
        v_store(b->r + i, d);
        v_store(b->g + i, nh);
    }
    size_t i = 0;
    for (; i + V_W < b->n; i += 2 * V_W) { /* two blocks at a time: their pows side by side */
        v_f c[2][3], d[2] = {v_load(b->r + i), v_load(b->r + i + V_W)}, nh[2] = {v_load(b->g + i), v_load(b->g + i + V_W)};
        for (int j = 0; j < 2; j++)
            for (int k = 0; k < 3; k++)
                c[j][k] = v_set(mt->ambient[k]);
        light_colour_k(prm, mt, L, d, nh, c, 2);
        store_colour(b, i, c[0]);
        store_colour(b, i + V_W, c[1]);
    }
    for (; i < b->n; i += V_W) {
        v_f c[3] = {v_set(mt->ambient[0]), v_set(mt->ambient[1]), v_set(mt->ambient[2])};
        light_colour(prm, mt, L, v_load(b->r + i), v_load(b->g + i), c);
        store_colour(b, i, c);
    }
}

/* The blocks of b, the loop specialized to scenes of 1 to SHADE_LIGHTS_MAX
 * lights: the count a constant, so the light loop unrolls, and the lights
 * and the material copied where the blocks' stores cannot reach them, so
 * their vectors can stay in registers from block to block. */
#define SHADE_LIGHTS_MAX 4
#define SHADE_BLOCKS(lights, nl)                                                                                       \
    for (size_t i = 0; i < b->n; i += V_W)                                                                         \
    shade_block(prm, &mt, lights, nl, b, i)
static void shade_blocks(const nrm_shade_params_ *prm, nrm_shade_batch_ *b)
{
    const nrm_material mt = *prm->mat;
    nrm_shade_light_ l[SHADE_LIGHTS_MAX];
    size_t nl = prm->nlights;
    if (nl >= 1 && nl <= SHADE_LIGHTS_MAX)
        memcpy(l, prm->lights, nl * sizeof *l);
    switch (nl) {
    case 1: shade_one_light(prm, &mt, &l[0], b); break;
    case 2: SHADE_BLOCKS(l, 2); break;
    case 3: SHADE_BLOCKS(l, 3); break;
    case 4: SHADE_BLOCKS(l, 4); break;
    default: SHADE_BLOCKS(prm->lights, nl); break;
    }
}

#ifdef SHADE_ENTRY
SHADE_ENTRY
{
    if (b->normalize)
        for (size_t i = 0; i < b->n; i += V_W)
            normalize_block(b, i);
    shade_blocks(prm, b);
    v_done();
    SHADE_RETURN;
}
#endif
