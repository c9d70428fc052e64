/* image_exr.c - OpenEXR through its C API: one scanline part, float R, G, B
 * (the file lists channels sorted by name: B, G, R), ZIP compression. */
#include <openexr.h>
#include <stdio.h>
#include <string.h>
#include "image_io.h"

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
