/* view_compose.h - the viewer's picture, composed on the CPU from the
 * software image, the OpenGL reference and their difference: the split
 * screen, the error heatmap and its legend. */
#ifndef SHELLRENDER_VIEW_COMPOSE_H
#define SHELLRENDER_VIEW_COMPOSE_H

#include <stddef.h>
#include <stdint.h>

typedef enum view_heat { VIEW_HEAT_OFF, VIEW_HEAT_LEVELS, VIEW_HEAT_DEGREES, VIEW_HEAT_COUNT } view_heat;

/* The heatmap's full scale: 4 levels, 0.5 degrees (brighter is worse, clamped). */
#define VIEW_HEAT_MAX_LEVELS 4.0
#define VIEW_HEAT_MAX_DEGREES 0.5

typedef struct view_frame {
    int w, h;
    const uint8_t *soft, *ref;  /* sRGB8 images, top row first; ref may be NULL */
    const float *soft_n, *ref_n; /* per-pixel normals, 3 floats, zero where nothing was drawn; ref_n may be NULL */
} view_frame;

/* Worst difference over the pixels both drew: in 8-bit levels (any
 * channel) and in degrees between the normals.  Zero without a reference. */
void view_errors(const view_frame *f, double *max_levels, double *max_degrees);

/* out (w*h*3): the software image, or the reference if show_ref; the heatmap
 * of the chosen error in its place if heat is on, with a legend bar at the
 * right edge (bottom = 0, top = full scale); with split, the right half is
 * the reference, behind a one-pixel white divider. */
void view_compose(const view_frame *f, int show_ref, int split, view_heat heat, uint8_t *out);

#endif
