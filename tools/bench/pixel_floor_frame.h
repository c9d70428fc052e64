/* pixel_floor_frame.h - the floor's inputs from a real frame: the pixels
 * the rasterizer covers, each with its interpolated normal n (the frame
 * drawn with its normalization left out, nrm_raster_options.unnormalized)
 * and P/w, 1/w (the inverse of the frame's projection and view applied,
 * in double, to the pixel's centre and window depth), and the classical
 * frame's sRGB8 colour to check the floor against. */
#ifndef PIXEL_FLOOR_FRAME_H
#define PIXEL_FLOOR_FRAME_H

#include "bench/pixel_floor.h"
#include "nrm/raster.h"

typedef struct floor_frame {
    floor_params prm;
    float threshold[257]; /* the sRGB thresholds prm points to */
    float *a[7];          /* nx ny nz qx qy qz qw, each n floats, n = covered rounded up to 16 (the last pixel again) */
    floor_pixels px;
    size_t covered;       /* pixels the frame covers */
    size_t shaded;        /* the classical frame's nrm_render_stats.pixels_shaded */
    uint8_t *ref;         /* 3 bytes a covered pixel: the classical frame's colour */
} floor_frame;

/* The inputs of s drawn at w x h.  0, or -1 after one line on stderr naming
 * the scene (name): a scene of more than one material or another light than
 * one directional one, or out of memory. */
int floor_frame_make(const char *name, const nrm_scene *s, int w, int h, floor_frame *f);
void floor_frame_free(floor_frame *f);

/* The covered pixels whose colour rgb (3 bytes each, in f's order) equals
 * the frame's, and into *worst the largest difference of a channel, in levels. */
size_t floor_frame_equal(const floor_frame *f, const uint8_t *rgb, int *worst);

/* The best path this CPU runs (2 AVX-512F, 1 AVX2 and FMA, 0 portable), and a path's kernels. */
int floor_best_path(void);
const char *floor_path_name(int path);
void floor_run(int path, const floor_params *p, const floor_pixels *in, uint8_t *rgb);
void floor_levels(int path, const floor_params *p, const float *v, int32_t *out, size_t n);

#endif
