/* shade_kernels.h - internal: Blinn-Phong for a batch of pixels, W at a time.
 * The rasterizer queues every pixel that passes the depth test (its normal
 * from the span and its perspective numerators P/w, 1/w) and shades the
 * queue in blocks: SSE2 (4 lanes), AVX2 (8), AVX-512 (16), and the portable
 * twin (1), all from one body (shade_body.h) with the same operations in the
 * same order, so that every path gives the same bits.
 *
 * Per pixel: with b->normalize, N = normalize(N) by normalizer b->norm
 * (written back: nlerp fused, bit for bit nrm_span()'s on the spans
 * nrm_shade_fuse_() admits); P =
 * (P/w) * (1/(1/w)), one reciprocal; V = normalize(eye - P)
 * and H = normalize(L + V) by the exact classical rule (1/sqrt(d), 3
 * multiplies; lanes with d outside [FLT_MIN, FLT_MAX] take
 * nrm_normalize_robust(), as nrm_normalize_classical() does); colour =
 * ambient + sum over lights of colour (diffuse max(N.L, 0) + specular
 * pow(N.H, s) where N.L > 0 and N.H > 0), as nrm/raster.h states.  pow is
 * nrm_shade_pow_ below; materials without specular skip H and pow.  A
 * benchmark's frame with prm->normalize_vh 0 leaves V and H as they come. */
#ifndef NRM_SHADE_KERNELS_H
#define NRM_SHADE_KERNELS_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/scene.h"
#include "nrm/simd.h"
#include "raster/4_pass2/queue_kernels.h"


typedef struct nrm_shade_light_ {
    int point;       /* 1: v is the position; 0: v is the direction toward the light (unit) */
    float v[3];
    float color[3];
} nrm_shade_light_;

typedef struct nrm_shade_params_ {
    float eye[3];
    const nrm_material *mat;
    int specular;    /* the material has a non-zero specular colour */
    const nrm_shade_light_ *lights;
    size_t nlights;
    int normalize_vh; /* 1 (every render): V and H normalized; 0: left as they come
                         (nrm_raster_options.unnormalized 2, a benchmark's frame) */
} nrm_shade_params_;


/* Pixels a block on path p: the shading kernels' and the batch
 * normalizers' (simd/vec_*.h's V_W) alike. */
static inline size_t nrm_shade_lanes_(nrm_simd p)
{
    return p == NRM_SIMD_AVX512 ? 16 : p == NRM_SIMD_AVX2 ? 8 : p == NRM_SIMD_SSE2 ? 4 : 1;
}

/* How an M-pixel nlerp span of normalizer m on path p gets its normals,
 * each with nrm_span()'s bits: NRM_FUSE_ALL_, normalized by the shading
 * kernel, every pixel by the same operations as the span kernel;
 * NRM_FUSE_BLOCK_, the same with rsqrt's pixels flagged (NRM_PX_BLOCK_,
 * and NRM_PX_FMA_ for pixels 0 .. nrm_rsqrt_fma_end_() - 1 on paths with
 * FMA) as its fused span kernel computes them on spans of at least
 * NRM_SPAN_SIMD_MIN_ pixels (span/nlerp/span_nlerp_body.h; shorter ones run
 * the portable loop, whose three Newton steps the unflagged pixels take);
 * NRM_FUSE_NONE_, the span stage's, made in pass 1 (also the route of the
 * methods that are not fused, and of a fused frame's spans whose normals
 * are not finite).  Every length fuses but rsqrt's over
 * NRM_FUSE_RSQRT_MAX_PX_ pixels on a SIMD path, where its span kernel's
 * blocks are not the shading kernel's: a long span's normals made in the
 * shading kernel save the span stage's pass over them, its normals
 * written and read back. */
#define NRM_FUSE_RSQRT_MAX_PX_ 128
enum { NRM_FUSE_NONE_, NRM_FUSE_ALL_, NRM_FUSE_BLOCK_ };
static inline int nrm_shade_fuse_(nrm_simd p, nrm_normalizer m, size_t M)
{
    if (m == NRM_RSQRT && M > NRM_FUSE_RSQRT_MAX_PX_ && p != NRM_SIMD_PORTABLE)
        return NRM_FUSE_NONE_;
    if (m != NRM_RSQRT || M < NRM_SPAN_SIMD_MIN_ || p == NRM_SIMD_PORTABLE) /* the portable loop's, at any M */
        return NRM_FUSE_ALL_;
    return NRM_FUSE_BLOCK_;
}
/* The pixels of an M-pixel rsqrt span (M >= NRM_SPAN_SIMD_MIN_) that take
 * the fused form on path p: the whole blocks before the one holding the
 * last pixel, on paths with FMA (AVX2 and AVX-512); none on SSE2. */
static inline size_t nrm_rsqrt_fma_end_(nrm_simd p, size_t M)
{
    size_t w = nrm_shade_lanes_(p);
    return p == NRM_SIMD_AVX2 || p == NRM_SIMD_AVX512 ? (M - 1) / w * w : 0;
}

/* Shade entries 0 .. n-1 of b on path p (the portable twin where the CPU
 * lacks p, or p has no kernel). */
void nrm_shade_batch_on_(nrm_simd p, const nrm_shade_params_ *prm, nrm_shade_batch_ *b);

/* Each path's kernel: 0 if this build has none for it. */
void nrm_shade_portable_(const nrm_shade_params_ *prm, nrm_shade_batch_ *b);
int nrm_shade_sse2_(const nrm_shade_params_ *prm, nrm_shade_batch_ *b);
int nrm_shade_avx2_(const nrm_shade_params_ *prm, nrm_shade_batch_ *b);
int nrm_shade_avx512_(const nrm_shade_params_ *prm, nrm_shade_batch_ *b);

/* x^s for x in [0, 1] (a little above 1 is fine) and 0 <= s <= 65536, as every
 * path computes it (the portable kernel's scalar form; `make verify` checks
 * it on every float x in [0, 1] for the scenes' shininesses):
 *   x = 0 -> 0 (1 for s = 0); else x = m 2^e with m in [sqrt(1/2), sqrt 2)
 *   (subnormal x scaled by 2^24 first),
 *   log2 x = e + (2/ln 2) atanh(u), u = (m-1)/(m+1), by the atanh series to
 *   u^9 (|u| <= 0.1716: truncation below 2^-28 relative);
 *   t = s log2 x; t < -126 -> 0; else 2^t = 2^n e^(r ln 2), n = round(t),
 *   |r| <= 1/2, e^y by its Taylor series to y^7 (|y| <= 0.347: truncation
 *   below 2^-27 relative).
 * Error: relative <= 2^-21 (1 + |t|) where the result is at least 2^-126;
 * absolute below 2^-126 elsewhere. */
float nrm_shade_pow_(float x, float s);
#define NRM_SHADE_POW_MAX_S 65536.0f

#endif
