/* span_nlerp.c - Phong's model: lerp the endpoints, normalize each pixel.
 * The lerp is (1-t)a + t b, exact at both ends; normalization runs on path p
 * as a batch.  (The classical and rsqrt SIMD paths fuse the two: normalize_simd_body.h.) */
#include "nrm/simd.h"
#include "span/span_internal.h"

void nrm_span_nlerp_(nrm_simd p, nrm_normalizer norm, nrm_vec3 a, nrm_vec3 b, size_t M, float *x, float *y, float *z)
{
    nrm_lerp_range_(a, b, M, 0, x, y, z);
    nrm_normalize_soa_on(p, norm, x, y, z, M);
}
