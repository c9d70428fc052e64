/* planes_avx512.c - nrm_planes_avx512_(), pass 2's kernels on AVX-512F
 * (planes.h): a triangle's planes and a fused span's attributes as vectors
 * of eight doubles, kept in registers from the vertices to whole-vector
 * stores (which the span kernel's loads then meet), the portable twin's
 * operations in its order (c0 + c1 dx + c2 dy, then + step i for the ends
 * at pixels 0 and M - 1, each rounded to float as the twin rounds it);
 * built with -mavx512f and run only where the CPU has it. */
#include "raster/3_pass1/planes.h"
#if defined(__AVX512F__)
#include <immintrin.h>

static void span(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q)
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
    q->h = nrm_planes_h_(M);
}

static void make(const nrm_rtri_ *t, int persp, nrm_planes_ *pl)
{
    const nrm_rvert_ *v = t->v;
    __m512d a[3];
    for (int i = 0; i < 3; i++) { /* A_PX .. A_Z, the last first */
        double w = persp ? v[i].inv_w : 1.0;
        a[i] = _mm512_set_pd(v[i].z, v[i].n.z * w, v[i].n.y * w, v[i].n.x * w, w, v[i].p.z * w, v[i].p.y * w, v[i].p.x * w);
    }
    pl->x0 = v[0].fx;
    pl->y0 = v[0].fy;
    __m512d dx1 = _mm512_set1_pd(v[1].fx - v[0].fx), dy1 = _mm512_set1_pd(v[1].fy - v[0].fy);
    __m512d dx2 = _mm512_set1_pd(v[2].fx - v[0].fx), dy2 = _mm512_set1_pd(v[2].fy - v[0].fy);
    __m512d inv = _mm512_set1_pd(t->inv_area2), d1 = _mm512_sub_pd(a[1], a[0]), d2 = _mm512_sub_pd(a[2], a[0]);
    __m512d c1 = _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(d1, dy2), _mm512_mul_pd(d2, dy1)), inv);
    __m512d c2 = _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(dx1, d2), _mm512_mul_pd(dx2, d1)), inv);
    _mm512_storeu_pd(pl->c0, a[0]);
    _mm512_storeu_pd(pl->c1, c1);
    _mm512_storeu_pd(pl->c2, c2);
    _mm512_storeu_pd(pl->step, _mm512_mul_pd(_mm512_set1_pd(256.0), c1));
}

nrm_planes_kernels_ nrm_planes_avx512_(void) { return (nrm_planes_kernels_){make, span}; }
#else
nrm_planes_kernels_ nrm_planes_avx512_(void) { return (nrm_planes_kernels_){NULL, NULL}; }
#endif
