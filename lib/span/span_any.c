/* span_any.c - nrm_span_any(): a span in any format, outputs as float. */
#include "nrm/fixed_convert.h"
#include "nrm/kernel.h"

nrm_status nrm_span_any(nrm_kernel k, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z,
                        int32_t *scratch)
{
    if (k.format == NRM_FORMAT_F32)
        return nrm_span(k.method, na, nb, M, x, y, z);
    if (!scratch || !x || !y || !z)
        return NRM_E_ARG;
    int32_t *rx = scratch, *ry = scratch + M, *rz = scratch + 2 * M;
    nrm_status st = nrm_fx_span(k.format, k.method, nrm_fx_from_vec3(k.format, na), nrm_fx_from_vec3(k.format, nb), M,
                                rx, ry, rz);
    for (size_t i = 0; i < M && st == NRM_OK; i++) {
        nrm_vec3 v = nrm_fx_to_vec3(k.format, (nrm_fx3){rx[i], ry[i], rz[i]});
        x[i] = v.x; y[i] = v.y; z[i] = v.z;
    }
    return st;
}
