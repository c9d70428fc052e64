/* group_avx512.h - internal: what the group kernels on AVX-512F share
 * (group_depth_avx512.c, 4_pass2/group_queue_avx512.c), included where
 * __AVX512F__ is defined: each span's first pixel centre and a plane there,
 * in doubles, as the span path makes them (nrm_planes_start_(),
 * nrm_planes_at_()). */
#ifndef NRM_RASTER_GROUP_AVX512_H
#define NRM_RASTER_GROUP_AVX512_H

#include <immintrin.h>
#include "raster/3_pass1/planes.h"

static inline __mmask16 below(uint32_t n) { return (__mmask16)((1u << n) - 1u); }

static inline __m512 lane_f(void) { return _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15); }

/* 16 lanes' floats from two halves of doubles, each rounded to nearest. */
static inline __m512 to_float(__m512d lo, __m512d hi)
{
    return _mm512_castpd_ps(_mm512_insertf64x4(_mm512_castps_pd(_mm512_castps256_ps512(_mm512_cvtpd_ps(lo))),
                                               _mm256_castps_pd(_mm512_cvtpd_ps(hi)), 1));
}

/* Each span's first pixel centre from the planes' anchor, dx and dy as two
 * halves of doubles (spans 0-7, 8-15), as nrm_planes_start_() makes them. */
static inline void span_starts(const nrm_group_ *g, const nrm_planes_ *pl, __m512d dx[2], __m512d dy[2])
{
    __m512i x0 = _mm512_load_si512(g->x0);
    __m512i yc = _mm512_add_epi32(_mm512_slli_epi32(_mm512_load_si512(g->row), 8), _mm512_set1_epi32(128));
    __m256i xh[2] = {_mm512_castsi512_si256(x0), _mm512_extracti64x4_epi64(x0, 1)};
    __m256i yh[2] = {_mm512_castsi512_si256(yc), _mm512_extracti64x4_epi64(yc, 1)};
#pragma GCC unroll 2
    for (int h = 0; h < 2; h++) {
        dx[h] = _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(_mm512_set1_pd(256.0), _mm512_cvtepi32_pd(xh[h])), _mm512_set1_pd(128.0)),
                              _mm512_set1_pd(pl->x0));
        dy[h] = _mm512_sub_pd(_mm512_cvtepi32_pd(yh[h]), _mm512_set1_pd(pl->y0));
    }
}

/* Plane k at (dx, dy), 8 lanes: c0 + c1 dx + c2 dy (nrm_planes_at_()). */
static inline __m512d plane_half(const nrm_planes_ *pl, int k, __m512d dx, __m512d dy)
{
    return _mm512_add_pd(_mm512_add_pd(_mm512_set1_pd(pl->c0[k]), _mm512_mul_pd(_mm512_set1_pd(pl->c1[k]), dx)),
                         _mm512_mul_pd(_mm512_set1_pd(pl->c2[k]), dy));
}

/* Plane k at each span's first pixel centre (span_starts()), a span a lane
 * in two halves: the upper one only where there are more than 8 spans, a
 * copy of the lower elsewhere, whose lanes hold no span. */
static inline void span_plane(const nrm_group_ *g, const nrm_planes_ *pl, int k, const __m512d dx[2], const __m512d dy[2],
                              __m512d at[2])
{
    at[0] = plane_half(pl, k, dx[0], dy[0]);
    at[1] = g->spans > 8 ? plane_half(pl, k, dx[1], dy[1]) : at[0];
}

#endif
