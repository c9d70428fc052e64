/* image_png.c - PNG in and out through libpng's simplified API. */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/image_io.h"

int image_write_png(const char *path, const void *ptr, char *err, size_t errlen)
{
    const image_rgb8 *im = ptr;
    png_image p;
    memset(&p, 0, sizeof p);
    p.version = PNG_IMAGE_VERSION;
    p.width = (png_uint_32)im->w;
    p.height = (png_uint_32)im->h;
    p.format = PNG_FORMAT_RGB; /* 8-bit, sRGB-encoded */
    if (!png_image_write_to_file(&p, path, 0, im->rgb, 3 * im->w, NULL)) {
        snprintf(err, errlen, "libpng: %s", p.message);
        return 1;
    }
    return 0;
}

int image_read_png(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path)) {
        snprintf(err, errlen, "not a readable PNG: %s", im.message);
        return 1;
    }
    if (im.width > IMAGE_MAX_SIZE || im.height > IMAGE_MAX_SIZE) {
        snprintf(err, errlen, "%ux%u is larger than %d a side", im.width, im.height, IMAGE_MAX_SIZE);
        png_image_free(&im);
        return 1;
    }
    im.format = PNG_FORMAT_RGB;
    size_t n = (size_t)im.width * im.height;
    unsigned char *px = malloc(PNG_IMAGE_SIZE(im));
    float *out = malloc(3 * n * sizeof *out);
    if (!px || !out || !png_image_finish_read(&im, NULL, px, 0, NULL)) {
        snprintf(err, errlen, "%s", px && out ? im.message : "out of memory");
        free(px); free(out);
        png_image_free(&im);
        return 1;
    }
    for (size_t i = 0; i < 3 * n; i++)
        out[i] = px[i] / 255.0f;
    free(px);
    *w = (int)im.width;
    *h = (int)im.height;
    *rgb = out;
    return 0;
}
