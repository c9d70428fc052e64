/* queue_kernels.h - internal: the pixel queue's entry for a span whose
 * depth test is done (3_pass1/band.c), W pixels at a time.  For pixels
 * from .. to-1 of the span, those it still owns (owner[i] == id: no later
 * span of the batch took them) are appended to the queue in pixel order:
 * their index, their normal (the span stage's nx[i], ny[i], nz[i], or
 * Phong's lerp (1 - t) a + t e with t = nrm_span_t_(i, M, h), as nrm_span()
 * computes it, span_internal.h, its last add fused below fma_end, as
 * rsqrt's fused blocks compute it, span/nlerp/span_nlerp_body.h) and their
 * perspective numerators q0 + dq i.
 * AVX2 (8 lanes) and AVX-512 (16) from one body (queue_body.h), and the
 * portable twin; every path gives the same queue, bit for bit, since each
 * lane does the scalar loop's operations in its order. */
#ifndef NRM_QUEUE_KERNELS_H
#define NRM_QUEUE_KERNELS_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/simd.h"
#include "normalize/normalize_kernels.h"
#include "span/span_internal.h"

#define NRM_SHADE_BATCH 256 /* pixels a queue holds; a multiple of every width */

/* The queue: n pixels in, their linear RGB out.  Entries n .. up to the next
 * multiple of the width are padding the kernels may shade and ignore. */
typedef struct nrm_shade_batch_ {
    size_t n;
    int normalize;   /* 1: the normals are nlerp's lerps, to normalize by norm first */
    nrm_normalizer norm;
    /* each pixel's index, and NRM_PX_BLOCK_ or NRM_PX_FMA_ (nrm_shade_fuse_()); it and the arrays after it
     * (each a multiple of 64 bytes) start on cache lines, so that no vector of a block spans two */
    _Alignas(64) uint32_t px[NRM_SHADE_BATCH];
    float nx[NRM_SHADE_BATCH], ny[NRM_SHADE_BATCH], nz[NRM_SHADE_BATCH];
    float qx[NRM_SHADE_BATCH], qy[NRM_SHADE_BATCH], qz[NRM_SHADE_BATCH], qw[NRM_SHADE_BATCH];
    float r[NRM_SHADE_BATCH], g[NRM_SHADE_BATCH], b[NRM_SHADE_BATCH];
} nrm_shade_batch_;

/* A queued pixel's index (nrm_shade_batch_.px) with its rsqrt flags
 * (NRM_PX_BLOCK_, NRM_PX_FMA_: normalize/normalize_kernels.h); the index
 * itself is below 2^26. */
#define NRM_PX_INDEX_ 0x3fffffffu

typedef struct nrm_queue_span_ {
    size_t M;                     /* the span's pixels */
    const uint32_t *owner;        /* each pixel's owner, from pixel 0 */
    uint32_t id;                  /* the span's own id */
    uint32_t px0;                 /* pixel 0's index in the framebuffer, NRM_PX_BLOCK_ set for rsqrt's vector forms */
    uint32_t fma_end;             /* pixels below it take rsqrt's fused form (nrm_rsqrt_fma_end_()): NRM_PX_FMA_ for NRM_PX_BLOCK_ */
    float q0[4], dq[4];           /* P/w (x, y, z) and 1/w at pixel 0, and their steps */
    const float *nx, *ny, *nz;    /* the span stage's normals, or NULL: the lerp below */
    float a[3], e[3], h;          /* the lerp's ends and h = 1/(M - 1) (unused for M = 1) */
} nrm_queue_span_;
/* a, e and h one after another: the SIMD kernels store a and e four floats at a time (3_pass1/planes.h) */
_Static_assert(offsetof(nrm_queue_span_, e) == offsetof(nrm_queue_span_, a) + 3 * sizeof(float) &&
                   offsetof(nrm_queue_span_, h) == offsetof(nrm_queue_span_, e) + 3 * sizeof(float),
               "nrm_queue_span_'s a, e and h are contiguous");

/* The most pixels one kernel call may take when the queue holds n: every
 * path stores whole vectors, so it needs room for whole ones. */
#define NRM_QUEUE_MAX_W_ 16u
static inline size_t nrm_queue_room_(size_t n)
{
    return (NRM_SHADE_BATCH - n) / NRM_QUEUE_MAX_W_ * NRM_QUEUE_MAX_W_;
}

/* A kernel: queue pixels from .. to-1 of s (to - from <=
 * nrm_queue_room_(q->n)); q->n grows by the pixels queued.  Returns 0 when
 * this build has no code for its path (and does nothing). */
typedef int (*nrm_queue_fn_)(const nrm_queue_span_ *s, size_t from, size_t to, nrm_shade_batch_ *q);
/* Path p's kernel: the portable twin where the CPU lacks p, p has none, or
 * this build has none for it. */
nrm_queue_fn_ nrm_queue_kernel_(nrm_simd p);

int nrm_queue_portable_(const nrm_queue_span_ *s, size_t from, size_t to, nrm_shade_batch_ *q);
int nrm_queue_avx2_(const nrm_queue_span_ *s, size_t from, size_t to, nrm_shade_batch_ *q);
int nrm_queue_avx512_(const nrm_queue_span_ *s, size_t from, size_t to, nrm_shade_batch_ *q);

#endif
