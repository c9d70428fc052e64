/* cmd_compare.c - `shellrender compare [SCENE]`: every method rendered by
 * the software rasterizer beside the OpenGL reference, in one run: median
 * frame times and their ratios to software classical and to GL's timed path
 * (glref.h), and the error in 8-bit levels and in normal angle against GL's
 * exact evaluation (its error path).  The measuring is compare_measure.c's,
 * the reports compare_report.c's. */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "compare/compare.h"
#include "input/scene_source.h"
#include "io/report.h"
#include "opts/cli_opts.h"
#include "opts/render_request.h"
#include "progress.h"

enum { OPT_METHOD = 0x200, OPT_FORMAT, OPT_ROUNDS, OPT_GL, OPT_METHODS_OLD, OPT_FORMATS_OLD, OPT_REPEAT_OLD };

static const cli_opt opts[] = {
    {OPT_METHOD, 0, "method", CLI_ARG, "LIST", "methods, comma-separated, or all; auto adds its row", "all", NULL},
    {OPT_FORMAT, 0, "format", CLI_ARG, "LIST", "number formats: f32, q2.13, q16.16", "f32", NULL},
    REQ_OPT_TOLERANCE,
    REQ_OPT_SIZE,
    {OPT_ROUNDS, 0, "rounds", CLI_ARG, "N", "timed frames a row, interleaved; a figure is their median", "5", NULL},
    REQ_OPT_THREADS,
    REQ_OPT_NOPERSPECTIVE,
    {OPT_GL, 0, "gl", CLI_ARG, "BACKEND", "OpenGL: osmesa, or egl (EGL's surfaceless platform)", "osmesa", NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    {OPT_METHOD, 0, "methods", CLI_ARG, "LIST", NULL, NULL, "--method LIST"},
    {OPT_FORMAT, 0, "formats", CLI_ARG, "LIST", NULL, NULL, "--format LIST"},
    {OPT_ROUNDS, 0, "repeat", CLI_ARG, "N", NULL, NULL, "--rounds N"},
    CLI_OPT_ALLOW_OUTSIDE,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_compare = {
    "compare", "[SCENE]", "Render SCENE with every method and with OpenGL: frame times, their ratios, and errors.",
    "One row per method and format: the median frame time, its ratios to software classical and to GL,\n"
    "and the errors against GL's exact evaluation of the method's own model and of nlerp.  The race:\n"
    "every frame from its clear to its last pixel, readback outside; the software into sRGB8 colour, GL\n"
    "into sRGB RGBA8 and a 24-bit depth with a shader written for the scene; GL's frames and the rows'\n"
    "interleaved in the same rounds after one untimed frame each; llvmpipe's threads (LP_NUM_THREADS)\n"
    "set to --threads.  A named method runs in each listed format it has; an explicit --format it\n"
    "lacks is an error.  --method may be given more than once.\n",
    opts, CLI_EXITS_SCENE | CLI_EXITS_SERVICE, 0};

/* The rows: methods x formats, classical f32 first (the ratio's baseline). */
static void make_rows(const method_selection *sel, compare_run *run)
{
    run->nrows = 0;
    run->rows[run->nrows++] = (compare_row){.k = {{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}};
    for (size_t f = 0; f < sel->nformats; f++)
        for (size_t i = 0; i < nrm_method_count() && run->nrows < COMPARE_MAX_ROWS; i++)
            if (cli_selection_runs(sel, i, sel->formats[f]) && !(sel->formats[f] == NRM_FORMAT_F32 && i == 0))
                run->rows[run->nrows++] = (compare_row){.k = {nrm_method_at(i)->method, sel->formats[f]}};
}

int cmd_compare(int argc, char **argv)
{
    static compare_run run;
    static const nrm_format f32 = NRM_FORMAT_F32;
    method_selection sel;
    render_request req;
    report_dest d = {0};
    cli_parser p;
    const char *arg;
    int c, rc;
    render_request_init(&req);
    cli_selection_init(&sel, &f32, 1);
    run = (compare_run){0};
    run.repeat = 5;
    cli_parse_begin(&p, &cli_cmd_compare, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case OPT_METHOD: if ((rc = cli_selection_add_methods("compare", &sel, arg, 1))) return rc; break;
        case OPT_FORMAT: if ((rc = cli_selection_set_formats("compare", &sel, arg))) return rc; break;
        case OPT_ROUNDS: if ((rc = cli_parse_size("compare", "--rounds", arg, 1, COMPARE_MAX_REPEAT, &run.repeat))) return rc; break;
        case OPT_GL: if ((rc = cli_parse_gl("compare", arg, &run.gl))) return rc; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        default:
            if ((rc = render_request_option("compare", &req, c, arg)) > 0)
                return rc;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 1)) || (rc = cli_selection_finish("compare", &sel, 1)))
        return rc;
    req.is_auto = sel.is_auto;
    if ((rc = render_request_check("compare", &req)))
        return rc;
    make_rows(&sel, &run);
    if (cli_args_only)
        return 0;
    if ((rc = report_check("compare", &d)))
        return rc;
    run.scene = p.nops ? p.ops[0] : NULL;
    run.w = req.w;
    run.h = req.h;
    run.perspective = req.perspective;
    run.threads = req.threads;
    run.tolerance = req.tolerance;
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    nrm_scene *s;
    if ((rc = scene_open("compare", run.scene, &no, &s)))
        return rc;
    if ((rc = scene_check_fill("compare", run.scene, s, run.w, run.h))) {
        nrm_scene_destroy(s);
        return rc;
    }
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
    progress_begin("compare", "rendering the references");
    nrm_status st = compare_measure(&run, s, g);
    progress_end();
    if (st != NRM_OK)
        rc = cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, "compare", "%s", nrm_strerror(st));
    if (!rc && report_text_wanted(&d))
        compare_report_text(&run, g);
    if (!rc && (d.json || d.csv))
        rc = report_write("compare", &d, compare_report_json(&run, g), NULL, NULL);
    nrm_auto_plan_destroy(run.plan);
    glref_destroy(g);
    nrm_scene_destroy(s);
    return rc;
}
