/* fixed_compare.h - a frame of the integer pipeline against the exact model:
 * the same pipeline with Phong's nlerp normal normalized exactly (classical
 * in q16.16, within 2^-16 of exact), pixel by pixel where both shaded. */
#ifndef SHELLRENDER_FIXED_COMPARE_H
#define SHELLRENDER_FIXED_COMPARE_H

#include "fixed/fixed_frame.h"

typedef struct fixed_error {
    double max_levels, mean_levels; /* 8-bit sRGB levels, from the colours before encoding */
    double max_deg;                 /* the angle between the shading normals */
    size_t pixels, over;            /* pixels compared; those over the budget given */
} fixed_error;

/* Both frames drawn with want_linear on the same baked scene. */
void fixed_frame_error(const fixed_frame *f, const fixed_frame *exact, double budget_levels, fixed_error *e);

/* The exact model's kernel. */
#define FIXED_EXACT_KERNEL ((nrm_fxr_kernel){NRM_FORMAT_Q16_16, NRM_SPAN_NLERP, NRM_CLASSICAL})

#endif
