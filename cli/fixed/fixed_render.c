/* fixed_render.c - `shellrender render --pipeline integer` and `--pipeline fpu`. */
#include <stdio.h>
#include "cli.h"
#include "fixed/fixed_frame.h"
#include "fixed/fixed_render.h"
#include "fixed/target_plan.h"
#include "io/json_out.h"
#include "io/output_file.h"
#include "nrm/methods.h"

/* The kernel the options ask for: --format f32 (the default) means q2.13 in
 * the integer pipeline; the fpu pipeline's kernel is f32, nlerp by --method's normalizer. */
static int check_options(const char *cmd, const render_request *req, int fpu, const char *out, const char *normals_out,
                         const target_costs_opt *costs, nrm_fxr_kernel *k)
{
    nrm_format f = req->kernel.format == NRM_FORMAT_F32 && !fpu ? NRM_FORMAT_Q2_13 : req->kernel.format;
    int rc;
    if (fpu && (req->is_auto || f != NRM_FORMAT_F32 || req->kernel.method.span != NRM_SPAN_NLERP))
        return cli_fail(EXIT_USAGE, cmd, "--pipeline fpu takes a normalizer (nlerp's: classical, newton, taylor, fastinv...) in f32, "
                        "not %s", req->is_auto ? "auto" : f != NRM_FORMAT_F32 ? nrm_format_name(f) : nrm_method_name(req->kernel.method));
    if (!cli_ends_with(out, ".png"))
        return cli_fail(EXIT_USAGE, cmd, "bad -o '%s': the integer pipeline writes PNG (RGB565 expanded)", out);
    if (normals_out)
        return cli_fail(EXIT_USAGE, cmd, "--normals-out goes with the float pipeline");
    if (!req->perspective)
        return cli_fail(EXIT_USAGE, cmd, "--noperspective goes with the float pipeline");
    if (req->w > NRM_FXR_MAX_SIZE || req->h > NRM_FXR_MAX_SIZE)
        return cli_fail(EXIT_USAGE, cmd, "bad --size %dx%d: the integer pipeline draws at most %dx%d", req->w, req->h,
                        NRM_FXR_MAX_SIZE, NRM_FXR_MAX_SIZE);
    const target_info *t;
    if (req->is_auto != (costs->file || costs->target))
        return cli_fail(EXIT_USAGE, cmd, req->is_auto ? "--method auto with --pipeline integer needs --target NAME or --costs FILE"
                                                      : "--target and --costs go with --method auto");
    if (costs->target && (rc = target_find(cmd, costs->target, &t)))
        return rc;
    if (!req->is_auto && !fpu && !nrm_format_supports(f, req->kernel.method))
        return cli_fail(EXIT_USAGE, cmd, "%s does not run in %s", nrm_method_name(req->kernel.method), nrm_format_name(f));
    *k = (nrm_fxr_kernel){(uint8_t)f, (uint8_t)req->kernel.method.span, (uint8_t)req->kernel.method.norm};
    return 0;
}

/* The spans each kernel took, where a plan chose. */
static void report_plan(const nrm_fxr_stats *st)
{
    printf("auto: %u spans;", st->spans);
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        for (int j = 0; j < NRM_SPAN_KIND_COUNT + NRM_NORMALIZER_COUNT; j++)
            if (st->kernel_spans[f][j]) {
                nrm_method m = fixed_stats_method(j);
                printf(" %s/%s %.1f%%;", nrm_method_name(m), nrm_format_name((nrm_format)f),
                       100.0 * st->kernel_spans[f][j] / (st->spans ? st->spans : 1));
            }
    putchar('\n');
}

/* The run as JSON (docs/json.md: render, integer pipeline). */
static cJSON *stats_json(const char *scene, const char *out, const render_request *req, int fpu, nrm_fxr_kernel k,
                         const fixed_frame *fr)
{
    cJSON *o = cJSON_CreateObject();
    nrm_method m = {(nrm_span_kind)k.span, (nrm_normalizer)k.norm};
    json_string(o, "scene", scene);
    cJSON_AddStringToObject(o, "output", out);
    cJSON_AddStringToObject(o, "pipeline", fpu ? "fpu" : "integer");
    cJSON_AddNumberToObject(o, "width", fr->w);
    cJSON_AddNumberToObject(o, "height", fr->h);
    cJSON_AddStringToObject(o, "method", req->is_auto ? "auto" : nrm_method_name(m));
    json_string(o, "format", req->is_auto ? NULL : nrm_format_name((nrm_format)k.format));
    json_string(o, "tolerance", req->is_auto ? req->tolerance : NULL);
    cJSON_AddNumberToObject(o, "threads", 1);
    cJSON_AddBoolToObject(o, "perspective", 1);
    json_count(o, "spans", fr->stats.spans);
    json_count(o, "spans_specular_skipped", fr->stats.specular_skipped);
    json_count(o, "pixels_shaded", fr->stats.pixels);
    json_count(o, "triangles_undrawable", fr->stats.triangles_undrawable);
    cJSON *shares = cJSON_AddArrayToObject(o, "auto");
    for (int f = 0; req->is_auto && f < NRM_FORMAT_COUNT; f++)
        for (int j = 0; j < NRM_SPAN_KIND_COUNT + NRM_NORMALIZER_COUNT; j++)
            if (fr->stats.kernel_spans[f][j]) {
                nrm_method mj = fixed_stats_method(j);
                cJSON *c = cJSON_CreateObject();
                cJSON_AddStringToObject(c, "method", nrm_method_name(mj));
                cJSON_AddStringToObject(c, "format", nrm_format_name((nrm_format)f));
                json_count(c, "spans", fr->stats.kernel_spans[f][j]);
                cJSON_AddItemToArray(shares, c);
            }
    return o;
}

int fixed_render_main(const char *cmd, const render_request *req, int fpu, const char *scene, const normals_opt *no,
                      const char *out, const char *normals_out, const target_costs_opt *costs, const report_dest *d)
{
    nrm_fxr_kernel k;
    int rc = check_options(cmd, req, fpu, out, normals_out, costs, &k);
    if (rc || cli_args_only)
        return rc;
    output_input(scene);
    if ((rc = output_check(cmd, out)) || (rc = report_check(cmd, d)))
        return rc;
    nrm_scene *s;
    if ((rc = scene_open(cmd, scene, no, &s)))
        return rc;
    static target_costs tc;
    static target_plan tp;
    if (req->is_auto && ((rc = target_costs_open(cmd, costs, &tc)) || (rc = target_plan_build(cmd, &tc, req->tolerance, s, &tp)))) {
        nrm_scene_destroy(s);
        return rc;
    }
    nrm_baked *b;
    nrm_status st = nrm_bake(s, req->w, req->h, &b);
    nrm_scene_destroy(s);
    if (st != NRM_OK)
        return cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, cmd, "%s: the scene does not fit the integer pipeline: %s",
                        scene ? scene : "the built-in sphere", nrm_strerror(st));
    target_choice ch;
    if (req->is_auto && (rc = target_plan_settle(cmd, &tc, req->tolerance, b, &tp, &ch))) {
        nrm_baked_destroy(b);
        return rc;
    }
    fixed_frame fr;
    st = fixed_frame_draw(b, k, req->is_auto ? &tp.plan : NULL, 0, &fr);
    nrm_baked_destroy(b);
    if (st != NRM_OK)
        return cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, cmd, "%s", nrm_strerror(st));
    rc = fixed_frame_write_png(cmd, out, &fr);
    if (!rc && report_text_wanted(d)) {
        nrm_method m = {(nrm_span_kind)k.span, (nrm_normalizer)k.norm};
        printf("%dx%d, %s pipeline, %u spans (%u skipped the specular), %u pixels shaded, %u triangles not drawable "
               "(%s, %s%s) -> %s\n",
               fr.w, fr.h, fpu ? "fpu" : "integer", fr.stats.spans, fr.stats.specular_skipped, fr.stats.pixels,
               fr.stats.triangles_undrawable,
               req->is_auto ? "auto" : nrm_method_name(m), req->is_auto ? "tolerance " : "",
               req->is_auto ? req->tolerance : nrm_format_name((nrm_format)k.format), out);
        if (req->is_auto && ch.single)
            printf("auto: one method, its spans %.3f of the plan's with its picks in the target's costs\n",
                   ch.single_cost / ch.plan_cost);
        if (req->is_auto)
            report_plan(&fr.stats);
    }
    if (!rc && (d->json || d->csv))
        rc = report_write(cmd, d, stats_json(scene, out, req, fpu, k, &fr), NULL, NULL);
    fixed_frame_free(&fr);
    return rc;
}
