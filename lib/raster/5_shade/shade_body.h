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

/* x^s: see nrm_shade_pow_() in shade_kernels.h for the method and its bound. */
static inline v_f v_pow01(v_f x, float s)
{
    v_m zero = v_le(x, v_set(0.0f)), sub = v_lt(x, v_set(FLT_MIN)); /* subnormals: scaled by 2^24 first */
    v_i bits = v_as_i(v_sel(sub, v_mul(x, v_set(16777216.0f)), x));
    v_f e = v_sub(v_i2f(v_i_sub(v_i_srl23(bits), 127)), v_sel(sub, v_set(24.0f), v_set(0.0f)));
    v_f m = v_as_f(v_i_or(v_i_and(bits, 0x007fffff), 0x3f800000)); /* [1, 2) */
    v_m big = v_gt(m, v_set(SHADE_SQRT2));
    m = v_sel(big, v_mul(m, v_set(0.5f)), m);
    e = v_sel(big, v_add(e, v_set(1.0f)), e);
    v_f f = v_sub(m, v_set(1.0f));
    v_f u = v_div(f, v_add(v_set(2.0f), f)), u2 = v_mul(u, u);
    v_f p = v_set(1.0f / 9);
    p = v_add(v_mul(p, u2), v_set(1.0f / 7));
    p = v_add(v_mul(p, u2), v_set(1.0f / 5));
    p = v_add(v_mul(p, u2), v_set(1.0f / 3));
    p = v_add(v_mul(p, u2), v_set(1.0f));
    v_f l2 = v_add(e, v_mul(v_mul(u, p), v_set(SHADE_2_OVER_LN2)));
    v_f t = v_mul(v_set(s), l2);
    v_m under = v_lt(t, v_set(-126.0f));
    t = v_sel(under, v_set(-126.0f), t);
    v_i ni = v_f2i(v_sub(t, v_set(0.5f))); /* round(t), toward +inf on ties; t - 0.5 < 0 unless t > 0.5 */
    v_f y = v_mul(v_sub(t, v_i2f(ni)), v_set(SHADE_LN2));
    v_f q = v_set(1.0f / 5040);
    q = v_add(v_mul(q, y), v_set(1.0f / 720));
    q = v_add(v_mul(q, y), v_set(1.0f / 120));
    q = v_add(v_mul(q, y), v_set(1.0f / 24));
    q = v_add(v_mul(q, y), v_set(1.0f / 6));
    q = v_add(v_mul(q, y), v_set(0.5f));
    q = v_add(v_mul(q, y), v_set(1.0f));
    q = v_add(v_mul(q, y), v_set(1.0f));
    v_f scale = v_as_f(v_i_sll23(v_i_add(ni, 127)));
    v_f r = v_sel(under, v_set(0.0f), v_mul(q, scale));
    return v_sel(zero, v_set(s == 0.0f ? 1.0f : 0.0f), r); /* 0^0 = 1, as C's pow */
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

/* Light L's colour from N.L = d and N.H = nh added to c where d > 0: its
 * diffuse, and its specular pow(nh, s) where nh > 0 too. */
static inline __attribute__((always_inline)) void light_colour(const nrm_shade_params_ *prm, const nrm_material *mt,
                                                               const nrm_shade_light_ *L, v_f d, v_f nh, v_f c[3])
{
    v_m lit = v_gt(d, v_set(0.0f));
    if (!v_any(lit))
        return;
    v_f sp = v_set(0.0f);
    if (prm->specular) {
        v_m up = v_and(lit, v_gt(nh, v_set(0.0f)));
        if (v_any(up))
            sp = v_sel(up, v_pow01(v_sel(up, nh, v_set(0.0f)), mt->shininess), v_set(0.0f));
    }
#pragma GCC unroll 3 /* the channels in registers, not a loop over an array in memory */
    for (int k = 0; k < 3; k++) {
        v_f term = v_mul(v_set(L->color[k]), v_add(v_mul(v_set(mt->diffuse[k]), d), v_mul(v_set(mt->specular[k]), sp)));
        c[k] = v_add(c[k], v_sel(lit, term, v_set(0.0f)));
    }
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
 * b->g), then their pow and colours.  Each pass is a short loop whose
 * blocks the core overlaps, where one pass would chain each block's
 * latencies (the normalizations, then the pow) block after block. */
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
    for (size_t i = 0; i < b->n; i += V_W) {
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
