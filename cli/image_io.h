/* image_io.h - image files: 8-bit sRGB PNG through libpng, float RGB OpenEXR
 * through the OpenEXR C API (openexr.h).  Writers take a path (the caller's
 * temporary file) and return 0, or non-zero with a message in err. */
#ifndef SHELLRENDER_IMAGE_IO_H
#define SHELLRENDER_IMAGE_IO_H

#include <stddef.h>
#include <stdint.h>

typedef struct image_rgb8 { int w, h; const uint8_t *rgb; } image_rgb8;      /* 3 bytes a pixel, top row first */
typedef struct image_rgbf { int w, h; const float *rgb; } image_rgbf;        /* 3 floats a pixel, top row first */

int image_write_png(const char *path, const void *image_rgb8_ptr, char *err, size_t errlen);
int image_write_exr(const char *path, const void *image_rgbf_ptr, char *err, size_t errlen);

#endif
