/* pixel_floor_x86.h - the floor's vocabulary (pixel_floor_body.h) that AVX2
 * and AVX-512 spell alike but for the prefix: X86_PS (_mm256_ or _mm512_)
 * and X86_SI (si256 or si512), which the including file defines first,
 * with vf, vi, the estimates X86_RCP and X86_RSQRT, and
 * X86_STORE_QUARTERS(o, x, pick): each 128-bit lane of x shuffled by pick,
 * stored 12 bytes apart. */
#define X86_CAT_(a, b) a##b
#define X86_CAT(a, b) X86_CAT_(a, b)
#define X86(op) X86_CAT(X86_PS, op)
#define F_SET(a) X86(set1_ps)(a)
#define F_LOAD(p) X86(loadu_ps)(p)
#define F_STORE(p, a) X86(storeu_ps)(p, a)
#define F_ADD(a, b) X86(add_ps)(a, b)
#define F_SUB(a, b) X86(sub_ps)(a, b)
#define F_MUL(a, b) X86(mul_ps)(a, b)
#define F_FMA(a, b, c) X86(fmadd_ps)(a, b, c)
#define F_CLAMP01(a) X86(min_ps)(X86(max_ps)(a, X86(setzero_ps)()), F_SET(1.0f)) /* NaN: max's second operand, 0 */
#define I_SET(a) X86(set1_epi32)(a)
#define I_ADD(a, b) X86(add_epi32)(a, b)
#define I_SUB(a, b) X86(sub_epi32)(a, b)
#define I_AND(a, b) X86(X86_CAT(and_, X86_SI))(a, b)
#define I_OR(a, b) X86(X86_CAT(or_, X86_SI))(a, b)
#define I_SRL(a, n) X86(srli_epi32)(a, n)
#define I_SLL(a, n) X86(slli_epi32)(a, n)
#define I_MAX(a, b) X86(max_epi32)(a, b)
#define I_MIN(a, b) X86(min_epi32)(a, b)
#define F_BITS(a) X86(X86_CAT(castps_, X86_SI))(a)
#define I_BITS(a) X86(X86_CAT(X86_CAT(cast, X86_SI), _ps))(a)
#define F2I(a) X86(cvttps_epi32)(a)
#define I2F(a) X86(cvtepi32_ps)(a)

/* the estimates and one Newton step: y (2 - a y), y (3 - a y^2) / 2 (seed eq. (4), corrected) */
static inline vf rcp_nr(vf a)
{
    vf y = X86_RCP(a);
    return F_MUL(y, F_SUB(F_SET(2.0f), F_MUL(a, y)));
}
static inline vf rsqrt_nr(vf a)
{
    vf y = X86_RSQRT(a);
    return F_MUL(F_MUL(F_SET(0.5f), y), F_SUB(F_SET(3.0f), F_MUL(F_MUL(a, y), y)));
}
#define F_RCP(a) rcp_nr(a)
#define F_RSQRT(a) rsqrt_nr(a)

/* r | g << 8 | b << 16 a lane, then each 128-bit lane's 12 bytes (16 stored) */
static inline void store_rgb(uint8_t *o, vi r, vi g, vi b)
{
    vi x = I_OR(r, I_OR(I_SLL(g, 8), I_SLL(b, 16)));
    const __m128i pick = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
    X86_STORE_QUARTERS(o, x, pick);
}
#define STORE_RGB(o, r, g, b) store_rgb(o, r, g, b)
