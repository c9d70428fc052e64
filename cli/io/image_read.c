/* image_read.c - read a PNG or an EXR by its magic number (image_png.c,
 * image_exr.c), for diff. */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/image_io.h"

image_kind image_sniff(const char *path, char *err, size_t errlen)
{
    unsigned char magic[8] = {0};
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open");
        return IMAGE_UNREADABLE;
    }
    size_t n = fread(magic, 1, sizeof magic, f);
    fclose(f);
    if (n >= 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01)
        return IMAGE_EXR;
    if (n >= 8 && png_sig_cmp(magic, 0, 8) == 0)
        return IMAGE_PNG;
    snprintf(err, errlen, "neither a PNG nor an OpenEXR file");
    return IMAGE_UNREADABLE;
}

int image_read_rgba(const char *path, int *w, int *h, float **rgba, int *alpha, char *err, size_t errlen)
{
    switch (image_sniff(path, err, errlen)) {
    case IMAGE_EXR: return image_read_exr(path, w, h, rgba, alpha, err, errlen);
    case IMAGE_PNG: return image_read_png(path, w, h, rgba, alpha, err, errlen);
    default: return 1;
    }
}

int image_read(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen)
{
    float *px;
    int alpha;
    if (image_read_rgba(path, w, h, &px, &alpha, err, errlen))
        return 1;
    size_t n = (size_t)*w * (size_t)*h;
    for (size_t i = 0; i < n; i++) /* in place: RGBA to RGB */
        for (int c = 0; c < 3; c++)
            px[3 * i + c] = px[4 * i + c];
    *rgb = px;
    return 0;
}
