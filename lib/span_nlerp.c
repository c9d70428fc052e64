/* span_nlerp.c - Phong's model: lerp the endpoints, normalize each pixel.
 * The lerp is (1-t)a + t b, exact at both ends; normalization runs on path p
 * as a batch.  (The classical and rsqrt SIMD paths fuse the two: normalize_simd_body.h.) */
#include "nrm/simd.h"
#include "span_internal.h"

void nrm_span_nlerp_(nrm_simd p, nrm_normalizer norm, nrm_vec3 a, nrm_vec3 b, size_t M, float *x, float *y, float *z)
{
    float h = 1.0f / (float)(M - 1);
    for (size_t i = 0; i < M; i++) {
        float t = nrm_span_t_(i, M, h), u = 1.0f - t;
        x[i] = u * a.x + t * b.x;
        y[i] = u * a.y + t * b.y;
        z[i] = u * a.z + t * b.z;
    }
    nrm_normalize_soa_on(p, norm, x, y, z, M);
}
