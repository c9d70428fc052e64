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

/* Which reader a file needs, by its magic number; IMAGE_UNREADABLE with
 * err set where it cannot be opened or is neither. */
typedef enum image_kind { IMAGE_UNREADABLE, IMAGE_PNG, IMAGE_EXR } image_kind;
image_kind image_sniff(const char *path, char *err, size_t errlen);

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

/* An image as OpenImageIO reads it for idiff, a row at a time
 * (image_rows.c), for diff: memory in proportion to a row, not the image.
 * The channels the file has (PNG: Y, YA, RGB or RGBA, palettes and tRNS
 * expanded; EXR below), 8- and 16-bit values v as v * (1/255.f) and
 * v * (1/65535.f), and a PNG's colour multiplied by its alpha as
 * OpenImageIO does (in the integers, (v * a) / max; through the file's
 * gamma where it has a gAMA chunk and no sRGB chunk).  Every channel of an EXR (half or float; not uint, not subsampled) in
 * OpenImageIO's order (by layer, then R, G, B, Y, A, Z and the like, then
 * by name), tiled or scanline, and the data window's origin (a PNG's oFFs)
 * in x, y.  An interlaced PNG is read whole, up to 256 MiB decoded. */
#define IMAGE_MAX_CHANNELS 64
/* The farthest a data window may start from (0, 0), each way: two images'
 * union stays inside an int. */
#define IMAGE_MAX_ORIGIN (1 << 29)
typedef struct image_info {
    int x, y, w, h;  /* the data window: its top-left pixel and size */
    int nch;
    char names[IMAGE_MAX_CHANNELS][32];
    int bits;        /* 8 or 16 (PNG), 32 (EXR, read as float) */
} image_info;
typedef struct image_rows image_rows;
/* Open path: 0 with *r and *info, or non-zero with a one-line message in err. */
int image_rows_open(const char *path, image_rows **r, image_info *info, char *err, size_t errlen);
/* The next row, top first, into row (w * nch floats): 0, or non-zero with err. */
int image_rows_read(image_rows *r, float *row, char *err, size_t errlen);
void image_rows_close(image_rows *r);

#endif
