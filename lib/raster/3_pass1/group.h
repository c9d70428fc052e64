/* group.h - internal: a small triangle's spans packed into groups.  On
 * small triangles most spans are of one or two pixels, and each pays a
 * record, a depth test and a queue entry of its own (3_pass1/band.c,
 * 4_pass2/defer.c).  A group holds the spans of consecutive rows of one
 * triangle, up to NRM_GROUP_LANES_ pixels, one pixel a lane, as one record
 * that pass 1 depth-tests a span at a time and pass 2 queues a vector at a
 * time (4_pass2/group_queue.h).  Each lane is computed as its span's pixel
 * is: depth z0 + dz i, Phong's lerp u a + t e with t = nrm_span_t_(i, M, h)
 * and u = 1 - t, numerators q0 + dq i, each from its span's parameters
 * (their bits the span's: the planes at the span's first pixel centre), so
 * that a frame's bytes do not depend on whether its spans were grouped
 * (tests/raster/test_frame_invariance.c: the AVX-512 path groups, the
 * others do not).  Spans of nlerp fused in the shading kernel
 * (NRM_FUSE_ALL_) only: no span-stage normals, no rsqrt flags. */
#ifndef NRM_RASTER_GROUP_H
#define NRM_RASTER_GROUP_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/simd.h"

#define NRM_GROUP_LANES_ 16
/* Groups a batch holds at most (besides its spans), under 1 MB a band. */
#define NRM_DEFER_GROUPS_ 4096

struct nrm_rtri_;
struct nrm_planes_;
/* Spans r = 0 .. spans - 1: pixels x0[r] .. x0[r] + M[r] - 1 of row
 * row[r], in lanes first[r] .. first[r] + M[r] - 1 (n in all).  The
 * kernels make each span's first pixel centre from the planes' anchor and
 * its depth there as the span path does (nrm_planes_start_()). */
typedef struct nrm_group_ {
    _Alignas(64) int32_t x0[NRM_GROUP_LANES_], row[NRM_GROUP_LANES_];
    uint8_t M[NRM_GROUP_LANES_], first[NRM_GROUP_LANES_];
    const struct nrm_rtri_ *tri;
    uint32_t id, n, spans; /* the owner id; lanes and spans in use */
    int normalize;         /* the queue's: the lerps normalized by the shading kernel */
} nrm_group_;

/* Pass 1: g's pixels in front (their depth, from its triangle's planes pl,
 * below depth[], strictly: a NaN never is) take it, and g's id in
 * owner[px - off] (px = row width + x); how many did. */
typedef size_t (*nrm_group_depth_fn_)(const nrm_group_ *g, const struct nrm_planes_ *pl, uint32_t width, float *depth,
                                      uint32_t *owner, uint32_t off);
/* The portable twin, each span by the span path's (depth_portable.c), and
 * AVX-512's (NULL where this build has none). */
size_t nrm_group_depth_portable_(const nrm_group_ *g, const struct nrm_planes_ *pl, uint32_t width, float *depth,
                                 uint32_t *owner, uint32_t off);
nrm_group_depth_fn_ nrm_group_depth_avx512_(void);

#endif
