/* image_png.c - PNG through libpng's simplified API. */
#include <png.h>
#include <stdio.h>
#include <string.h>
#include "image_io.h"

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
