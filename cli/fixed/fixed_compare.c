/* fixed_compare.c - the integer pipeline's error against its exact model. */
#include <math.h>
#include "fixed/fixed_compare.h"
#include "nrm/color.h"

static double level(uint16_t c) { return 255.0 * nrm_srgb_encode((float)(c / 65536.0)); }

static double angle_deg(const int32_t *a, const int32_t *b)
{
    double cx = (double)a[1] * b[2] - (double)a[2] * b[1], cy = (double)a[2] * b[0] - (double)a[0] * b[2],
           cz = (double)a[0] * b[1] - (double)a[1] * b[0], d = (double)a[0] * b[0] + (double)a[1] * b[1] + (double)a[2] * b[2];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), d) * (180.0 / M_PI);
}

void fixed_frame_error(const fixed_frame *f, const fixed_frame *exact, double budget_levels, fixed_error *e)
{
    *e = (fixed_error){0, 0, 0, 0, 0};
    double sum = 0;
    for (size_t i = 0; i < (size_t)f->w * (size_t)f->h; i++) {
        const int32_t *na = f->normal + 3 * i, *nb = exact->normal + 3 * i;
        if (!(na[0] | na[1] | na[2]) || !(nb[0] | nb[1] | nb[2]))
            continue; /* not shaded (coverage and depth do not depend on the normals) */
        double worst = 0;
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(level(f->linear[3 * i + k]) - level(exact->linear[3 * i + k])));
        e->pixels++;
        e->over += worst > budget_levels;
        sum += worst;
        e->max_levels = fmax(e->max_levels, worst);
        e->max_deg = fmax(e->max_deg, angle_deg(na, nb));
    }
    e->mean_levels = e->pixels ? sum / (double)e->pixels : 0;
}
