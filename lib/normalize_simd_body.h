/* normalize_simd_body.h - internal: the one batch-kernel body that every SIMD
 * file instantiates with its own vector type and intrinsics (V_* macros),
 * so that SSE2, AVX2 and AVX-512 run the same arithmetic as each other.
 *
 * classical: r = 1/sqrt(d) by a vector sqrt and divide, 3 multiplies.
 * rsqrt: hardware estimate (rel. err <= 1.5*2^-12, AVX-512 2^-14) and one
 * Newton step y(3 - d y^2)/2.  Lanes with d outside [FLT_MIN, FLT_MAX] get
 * nrm_normalize_robust(), as in the scalar code. */
#include "simd_kernels.h"

#define V_BLOCK_(NAME, SCALE_EXPR)                                                   \
    static void NAME(float *x, float *y, float *z)                                   \
    {                                                                                \
        V_T vx = V_LOAD(x), vy = V_LOAD(y), vz = V_LOAD(z);                          \
        V_T d = V_ADD(V_ADD(V_MUL(vx, vx), V_MUL(vy, vy)), V_MUL(vz, vz));           \
        unsigned ok = V_OK_MASK(d);                                                  \
        V_T r = SCALE_EXPR;                                                          \
        float ox[V_W], oy[V_W], oz[V_W]; /* the inputs, for lanes out of the domain */ \
        if (ok != V_FULL) {                                                          \
            V_STORE(ox, vx); V_STORE(oy, vy); V_STORE(oz, vz);                       \
        }                                                                            \
        V_STORE(x, V_MUL(vx, r)); V_STORE(y, V_MUL(vy, r)); V_STORE(z, V_MUL(vz, r)); \
        for (unsigned j = 0; ok != V_FULL && j < V_W; j++)                           \
            if (!(ok >> j & 1u))                                                     \
                nrm_fix_lane_(x, y, z, j, ox[j], oy[j], oz[j]);                      \
    }

static inline V_T v_rsqrt_newton_(V_T d)
{
    V_T e = V_RSQRT_EST(d);
    return V_MUL(V_MUL(V_SET1(0.5f), e), V_SUB(V_SET1(3.0f), V_MUL(d, V_MUL(e, e))));
}

V_BLOCK_(block_classical_, V_DIV(V_SET1(1.0f), V_SQRT(d)))
V_BLOCK_(block_rsqrt_, v_rsqrt_newton_(d))

/* 1/sqrt(d) alone, for `make verify` and nrm_rsqrt_soa_on(). */
#define V_RSQRT_BLOCK_(NAME, SCALE_EXPR)                                             \
    static void NAME(const float *dp, float *out)                                    \
    {                                                                                \
        V_T d = V_LOAD(dp);                                                          \
        V_STORE(out, SCALE_EXPR);                                                    \
    }
V_RSQRT_BLOCK_(rsqrt_only_classical_, V_DIV(V_SET1(1.0f), V_SQRT(d)))
V_RSQRT_BLOCK_(rsqrt_only_rsqrt_, v_rsqrt_newton_(d))

static void run_blocks_(void (*block)(float *, float *, float *), float *x, float *y, float *z, size_t n)
{
    size_t i = 0;
    for (; i + V_W <= n; i += V_W)
        block(x + i, y + i, z + i);
    if (i < n) { /* the tail runs through the same kernel, padded with unit vectors */
        float tx[V_W], ty[V_W], tz[V_W];
        size_t k = n - i;
        for (size_t j = 0; j < V_W; j++) {
            tx[j] = j < k ? x[i + j] : 1.0f;
            ty[j] = j < k ? y[i + j] : 0.0f;
            tz[j] = j < k ? z[i + j] : 0.0f;
        }
        block(tx, ty, tz);
        for (size_t j = 0; j < k; j++) { x[i + j] = tx[j]; y[i + j] = ty[j]; z[i + j] = tz[j]; }
    }
}

int V_ENTRY(nrm_normalizer m, float *x, float *y, float *z, size_t n)
{
    switch (m) {
    case NRM_CLASSICAL: run_blocks_(block_classical_, x, y, z, n); return 1;
    case NRM_RSQRT: run_blocks_(block_rsqrt_, x, y, z, n); return 1;
    default: return 0;
    }
}

int V_RSQRT_ENTRY(nrm_normalizer m, const float *d, float *out, size_t n)
{
    void (*block)(const float *, float *) = m == NRM_CLASSICAL ? rsqrt_only_classical_
                                          : m == NRM_RSQRT   ? rsqrt_only_rsqrt_ : NULL;
    if (!block)
        return 0;
    size_t i = 0;
    for (; i + V_W <= n; i += V_W)
        block(d + i, out + i);
    if (i < n) {
        float td[V_W], tr[V_W];
        for (size_t j = 0; j < V_W; j++)
            td[j] = i + j < n ? d[i + j] : 1.0f;
        block(td, tr);
        for (size_t j = 0; i + j < n; j++)
            out[i + j] = tr[j];
    }
    return 1;
}
