/* image_read.c - PNG (libpng's simplified API) and EXR (OpenEXR's C API)
 * into float RGB, for diff. */
#include <openexr.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "image_io.h"

/* OpenEXR prints every error on stderr by default; the caller reports one line. */
static void exr_quiet(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    (void)ctxt; (void)code; (void)msg;
}

static int read_png(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen)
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

static int read_exr(const char *path, int *w, int *h, float **rgb, char *err, size_t errlen)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_quiet; /* our own one-line message instead of the library's */
    exr_context_t ctx;
    exr_result_t r = exr_start_read(&ctx, path, &init);
    if (r) {
        snprintf(err, errlen, "not a readable EXR: %s", exr_get_default_error_message(r));
        return 1;
    }
    exr_attr_box2i_t dw;
    exr_storage_t storage;
    int32_t lines = 0, rc = 0;
    float *out = NULL;
    if ((r = exr_get_storage(ctx, 0, &storage)) || storage != EXR_STORAGE_SCANLINE || (r = exr_get_data_window(ctx, 0, &dw)) ||
        (r = exr_get_scanlines_per_chunk(ctx, 0, &lines))) {
        snprintf(err, errlen, "not a scanline EXR image%s%s", r ? ": " : "", r ? exr_get_default_error_message(r) : "");
        rc = 1;
    }
    long ww = rc ? 0 : (long)dw.max.x - dw.min.x + 1, hh = rc ? 0 : (long)dw.max.y - dw.min.y + 1;
    if (!rc && (ww < 1 || hh < 1 || ww > IMAGE_MAX_SIZE || hh > IMAGE_MAX_SIZE)) {
        snprintf(err, errlen, "its data window %ldx%ld is empty or larger than %d a side", ww, hh, IMAGE_MAX_SIZE);
        rc = 1;
    }
    if (!rc && !(out = calloc(3 * (size_t)ww * (size_t)hh, sizeof *out))) {
        snprintf(err, errlen, "out of memory");
        rc = 1;
    }
    exr_decode_pipeline_t dec;
    int have = 0, found = 0;
    for (int y = dw.min.y; !rc && y <= dw.max.y; y += lines) {
        exr_chunk_info_t ci;
        if ((r = exr_read_scanline_chunk_info(ctx, 0, y, &ci)) ||
            (r = have ? exr_decoding_update(ctx, 0, &ci, &dec) : exr_decoding_initialize(ctx, 0, &ci, &dec))) {
            snprintf(err, errlen, "a damaged chunk: %s", exr_get_default_error_message(r));
            rc = 1;
            break;
        }
        have = 1;
        found = 0;
        for (int c = 0; c < dec.channel_count; c++) {
            const char *nm = dec.channels[c].channel_name;
            int k = strcmp(nm, "R") == 0 ? 0 : strcmp(nm, "G") == 0 ? 1 : strcmp(nm, "B") == 0 ? 2 : -1;
            if (k < 0 || dec.channels[c].x_samples != 1 || dec.channels[c].y_samples != 1) {
                dec.channels[c].decode_to_ptr = NULL; /* skip other channels */
                continue;
            }
            found |= 1 << k;
            dec.channels[c].decode_to_ptr = (uint8_t *)(out + 3 * (size_t)(ci.start_y - dw.min.y) * (size_t)ww + k);
            dec.channels[c].user_pixel_stride = 3 * sizeof(float);
            dec.channels[c].user_line_stride = 3 * (int32_t)sizeof(float) * (int32_t)ww;
            dec.channels[c].user_data_type = EXR_PIXEL_FLOAT;
            dec.channels[c].user_bytes_per_element = sizeof(float);
        }
        if (found != 7) {
            snprintf(err, errlen, "it has no R, G and B channels");
            rc = 1;
            break;
        }
        if ((y == dw.min.y && (r = exr_decoding_choose_default_routines(ctx, 0, &dec))) || (r = exr_decoding_run(ctx, 0, &dec))) {
            snprintf(err, errlen, "cannot decode: %s", exr_get_default_error_message(r));
            rc = 1;
        }
    }
    if (have)
        exr_decoding_destroy(ctx, &dec);
    exr_finish(&ctx);
    if (rc) {
        free(out);
        return 1;
    }
    *w = (int)ww;
    *h = (int)hh;
    *rgb = out;
    return 0;
}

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
        return read_exr(path, w, h, rgb, err, errlen);
    if (n >= 8 && png_sig_cmp(magic, 0, 8) == 0)
        return read_png(path, w, h, rgb, err, errlen);
    snprintf(err, errlen, "neither a PNG nor an OpenEXR file");
    return 1;
}
