/* view_compose.c - the viewer's picture; see view_compose.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nrm/reference.h"
#include "view/view_compose.h"

static int drawn(const float *n) { return n[0] != 0 || n[1] != 0 || n[2] != 0; }

static double level_diff(const uint8_t *a, const uint8_t *b)
{
    int d = 0;
    for (int c = 0; c < 3; c++)
        d = abs(a[c] - b[c]) > d ? abs(a[c] - b[c]) : d;
    return d;
}

/* Angle between two non-zero normals, degrees (nrm_dangle: accurate near 0). */
static double angle_deg(const float *u, const float *v)
{
    return nrm_dangle((nrm_dvec3){u[0], u[1], u[2]}, (nrm_dvec3){v[0], v[1], v[2]}) * 180 / M_PI;
}

static double pixel_error(const view_frame *f, size_t i, view_heat heat)
{
    if (!f->ref)
        return 0;
    if (heat == VIEW_HEAT_DEGREES)
        return f->ref_n && drawn(f->soft_n + 3 * i) && drawn(f->ref_n + 3 * i)
                   ? angle_deg(f->soft_n + 3 * i, f->ref_n + 3 * i) : 0;
    return level_diff(f->soft + 3 * i, f->ref + 3 * i);
}

void view_errors(const view_frame *f, double *max_levels, double *max_degrees)
{
    *max_levels = *max_degrees = 0;
    size_t n = (size_t)f->w * (size_t)f->h;
    for (size_t i = 0; f->ref && i < n; i++) {
        *max_levels = fmax(*max_levels, pixel_error(f, i, VIEW_HEAT_LEVELS));
        *max_degrees = fmax(*max_degrees, pixel_error(f, i, VIEW_HEAT_DEGREES));
    }
}

/* Black, blue, magenta, orange, white over v in [0, 1]. */
static void ramp(double v, uint8_t *out)
{
    static const double stops[5][3] = {{0, 0, 0}, {0, 0, 200}, {200, 0, 200}, {255, 140, 0}, {255, 255, 255}};
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    double x = v * 4;
    int k = x >= 4 ? 3 : (int)x;
    double t = x - k;
    for (int c = 0; c < 3; c++)
        out[c] = (uint8_t)lrint(stops[k][c] + t * (stops[k + 1][c] - stops[k][c]));
}

void view_compose(const view_frame *f, int show_ref, int split, view_heat heat, uint8_t *out)
{
    size_t n = (size_t)f->w * (size_t)f->h;
    const uint8_t *base = show_ref && f->ref ? f->ref : f->soft;
    memcpy(out, base, 3 * n);
    if (heat != VIEW_HEAT_OFF) {
        double full = heat == VIEW_HEAT_DEGREES ? VIEW_HEAT_MAX_DEGREES : VIEW_HEAT_MAX_LEVELS;
        for (size_t i = 0; i < n; i++)
            ramp(pixel_error(f, i, heat) / full, out + 3 * i);
    }
    if (split && f->ref) {
        int half = f->w / 2;
        for (int y = 0; y < f->h; y++) {
            size_t row = (size_t)y * (size_t)f->w;
            memcpy(out + 3 * (row + (size_t)half), f->ref + 3 * (row + (size_t)half), 3 * (size_t)(f->w - half));
            memset(out + 3 * (row + (size_t)half), 255, 3);
        }
    }
    int bar = heat != VIEW_HEAT_OFF && f->w >= 64 && f->h >= 32 ? 12 : 0; /* the legend: 0 at the bottom, full scale at the top */
    for (int y = 8; bar && y < f->h - 8; y++)
        for (int x = f->w - bar - 8; x < f->w - 8; x++)
            ramp((double)(f->h - 9 - y) / (f->h - 17), out + 3 * ((size_t)y * (size_t)f->w + (size_t)x));
}
