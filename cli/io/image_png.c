/* image_png.c - PNG in and out through libpng's simplified API. */
#include <math.h>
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

/* The file's rows as stored, expanded to RGBA at 8 or 16 bits (palettes,
 * gray and tRNS expanded; no gamma or background applied), into out as v/255
 * or v/65535.  libpng reports errors by longjmp: what the jump crosses is
 * volatile or freed after it. */
/* libpng's messages go to the caller's one line, never to stderr. */
typedef struct png_msg { char text[200]; } png_msg;
static void on_png_error(png_structp png, png_const_charp msg)
{
    png_msg *m = png_get_error_ptr(png);
    snprintf(m->text, sizeof m->text, "%s", msg);
    png_longjmp(png, 1);
}
static void on_png_warning(png_structp png, png_const_charp msg) { (void)png; (void)msg; }

int image_read_png(const char *path, int *w, int *h, float **rgba, int *alpha, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open");
        return 1;
    }
    png_msg msg = {"out of memory"};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &msg, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    unsigned char *volatile row = NULL;
    float *volatile out = NULL;
    png_bytep *volatile rows = NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        snprintf(err, errlen, "not a readable PNG: %s", msg.text);
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        free(row); free(out); free(rows);
        return 1;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    png_uint_32 pw = png_get_image_width(png, info), ph = png_get_image_height(png, info);
    int type = png_get_color_type(png, info), has_alpha = (type & PNG_COLOR_MASK_ALPHA) || png_get_valid(png, info, PNG_INFO_tRNS);
    if (pw > IMAGE_MAX_SIZE || ph > IMAGE_MAX_SIZE) {
        snprintf(err, errlen, "%ux%u is larger than %d a side", (unsigned)pw, (unsigned)ph, IMAGE_MAX_SIZE);
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return 1;
    }
    png_set_expand(png);           /* palette to RGB, gray below 8 bits to 8, tRNS to alpha */
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xffff, PNG_FILLER_AFTER); /* opaque where the file has none */
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    int depth = png_get_bit_depth(png, info);
    size_t rb = png_get_rowbytes(png, info), n = (size_t)pw * ph;
    row = malloc(rb * ph);
    out = malloc(4 * n * sizeof *out);
    if (!row || !out)
        png_error(png, "out of memory");
    rows = malloc(ph * sizeof *rows);
    if (!rows)
        png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < ph; y++)
        rows[y] = row + (size_t)y * rb;
    png_read_image(png, rows);
    free(rows);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    for (size_t i = 0; i < 4 * n; i++)
        out[i] = depth == 16 ? (float)((row[2 * i] << 8 | row[2 * i + 1]) / 65535.0) : (float)(row[i] / 255.0);
    free(row);
    *w = (int)pw;
    *h = (int)ph;
    *rgba = out;
    *alpha = has_alpha;
    return 0;
}
