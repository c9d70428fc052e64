/* pixel_floor_avx2.c - the floor on AVX2 and FMA, 8 lanes
 * (pixel_floor_body.h); run only where the CPU has both. */
#include "bench/pixel_floor.h"
#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
typedef __m256 vf;
typedef __m256i vi;
typedef __m256 vm;
#define V_W 8
#define X86_PS _mm256_
#define X86_SI si256
#define X86_RCP(a) _mm256_rcp_ps(a)
#define X86_RSQRT(a) _mm256_rsqrt_ps(a)
#define X86_STORE_QUARTERS(o, x, pick)                                                                   \
    (_mm_storeu_si128((__m128i *)(o), _mm_shuffle_epi8(_mm256_castsi256_si128(x), pick)),                 \
     _mm_storeu_si128((__m128i *)((o) + 12), _mm_shuffle_epi8(_mm256_extracti128_si256(x, 1), pick)))
#include "bench/pixel_floor_x86.h"
#define F_FLOOR(a) _mm256_floor_ps(a)
#define F_GT(a, b) _mm256_cmp_ps(a, b, _CMP_GT_OQ)
#define F_LT(a, b) _mm256_cmp_ps(a, b, _CMP_LT_OQ)
#define F_SEL(m, a, b) _mm256_blendv_ps(b, a, m)
#define M_AND(a, b) _mm256_and_ps(a, b)
#define M_ANY(m) (_mm256_movemask_ps(m) != 0)
#define I_LOAD(p) _mm256_loadu_si256((const __m256i *)(p))
#define I_STORE(p, a) _mm256_storeu_si256((__m256i *)(p), a)
#define I_SEL(m, a, b) _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(b), _mm256_castsi256_ps(a), m))
/* 16 floats by an index in 0 .. 15: each half by a permute, then the half the index names */
static inline vf table16(const float *t, vi i)
{
    vf lo = _mm256_permutevar8x32_ps(_mm256_loadu_ps(t), i), hi = _mm256_permutevar8x32_ps(_mm256_loadu_ps(t + 8), i);
    return _mm256_blendv_ps(lo, hi, _mm256_castsi256_ps(_mm256_cmpgt_epi32(i, _mm256_set1_epi32(7))));
}
#define F_TABLE16(t, i) table16(t, i)
#define F_GATHER(t, i) _mm256_i32gather_ps(t, i, 4)
#define FLOOR_ENTRY int pixel_floor_avx2(const floor_params *p, const floor_pixels *in, uint8_t *rgb)
#define LEVELS_ENTRY int pixel_floor_levels_avx2(const floor_params *p, const float *v, int32_t *out, size_t n)
#define FLOOR_RETURN return 1
#include "bench/pixel_floor_body.h"
#else
int pixel_floor_avx2(const floor_params *p, const floor_pixels *in, uint8_t *rgb) { (void)p; (void)in; (void)rgb; return 0; }
int pixel_floor_levels_avx2(const floor_params *p, const float *v, int32_t *out, size_t n)
{
    (void)p; (void)v; (void)out; (void)n;
    return 0;
}
#endif
