/* pixel_floor_portable.c - the floor's portable twin (pixel_floor_body.h,
 * one lane in plain C), and its sRGB table. */
#include <math.h>
#include <string.h>
#include "nrm/color.h"
#include "bench/pixel_floor.h"

typedef float vf;
typedef int32_t vi;
typedef int vm;
#define V_W 1
static inline vi bits_of(float f) { vi b; memcpy(&b, &f, sizeof b); return b; }
static inline float float_of(vi b) { float f; memcpy(&f, &b, sizeof f); return f; }
#define F_SET(a) (a)
#define F_LOAD(p) (*(p))
#define F_STORE(p, a) (*(p) = (a))
#define F_ADD(a, b) ((a) + (b))
#define F_SUB(a, b) ((a) - (b))
#define F_MUL(a, b) ((a) * (b))
#define F_FMA(a, b, c) ((a) * (b) + (c)) /* unfused: -ffp-contract=off */
#define F_RCP(a) (1.0f / (a))
#define F_RSQRT(a) (1.0f / sqrtf(a))
#define F_FLOOR(a) floorf(a)
#define F_CLAMP01(a) ((a) > 0.0f ? ((a) < 1.0f ? (a) : 1.0f) : 0.0f)
#define F_GT(a, b) ((a) > (b))
#define F_LT(a, b) ((a) < (b))
#define F_SEL(m, a, b) ((m) ? (a) : (b))
#define M_AND(a, b) ((a) && (b))
#define M_ANY(m) (m)
#define I_LOAD(p) (*(p))
#define I_STORE(p, a) (*(p) = (a))
#define I_SET(a) ((vi)(a))
#define I_ADD(a, b) ((vi)((uint32_t)(a) + (uint32_t)(b)))
#define I_SUB(a, b) ((vi)((uint32_t)(a) - (uint32_t)(b)))
#define I_AND(a, b) ((a) & (b))
#define I_OR(a, b) ((a) | (b))
#define I_SRL(a, n) ((vi)((uint32_t)(a) >> (n)))
#define I_SLL(a, n) ((vi)((uint32_t)(a) << (n)))
#define I_MAX(a, b) ((a) > (b) ? (a) : (b))
#define I_MIN(a, b) ((a) < (b) ? (a) : (b))
#define I_SEL(m, a, b) ((m) ? (a) : (b))
#define F_BITS(a) bits_of(a)
#define I_BITS(a) float_of(a)
#define F2I(a) ((vi)(a))
#define I2F(a) ((float)(a))
#define F_TABLE16(t, i) ((t)[i])
#define F_GATHER(t, i) ((t)[i])
#define STORE_RGB(o, r, g, b) ((o)[0] = (uint8_t)(r), (o)[1] = (uint8_t)(g), (o)[2] = (uint8_t)(b))
#define FLOOR_ENTRY void pixel_floor_portable(const floor_params *p, const floor_pixels *in, uint8_t *rgb)
#define LEVELS_ENTRY void pixel_floor_levels_portable(const floor_params *p, const float *v, int32_t *out, size_t n)
#define FLOOR_RETURN return
#include "bench/pixel_floor_body.h"

/* The least float in [lo, hi] (bits, positive floats order as their bits)
 * whose level is at least k, where hi's is. */
static uint32_t least_at(int k, uint32_t lo, uint32_t hi)
{
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (nrm_srgb8(float_of((vi)mid)) >= k)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

void floor_srgb_tables(floor_params *p, float threshold[257])
{
    uint32_t at = 0; /* the least float of level k, as bits (positive floats order as their bits) */
    threshold[0] = 0.0f;
    for (int k = 1; k <= 255; k++)
        threshold[k] = float_of((vi)(at = least_at(k, at, 0x3f800000u)));
    threshold[256] = INFINITY;
    for (int j = 0; j < 16; j++)
        p->scale[j] = j <= 9 ? (float)pow(2.0, (j - 9) / 2.4) : 0.0f;
    p->threshold = threshold;
}
