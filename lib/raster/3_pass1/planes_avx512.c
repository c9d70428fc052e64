/* planes_avx512.c - nrm_planes_span_avx512_() (planes.h): a fused span's
 * attributes as one vector of eight doubles, the portable twin's
 * operations in its order (c0 + c1 dx + c2 dy, then + step i for the
 * ends at pixels 0 and M - 1, each rounded to float as the twin rounds it); built with
 * -mavx512f and run only where the CPU has it. */
#include "raster/3_pass1/planes.h"
#if defined(__AVX512F__)
#include <immintrin.h>

int nrm_planes_span_avx512_(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q)
{
    size_t M = q->M;
    __m512d at = _mm512_add_pd(_mm512_add_pd(_mm512_loadu_pd(pl->c0), _mm512_mul_pd(_mm512_loadu_pd(pl->c1), _mm512_set1_pd(dx))),
                               _mm512_mul_pd(_mm512_loadu_pd(pl->c2), _mm512_set1_pd(dy)));
    __m512d step = _mm512_loadu_pd(pl->step);
    /* the ends at pixels 0 and M - 1 as nrm_planes_vec_() takes them, at + step i (-0 + 0 is +0) */
    __m512d first = _mm512_add_pd(at, _mm512_mul_pd(step, _mm512_setzero_pd()));
    __m512d last = M > 1 ? _mm512_add_pd(at, _mm512_mul_pd(step, _mm512_set1_pd((double)(M - 1)))) : first;
    _mm_storeu_ps(q->q0, _mm256_castps256_ps128(_mm512_cvtpd_ps(at))); /* P/w, 1/w: A_PX .. A_W */
    _mm_storeu_ps(q->dq, _mm256_castps256_ps128(_mm512_cvtpd_ps(step)));
    /* N/w (A_NX .. A_NZ, and z) at each end, each store's fourth lane overwritten by the next */
    _mm_storeu_ps(q->a, _mm256_extractf128_ps(_mm512_cvtpd_ps(first), 1));
    _mm_storeu_ps(q->e, _mm256_extractf128_ps(_mm512_cvtpd_ps(last), 1));
    q->h = 1.0f / (float)(M > 1 ? M - 1 : 1);
    return 1;
}
#else
int nrm_planes_span_avx512_(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q)
{
    (void)pl; (void)dx; (void)dy; (void)q;
    return 0;
}
#endif
