/* group_queue_avx512.c - pass 2 for a group (group_queue.h) on AVX-512F:
 * the owners a span at a time, by masked loads; the queue a group at a
 * time, each span's parameters made a span a lane from its first pixel
 * centre (the planes in double, as the planes' span kernel makes them),
 * each lane given its span's, then the lerp and the numerators in float as
 * the queue's kernel makes them: every value the portable twin's
 * operations in its order (group_queue_portable.c).  Built with -mavx512f
 * and run only where the CPU has it. */
#include "raster/4_pass2/group_queue.h"
#if defined(__AVX512F__)
#include "raster/3_pass1/group_avx512.h"

static uint32_t owned(const nrm_group_ *g, uint32_t width, const uint32_t *owner, uint32_t off)
{
    const __m512i id = _mm512_set1_epi32((int)g->id);
    uint32_t bits = 0;
    for (uint32_t r = 0; r < g->spans; r++) {
        __mmask16 in = below(g->M[r]);
        __m512i o = _mm512_maskz_loadu_epi32(in, owner + ((uint32_t)g->row[r] * width + (uint32_t)g->x0[r] - off));
        bits |= (uint32_t)_mm512_mask_cmpeq_epi32_mask(in, o, id) << g->first[r];
    }
    _mm256_zeroupper();
    return bits;
}

static void queue(const nrm_group_ *g, const nrm_planes_ *pl, uint32_t width, int scale, uint32_t owned,
                  nrm_shade_batch_ *q)
{
    const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15), one = _mm512_set1_epi32(1);
    const __m512 onef = _mm512_set1_ps(1.0f);
    /* each lane's span: how many spans after the first start at or before it */
    __m512i span = _mm512_setzero_si512();
    for (uint32_t r = 1; r < g->spans; r++)
        span = _mm512_mask_add_epi32(span, _mm512_cmpge_epi32_mask(lane, _mm512_set1_epi32(g->first[r])), span, one);
    __m512i first = _mm512_permutexvar_epi32(span, _mm512_cvtepu8_epi32(_mm_loadu_si128((const __m128i *)(const void *)g->first)));
    __m512i sM = _mm512_cvtepu8_epi32(_mm_loadu_si128((const __m128i *)(const void *)g->M)), slast = _mm512_sub_epi32(sM, one);
    __m512i iv = _mm512_sub_epi32(lane, first), last = _mm512_permutexvar_epi32(span, slast); /* each span's M - 1, each lane's */
    __m512i px0 = _mm512_add_epi32(_mm512_mullo_epi32(_mm512_load_si512(g->row), _mm512_set1_epi32((int)width)),
                                   _mm512_load_si512(g->x0));
    __m512i px = _mm512_add_epi32(_mm512_permutexvar_epi32(span, px0), iv);
    /* each span's P/w and 1/w at its first pixel centre, rounded as they are, and N/w at its pixels 0 and
     * M - 1 as at + step i (nrm_planes_at_(), nrm_planes_vec_()), e = a for M = 1, its ends scaled where
     * `scale`: a span a lane, the upper half of the doubles only where there are more than 8 spans */
    __m512d sdx[2], sdy[2];
    span_starts(g, pl, sdx, sdy);
    __m512d f[2] = {_mm512_cvtepi32_pd(_mm512_castsi512_si256(slast)), _mm512_cvtepi32_pd(_mm512_extracti64x4_epi64(slast, 1))};
    __mmask16 longer = _mm512_cmpgt_epi32_mask(sM, one);
    __m512 qv[4], a[3], e[3];
#pragma GCC unroll 8 /* every vector in a register, none on the stack */
    for (int k = 0; k < A_NZ + 1; k++) {
        __m512d at[2];
        span_plane(g, pl, k, sdx, sdy, at);
        if (k < A_NX) {
            qv[k] = to_float(at[0], at[1]);
            continue;
        }
        __m512d st = _mm512_set1_pd(pl->step[k]), zero = _mm512_setzero_pd();
        a[k - A_NX] = to_float(_mm512_add_pd(at[0], _mm512_mul_pd(st, zero)), _mm512_add_pd(at[1], _mm512_mul_pd(st, zero)));
        e[k - A_NX] = _mm512_mask_blend_ps(longer, a[k - A_NX],
                                           to_float(_mm512_add_pd(at[0], _mm512_mul_pd(st, f[0])),
                                                    _mm512_add_pd(at[1], _mm512_mul_pd(st, f[1]))));
    }
    if (scale) { /* nrm_raster_span_scale_() with |a| and |e| by sqrtf */
        __m512 la = _mm512_sqrt_ps(_mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(a[0], a[0]), _mm512_mul_ps(a[1], a[1])), _mm512_mul_ps(a[2], a[2])));
        __m512 lb = _mm512_sqrt_ps(_mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(e[0], e[0]), _mm512_mul_ps(e[1], e[1])), _mm512_mul_ps(e[2], e[2])));
        __m512 sum = _mm512_add_ps(la, lb);
        __mmask16 pos = _mm512_cmp_ps_mask(sum, _mm512_setzero_ps(), _CMP_GT_OQ);
        __m512 kf = _mm512_div_ps(_mm512_set1_ps(2.0f), sum);
#pragma GCC unroll 3
        for (int j = 0; j < 3; j++) {
            a[j] = _mm512_mask_mul_ps(a[j], pos, a[j], kf);
            e[j] = _mm512_mask_mul_ps(e[j], pos, e[j], kf);
        }
    }
    /* then each lane its span's */
#pragma GCC unroll 4
    for (int j = 0; j < 4; j++)
        qv[j] = _mm512_permutexvar_ps(span, qv[j]);
#pragma GCC unroll 3
    for (int j = 0; j < 3; j++) {
        a[j] = _mm512_permutexvar_ps(span, a[j]);
        e[j] = _mm512_permutexvar_ps(span, e[j]);
    }
    /* the lerp's t = 1 at the last pixel, i h before (nrm_span_t_), h = 1 / (M - 1) (1 for M = 1: nrm_planes_h_()) */
    __m512 fi = _mm512_cvtepi32_ps(iv), hv = _mm512_div_ps(onef, _mm512_cvtepi32_ps(_mm512_max_epi32(last, one)));
    __m512 t = _mm512_mask_blend_ps(_mm512_cmpeq_epi32_mask(iv, last), _mm512_mul_ps(fi, hv), onef), u = _mm512_sub_ps(onef, t);
    __mmask16 c = (__mmask16)owned;
    size_t k = q->n;
    float *nq[3] = {q->nx + k, q->ny + k, q->nz + k}, *qq[4] = {q->qx + k, q->qy + k, q->qz + k, q->qw + k};
    _mm512_storeu_si512(q->px + k, _mm512_maskz_compress_epi32(c, px));
#pragma GCC unroll 3
    for (int j = 0; j < 3; j++)
        _mm512_storeu_ps(nq[j], _mm512_maskz_compress_ps(c, _mm512_add_ps(_mm512_mul_ps(u, a[j]), _mm512_mul_ps(t, e[j]))));
#pragma GCC unroll 4
    for (int j = 0; j < 4; j++) {
        __m512 v = _mm512_add_ps(qv[j], _mm512_mul_ps(_mm512_set1_ps((float)pl->step[j]), fi));
        _mm512_storeu_ps(qq[j], _mm512_maskz_compress_ps(c, v));
    }
    q->n = k + (size_t)__builtin_popcount(owned);
    _mm256_zeroupper();
}

nrm_group_kernels_ nrm_group_avx512_(void) { return (nrm_group_kernels_){nrm_group_depth_avx512_(), owned, queue}; }
#else
nrm_group_kernels_ nrm_group_avx512_(void) { return (nrm_group_kernels_){NULL, NULL, NULL}; }
#endif
