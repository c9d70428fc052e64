/* image_compare.c - image difference statistics and heatmaps. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "compare/image_compare.h"
#include "io/image_io.h"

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

/* One value pair, as OpenImageIO's compare_value(). */
static void idiff_value(idiff_stats *r, int x, int y, int c, float a, float b, double *err, double *err2, int *warned,
                        int *failed, float failthresh, float warnthresh, float failrel, float warnrel)
{
    if (!isfinite(a) || !isfinite(b)) {
        if ((isnan(a) != 0) == (isnan(b) != 0) && (isinf(a) != 0) == (isinf(b) != 0))
            return; /* NaN matches NaN, and inf inf */
        if (isfinite(r->max)) { /* the first mismatch of them: inf, and nothing counted */
            r->max = INFINITY;
            r->max_x = x; r->max_y = y; r->max_c = c;
            return;
        }
    }
    float m = a < b ? b : a; /* std::max's argument order, for NaN */
    r->peak = r->peak < m ? m : r->peak;
    double f = fabs((double)(a - b));
    *err += f;
    *err2 += f * f;
    if (!(f <= r->max)) {
        r->max = f;
        r->max_x = x; r->max_y = y; r->max_c = c;
    }
    double mean = 0.5 * ((double)fabsf(a) + (double)fabsf(b));
    if (!*warned && !(f <= warnthresh) && !(f <= warnrel * mean)) {
        r->nwarn++;
        *warned = 1;
    }
    if (!*failed && !(f <= failthresh) && !(f <= failrel * mean)) {
        r->nfail++;
        *failed = 1;
    }
}

/* One image's rows as the comparison walks the union top-down: row y's
 * values, or NULL where y is outside its data window. */
typedef struct row_source {
    image_rows *r;
    const image_info *in;
    float *row;
} row_source;

/* which: 1 for A, 2 for B, what *bad becomes when its row cannot be read. */
static const float *row_at(row_source *s, int which, int y, int *bad, char *err, size_t errlen)
{
    if (y < s->in->y || y >= s->in->y + s->in->h)
        return NULL;
    if (!*bad && image_rows_read(s->r, s->row, err, errlen))
        *bad = which;
    return s->row;
}

static float value_in(const row_source *s, const float *row, int x, int c)
{
    return row && x >= s->in->x && x < s->in->x + s->in->w && c < s->in->nch
               ? row[(size_t)(x - s->in->x) * (size_t)s->in->nch + (size_t)c] : 0.0f;
}

int image_idiff_rows(image_rows *ra, const image_info *a, image_rows *rb, const image_info *b, float failthresh,
                     float warnthresh, float failrelative, float warnrelative, idiff_stats *out, float *heat, double *absd,
                     float *max_a, float *max_b, char *err, size_t errlen)
{
    idiff_stats r = {0};
    r.x = a->x < b->x ? a->x : b->x;
    r.y = a->y < b->y ? a->y : b->y;
    int x1 = a->x + a->w > b->x + b->w ? a->x + a->w : b->x + b->w, y1 = a->y + a->h > b->y + b->h ? a->y + a->h : b->y + b->h;
    r.w = x1 - r.x;
    r.h = y1 - r.y;
    r.nch = a->nch > b->nch ? a->nch : b->nch;
    r.max_x = r.x;
    r.max_y = r.y;
    r.peak = 1.0f;
    row_source sa = {ra, a, malloc((size_t)a->w * (size_t)a->nch * sizeof(float))};
    row_source sb = {rb, b, malloc((size_t)b->w * (size_t)b->nch * sizeof(float))};
    int bad = 0;
    if (!sa.row || !sb.row) {
        snprintf(err, errlen, "out of memory for a row");
        bad = 3;
    }
    for (int c = 0; c < IMAGE_MAX_CHANNELS; c++)
        max_a[c] = max_b[c] = 0;
    double total = 0, total2 = 0, err1 = 0, err2 = 0;
    size_t in_batch = 0, i = 0;
    for (int y = r.y; y < y1 && !bad; y++) {
        const float *pa = row_at(&sa, 1, y, &bad, err, errlen), *pb = row_at(&sb, 2, y, &bad, err, errlen);
        for (int x = r.x; x < x1 && !bad; x++, i++) {
            int warned = 0, failed = 0;
            float pm = 0;
            for (int c = 0; c < r.nch; c++) {
                float av = value_in(&sa, pa, x, c), bv = value_in(&sb, pb, x, c), d = fabsf(av - bv);
                idiff_value(&r, x, y, c, av, bv, &err1, &err2, &warned, &failed, failthresh, warnthresh, failrelative,
                            warnrelative);
                pm = d != d ? INFINITY : d > pm ? d : pm; /* NaN on either side: the largest error */
                if (absd && c < 3)
                    absd[3 * i + (size_t)c] = fabs((double)av - bv); /* in double, as -o --abs scales it */
            }
            for (int c = r.nch; absd && c < 3; c++)
                absd[3 * i + (size_t)c] = 0;
            if (r.max_x == x && r.max_y == y) /* the largest error is here (or nothing yet: the first pixel) */
                for (int c = 0; c < IMAGE_MAX_CHANNELS; c++) { /* the values where the largest error is, for the report */
                    max_a[c] = value_in(&sa, pa, x, c);
                    max_b[c] = value_in(&sb, pb, x, c);
                }
            if (heat)
                heat[i] = pm;
            if (++in_batch == 4096) { /* in batches of 4096 pixels, as OpenImageIO sums them */
                total += err1;
                total2 += err2;
                err1 = err2 = 0;
                in_batch = 0;
            }
        }
    }
    total += err1;
    total2 += err2;
    free(sa.row);
    free(sb.row);
    double nvals = (double)r.w * (double)r.h * (double)r.nch;
    r.mean = total / nvals;
    r.rms = sqrt(total2 / nvals);
    r.psnr = 20.0 * log10(r.peak / r.rms);
    *out = r;
    return bad;
}

