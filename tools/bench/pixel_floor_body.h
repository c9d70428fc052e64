/* pixel_floor_body.h - the floor's one body (pixel_floor.h), in the
 * vocabulary each path defines before including it: V_W lanes; vf, vi, vm;
 * F_SET F_LOAD F_STORE F_ADD F_SUB F_MUL F_FMA (a b + c, fused where the
 * path has it) F_RCP F_RSQRT F_FLOOR F_CLAMP01
 * (NaN to 0) F_GT F_LT F_SEL(m, a, b) (a where m); M_AND M_ANY; I_SET I_ADD
 * I_SUB I_AND I_OR I_SRL I_SLL I_MAX I_MIN I_SEL F_BITS I_BITS (a float
 * from its bits) F2I (of an integral float) I2F F_TABLE16 (16 floats by
 * index) F_GATHER I_LOAD I_STORE STORE_RGB; FLOOR_ENTRY and LEVELS_ENTRY,
 * the kernels' signatures, and FLOOR_RETURN. */
#include <float.h>
#include "bench/pixel_floor.h"

/* x^s for x in (0, 1] (a little above is fine), 0 for x < FLT_MIN: the
 * frame's method (shade_kernels.h, nrm_shade_pow_). */
static inline vf floor_pow(vf x, float s)
{
    vi bits = F_BITS(x);
    vf e = I2F(I_SUB(I_SRL(bits, 23), I_SET(127)));
    vf m = I_BITS(I_OR(I_AND(bits, I_SET(0x007fffff)), I_SET(0x3f800000))); /* [1, 2) */
    vm big = F_GT(m, F_SET(1.41421356f));
    m = F_SEL(big, F_MUL(m, F_SET(0.5f)), m);
    e = F_SEL(big, F_ADD(e, F_SET(1.0f)), e);
    vf f = F_SUB(m, F_SET(1.0f)), u = F_MUL(f, F_RCP(F_ADD(F_SET(2.0f), f))), u2 = F_MUL(u, u);
    vf p = F_FMA(F_SET(1.0f / 9), u2, F_SET(1.0f / 7));
    p = F_FMA(p, u2, F_SET(1.0f / 5));
    p = F_FMA(p, u2, F_SET(1.0f / 3));
    p = F_FMA(p, u2, F_SET(1.0f));
    vf t = F_MUL(F_SET(s), F_ADD(e, F_MUL(F_MUL(u, p), F_SET(2.88539008f)))); /* s log2 x */
    vm under = F_LT(t, F_SET(-126.0f));
    t = F_SEL(under, F_SET(-126.0f), t);
    vf n = F_FLOOR(F_ADD(t, F_SET(0.5f)));
    vf y = F_MUL(F_SUB(t, n), F_SET(0.693147181f));
    vf q = F_FMA(F_SET(1.0f / 5040), y, F_SET(1.0f / 720));
    q = F_FMA(q, y, F_SET(1.0f / 120));
    q = F_FMA(q, y, F_SET(1.0f / 24));
    q = F_FMA(q, y, F_SET(1.0f / 6));
    q = F_FMA(q, y, F_SET(0.5f));
    q = F_FMA(q, y, F_SET(1.0f));
    q = F_FMA(q, y, F_SET(1.0f));
    vf r = F_MUL(q, I_BITS(I_SLL(I_ADD(F2I(n), I_SET(127)), 23)));
    return F_SEL(F_GT(x, F_SET(FLT_MIN)), F_SEL(under, F_SET(0.0f), r), F_SET(0.0f));
}

/* A linear value's 8-bit sRGB level, nrm_srgb8()'s (pixel_floor.h): m^(1/2.4)
 * by the Chebyshev interpolant of degree 6 at its nodes on [1, 2], in
 * t = 2m - 3 (monomial coefficients from the Chebyshev ones in double;
 * relative error 3.6e-7 evaluated in float, every t tried). */
static inline vi floor_srgb(const floor_params *p, vf c)
{
    vf v = F_CLAMP01(c);
    vi bits = F_BITS(v);
    vf m = I_BITS(I_OR(I_AND(bits, I_SET(0x007fffff)), I_SET(0x3f800000))), t = F_SUB(F_ADD(m, m), F_SET(3.0f));
    vf q = F_FMA(F_SET(-4.205508960e-05f), t, F_SET(1.636075037e-04f));
    q = F_FMA(q, t, F_SET(-6.028343877e-04f));
    q = F_FMA(q, t, F_SET(2.803009362e-03f));
    q = F_FMA(q, t, F_SET(-1.598871793e-02f));
    q = F_FMA(q, t, F_SET(1.644531192e-01f));
    q = F_FMA(q, t, F_SET(1.184053587e+00f));
    vi e9 = I_MIN(I_MAX(I_SUB(I_SRL(bits, 23), I_SET(127 - 9)), I_SET(0)), I_SET(15)); /* e + 9 */
    vf est = F_FMA(F_MUL(q, F_TABLE16(p->scale, e9)), F_SET(255.0f * 1.055f), F_SET(0.5f - 255.0f * 0.055f));
    est = F_SEL(F_GT(v, F_SET(0.0031308f)), est, F_FMA(v, F_SET(255.0f * 12.92f), F_SET(0.5f)));
    vf r = F_FLOOR(F_ADD(est, F_SET(0.5f))), off = F_SUB(est, r); /* the nearest integer, and est's distance */
    vi level = I_MIN(I_MAX(F2I(F_FLOOR(est)), I_SET(0)), I_SET(255));
    vm near = M_AND(F_LT(off, F_SET(FLOOR_SRGB_NEAR)), F_GT(off, F_SET(-FLOOR_SRGB_NEAR)));
    if (M_ANY(near)) { /* r or r - 1, by the threshold of level r */
        vi L = I_MIN(I_MAX(F2I(r), I_SET(0)), I_SET(255));
        vi exact = I_SUB(L, I_SEL(F_LT(v, F_GATHER(p->threshold, L)), I_SET(1), I_SET(0)));
        level = I_SEL(near, exact, level); /* L = 0 stays 0: v >= 0 = threshold[0] */
    }
    return level;
}

/* u / |u| by 1/sqrt and three multiplies. */
static inline void floor_unit(vf *x, vf *y, vf *z)
{
    vf r = F_RSQRT(F_FMA(*x, *x, F_FMA(*y, *y, F_MUL(*z, *z))));
    *x = F_MUL(*x, r); *y = F_MUL(*y, r); *z = F_MUL(*z, r);
}

static inline vf floor_dot(vf ax, vf ay, vf az, vf bx, vf by, vf bz)
{
    return F_FMA(ax, bx, F_FMA(ay, by, F_MUL(az, bz)));
}

/* The pixels in chunks of FLOOR_CHUNK, each in three passes, each a short
 * loop whose blocks are independent (the core overlaps them): the dot
 * products; the pow where a block has a highlight; the colours, their
 * levels and the bytes.  One long pass would chain each block's latencies. */
#define FLOOR_CHUNK 256
FLOOR_ENTRY
{
    const float lx = p->l[0], ly = p->l[1], lz = p->l[2];
    float d_[FLOOR_CHUNK], s_[FLOOR_CHUNK]; /* N.L (0 where unlit); N.H, then its pow (0 where no highlight) */
    int32_t c_[3][FLOOR_CHUNK];            /* each channel's levels */
    for (size_t at = 0; at < in->n; at += FLOOR_CHUNK) {
        size_t m = in->n - at < FLOOR_CHUNK ? in->n - at : FLOOR_CHUNK;
        int highlights = 0;
        for (size_t j = 0; j < m; j += V_W) {
            size_t i = at + j;
            vf nx = F_LOAD(in->nx + i), ny = F_LOAD(in->ny + i), nz = F_LOAD(in->nz + i);
            floor_unit(&nx, &ny, &nz);
            vf d = floor_dot(nx, ny, nz, F_SET(lx), F_SET(ly), F_SET(lz)), h = F_SET(0.0f);
            vm lit = F_GT(d, F_SET(0.0f));
            if (p->specular && M_ANY(lit)) {
                vf rw = F_RCP(F_LOAD(in->qw + i));
                vf vx = F_SUB(F_SET(p->eye[0]), F_MUL(F_LOAD(in->qx + i), rw));
                vf vy = F_SUB(F_SET(p->eye[1]), F_MUL(F_LOAD(in->qy + i), rw));
                vf vz = F_SUB(F_SET(p->eye[2]), F_MUL(F_LOAD(in->qz + i), rw));
                floor_unit(&vx, &vy, &vz);
                vf hx = F_ADD(F_SET(lx), vx), hy = F_ADD(F_SET(ly), vy), hz = F_ADD(F_SET(lz), vz);
                floor_unit(&hx, &hy, &hz);
                h = floor_dot(nx, ny, nz, hx, hy, hz);
                vm up = M_AND(lit, F_GT(h, F_SET(0.0f)));
                h = F_SEL(up, h, F_SET(0.0f));
                highlights |= M_ANY(up);
            }
            F_STORE(d_ + j, F_SEL(lit, d, F_SET(0.0f)));
            F_STORE(s_ + j, h);
        }
        for (size_t j = 0; highlights && j < m; j += V_W) {
            vf h = F_LOAD(s_ + j);
            vm up = F_GT(h, F_SET(0.0f));
            if (M_ANY(up))
                F_STORE(s_ + j, F_SEL(up, floor_pow(h, p->shininess), F_SET(0.0f)));
        }
        for (int k = 0; k < 3; k++) { /* a channel at a time: its levels into c_[k] */
            const float ka = p->ka[k], lk = p->lc[k] * p->kd[k], sk = p->lc[k] * p->ks[k];
            for (size_t j = 0; j < m; j += V_W) {
                vf d = F_LOAD(d_ + j), sp = F_LOAD(s_ + j);
                vf c = F_ADD(F_SET(ka), F_SEL(F_GT(d, F_SET(0.0f)), F_FMA(F_SET(lk), d, F_MUL(F_SET(sk), sp)), F_SET(0.0f)));
                I_STORE(c_[k] + j, floor_srgb(p, c));
            }
        }
        for (size_t j = 0; j < m; j += V_W)
            STORE_RGB(rgb + 3 * (at + j), I_LOAD(c_[0] + j), I_LOAD(c_[1] + j), I_LOAD(c_[2] + j));
    }
    FLOOR_RETURN;
}

/* The levels of n values (a multiple of V_W), as floor_srgb() makes them. */
LEVELS_ENTRY
{
    for (size_t i = 0; i < n; i += V_W)
        I_STORE(out + i, floor_srgb(p, F_LOAD(v + i)));
    FLOOR_RETURN;
}
