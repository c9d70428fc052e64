/* image_compare.c - image difference statistics and heatmaps. */
#include <math.h>
#include "compare/image_compare.h"

void image_diff(const float *a, const float *b, int w, int h, int nch, const unsigned char *mask, double warn,
                double fail, image_diff_stats *o, float *heat)
{
    image_diff_stats s = {0};
    double sum = 0, sum2 = 0;
    size_t n = (size_t)w * (size_t)h;
    s.max = -1;
    for (size_t i = 0; i < n; i++) {
        double pm = 0;
        for (int c = 0; c < nch; c++) {
            double d = fabs((double)a[4 * i + c] - b[4 * i + c]);
            if (d != d) d = INFINITY; /* NaN on either side is the largest error */
            pm = fmax(pm, d);
            if (mask && !mask[i])
                continue;
            sum += d;
            sum2 += d * d;
            if (d > s.max) {
                s.max = d;
                s.max_x = (int)(i % (size_t)w);
                s.max_y = (int)(i / (size_t)w);
                s.max_c = c;
                for (int k = 0; k < 4; k++) { s.max_a[k] = a[4 * i + k]; s.max_b[k] = b[4 * i + k]; }
            }
        }
        if (heat)
            heat[i] = (float)pm;
        if (mask && !mask[i])
            continue;
        s.pixels++;
        /* a relative slack of 1e-5: 8-bit levels stored as floats compare as the levels they are */
        s.over_warn += pm > warn * (1 + 1e-5);
        s.over_fail += pm > fail * (1 + 1e-5);
    }
    double cnt = (double)nch * (double)(s.pixels ? s.pixels : 1);
    s.mean = sum / cnt;
    s.rms = sqrt(sum2 / cnt);
    s.psnr = s.rms > 0 ? 20 * log10(1.0 / s.rms) : INFINITY;
    if (s.max < 0) s.max = 0;
    *o = s;
}

void image_heatmap(const float *heat, size_t n, double full, unsigned char *rgb)
{
    static const float stops[5][3] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
    for (size_t i = 0; i < n; i++) {
        double t = heat[i] > 0 ? fmin(1.0, heat[i] / full) * 4 : 0;
        int k = t >= 4 ? 3 : (int)t;
        double f = t - k;
        for (int c = 0; c < 3; c++)
            rgb[3 * i + c] = (unsigned char)lrint(255 * (stops[k][c] + (stops[k + 1][c] - stops[k][c]) * f));
    }
}
