/* planes.h - internal: a triangle's attribute planes, and a span's
 * attributes from them, which pass 1 (3_pass1/band.c) and pass 2
 * (4_pass2/defer.c) both evaluate, with the same operations. */
#ifndef NRM_RASTER_PLANES_H
#define NRM_RASTER_PLANES_H

#include <math.h>
#include "raster/raster_internal.h"

/* The attributes a row needs, as planes over the window in 1/256-pixel
 * units anchored at vertex 0: value = c0[k] + c1[k] (x - x0) + c2[k] (y - y0).
 * N/w, 1/w and P/w under perspective (GL's smooth interpolation: linear in
 * the window), N, 1 and P without; z always.  In double, over the
 * vertices' positions before the snap, as llvmpipe's setup (make_tri).
 * Structure of arrays, so that the compiler's vectorizer takes the loops
 * over k (the same operations on each element: the same bits).  In the
 * order the queue reads them (nrm_planes_queue_span_: P/w and 1/w, then
 * N/w), so that the vectorizer's pairs of loads from at[] meet its pairs of
 * stores: a load across two stores waits for both to reach the cache. */
enum { A_PX, A_PY, A_PZ, A_W, A_NX, A_NY, A_NZ, A_Z, A_COUNT };
_Static_assert(A_PX == 0 && A_W == 3 && A_NX == 4 && A_NZ == 6 && A_COUNT == 8,
               "the SIMD span kernels take P/w and 1/w as the first four attributes, N/w as the next three");
typedef struct nrm_planes_ {
    double x0, y0;
    double c0[A_COUNT], c1[A_COUNT], c2[A_COUNT];
    double step[A_COUNT]; /* each attribute's step a pixel, 256 c1[k] */
    /* the vertices' N/w are finite: so is every span's end (a convex
     * combination); set by nrm_planes_make_depth_() alone */
    int finite_normals;
} nrm_planes_;

/* Triangle t's planes (persp: perspective-correct). */
void nrm_planes_make_(const nrm_rtri_ *t, int persp, nrm_planes_ *pl);
/* Only its anchor, its depth's plane and finite_normals, with the same bits:
 * what pass 1 needs of a span it defers to pass 2 with its triangle
 * (nrm_span_rec_.tri), which makes the rest only for a triangle one of
 * whose spans still owns a pixel. */
void nrm_planes_make_depth_(const nrm_rtri_ *t, int persp, nrm_planes_ *pl);

/* Every attribute at (dx, dy) from the planes' anchor: a span's first pixel centre. */
static inline void nrm_planes_at_(const nrm_planes_ *pl, double dx, double dy, double at[A_COUNT])
{
    for (int k = 0; k < A_COUNT; k++)
        at[k] = pl->c0[k] + pl->c1[k] * dx + pl->c2[k] * dy;
}

/* A span's first pixel centre (pixel x0 of row `row`) from the planes'
 * anchor, (dx, dy), and its depth there: the span path's and a group's
 * (3_pass1/group.h), with the same bits. */
static inline double nrm_planes_start_(const nrm_planes_ *pl, int64_t x0, int64_t row, double *dx, double *dy)
{
    *dx = 256.0 * (double)x0 + 128 - pl->x0;
    *dy = (double)(256 * row + 128) - pl->y0;
    return pl->c0[A_Z] + pl->c1[A_Z] * *dx + pl->c2[A_Z] * *dy;
}

/* An attribute triple k .. k+2 at pixel i of a span whose first pixel has at[], as float. */
static inline nrm_vec3 nrm_planes_vec_(const double *at, const double *step, int k, size_t i)
{
    double f = (double)i;
    return nrm_v3((float)(at[k] + step[k] * f), (float)(at[k + 1] + step[k + 1] * f), (float)(at[k + 2] + step[k + 2] * f));
}

/* The lerp's h = 1/(M - 1) for an M-pixel span (1 for M = 1, where it is unused: nrm_span_t_). */
static inline float nrm_planes_h_(size_t M) { return 1.0f / (float)(M > 1 ? M - 1 : 1); }

/* The queue's numerators for a span whose first pixel has at[] (P/w and 1/w
 * and their steps) and, with ends, nlerp's lerp ends and h = 1/(M - 1). */
static inline void nrm_planes_queue_span_(nrm_queue_span_ *q, const double *at, const double *step,
                                          const nrm_vec3 *ends)
{
    size_t M = q->M;
    q->q0[0] = (float)at[A_PX]; q->q0[1] = (float)at[A_PY]; q->q0[2] = (float)at[A_PZ]; q->q0[3] = (float)at[A_W];
    q->dq[0] = (float)step[A_PX]; q->dq[1] = (float)step[A_PY]; q->dq[2] = (float)step[A_PZ]; q->dq[3] = (float)step[A_W];
    if (ends) {
        nrm_vec3 a = ends[0], e = M > 1 ? ends[1] : a;
        q->a[0] = a.x; q->a[1] = a.y; q->a[2] = a.z;
        q->e[0] = e.x; q->e[1] = e.y; q->e[2] = e.z;
        q->h = nrm_planes_h_(M);
    }
}

/* A span's endpoint normals at its first and last pixel centres: N/w under
 * perspective (see nrm/raster.h). */
static inline void nrm_planes_ends_(const double *at, const double *step, size_t M, nrm_vec3 ends[2])
{
    ends[0] = nrm_planes_vec_(at, step, A_NX, 0);
    ends[1] = nrm_planes_vec_(at, step, A_NX, M - 1);
}

/* A fused span's ends as the kernel takes them (nrm_band_.scale_fused_ends):
 * N/w as they come for classical, which normalizes each pixel whatever its
 * length; near unit length for the others, as the span stage scales them
 * (nrm_raster_span_scale_). */
static inline void nrm_planes_fused_scale_(const nrm_band_ *b, nrm_vec3 ends[2])
{
    if (b->scale_fused_ends)
        nrm_raster_span_scale_(&ends[0], &ends[1], sqrtf(nrm_v3_dot(ends[0], ends[0])), sqrtf(nrm_v3_dot(ends[1], ends[1])));
}

/* Pass 2's kernels on path p (nrm_planes_kernels_): make, nrm_planes_make_();
 * span, a fused span's queue entry, q's numerators (P/w, 1/w and their
 * steps), its lerp ends and h, from the planes at (dx, dy), its first pixel
 * centre, for q->M pixels (nrm_planes_span_portable_()).  The portable
 * twins, and AVX2 and AVX-512, which take the attributes in vectors of
 * doubles with the same operations: every path gives the twins' bits
 * (tests/raster/test_queue.c).  The SIMD make stores the planes in the span
 * kernel's vectors, which the twin's narrower stores would make its loads
 * wait for.  The twins where the CPU lacks p, p has none, or this build has
 * none for it. */
nrm_planes_kernels_ nrm_planes_kernels_on_(nrm_simd p);
/* nrm_planes_at_(), nrm_planes_ends_() and nrm_planes_queue_span_() with the ends. */
void nrm_planes_span_portable_(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q);
/* Each SIMD path's kernels: NULLs where this build has no code for it. */
nrm_planes_kernels_ nrm_planes_avx2_(void);
nrm_planes_kernels_ nrm_planes_avx512_(void);

#endif
