/* pixel_floor_avx512.c - the floor on AVX-512F, 16 lanes
 * (pixel_floor_body.h); run only where the CPU has it. */
#include "bench/pixel_floor.h"
#if defined(__AVX512F__)
#include <immintrin.h>
typedef __m512 vf;
typedef __m512i vi;
typedef __mmask16 vm;
#define V_W 16
#define X86_PS _mm512_
#define X86_SI si512
#define X86_RCP(a) _mm512_rcp14_ps(a)
#define X86_RSQRT(a) _mm512_rsqrt14_ps(a)
#define X86_STORE_QUARTERS(o, x, pick)                                                                   \
    (_mm_storeu_si128((__m128i *)(o), _mm_shuffle_epi8(_mm512_castsi512_si128(x), pick)),                 \
     _mm_storeu_si128((__m128i *)((o) + 12), _mm_shuffle_epi8(_mm512_extracti32x4_epi32(x, 1), pick)),    \
     _mm_storeu_si128((__m128i *)((o) + 24), _mm_shuffle_epi8(_mm512_extracti32x4_epi32(x, 2), pick)),    \
     _mm_storeu_si128((__m128i *)((o) + 36), _mm_shuffle_epi8(_mm512_extracti32x4_epi32(x, 3), pick)))
#include "bench/pixel_floor_x86.h"
#define F_FLOOR(a) _mm512_roundscale_ps(a, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)
#define F_GT(a, b) _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ)
#define F_LT(a, b) _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ)
#define F_SEL(m, a, b) _mm512_mask_blend_ps(m, b, a)
#define M_AND(a, b) ((vm)((a) & (b)))
#define M_ANY(m) ((m) != 0)
#define I_LOAD(p) _mm512_loadu_si512(p)
#define I_STORE(p, a) _mm512_storeu_si512(p, a)
#define I_SEL(m, a, b) _mm512_mask_blend_epi32(m, b, a)
#define F_TABLE16(t, i) _mm512_permutexvar_ps(i, _mm512_loadu_ps(t))
#define F_GATHER(t, i) _mm512_i32gather_ps(i, t, 4)
#define FLOOR_ENTRY int pixel_floor_avx512(const floor_params *p, const floor_pixels *in, uint8_t *rgb)
#define LEVELS_ENTRY int pixel_floor_levels_avx512(const floor_params *p, const float *v, int32_t *out, size_t n)
#define FLOOR_RETURN return 1
#include "bench/pixel_floor_body.h"
#else
int pixel_floor_avx512(const floor_params *p, const floor_pixels *in, uint8_t *rgb) { (void)p; (void)in; (void)rgb; return 0; }
int pixel_floor_levels_avx512(const floor_params *p, const float *v, int32_t *out, size_t n)
{
    (void)p; (void)v; (void)out; (void)n;
    return 0;
}
#endif
