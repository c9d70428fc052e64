/* group_depth_avx512.c - pass 1's depth test of a group (group.h) on
 * AVX-512F: every span's depth at its first pixel at once, then a span at a
 * time by masked loads and stores, each lane the portable twin's
 * operations in its order; built with -mavx512f and run only where the
 * CPU has it. */
#include "raster/3_pass1/group.h"
#if defined(__AVX512F__)
#include "raster/3_pass1/group_avx512.h"

static size_t depth_test(const nrm_group_ *g, const nrm_planes_ *pl, uint32_t width, float *depth, uint32_t *owner, uint32_t off)
{
    __m512d dx[2], dy[2], z[2];
    span_starts(g, pl, dx, dy);
    span_plane(g, pl, A_Z, dx, dy, z);
    const __m512 z0 = to_float(z[0], z[1]), dzi = _mm512_mul_ps(_mm512_set1_ps((float)pl->step[A_Z]), lane_f());
    const __m512i id = _mm512_set1_epi32((int)g->id);
    size_t passed = 0;
    for (uint32_t r = 0; r < g->spans; r++) { /* z0 + dz i, as depth_body.h's lanes */
        __mmask16 in = below(g->M[r]);
        uint32_t px0 = (uint32_t)g->row[r] * width + (uint32_t)g->x0[r];
        float *d = depth + px0;
        __m512 zr = _mm512_add_ps(_mm512_permutexvar_ps(_mm512_set1_epi32((int)r), z0), dzi);
        __mmask16 front = _mm512_mask_cmp_ps_mask(in, zr, _mm512_maskz_loadu_ps(in, d), _CMP_LT_OQ);
        _mm512_mask_storeu_ps(d, front, zr);
        _mm512_mask_storeu_epi32(owner + (px0 - off), front, id);
        passed += (size_t)__builtin_popcount(front);
    }
    _mm256_zeroupper();
    return passed;
}

nrm_group_depth_fn_ nrm_group_depth_avx512_(void) { return depth_test; }
#else
nrm_group_depth_fn_ nrm_group_depth_avx512_(void) { return NULL; }
#endif
