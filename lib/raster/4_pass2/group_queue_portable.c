/* group_queue_portable.c - pass 2 for a group (group_queue.h) a span at a
 * time: the portable twins, each span through the span path's own
 * (nrm_planes_span_portable_(), nrm_raster_span_scale_() and
 * nrm_queue_portable_()); and the path's kernels. */
#include <math.h>
#include "raster/3_pass1/planes.h"

uint32_t nrm_group_owned_portable_(const nrm_group_ *g, uint32_t width, const uint32_t *owner, uint32_t off)
{
    uint32_t bits = 0;
    for (uint32_t r = 0; r < g->spans; r++) {
        const uint32_t *o = owner + ((uint32_t)g->row[r] * width + (uint32_t)g->x0[r] - off);
        for (uint32_t i = 0; i < g->M[r]; i++)
            bits |= (uint32_t)(o[i] == g->id) << (g->first[r] + i);
    }
    return bits;
}

void nrm_group_queue_portable_(const nrm_group_ *g, const nrm_planes_ *pl, uint32_t width, int scale, uint32_t owned,
                               nrm_shade_batch_ *q)
{
    for (uint32_t r = 0; r < g->spans; r++) {
        uint32_t lanes = owned >> g->first[r] & ((1u << g->M[r]) - 1u), mark[NRM_GROUP_LANES_];
        if (!lanes)
            continue;
        for (uint32_t i = 0; i < g->M[r]; i++)
            mark[i] = lanes >> i & 1u;
        double dx, dy;
        nrm_planes_start_(pl, g->x0[r], g->row[r], &dx, &dy);
        nrm_queue_span_ s = {.M = g->M[r], .owner = mark, .id = 1, .px0 = (uint32_t)g->row[r] * width + (uint32_t)g->x0[r]};
        nrm_planes_span_portable_(pl, dx, dy, &s);
        if (scale) {
            nrm_vec3 a = nrm_v3(s.a[0], s.a[1], s.a[2]), e = nrm_v3(s.e[0], s.e[1], s.e[2]);
            nrm_raster_span_scale_(&a, &e, sqrtf(nrm_v3_dot(a, a)), sqrtf(nrm_v3_dot(e, e)));
            s.a[0] = a.x; s.a[1] = a.y; s.a[2] = a.z;
            s.e[0] = e.x; s.e[1] = e.y; s.e[2] = e.z;
        }
        nrm_queue_portable_(&s, 0, s.M, q);
    }
}

nrm_group_kernels_ nrm_group_kernels_on_(nrm_simd p)
{
    nrm_group_kernels_ k = {NULL, NULL, NULL};
    if (p == NRM_SIMD_AVX512 && nrm_simd_supported(p))
        k = nrm_group_avx512_();
    return k.depth && k.owned && k.queue ? k : (nrm_group_kernels_){NULL, NULL, NULL};
}
