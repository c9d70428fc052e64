/* planes_avx2.c - nrm_planes_span_avx2_() (planes.h): a fused span's
 * attributes as two vectors of four doubles (P/w and 1/w; N/w and z), the
 * portable twin's operations in its order; built with -mavx2 (no FMA: the
 * twin's roundings) and run only where the CPU has it. */
#include "raster/3_pass1/planes.h"
#if defined(__AVX2__)
#include <immintrin.h>

/* Attributes k .. k + 3 at (dx, dy). */
static inline __m256d at4(const nrm_planes_ *pl, int k, __m256d dx, __m256d dy)
{
    return _mm256_add_pd(_mm256_add_pd(_mm256_loadu_pd(pl->c0 + k), _mm256_mul_pd(_mm256_loadu_pd(pl->c1 + k), dx)),
                         _mm256_mul_pd(_mm256_loadu_pd(pl->c2 + k), dy));
}

int nrm_planes_span_avx2_(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q)
{
    size_t M = q->M;
    __m256d vx = _mm256_set1_pd(dx), vy = _mm256_set1_pd(dy);
    __m256d p = at4(pl, A_PX, vx, vy), n = at4(pl, A_NX, vx, vy); /* A_PX .. A_W, A_NX .. A_Z */
    /* the ends at pixels 0 and M - 1 as nrm_planes_vec_() takes them, n + step i (-0 + 0 is +0) */
    __m256d sn = _mm256_loadu_pd(pl->step + A_NX), first = _mm256_add_pd(n, _mm256_mul_pd(sn, _mm256_setzero_pd()));
    __m256d last = M > 1 ? _mm256_add_pd(n, _mm256_mul_pd(sn, _mm256_set1_pd((double)(M - 1)))) : first;
    _mm_storeu_ps(q->q0, _mm256_cvtpd_ps(p));
    _mm_storeu_ps(q->dq, _mm256_cvtpd_ps(_mm256_loadu_pd(pl->step + A_PX)));
    /* N/w (and z) at each end, each store's fourth lane overwritten by the next */
    _mm_storeu_ps(q->a, _mm256_cvtpd_ps(first));
    _mm_storeu_ps(q->e, _mm256_cvtpd_ps(last));
    q->h = 1.0f / (float)(M > 1 ? M - 1 : 1);
    _mm256_zeroupper();
    return 1;
}
#else
int nrm_planes_span_avx2_(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q)
{
    (void)pl; (void)dx; (void)dy; (void)q;
    return 0;
}
#endif
