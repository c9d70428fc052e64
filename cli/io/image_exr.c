/* image_exr.c - OpenEXR in and out through its C API.  Written: one scanline
 * part, float R, G, B (the file lists channels sorted by name: B, G, R), ZIP
 * compression.  Read: the R, G and B channels of a scanline part, as float. */
#include <openexr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/image_io.h"

/* OpenEXR prints every error on stderr by default; the caller reports one line. */
static void exr_quiet(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    (void)ctxt; (void)code; (void)msg;
}

static int exr_fail(exr_result_t r, const char *what, char *err, size_t errlen)
{
    snprintf(err, errlen, "OpenEXR: %s: %s", what, exr_get_default_error_message(r));
    return 1;
}

int image_write_exr(const char *path, const void *ptr, char *err, size_t errlen)
{
    const image_rgbf *im = ptr;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_quiet; /* our own one-line message instead of the library's */
    exr_context_t ctx;
    exr_result_t r = exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (r != EXR_ERR_SUCCESS)
        return exr_fail(r, "cannot create the file", err, errlen);
    int part, rc = 0;
    const char *names[3] = {"R", "G", "B"};
    if ((r = exr_add_part(ctx, "rgb", EXR_STORAGE_SCANLINE, &part)) ||
        (r = exr_initialize_required_attr_simple(ctx, part, im->w, im->h, EXR_COMPRESSION_ZIP)))
        rc = exr_fail(r, "header", err, errlen);
    for (int c = 0; c < 3 && !rc; c++)
        if ((r = exr_add_channel(ctx, part, names[c], EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1)))
            rc = exr_fail(r, "channel", err, errlen);
    int32_t lines = 1;
    if (!rc && ((r = exr_write_header(ctx)) || (r = exr_get_scanlines_per_chunk(ctx, part, &lines))))
        rc = exr_fail(r, "header", err, errlen);
    exr_encode_pipeline_t enc;
    int have_enc = 0;
    for (int y = 0; y < im->h && !rc; y += lines) {
        exr_chunk_info_t ci;
        if ((r = exr_write_scanline_chunk_info(ctx, part, y, &ci))) { rc = exr_fail(r, "chunk", err, errlen); break; }
        r = have_enc ? exr_encoding_update(ctx, part, &ci, &enc) : exr_encoding_initialize(ctx, part, &ci, &enc);
        if (r) { rc = exr_fail(r, "encoder", err, errlen); break; }
        for (int c = 0; c < enc.channel_count; c++) { /* by name: the file's order is B, G, R */
            int k = enc.channels[c].channel_name[0] == 'R' ? 0 : enc.channels[c].channel_name[0] == 'G' ? 1 : 2;
            enc.channels[c].encode_from_ptr = (const uint8_t *)(im->rgb + 3 * (size_t)y * im->w + k);
            enc.channels[c].user_pixel_stride = 3 * sizeof(float);
            enc.channels[c].user_line_stride = 3 * (int32_t)sizeof(float) * im->w;
            enc.channels[c].user_data_type = EXR_PIXEL_FLOAT;
            enc.channels[c].user_bytes_per_element = sizeof(float);
        }
        if (!have_enc && (r = exr_encoding_choose_default_routines(ctx, part, &enc))) { rc = exr_fail(r, "encoder", err, errlen); break; }
        have_enc = 1;
        if ((r = exr_encoding_run(ctx, part, &enc)))
            rc = exr_fail(r, "write", err, errlen);
    }
    if (have_enc)
        exr_encoding_destroy(ctx, &enc);
    r = exr_finish(&ctx);
    if (!rc && r)
        rc = exr_fail(r, "finish", err, errlen);
    return rc;
}

int image_read_exr(const char *path, int *w, int *h, float **rgba, int *alpha, char *err, size_t errlen)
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
    if (!rc && !(out = calloc(4 * (size_t)ww * (size_t)hh, sizeof *out))) {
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
            int k = strcmp(nm, "R") == 0 ? 0 : strcmp(nm, "G") == 0 ? 1 : strcmp(nm, "B") == 0 ? 2 : strcmp(nm, "A") == 0 ? 3 : -1;
            if (k < 0 || dec.channels[c].x_samples != 1 || dec.channels[c].y_samples != 1) {
                dec.channels[c].decode_to_ptr = NULL; /* skip other channels */
                continue;
            }
            found |= 1 << k;
            dec.channels[c].decode_to_ptr = (uint8_t *)(out + 4 * (size_t)(ci.start_y - dw.min.y) * (size_t)ww + k);
            dec.channels[c].user_pixel_stride = 4 * sizeof(float);
            dec.channels[c].user_line_stride = 4 * (int32_t)sizeof(float) * (int32_t)ww;
            dec.channels[c].user_data_type = EXR_PIXEL_FLOAT;
            dec.channels[c].user_bytes_per_element = sizeof(float);
        }
        if ((found & 7) != 7) {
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
    *alpha = (found & 8) != 0;
    for (size_t i = 0; !*alpha && i < (size_t)ww * (size_t)hh; i++)
        out[4 * i + 3] = 1.0f; /* no A channel: opaque */
    *w = (int)ww;
    *h = (int)hh;
    *rgba = out;
    return 0;
}
