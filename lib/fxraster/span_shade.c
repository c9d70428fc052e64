/* span_shade.c - a span's colours from its kernel's normals (nrm_fx_span)
 * by the shader (fxraster_shade.c), where nrm_fxr_span_shade_() does not
 * shade it in dot-product space (shade_dots.c). */
#include "fixed/fixed_internal.h"
#include "fxraster/fxraster_span.h"

nrm_status nrm_fxr_span_kernel_(const nrm_fxr_shader_ *sh, nrm_format f, nrm_method *m, const nrm_fx3 *A,
                                const nrm_fx3 *B, nrm_fxr_span_ *px, const nrm_fxr_zdda_ *z, int32_t M,
                                uint32_t *shaded)
{
    nrm_status r = nrm_fx_span_checked_(f, *m, *A, *B, (size_t)M, px->X, px->Y, px->Z);
    if (r == NRM_E_ARG) { /* a zero endpoint: Phong's value, as the float rasterizer */
        *m = (nrm_method){NRM_SPAN_NLERP, NRM_CLASSICAL};
        r = nrm_fx_span_checked_(f, *m, *A, *B, (size_t)M, px->X, px->Y, px->Z);
    }
    if (r != NRM_OK)
        return r;
    /* nlerp by the exact normalizer or newton's steps: components within 2^F (1 + 2^-13), below 1.125 */
    px->bounded = m->span == NRM_SPAN_NLERP && (m->norm == NRM_CLASSICAL || m->norm == NRM_ROBUST ||
                                                m->norm == NRM_NEWTON || m->norm == NRM_NEWTON2 || m->norm == NRM_NEWTON3);
    *shaded = nrm_fxr_shade_span_(sh, px, z, M);
    return NRM_OK;
}
