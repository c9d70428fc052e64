/* cmd_compare.c - `shellrender compare [SCENE] [--methods all|LIST] [--formats LIST]
 * [--size WxH] [--repeat N] [--threads N] [--noperspective] [--gl osmesa|egl]
 * [--json]`: every method rendered by the software rasterizer beside the
 * OpenGL reference, in one run: median frame times and their ratios to
 * software classical and to GL's timed path (glref.h), and the error in 8-bit
 * levels and in normal angle against GL's exact evaluation (its error path).
 * The measuring is compare_measure.c's, the tables compare_report.c's. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "compare/compare.h"
#include "input/scene_source.h"
#include "opts/render_request.h"

static const char *const help =
    "usage: shellrender compare [SCENE] [--methods all|NAME,...] [--formats f32,q2.13,q16.16] [--size WxH]\n"
    "                           [--repeat N] [--threads N] [--noperspective] [--gl osmesa|egl] [--json]\n"
    "                           [--method auto --tolerance 0.05deg|0.5lv]\n"
    "Render SCENE with every method (default all, in f32) and with OpenGL; print one\n"
    "row per method: median frame time of N frames (default 5), ratios to software\n"
    "classical and to GL, and errors against GL's exact evaluation of the method's\n"
    "model and of nlerp.  The race: every frame from its clear to its last pixel,\n"
    "readback outside; the software into sRGB8 colour, GL into sRGB RGBA8 and a\n"
    "24-bit depth with a shader written for the scene; GL's frames and the rows'\n"
    "interleaved in the same rounds after one untimed frame each; llvmpipe's\n"
    "threads (LP_NUM_THREADS) set to --threads (default one per core).\n";

/* The rows: methods x formats, classical f32 first (the ratio's baseline). */
static int make_rows(const char *methods, const char *formats, compare_run *run)
{
    unsigned char wanted[COMPARE_MAX_ROWS];
    nrm_format fs[NRM_FORMAT_COUNT];
    size_t nf;
    int rc;
    run->nrows = 0;
    run->rows[run->nrows++] = (compare_row){.k = {{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}};
    if ((rc = cli_parse_method_set("compare", methods, wanted)) || (rc = cli_parse_format_list("compare", formats, fs, &nf)) ||
        (rc = cli_check_method_formats("compare", methods, wanted, fs, nf)))
        return rc;
    for (size_t f = 0; f < nf; f++)
        for (size_t i = 0; i < nrm_method_count() && run->nrows < COMPARE_MAX_ROWS; i++) {
            nrm_method m = nrm_method_at(i)->method;
            if (wanted[i] && nrm_format_supports(fs[f], m) && !(fs[f] == NRM_FORMAT_F32 && i == 0))
                run->rows[run->nrows++] = (compare_row){.k = {m, fs[f]}};
        }
    return 0;
}

int cmd_compare(int argc, char **argv)
{
    static const struct option opts[] = {
        {"methods", required_argument, 0, 'm'}, {"formats", required_argument, 0, 'f'}, REQ_OPTION_SIZE,
        {"repeat", required_argument, 0, 'r'}, REQ_OPTION_THREADS, REQ_OPTION_NOPERSPECTIVE,
        {"json", no_argument, 0, 'j'}, {"help", no_argument, 0, 'h'}, REQ_OPTION_METHOD,
        REQ_OPTION_TOLERANCE, CLI_OPTION_GL, {0, 0, 0, 0}};
    const char *methods = "all", *formats = "f32";
    int json = 0, c, rc;
    static compare_run run;
    render_request req;
    render_request_init(&req);
    run = (compare_run){0};
    run.repeat = 5;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (c == REQ_METHOD && strcmp(optarg, "auto") != 0)
            return cli_fail(EXIT_USAGE, "compare", "bad --method '%s': compare takes --method auto (and --methods LIST)", optarg);
        if ((rc = render_request_option("compare", &req, c, optarg)) >= 0) {
            if (rc) return rc;
            continue;
        }
        switch (c) {
        case 'm': methods = optarg; break;
        case 'f': formats = optarg; break;
        case 'r': if ((rc = cli_parse_size("compare", "--repeat", optarg, 1, COMPARE_MAX_REPEAT, &run.repeat))) return rc; break;
        case 'j': json = 1; break;
        case 'G': if ((rc = cli_parse_gl("compare", optarg, &run.gl))) return rc; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("compare", argv, optind);
        }
    }
    if (argc - optind > 1)
        return cli_fail(EXIT_USAGE, "compare", "takes at most one scene (try --help)");
    if ((rc = make_rows(methods, formats, &run)) || (rc = render_request_check("compare", &req)))
        return rc;
    if (cli_args_only)
        return 0;
    run.scene = optind < argc ? argv[optind] : NULL;
    run.w = req.w;
    run.h = req.h;
    run.perspective = req.perspective;
    run.threads = req.threads;
    run.tolerance = req.tolerance;
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    nrm_scene *s;
    if ((rc = scene_open("compare", run.scene, &no, &s)))
        return rc;
    nrm_raster_options ro;
    if ((rc = render_request_options("compare", &req, s, &ro, &run.plan, &run.tol, &run.length_weight))) {
        nrm_scene_destroy(s);
        return rc;
    }
    if (run.plan && run.nrows < COMPARE_MAX_ROWS)
        run.rows[run.nrows++] = (compare_row){.k = ro.kernel, .is_auto = 1};
    char err[300];
    glref_config gc = {run.gl, run.threads}; /* llvmpipe gets the software's threads */
    glref *g = glref_create(&gc, run.w, run.h, err, sizeof err);
    if (!g) {
        nrm_scene_destroy(s);
        nrm_auto_plan_destroy(run.plan);
        return cli_fail(EXIT_UNAVAILABLE, "compare", "%s", err);
    }
    nrm_status st = compare_measure(&run, s, g);
    if (st != NRM_OK)
        rc = cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, "compare", "%s", nrm_strerror(st));
    else if (json)
        compare_report_json(&run, g);
    else
        compare_report_text(&run, g);
    nrm_auto_plan_destroy(run.plan);
    glref_destroy(g);
    nrm_scene_destroy(s);
    return rc;
}
