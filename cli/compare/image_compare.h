/* image_compare.h - the figures `diff` and `compare` report, after
 * OpenImageIO's idiff: over every channel of every pixel, mean and RMS
 * absolute error, peak SNR (20 log10(1 / RMS)), the largest error and
 * where, and how many pixels have any channel over the warn and fail
 * thresholds (compared with a relative slack of 1e-5, so that 8-bit levels
 * read as v/255 floats count as the whole levels they are). */
#ifndef SHELLRENDER_IMAGE_COMPARE_H
#define SHELLRENDER_IMAGE_COMPARE_H

#include <stddef.h>

typedef struct image_diff_stats {
    double mean, rms, psnr, max;
    int max_x, max_y, max_c;
    float max_a[4], max_b[4];
    size_t pixels, over_warn, over_fail;
} image_diff_stats;

/* a and b: w x h, 4 floats a pixel (RGBA); the first nch channels (3: RGB,
 * 4: with alpha) are compared.  mask (NULL: every pixel) limits the pixels
 * counted; heat (NULL: none) receives each pixel's largest channel error. */
void image_diff(const float *a, const float *b, int w, int h, int nch, const unsigned char *mask, double warn,
                double fail, image_diff_stats *out, float *heat);

/* diff's comparison, OpenImageIO's (ImageBufAlgo::compare, as idiff calls
 * it): over the union of the two images (a pixel only one has is black in
 * the other) and the larger channel count (a channel only one has is 0 in
 * the other), each value's |a - b| in float; a pixel is over a threshold when
 * any channel's difference is above it and above the relative threshold
 * times the mean of |a| and |b|; mean and RMS over every value; the largest
 * difference and where (the first value that is non-finite on one side only
 * makes it inf, and is not counted); PSNR 20 log10(peak / RMS), the peak the
 * largest value in either image, at least 1. */
typedef struct idiff_stats {
    int x, y, w, h, nch;           /* the compared region (its top-left pixel, its size) and channels */
    double mean, rms, psnr, max;
    int max_x, max_y, max_c;
    size_t nwarn, nfail;
    float peak;
} idiff_stats;

/* That comparison over two images read a row at a time (image_io.h's
 * image_rows), over the union of their data windows (a pixel outside one's window is
 * black there), positions as the files place them; heat (NULL: none) gets
 * each pixel of the union's largest channel error, absd (NULL: none) its
 * first three channels' |a - b| in double (0 past the channels), and max_a, max_b (IMAGE_MAX_CHANNELS
 * each) every channel's value where the largest error is.  0, or non-zero
 * with a one-line message in err when a row cannot be read: 1 when it is
 * A's, 2 when it is B's, 3 out of memory. */
typedef struct image_rows image_rows;
typedef struct image_info image_info;
int image_idiff_rows(image_rows *ra, const image_info *a, image_rows *rb, const image_info *b, float failthresh,
                     float warnthresh, float failrelative, float warnrelative, idiff_stats *out, float *heat, double *absd,
                     float *max_a, float *max_b, char *err, size_t errlen);

/* The heatmap of heat (errors in [0, 1] units): black at 0, then blue, red,
 * yellow and white at `full` (8-bit RGB, 3 bytes a pixel). */
void image_heatmap(const float *heat, size_t n, double full, unsigned char *rgb);

#endif
