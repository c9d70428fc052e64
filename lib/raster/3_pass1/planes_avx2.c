/* planes_avx2.c - nrm_planes_avx2_(), pass 2's kernels on AVX2
 * (planes.h): a triangle's planes and a fused span's attributes as two
 * vectors of four doubles (P/w and 1/w; N/w and z), kept in registers from
 * the vertices to whole-vector stores, the portable twin's operations in
 * its order; built with -mavx2 (no FMA: the twin's roundings) and run only
 * where the CPU has it. */
#include "raster/3_pass1/planes.h"
#if defined(__AVX2__)
#include <immintrin.h>

/* Attributes k .. k + 3 at (dx, dy). */
static inline __m256d at4(const nrm_planes_ *pl, int k, __m256d dx, __m256d dy)
{
    return _mm256_add_pd(_mm256_add_pd(_mm256_loadu_pd(pl->c0 + k), _mm256_mul_pd(_mm256_loadu_pd(pl->c1 + k), dx)),
                         _mm256_mul_pd(_mm256_loadu_pd(pl->c2 + k), dy));
}

static void span(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q)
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
    q->h = nrm_planes_h_(M);
    _mm256_zeroupper();
}

static void make(const nrm_rtri_ *t, int persp, nrm_planes_ *pl)
{
    const nrm_rvert_ *v = t->v;
    __m256d a[2][3]; /* A_PX .. A_W, then A_NX .. A_Z, the last first */
    for (int i = 0; i < 3; i++) {
        double w = persp ? v[i].inv_w : 1.0;
        a[0][i] = _mm256_set_pd(w, v[i].p.z * w, v[i].p.y * w, v[i].p.x * w);
        a[1][i] = _mm256_set_pd(v[i].z, v[i].n.z * w, v[i].n.y * w, v[i].n.x * w);
    }
    pl->x0 = v[0].fx;
    pl->y0 = v[0].fy;
    __m256d dx1 = _mm256_set1_pd(v[1].fx - v[0].fx), dy1 = _mm256_set1_pd(v[1].fy - v[0].fy);
    __m256d dx2 = _mm256_set1_pd(v[2].fx - v[0].fx), dy2 = _mm256_set1_pd(v[2].fy - v[0].fy);
    __m256d inv = _mm256_set1_pd(t->inv_area2);
    for (int h = 0; h < 2; h++) {
        __m256d d1 = _mm256_sub_pd(a[h][1], a[h][0]), d2 = _mm256_sub_pd(a[h][2], a[h][0]);
        __m256d c1 = _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(d1, dy2), _mm256_mul_pd(d2, dy1)), inv);
        __m256d c2 = _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(dx1, d2), _mm256_mul_pd(dx2, d1)), inv);
        _mm256_storeu_pd(pl->c0 + 4 * h, a[h][0]);
        _mm256_storeu_pd(pl->c1 + 4 * h, c1);
        _mm256_storeu_pd(pl->c2 + 4 * h, c2);
        _mm256_storeu_pd(pl->step + 4 * h, _mm256_mul_pd(_mm256_set1_pd(256.0), c1));
    }
    _mm256_zeroupper();
}

nrm_planes_kernels_ nrm_planes_avx2_(void) { return (nrm_planes_kernels_){make, span}; }
#else
nrm_planes_kernels_ nrm_planes_avx2_(void) { return (nrm_planes_kernels_){NULL, NULL}; }
#endif
