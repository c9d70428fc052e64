/* image_io.h - image files: 8-bit sRGB PNG through libpng, float RGB OpenEXR
 * through the OpenEXR C API (openexr.h).  Writers take a path (the caller's
 * temporary file) and return 0, or non-zero with a message in err.
 * image_read.c reads either back, for diff. */
#ifndef SHELLRENDER_IMAGE_IO_H
#define SHELLRENDER_IMAGE_IO_H

#include <stddef.h>
#include <stdint.h>

typedef struct image_rgb8 { int w, h; const uint8_t *rgb; } image_rgb8;      /* 3 bytes a pixel, top row first */
typedef struct image_rgbf { int w, h; const float *rgb; } image_rgbf;        /* 3 floats a pixel, top row first */

int image_write_png(const char *path, const void *image_rgb8_ptr, char *err, size_t errlen);

/* Read an image as float RGBA, at full precision and as stored: PNG of 8 or
 * 16 bits as v/255 or v/65535 (no transfer function undone, no compositing:
 * palettes and gray expanded, tRNS to alpha), EXR channels R, G, B and A
 * (float or half) as they are; *rgba is malloc'd, 4 floats a pixel, top row
 * first, alpha 1 where the file has none, and *alpha says whether it has.
 * Sizes above IMAGE_MAX_SIZE a side are refused before any allocation of the
 * image.  0, or non-zero with a one-line message in err. */
#define IMAGE_MAX_SIZE 16384
int image_read_rgba(const char *path, int *w, int *h, float **rgba, int *alpha, char *err, size_t errlen);
/* The same as RGB, 3 floats a pixel: alpha dropped (never composited). */
int image_read(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen);
/* One format (image_read_rgba() picks by the file's magic number). */
int image_read_png(const char *path, int *w, int *h, float **rgba, int *alpha, char *err, size_t errlen);
int image_read_exr(const char *path, int *w, int *h, float **rgba, int *alpha, char *err, size_t errlen);
int image_write_exr(const char *path, const void *image_rgbf_ptr, char *err, size_t errlen);

#endif
