/* group_queue.h - internal: pass 2 for the groups of a small triangle's
 * spans (3_pass1/group.h): which of a group's pixels it still owns, and
 * their queue entries; and every group kernel of a path. */
#ifndef NRM_RASTER_GROUP_QUEUE_H
#define NRM_RASTER_GROUP_QUEUE_H

#include "raster/3_pass1/group.h"
#include "raster/4_pass2/queue_kernels.h"

/* The lanes whose owner[px - off] is still g's id, as bits (lane j: bit j). */
typedef uint32_t (*nrm_group_owned_fn_)(const nrm_group_ *g, uint32_t width, const uint32_t *owner, uint32_t off);
/* Lanes `owned` of g appended to q in lane order (q has room for
 * NRM_GROUP_LANES_ more): each span's numerators and lerp ends from the
 * triangle's planes pl at its first pixel centre, as the planes' span
 * kernel makes them (nrm_planes_span_portable_()), its ends scaled where
 * `scale` (nrm_planes_fused_scale_()), then each lane as the queue's
 * kernel takes it (queue_portable.c). */
typedef void (*nrm_group_queue_fn_)(const nrm_group_ *g, const struct nrm_planes_ *pl, uint32_t width, int scale,
                                    uint32_t owned, nrm_shade_batch_ *q);

typedef struct nrm_group_kernels_ {
    nrm_group_depth_fn_ depth;
    nrm_group_owned_fn_ owned;
    nrm_group_queue_fn_ queue;
} nrm_group_kernels_;
/* Path p's kernels, NULLs where it has none (spans are then not grouped):
 * AVX-512's, where the CPU has it. */
nrm_group_kernels_ nrm_group_kernels_on_(nrm_simd p);

/* The portable twins, each span by the span path's (tests/raster/test_group.c
 * holds AVX-512 to them), and AVX-512's (NULLs where this build has none). */
uint32_t nrm_group_owned_portable_(const nrm_group_ *g, uint32_t width, const uint32_t *owner, uint32_t off);
void nrm_group_queue_portable_(const nrm_group_ *g, const struct nrm_planes_ *pl, uint32_t width, int scale,
                               uint32_t owned, nrm_shade_batch_ *q);
nrm_group_kernels_ nrm_group_avx512_(void);

#endif
