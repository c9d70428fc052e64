/* nrm/color.h - the output transfer function both renderers share: linear
 * RGB, clamped to [0, 1], encoded with the sRGB curve (IEC 61966-2-1:
 * 12.92 v below 0.0031308, else 1.055 v^(1/2.4) - 0.055) and rounded to the
 * nearest 8-bit level (never truncated).  NaN encodes as 0. */
#ifndef NRM_COLOR_H
#define NRM_COLOR_H

#include <math.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

static inline float nrm_srgb_encode(float v)
{
    if (!(v > 0.0f)) return 0.0f;
    if (v >= 1.0f) return 1.0f;
    return v <= 0.0031308f ? 12.92f * v : 1.055f * powf(v, 1.0f / 2.4f) - 0.055f;
}

static inline uint8_t nrm_srgb8(float v) { return (uint8_t)(nrm_srgb_encode(v) * 255.0f + 0.5f); }

#ifdef __cplusplus
}
#endif

#endif
