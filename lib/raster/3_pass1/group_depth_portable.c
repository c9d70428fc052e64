/* group_depth_portable.c - pass 1's depth test of a group (group.h) a
 * span at a time: the portable twin, each span by the span path's. */
#include "raster/3_pass1/planes.h"

size_t nrm_group_depth_portable_(const nrm_group_ *g, const nrm_planes_ *pl, uint32_t width, float *depth,
                                 uint32_t *owner, uint32_t off)
{
    size_t passed = 0, first;
    for (uint32_t r = 0; r < g->spans; r++) {
        double dx, dy;
        float z0 = (float)nrm_planes_start_(pl, g->x0[r], g->row[r], &dx, &dy);
        uint32_t px0 = (uint32_t)g->row[r] * width + (uint32_t)g->x0[r];
        passed += nrm_depth_write_portable_(z0, (float)pl->step[A_Z], g->M[r], depth + px0, owner + (px0 - off), g->id,
                                            &first);
    }
    return passed;
}
