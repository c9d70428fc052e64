/* cmd_render.c - `shellrender render [SCENE]`: the software rasterizer to
 * PNG (8-bit sRGB) or EXR (float linear RGB), chosen by the extension, or
 * with --pipeline integer the targets' integer pipeline (nrm/fixed_raster.h), with
 * --pipeline fpu the FPU targets' float pipeline on the same scene (nrm/float_raster.h); the
 * summary line, or its JSON or CSV. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "fixed/fixed_render.h"
#include "input/scene_source.h"
#include "io/image_io.h"
#include "io/json_out.h"
#include "io/output_file.h"
#include "io/report.h"
#include "nrm/raster.h"
#include "opts/render_request.h"
#include "progress.h"
#include "timing.h"

enum { OPT_NORMALS_OUT = 0x200, OPT_NORMALS, OPT_WEIGHT, OPT_PIPELINE, OPT_COSTS, OPT_TARGET };

static const cli_opt opts[] = {
    {'o', 'o', "output", CLI_ARG, "FILE", "the image: .png (8-bit sRGB) or .exr (float, linear)", "render.png", NULL},
    REQ_OPT_METHOD,
    REQ_OPT_FORMAT,
    REQ_OPT_TOLERANCE,
    REQ_OPT_SIZE,
    REQ_OPT_THREADS,
    {OPT_NORMALS_OUT, 0, "normals-out", CLI_ARG, "FILE", "also the shaded normals, as an EXR", NULL, NULL},
    REQ_OPT_NOPERSPECTIVE,
    {OPT_NORMALS, 0, "normals", CLI_ARG, "MODE", "the normals: keep, flat, or smooth[=DEG] (a crease angle)", "keep", NULL},
    {OPT_WEIGHT, 0, "weight", CLI_ARG, "W", "smooth normals' weights: uniform, area, angle or max", "angle", NULL},
    {OPT_PIPELINE, 0, "pipeline", CLI_ARG, "P", "float; integer, fpu: the firmware's (PNG, 1 thread)", "float", NULL},
    {OPT_COSTS, 0, "costs", CLI_ARG, "FILE", "with --pipeline integer --method auto: a target's instruction counts", NULL, NULL},
    {OPT_TARGET, 0, "target", CLI_ARG, "NAME", "with --pipeline integer --method auto: NAME's cycles (methods --target)", NULL, NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_ALLOW_OUTSIDE,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_render = {
    "render", "[SCENE]", "Draw SCENE with the software rasterizer into a PNG or EXR image.",
    "SCENE: a name from data/ (shellrender scene --list), a .gltf or .glb file; default: a sphere.\n"
    "--method auto picks, per span, the cheapest method and format whose error bound (angle to nlerp plus\n"
    "length error) meets --tolerance, and reports the shares it chose.\n"
    "--pipeline integer draws as the targets' firmware does (nrm/fixed_raster.h: the scene baked to\n"
    "fixed point, RGB565 in strips); there --size defaults to 160x128 (at most 512x512), --format to\n"
    "q2.13, and --method auto plans by --target NAME's measured table in its cycles, or by --costs FILE\n"
    "(tools/target/run_costs.sh --raw) in instructions, or in NAME's cycles with both.\n"
    "--pipeline fpu draws as the M4F's float firmware does (nrm/float_raster.h: the same baked scene and\n"
    "coverage, the spans and pixels in float), with --method's normalizer per pixel (format f32).\n",
    opts, CLI_EXITS_SCENE, 0};

static cJSON *stats_json(const char *scene, const char *out, const render_request *req, const nrm_raster_options *ro,
                         const nrm_auto_plan *plan, const nrm_render_stats *st, double ms)
{
    cJSON *o = cJSON_CreateObject();
    json_string(o, "scene", scene);
    cJSON_AddStringToObject(o, "output", out);
    cJSON_AddStringToObject(o, "pipeline", "float");
    cJSON_AddNumberToObject(o, "width", req->w);
    cJSON_AddNumberToObject(o, "height", req->h);
    cJSON_AddStringToObject(o, "method", plan ? "auto" : nrm_method_name(ro->kernel.method));
    json_string(o, "format", plan ? NULL : nrm_format_name(ro->kernel.format));
    json_string(o, "tolerance", plan ? req->tolerance : NULL);
    cJSON_AddNumberToObject(o, "threads", ro->threads);
    cJSON_AddBoolToObject(o, "perspective", ro->perspective);
    json_count(o, "triangles_drawn", st->triangles_drawn);
    json_count(o, "pixels_shaded", st->pixels_shaded);
    json_count(o, "pixels_passed", st->pixels_passed);
    json_number(o, "ms", ms);
    cJSON *shares = cJSON_AddArrayToObject(o, "auto");
    for (size_t i = 0; plan && i < NRM_AUTO_MAX_CANDIDATES; i++)
        if (st->auto_spans[i]) {
            const nrm_kernel *k = nrm_auto_plan_candidate(plan, i);
            cJSON *c = cJSON_CreateObject();
            cJSON_AddStringToObject(c, "method", nrm_method_name(k->method));
            cJSON_AddStringToObject(c, "format", nrm_format_name(k->format));
            json_count(c, "spans", st->auto_spans[i]);
            json_count(c, "pixels", st->auto_pixels[i]);
            cJSON_AddItemToArray(shares, c);
        }
    return o;
}

int cmd_render(int argc, char **argv)
{
    const char *out = "render.png", *normals_out = NULL, *arg;
    target_costs_opt costs = {NULL, NULL};
    int integer = 0, fpu = 0, size_given = 0, format_given = 0, threads_given = 0, c, rc;
    render_request req;
    report_dest d = {0};
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    cli_parser p;
    render_request_init(&req);
    cli_parse_begin(&p, &cli_cmd_render, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        size_given |= c == REQ_SIZE;
        format_given |= c == REQ_FORMAT;
        threads_given |= c == REQ_THREADS;
        if ((rc = render_request_option("render", &req, c, arg)) >= 0) {
            if (rc) return rc;
            continue;
        }
        switch (c) {
        case 'o': out = arg; break;
        case OPT_NORMALS_OUT: normals_out = arg; break;
        case OPT_COSTS: costs.file = arg; break;
        case OPT_TARGET: costs.target = arg; break;
        case OPT_PIPELINE:
            if (strcmp(arg, "integer") && strcmp(arg, "float") && strcmp(arg, "fpu"))
                return cli_fail(EXIT_USAGE, "render", "bad --pipeline '%s': expected float, integer or fpu", arg);
            fpu = strcmp(arg, "fpu") == 0;
            integer = strcmp(arg, "integer") == 0 || fpu;
            break;
        case OPT_NORMALS: if ((rc = scene_parse_normals("render", arg, &no))) return rc; break;
        case OPT_WEIGHT: if ((rc = scene_parse_weight("render", arg, &no))) return rc; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 1)))
        return rc;
    const char *scene = p.nops ? p.ops[0] : NULL;
    if ((rc = cli_check_color_names("render", out, normals_out)))
        return rc;
    if ((rc = render_request_tolerance("render", &req)))
        return rc;
    if (integer && !size_given) { /* the target's screen, an ST7735's */
        req.w = 160;
        req.h = 128;
    }
    if (integer && !fpu && format_given && req.kernel.format == NRM_FORMAT_F32)
        return cli_fail(EXIT_USAGE, "render", "--pipeline integer runs in q2.13 or q16.16, not f32 (--pipeline fpu runs in f32)");
    if (integer && threads_given && req.threads != 1)
        return cli_fail(EXIT_USAGE, "render", "--pipeline %s draws on one thread, as the firmware does, not %d", fpu ? "fpu" : "integer",
                        req.threads);
    if (integer)
        return fixed_render_main("render", &req, fpu, scene, &no, out, normals_out, &costs, &d);
    if (costs.file || costs.target)
        return cli_fail(EXIT_USAGE, "render", "%s goes with --pipeline integer", costs.target ? "--target" : "--costs");
    if ((rc = render_request_check("render", &req)))
        return rc;
    if (cli_args_only)
        return 0;
    output_input(scene);
    if ((rc = output_check("render", out)) || (normals_out && (rc = output_check("render", normals_out))) ||
        (rc = report_check("render", &d)))
        return rc;
    nrm_scene *s;
    if ((rc = scene_open("render", scene, &no, &s)))
        return rc;
    if ((rc = scene_check_fill("render", scene, s, req.w, req.h))) {
        nrm_scene_destroy(s);
        return rc;
    }
    nrm_raster_options ro;
    nrm_auto_plan *plan;
    double tol, length_weight;
    if ((rc = render_request_options("render", &req, s, &ro, &plan, &tol, &length_weight))) {
        nrm_scene_destroy(s);
        return rc;
    }
    int w = req.w, h = req.h;
    /* only what the outputs need: 8-bit colour for PNG, float for EXR, normals for --normals-out */
    unsigned flags = (cli_ends_with(out, ".exr") ? NRM_FB_COLOR_FLOAT : NRM_FB_COLOR_SRGB8) |
                     (normals_out ? NRM_FB_NORMALS : 0u);
    nrm_framebuffer *fb = nrm_framebuffer_create_with(w, h, flags);
    if (!fb) {
        nrm_scene_destroy(s);
        nrm_auto_plan_destroy(plan);
        return cli_fail(EXIT_INTERNAL, "render", "out of memory for a %dx%d framebuffer", w, h);
    }
    nrm_render_stats st;
    char what[64];
    snprintf(what, sizeof what, "drawing %dx%d", w, h);
    progress_begin("render", what);
    double t0 = cli_now_ms();
    nrm_status r = nrm_render(s, &ro, fb, &st);
    double ms = cli_now_ms() - t0;
    nrm_scene_destroy(s);
    if (r != NRM_OK) {
        nrm_framebuffer_destroy(fb);
        nrm_auto_plan_destroy(plan);
        return cli_fail(r == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, "render", "%s", nrm_strerror(r));
    }
    progress_set("writing %s", out);
    rc = cli_write_color("render", out, fb);
    if (!rc && normals_out) {
        image_rgbf im = {w, h, nrm_framebuffer_normals(fb)};
        rc = output_commit("render", normals_out, image_write_exr, &im);
    }
    progress_end();
    nrm_framebuffer_destroy(fb);
    if (!rc && report_text_wanted(&d)) {
        printf("%dx%d, %zu triangles drawn, %zu pixels shaded (%zu passed the depth test), %.2f ms (%s, %s%s, %d thread%s) -> %s\n",
               w, h, st.triangles_drawn, st.pixels_shaded, st.pixels_passed, ms,
               plan ? "auto" : nrm_method_name(ro.kernel.method), plan ? "tolerance " : "",
               plan ? req.tolerance : nrm_format_name(ro.kernel.format), ro.threads, ro.threads == 1 ? "" : "s", out);
        if (plan)
            cli_auto_report(stdout, plan, &st);
    }
    if (!rc && (d.json || d.csv))
        rc = report_write("render", &d, stats_json(scene, out, &req, &ro, plan, &st, ms), NULL, NULL);
    nrm_auto_plan_destroy(plan);
    return rc;
}
