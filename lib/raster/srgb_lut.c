/* srgb_lut.c - the exact sRGB encoding table (srgb_lut.h). */
#include <math.h>
#include <string.h>
#include "nrm/color.h"
#include "raster/srgb_lut.h"

static float from_bits(uint32_t b) { float v; memcpy(&v, &b, sizeof v); return v; }

/* The least positive float that encodes to level k or more (k >= 1). */
static float least_of_level(unsigned k)
{
    uint32_t lo = 0, hi = 0x3f800000u; /* encode(0) = 0 < k <= 255 = encode(1) */
    while (hi - lo > 1) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (nrm_srgb8(from_bits(mid)) >= k) hi = mid; else lo = mid;
    }
    return from_bits(hi);
}

int nrm_srgb_lut_init_(nrm_srgb_lut_ *t)
{
    t->threshold[0] = 0.0f;
    for (unsigned k = 1; k < 256; k++)
        t->threshold[k] = least_of_level(k);
    t->threshold[256] = INFINITY;
    for (uint32_t i = 0; i < NRM_SRGB_LUT_N; i++) {
        uint32_t b0 = ((NRM_SRGB_LUT_E0 << 7) + i) << 16, b1 = b0 | 0xffffu;
        unsigned lo = nrm_srgb8(from_bits(b0)), hi = nrm_srgb8(from_bits(b1));
        if (hi > lo + 1)
            return 0;
        uint32_t next, cut = 0x10000u; /* level lo + 1's first float, if in the bucket */
        memcpy(&next, &t->threshold[lo + 1], sizeof next);
        if (lo < 255 && next >> 16 == b0 >> 16)
            cut = next & 0xffffu;
        t->bucket[i] = lo << NRM_SRGB_LUT_CUT_BITS | cut;
    }
    return 1;
}
