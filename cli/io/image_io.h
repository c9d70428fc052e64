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

/* Read an image as linear-or-encoded float RGB in [0, 1] for 8-bit files
 * (value / 255, as stored: no transfer function is undone) and as stored for
 * EXR (channels R, G, B, float or half); *rgb is malloc'd, 3 floats a pixel,
 * top row first.  Sizes above IMAGE_MAX_SIZE a side are refused before any
 * allocation.  0, or non-zero with a one-line message in err. */
#define IMAGE_MAX_SIZE 16384
int image_read(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen);
/* The same for one format (image_read() picks by the file's magic number). */
int image_read_png(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen);
int image_read_exr(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen);
int image_write_exr(const char *path, const void *image_rgbf_ptr, char *err, size_t errlen);

#endif
