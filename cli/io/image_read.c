/* image_read.c - read a PNG or an EXR by its magic number (image_png.c,
 * image_exr.c), for diff. */
#include <png.h>
#include <stdio.h>
#include <string.h>
#include "io/image_io.h"

int image_read(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen)
{
    unsigned char magic[8] = {0};
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open");
        return 1;
    }
    size_t n = fread(magic, 1, sizeof magic, f);
    fclose(f);
    if (n >= 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01)
        return image_read_exr(path, w, h, rgb, err, errlen);
    if (n >= 8 && png_sig_cmp(magic, 0, 8) == 0)
        return image_read_png(path, w, h, rgb, err, errlen);
    snprintf(err, errlen, "neither a PNG nor an OpenEXR file");
    return 1;
}
