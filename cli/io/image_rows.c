/* image_rows.c - PNG and EXR read a row at a time, for diff (image_io.h):
 * memory in proportion to a row (a chunk's or a tile's height of rows for
 * EXR), not to the image. */
#include <openexr.h>
#include <png.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "io/image_io.h"

struct image_rows {
    image_info info;
    char msg[200];            /* libpng's message, for the one line */
    png_bytep *rows;          /* an interlaced image's row pointers */
    int next;                 /* the next row to hand out, 0 the top */
    /* PNG */
    FILE *f;
    png_structp png;
    png_infop pinfo;
    unsigned char *raw;       /* one row as decoded, or the whole image (interlaced) */
    size_t rowbytes;
    int interlaced, depth, alpha;
    float gamma;
    /* EXR */
    exr_context_t exr;
    int exr_open, tiled, dec_ready;
    exr_decode_pipeline_t dec;
    int order[IMAGE_MAX_CHANNELS]; /* file channel -> our channel (OpenImageIO's order), -1 none */
    int lines;                /* rows per chunk, or the tile height */
    int tile_w;
    const exr_attr_chlist_t *ch; /* the file's channels, in its order */
    float *block;             /* lines rows of w * nch floats */
    int block_y0, block_n;    /* the block's first row (0 the top) and its rows */
};

/* --- PNG --- */

static void on_png_error(png_structp png, png_const_charp msg)
{
    image_rows *r = png_get_error_ptr(png);
    snprintf(r->msg, sizeof r->msg, "%s", msg);
    png_longjmp(png, 1);
}
static void on_png_warning(png_structp png, png_const_charp msg) { (void)png; (void)msg; }

/* The largest interlaced image read whole (Adam7 needs every pass before a row is complete). */
#define IMAGE_MAX_INTERLACED_BYTES ((size_t)256 << 20)
/* The largest EXR block (a chunk's or a tile's height of rows, as float). */
#define IMAGE_MAX_BLOCK_BYTES ((size_t)256 << 20)

static int png_open(image_rows *r, const char *path, char *err, size_t errlen)
{
    if (!(r->f = fopen(path, "rb"))) {
        snprintf(err, errlen, "cannot open");
        return 1;
    }
    snprintf(r->msg, sizeof r->msg, "out of memory");
    r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, r, on_png_error, on_png_warning);
    r->pinfo = r->png ? png_create_info_struct(r->png) : NULL;
    if (!r->pinfo) {
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    if (setjmp(png_jmpbuf(r->png))) {
        snprintf(err, errlen, "not a readable PNG: %s", r->msg);
        return 1;
    }
    png_init_io(r->png, r->f);
    png_read_info(r->png, r->pinfo); /* the header: nothing of the image's size is allocated yet */
    png_uint_32 w = png_get_image_width(r->png, r->pinfo), h = png_get_image_height(r->png, r->pinfo);
    if (w > IMAGE_MAX_SIZE || h > IMAGE_MAX_SIZE) {
        snprintf(err, errlen, "%ux%u is larger than %d a side", (unsigned)w, (unsigned)h, IMAGE_MAX_SIZE);
        return 1;
    }
    /* OpenImageIO's gamma for associating alpha: none under an sRGB chunk, else 1/gAMA to hundredths */
    int intent;
    double file_gamma = 0;
    r->gamma = 1.0f;
    if (!png_get_sRGB(r->png, r->pinfo, &intent) && png_get_gAMA(r->png, r->pinfo, &file_gamma) && file_gamma > 0)
        r->gamma = roundf(100.0f * (float)(1.0 / file_gamma)) / 100.0f;
    r->interlaced = png_get_interlace_type(r->png, r->pinfo) != PNG_INTERLACE_NONE;
    png_set_expand(r->png); /* palette to RGB, gray below 8 bits to 8, tRNS to alpha */
    if (r->interlaced)
        png_set_interlace_handling(r->png);
    png_read_update_info(r->png, r->pinfo);
    r->depth = png_get_bit_depth(r->png, r->pinfo);
    int nch = png_get_channels(r->png, r->pinfo), type = png_get_color_type(r->png, r->pinfo);
    if (nch < 1 || nch > 4)
        png_error(r->png, "an unexpected channel count");
    r->alpha = (type & PNG_COLOR_MASK_ALPHA) ? nch - 1 : -1;
    r->rowbytes = png_get_rowbytes(r->png, r->pinfo);
    if (r->interlaced && r->rowbytes * h > IMAGE_MAX_INTERLACED_BYTES) {
        snprintf(err, errlen, "an interlaced %ux%u PNG is read whole, and %zu bytes is past diff's %zu", (unsigned)w,
                 (unsigned)h, r->rowbytes * h, IMAGE_MAX_INTERLACED_BYTES);
        return 1;
    }
    if (!(r->raw = malloc(r->rowbytes * (r->interlaced ? h : 1))))
        png_error(r->png, "out of memory");
    if (r->interlaced) {
        if (!(r->rows = malloc(h * sizeof *r->rows)))
            png_error(r->png, "out of memory");
        for (png_uint_32 y = 0; y < h; y++)
            r->rows[y] = r->raw + (size_t)y * r->rowbytes;
        png_read_image(r->png, r->rows);
    }
    static const char *const gray[2] = {"Y", "A"}, *const rgb[4] = {"R", "G", "B", "A"};
    image_info *in = &r->info;
    in->w = (int)w;
    in->h = (int)h;
    in->x = png_get_x_offset_pixels(r->png, r->pinfo); /* oFFs, as OpenImageIO reads it */
    in->y = png_get_y_offset_pixels(r->png, r->pinfo);
    in->nch = nch;
    in->bits = r->depth;
    for (int c = 0; c < nch; c++)
        snprintf(in->names[c], sizeof in->names[c], "%s", nch <= 2 ? gray[c] : rgb[c]);
    return 0;
}

/* A row's values as OpenImageIO reads them: v/255 or v/65535, the colour
 * multiplied by alpha in the integers ((v * a) / max), through the file's
 * gamma where it has one. */
static void png_convert(const image_rows *r, const unsigned char *raw, float *out)
{
    int nch = r->info.nch, a = r->alpha;
    unsigned max = r->depth == 16 ? 65535u : 255u;
    float scale = r->depth == 16 ? 1.0f / 65535.0f : 1.0f / 255.0f, inv_max = 1.0f / (float)max;
    for (int x = 0; x < r->info.w; x++) {
        unsigned v[4];
        size_t i = (size_t)x * (size_t)nch;
        for (int c = 0; c < nch; c++)
            v[c] = r->depth == 16 ? (unsigned)(raw[2 * (i + c)] << 8 | raw[2 * (i + c) + 1]) : raw[i + c];
        if (a >= 0) {
            float assoc = r->gamma == 1.0f ? 0 : powf((float)v[a] * inv_max, r->gamma);
            for (int c = 0; c < nch; c++)
                if (c != a)
                    v[c] = r->gamma == 1.0f ? v[c] * v[a] / max : (unsigned)((float)v[c] * assoc);
        }
        for (int c = 0; c < nch; c++)
            out[i + c] = (float)v[c] * scale;
    }
}

static int png_row(image_rows *r, float *out, char *err, size_t errlen)
{
    if (setjmp(png_jmpbuf(r->png))) {
        snprintf(err, errlen, "not a readable PNG: %s", r->msg);
        return 1;
    }
    const unsigned char *raw = r->raw;
    if (r->interlaced)
        raw += (size_t)r->next * r->rowbytes;
    else
        png_read_row(r->png, r->raw, NULL);
    png_convert(r, raw, out);
    return 0;
}

/* --- EXR --- */

static void exr_quiet(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    (void)ctxt; (void)code; (void)msg;
}

/* OpenImageIO's channel order (exrinput.cpp): by layer (the name up to its
 * last '.', none first), then the names it knows in this order (any case),
 * then the rest by name. */
static int special_rank(const char *name)
{
    static const char *const special[] = {"R", "Red", "G", "Green", "B", "Blue", "Y", "real", "imag", "A", "Alpha",
                                          "AR", "RA", "AG", "GA", "AB", "BA", "Z", "Depth", "Zback"};
    const char *dot = strrchr(name, '.'), *base = dot ? dot + 1 : name;
    for (int i = 0; i < (int)(sizeof special / sizeof special[0]); i++)
        if (strcasecmp(base, special[i]) == 0)
            return i;
    return 1000;
}

static int channel_before(const char *a, const char *b)
{
    const char *da = strrchr(a, '.'), *db = strrchr(b, '.');
    size_t la = da ? (size_t)(da - a) : 0, lb = db ? (size_t)(db - b) : 0;
    int c = strncmp(a, b, la < lb ? la : lb);
    if (la != lb || c)
        return c ? c < 0 : la < lb;
    int ra = special_rank(a), rb = special_rank(b);
    if (ra != rb)
        return ra < rb;
    return strcmp(a, b) < 0;
}

static int exr_open(image_rows *r, const char *path, char *err, size_t errlen)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_quiet; /* our own one-line message instead of the library's */
    exr_result_t e = exr_start_read(&r->exr, path, &init);
    if (e) {
        snprintf(err, errlen, "not a readable EXR: %s", exr_get_default_error_message(e));
        return 1;
    }
    r->exr_open = 1;
    exr_storage_t storage;
    exr_attr_box2i_t dw;
    const exr_attr_chlist_t *ch;
    if ((e = exr_get_storage(r->exr, 0, &storage)) || (e = exr_get_data_window(r->exr, 0, &dw)) ||
        (e = exr_get_channels(r->exr, 0, &ch))) {
        snprintf(err, errlen, "not a readable EXR: %s", exr_get_default_error_message(e));
        return 1;
    }
    if (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED) {
        snprintf(err, errlen, "a deep EXR, which diff does not read");
        return 1;
    }
    long w = (long)dw.max.x - dw.min.x + 1, h = (long)dw.max.y - dw.min.y + 1;
    if (w < 1 || h < 1 || w > IMAGE_MAX_SIZE || h > IMAGE_MAX_SIZE) {
        snprintf(err, errlen, "its data window %ldx%ld is empty or larger than %d a side", w, h, IMAGE_MAX_SIZE);
        return 1;
    }
    if (ch->num_channels < 1 || ch->num_channels > IMAGE_MAX_CHANNELS) {
        snprintf(err, errlen, "it has %d channels; diff reads 1 to %d", ch->num_channels, IMAGE_MAX_CHANNELS);
        return 1;
    }
    image_info *in = &r->info;
    in->x = dw.min.x;
    in->y = dw.min.y;
    in->w = (int)w;
    in->h = (int)h;
    in->nch = ch->num_channels;
    in->bits = 32;
    int sorted[IMAGE_MAX_CHANNELS];
    for (int i = 0; i < in->nch; i++) {
        const exr_attr_chlist_entry_t *c = &ch->entries[i];
        if (c->x_sampling != 1 || c->y_sampling != 1 || c->pixel_type == EXR_PIXEL_UINT) {
            snprintf(err, errlen, "its channel %.40s is %s, which diff does not read", c->name.str,
                     c->pixel_type == EXR_PIXEL_UINT ? "uint" : "subsampled");
            return 1;
        }
        int k = i; /* insertion into OpenImageIO's order */
        while (k > 0 && channel_before(c->name.str, ch->entries[sorted[k - 1]].name.str)) {
            sorted[k] = sorted[k - 1];
            k--;
        }
        sorted[k] = i;
    }
    for (int k = 0; k < in->nch; k++) {
        r->order[sorted[k]] = k;
        snprintf(in->names[k], sizeof in->names[k], "%s", ch->entries[sorted[k]].name.str);
    }
    r->tiled = storage == EXR_STORAGE_TILED;
    int32_t tw = 0, th = 0;
    if (r->tiled ? (e = exr_get_tile_sizes(r->exr, 0, 0, 0, &tw, &th)) : (e = exr_get_scanlines_per_chunk(r->exr, 0, &th))) {
        snprintf(err, errlen, "not a readable EXR: %s", exr_get_default_error_message(e));
        return 1;
    }
    if (th < 1 || th > 65536 || (r->tiled && tw < 1)) {
        snprintf(err, errlen, "its chunks of %d rows are not readable", (int)th);
        return 1;
    }
    r->lines = th;
    r->tile_w = tw;
    r->ch = ch;
    size_t block = (size_t)th * (size_t)w * (size_t)in->nch * sizeof *r->block;
    if (block > IMAGE_MAX_BLOCK_BYTES) {
        snprintf(err, errlen, "its chunks of %d rows of %ldx%d values are %zu bytes as float, past diff's %zu", (int)th, w,
                 in->nch, block, IMAGE_MAX_BLOCK_BYTES);
        return 1;
    }
    if (!(r->block = calloc((size_t)th * (size_t)w * (size_t)in->nch, sizeof *r->block))) {
        snprintf(err, errlen, "out of memory for %d rows", (int)th);
        return 1;
    }
    r->block_y0 = 0;
    r->block_n = 0;
    return 0;
}

/* Decode one chunk into the block, at its place: its first column x and its
 * first row y in the block (a tile's start_x and start_y are its indices in
 * OpenEXR 3.1, so the caller says where it is). */
static int exr_chunk(image_rows *r, const exr_chunk_info_t *ci, long x, long y, char *err, size_t errlen)
{
    image_info *in = &r->info;
    exr_result_t e = r->dec_ready ? exr_decoding_update(r->exr, 0, ci, &r->dec) : exr_decoding_initialize(r->exr, 0, ci, &r->dec);
    if (e) {
        snprintf(err, errlen, "a damaged chunk: %s", exr_get_default_error_message(e));
        return 1;
    }
    int first = !r->dec_ready;
    r->dec_ready = 1;
    if (y < 0 || y + ci->height > r->lines || x < 0 || x + ci->width > in->w) {
        snprintf(err, errlen, "a chunk outside its data window");
        return 1;
    }
    size_t line = (size_t)in->w * (size_t)in->nch;
    for (int c = 0; c < r->dec.channel_count; c++) {
        int k = -1; /* by the file's full name (in->names may be cut short) */
        for (int i = 0; i < in->nch && k < 0; i++)
            if (strcmp(r->dec.channels[c].channel_name, r->ch->entries[i].name.str) == 0)
                k = r->order[i];
        if (k < 0) {
            r->dec.channels[c].decode_to_ptr = NULL;
            continue;
        }
        r->dec.channels[c].decode_to_ptr = (uint8_t *)(r->block + (size_t)y * line + (size_t)x * (size_t)in->nch + (size_t)k);
        r->dec.channels[c].user_pixel_stride = in->nch * (int32_t)sizeof(float);
        r->dec.channels[c].user_line_stride = (int32_t)(line * sizeof(float));
        r->dec.channels[c].user_data_type = EXR_PIXEL_FLOAT;
        r->dec.channels[c].user_bytes_per_element = sizeof(float);
    }
    if ((first && (e = exr_decoding_choose_default_routines(r->exr, 0, &r->dec))) || (e = exr_decoding_run(r->exr, 0, &r->dec))) {
        snprintf(err, errlen, "cannot decode: %s", exr_get_default_error_message(e));
        return 1;
    }
    return 0;
}

/* The block of rows from y0 (0 the top): a scanline chunk, or a row of tiles. */
static int exr_block(image_rows *r, int y0, char *err, size_t errlen)
{
    image_info *in = &r->info;
    r->block_y0 = y0;
    r->block_n = in->h - y0 < r->lines ? in->h - y0 : r->lines;
    exr_chunk_info_t ci;
    exr_result_t e;
    if (!r->tiled) {
        if ((e = exr_read_scanline_chunk_info(r->exr, 0, in->y + y0, &ci))) {
            snprintf(err, errlen, "a damaged chunk: %s", exr_get_default_error_message(e));
            return 1;
        }
        if (ci.start_y - in->y != y0) {
            snprintf(err, errlen, "a chunk outside its data window");
            return 1;
        }
        return exr_chunk(r, &ci, 0, 0, err, errlen);
    }
    int ty = y0 / r->lines, nx = (in->w + r->tile_w - 1) / r->tile_w;
    for (int tx = 0; tx < nx; tx++) {
        if ((e = exr_read_tile_chunk_info(r->exr, 0, tx, ty, 0, 0, &ci))) {
            snprintf(err, errlen, "a damaged tile: %s", exr_get_default_error_message(e));
            return 1;
        }
        if (exr_chunk(r, &ci, (long)tx * r->tile_w, 0, err, errlen))
            return 1;
    }
    return 0;
}

static int exr_row(image_rows *r, float *out, char *err, size_t errlen)
{
    if (r->next >= r->block_y0 + r->block_n && exr_block(r, r->next, err, errlen))
        return 1;
    size_t line = (size_t)r->info.w * (size_t)r->info.nch;
    memcpy(out, r->block + (size_t)(r->next - r->block_y0) * line, line * sizeof *out);
    return 0;
}

/* --- either --- */

int image_rows_open(const char *path, image_rows **out, image_info *info, char *err, size_t errlen)
{
    *out = NULL;
    image_kind kind = image_sniff(path, err, errlen);
    if (kind == IMAGE_UNREADABLE)
        return 1;
    image_rows *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    if (kind == IMAGE_PNG ? png_open(r, path, err, errlen) : exr_open(r, path, err, errlen)) {
        image_rows_close(r);
        return 1;
    }
    if (labs((long)r->info.x) > IMAGE_MAX_ORIGIN || labs((long)r->info.y) > IMAGE_MAX_ORIGIN) {
        snprintf(err, errlen, "its data window starts at (%d, %d), past %d from (0, 0)", r->info.x, r->info.y,
                 IMAGE_MAX_ORIGIN);
        image_rows_close(r);
        return 1;
    }
    *info = r->info;
    *out = r;
    return 0;
}

int image_rows_read(image_rows *r, float *row, char *err, size_t errlen)
{
    if (r->next >= r->info.h) {
        snprintf(err, errlen, "no more rows");
        return 1;
    }
    int rc = r->png ? png_row(r, row, err, errlen) : exr_row(r, row, err, errlen);
    r->next++;
    return rc;
}

void image_rows_close(image_rows *r)
{
    if (!r)
        return;
    if (r->png)
        png_destroy_read_struct(&r->png, &r->pinfo, NULL);
    if (r->f)
        fclose(r->f);
    if (r->dec_ready)
        exr_decoding_destroy(r->exr, &r->dec);
    if (r->exr_open)
        exr_finish(&r->exr);
    free(r->raw);
    free(r->rows);
    free(r->block);
    free(r);
}
