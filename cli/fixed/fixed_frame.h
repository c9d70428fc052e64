/* fixed_frame.h - the integer pipeline on the host: a whole frame of a
 * baked scene, strip by strip as the target draws it, and its PNG. */
#ifndef SHELLRENDER_FIXED_FRAME_H
#define SHELLRENDER_FIXED_FRAME_H

#include "nrm/bake.h"
#include "nrm/methods.h"

#define FIXED_STRIP_ROWS 8 /* rows a strip on the host; the firmware's are 4 or 3 (tools/target/common/render.c), the same bytes (test_fixed_raster's test_strips_change_nothing) */

typedef struct fixed_frame {
    int w, h;
    uint16_t *rgb565; /* w h */
    uint16_t *linear; /* 3 w h, Q16 linear RGB before encoding; NULL unless asked for */
    int32_t *normal;  /* 3 w h, the shading normals, Q13; with linear */
    nrm_fxr_stats stats;
} fixed_frame;

/* Draw b with kernel k (or plan's picks) into a new frame *out (linear and
 * normal too when want_linear); a kernel of format f32 (and no plan) draws
 * the float pipeline (nrm/float_raster.h) with k.norm.  NRM_OK, NRM_E_NOMEM, or the pipeline's status. */
nrm_status fixed_frame_draw(const nrm_baked *b, nrm_fxr_kernel k, const nrm_fxr_plan *plan, int want_linear,
                            fixed_frame *out);
void fixed_frame_free(fixed_frame *f);
/* The method of a stats entry kernel_spans[f][j] (nrm/fixed_raster.h). */
nrm_method fixed_stats_method(int j);

/* RGB565 to 8 bits a channel, v * 255 / 31 (or 63) rounded: 3 bytes a pixel. */
void fixed_frame_rgb8(const fixed_frame *f, uint8_t *rgb);
/* The frame as PNG at path, through a temporary file; 0 or the exit code after the error. */
int fixed_frame_write_png(const char *cmd, const char *path, const fixed_frame *f);

#endif
