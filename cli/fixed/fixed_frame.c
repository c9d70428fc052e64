/* fixed_frame.c - a baked scene drawn on the host by the integer pipeline,
 * in strips of FIXED_STRIP_ROWS, as the firmware draws it in its own strips. */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "fixed/fixed_frame.h"
#include "io/image_io.h"
#include "io/output_file.h"
#include "nrm/float_raster.h"

nrm_status fixed_frame_draw(const nrm_baked *b, nrm_fxr_kernel k, const nrm_fxr_plan *plan, int want_linear,
                            fixed_frame *out)
{
    const nrm_fxr_scene *s = &b->scene;
    size_t n = (size_t)s->width * (size_t)s->height, strip = (size_t)s->width * FIXED_STRIP_ROWS;
    memset(out, 0, sizeof *out);
    out->w = s->width;
    out->h = s->height;
    out->rgb565 = malloc(n * sizeof *out->rgb565);
    out->linear = want_linear ? malloc(3 * n * sizeof *out->linear) : NULL;
    out->normal = want_linear ? malloc(3 * n * sizeof *out->normal) : NULL;
    int fl = k.format == NRM_FORMAT_F32 && !plan; /* the float pipeline, k.norm per pixel */
    nrm_fxr_screen_vertex *sv = malloc((s->vertex_count + 1) * sizeof *sv);
    nrm_flr_vertex *fv = fl ? malloc((s->vertex_count + 1) * sizeof *fv) : NULL;
    uint16_t *depth = malloc(strip * sizeof *depth);
    int32_t *xyz = malloc(3 * (size_t)s->width * sizeof *xyz);
    nrm_status st = NRM_E_NOMEM;
    if (out->rgb565 && ((out->linear && out->normal) || !want_linear) && sv && (fv || !fl) && depth && xyz &&
        (st = nrm_fxr_transform(s, sv)) == NRM_OK && (!fl || (st = nrm_flr_vertices(s, sv, fv)) == NRM_OK)) {
        out->stats.triangles_undrawable = nrm_fxr_undrawable(s, sv);
        for (int y0 = 0; y0 < s->height && st == NRM_OK; y0 += FIXED_STRIP_ROWS) {
            size_t at = (size_t)y0 * (size_t)s->width;
            nrm_fxr_strip buf = {out->rgb565 + at, depth, xyz, xyz + s->width, xyz + 2 * s->width,
                                 out->linear ? out->linear + 3 * at : NULL, out->normal ? out->normal + 3 * at : NULL};
            st = fl ? nrm_flr_draw_strip(s, sv, fv, (nrm_normalizer)k.norm, y0, FIXED_STRIP_ROWS, &buf, &out->stats)
                    : nrm_fxr_draw_strip(s, sv, k, plan, y0, FIXED_STRIP_ROWS, &buf, &out->stats);
        }
    }
    free(sv);
    free(fv);
    free(depth);
    free(xyz);
    if (st != NRM_OK)
        fixed_frame_free(out);
    return st;
}

void fixed_frame_free(fixed_frame *f)
{
    free(f->rgb565);
    free(f->linear);
    free(f->normal);
    f->rgb565 = NULL;
    f->linear = NULL;
    f->normal = NULL;
}

nrm_method fixed_stats_method(int j)
{
    return j < NRM_SPAN_KIND_COUNT ? (nrm_method){(nrm_span_kind)j, NRM_CLASSICAL}
                                   : (nrm_method){NRM_SPAN_NLERP, (nrm_normalizer)(j - NRM_SPAN_KIND_COUNT)};
}

void fixed_frame_rgb8(const fixed_frame *f, uint8_t *rgb)
{
    for (size_t i = 0; i < (size_t)f->w * (size_t)f->h; i++) {
        unsigned v = f->rgb565[i], r = v >> 11, g = (v >> 5) & 63, b = v & 31;
        rgb[3 * i] = (uint8_t)((r * 255 + 15) / 31);
        rgb[3 * i + 1] = (uint8_t)((g * 255 + 31) / 63);
        rgb[3 * i + 2] = (uint8_t)((b * 255 + 15) / 31);
    }
}

int fixed_frame_write_png(const char *cmd, const char *path, const fixed_frame *f)
{
    uint8_t *rgb = malloc(3 * (size_t)f->w * (size_t)f->h);
    if (!rgb)
        return cli_fail(EXIT_INTERNAL, cmd, "out of memory for the %dx%d image", f->w, f->h);
    fixed_frame_rgb8(f, rgb);
    image_rgb8 im = {f->w, f->h, rgb};
    int rc = output_commit(cmd, path, image_write_png, &im);
    free(rgb);
    return rc;
}
