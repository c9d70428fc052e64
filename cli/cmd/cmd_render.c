/* cmd_render.c - `shellrender render [SCENE] [-o FILE] [--method NAME] [--format F]
 * [--size WxH] [--threads N] [--normals-out FILE.exr] [--noperspective]
 * [--normals MODE] [--weight W]`: the software rasterizer to PNG (8-bit
 * sRGB) or EXR (float linear RGB), chosen by the extension. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "io/image_io.h"
#include "nrm/raster.h"
#include "io/output_file.h"
#include "input/scene_source.h"
#include "opts/render_request.h"
#include "timing.h"
#include "fixed/fixed_render.h"

static const char *const help =
    "usage: shellrender render [SCENE] [-o FILE.png|FILE.exr] [--method NAME] [--format f32|q2.13|q16.16]\n"
    "                          [--size WxH] [--threads N] [--normals-out FILE.exr] [--noperspective]\n"
    "                          [--normals keep|flat|smooth[=DEG]] [--weight uniform|area|angle|max]\n"
    "       shellrender render ... --method auto --tolerance 0.05deg|0.5lv\n"
    "       shellrender render ... --pipeline integer [--format q2.13|q16.16] [--costs FILE]\n"
    "Draw SCENE (default: the built-in sphere) with the software rasterizer, the\n"
    "normals of every span from --method (default classical).  Defaults: -o\n"
    "render.png, --size 640x480, one thread per core, perspective-correct.\n"
    "--method auto picks, per span, the cheapest method and format whose error\n"
    "bound (angle to nlerp plus length error) meets the tolerance.\n"
    "--pipeline integer draws with the integer pipeline of a Cortex-M0 target\n"
    "(nrm/fixed_raster.h: the scene baked to fixed point, RGB565 in strips; PNG\n"
    "only, one thread; there --size defaults to 160x128, at most 512x512, and\n"
    "--format to q2.13).  Its --method auto plans by the target's instruction\n"
    "counts: --costs FILE, the output of tools/target/run_m0.sh --raw.\n";

int cmd_render(int argc, char **argv)
{
    static const struct option opts[] = {
        {"output", required_argument, 0, 'o'}, REQ_OPTION_METHOD, REQ_OPTION_FORMAT, REQ_OPTION_SIZE, REQ_OPTION_THREADS,
        {"normals-out", required_argument, 0, 'N'}, REQ_OPTION_NOPERSPECTIVE,
        {"normals", required_argument, 0, 'n'}, {"weight", required_argument, 0, 'w'}, {"help", no_argument, 0, 'h'},
        REQ_OPTION_TOLERANCE, {"pipeline", required_argument, 0, 'p'}, {"costs", required_argument, 0, 'c'},
        {0, 0, 0, 0}};
    const char *out = "render.png", *normals_out = NULL, *costs = NULL;
    int integer = 0, size_given = 0;
    render_request req;
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    int c, rc;
    render_request_init(&req);
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "o:", opts, NULL)) != -1) {
        size_given |= c == REQ_SIZE;
        if ((rc = render_request_option("render", &req, c, optarg)) >= 0) {
            if (rc) return rc;
            continue;
        }
        switch (c) {
        case 'o': out = optarg; break;
        case 'N': normals_out = optarg; break;
        case 'c': costs = optarg; break;
        case 'p':
            if (strcmp(optarg, "integer") && strcmp(optarg, "float"))
                return cli_fail(EXIT_USAGE, "render", "bad --pipeline '%s': expected float or integer", optarg);
            integer = strcmp(optarg, "integer") == 0;
            break;
        case 'n': if ((rc = scene_parse_normals("render", optarg, &no))) return rc; break;
        case 'w': if ((rc = scene_parse_weight("render", optarg, &no))) return rc; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("render", argv, optind);
        }
    }
    if (argc - optind > 1)
        return cli_fail(EXIT_USAGE, "render", "takes at most one scene (try --help)");
    if (!cli_ends_with(out, ".png") && !cli_ends_with(out, ".exr"))
        return cli_fail(EXIT_USAGE, "render", "bad -o '%s': the name must end in .png or .exr", out);
    if (normals_out && !cli_ends_with(normals_out, ".exr"))
        return cli_fail(EXIT_USAGE, "render", "bad --normals-out '%s': the name must end in .exr", normals_out);
    if (integer && !size_given) { /* the target's screen, an ST7735's */
        req.w = 160;
        req.h = 128;
    }
    if (integer)
        return fixed_render_main("render", &req, optind < argc ? argv[optind] : NULL, &no, out, normals_out, costs);
    if (costs)
        return cli_fail(EXIT_USAGE, "render", "--costs goes with --pipeline integer");
    if ((rc = render_request_check("render", &req)))
        return rc;
    if (cli_args_only)
        return 0;
    if ((rc = output_check("render", out)) || (normals_out && (rc = output_check("render", normals_out))))
        return rc;
    nrm_scene *s;
    if ((rc = scene_open("render", optind < argc ? argv[optind] : NULL, &no, &s)))
        return rc;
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
    double t0 = cli_now_ms();
    nrm_status r = nrm_render(s, &ro, fb, &st);
    double ms = cli_now_ms() - t0;
    nrm_scene_destroy(s);
    if (r != NRM_OK) {
        nrm_framebuffer_destroy(fb);
        return cli_fail(r == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, "render", "%s", nrm_strerror(r));
    }
    rc = cli_write_color("render", out, fb);
    if (!rc && normals_out) {
        image_rgbf im = {w, h, nrm_framebuffer_normals(fb)};
        rc = output_commit("render", normals_out, image_write_exr, &im);
    }
    nrm_framebuffer_destroy(fb);
    if (!rc)
        printf("%dx%d, %zu triangles drawn, %zu pixels shaded (%zu passed the depth test), %.2f ms (%s, %s, %d thread%s) -> %s\n",
               w, h, st.triangles_drawn, st.pixels_shaded, st.pixels_passed, ms,
               plan ? "auto" : nrm_method_name(ro.kernel.method), plan ? req.tolerance : nrm_format_name(ro.kernel.format),
               ro.threads, ro.threads == 1 ? "" : "s", out);
    if (!rc && plan)
        cli_auto_report(stdout, plan, &st);
    nrm_auto_plan_destroy(plan);
    return rc;
}
