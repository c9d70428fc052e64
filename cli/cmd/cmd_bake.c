/* cmd_bake.c - `shellrender bake [SCENE] -o FILE.c`: the scene as constant
 * fixed-point data for the integer pipeline's firmware
 * (tools/target/common/render.c), and with --costs or --target the plan of
 * --method auto. */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "fixed/bake_source.h"
#include "fixed/target_costs.h"
#include "fixed/target_plan.h"
#include "input/scene_source.h"
#include "io/json_out.h"
#include "io/output_file.h"
#include "io/report.h"
#include "opts/cli_opts.h"

enum { OPT_SIZE = 0x200, OPT_COSTS, OPT_TARGET, OPT_TOLERANCE };

static const cli_opt opts[] = {
    {'o', 'o', "output", CLI_ARG, "FILE.c", "the C source to write; required", NULL, NULL},
    {OPT_SIZE, 0, "size", CLI_ARG, "WxH", "the frame, at most 512x512", "160x128", NULL},
    {OPT_COSTS, 0, "costs", CLI_ARG, "FILE", "auto's plan too, from a target's counts (tools/target/run_costs.sh --raw)", NULL, NULL},
    {OPT_TARGET, 0, "target", CLI_ARG, "NAME", "auto's plan too, in NAME's cycles: its table, or with --costs FILE's", NULL, NULL},
    {OPT_TOLERANCE, 0, "tolerance", CLI_ARG, "T", "the plan's budget: levels or an angle (0.05deg)", CLI_AUTO_DEFAULT_TOLERANCE, NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_ALLOW_OUTSIDE,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_bake = {
    "bake", "[SCENE]", "Bake SCENE as fixed-point C data for the targets' integer pipeline (m0, rv32, m4f).",
    "Vertices, normals, materials, pow tables, lights and the camera of a WxH frame (nrm_baked_scene);\n"
    "with --costs or --target, also the plan of --method auto (nrm_baked_plan), made from a target's\n"
    "costs: --costs FILE's instructions, or --target NAME's cycles ('shellrender methods --target all'\n"
    "names the targets); at a budget in levels, one method for every span where that costs the baked\n"
    "frame less than the plan's picks and keeps it within the budget (docs/auto.md).  'shellrender\n"
    "render --pipeline integer' draws the same bytes.\n",
    opts, CLI_EXITS_SCENE, 0};

/* The command line, for the file's comment. */
static void command_line(int argc, char **argv, char *buf, size_t len)
{
    size_t at = (size_t)snprintf(buf, len, "shellrender");
    for (int i = 0; i < argc && at < len; i++)
        at += (size_t)snprintf(buf + at, len - at, " %s", argv[i]);
}

int cmd_bake(int argc, char **argv)
{
    const char *out = NULL, *tolerance = NULL, *arg;
    target_costs_opt co = {NULL, NULL};
    report_dest d = {0};
    cli_parser p;
    int c, rc, w = 160, h = 128;
    cli_parse_begin(&p, &cli_cmd_bake, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case 'o': out = arg; break;
        case OPT_SIZE: if ((rc = cli_parse_image_size("bake", arg, &w, &h))) return rc; break;
        case OPT_COSTS: co.file = arg; break;
        case OPT_TARGET: co.target = arg; break;
        case OPT_TOLERANCE: tolerance = arg; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 1)))
        return rc;
    if (!out)
        return cli_fail(EXIT_USAGE, "bake", "needs -o FILE.c");
    if (!cli_ends_with(out, ".c"))
        return cli_fail(EXIT_USAGE, "bake", "%s: the baked source's name must end in .c", out);
    if (w > NRM_FXR_MAX_SIZE || h > NRM_FXR_MAX_SIZE)
        return cli_fail(EXIT_USAGE, "bake", "bad --size %dx%d: the integer pipeline draws at most %dx%d", w, h,
                        NRM_FXR_MAX_SIZE, NRM_FXR_MAX_SIZE);
    const int costs = co.file || co.target;
    if (tolerance && !costs)
        return cli_fail(EXIT_USAGE, "bake", "--tolerance goes with --costs or --target");
    if (costs && !tolerance)
        tolerance = CLI_AUTO_DEFAULT_TOLERANCE;
    const target_info *t;
    if (co.target && (rc = target_find("bake", co.target, &t)))
        return rc;
    if (cli_args_only)
        return 0;
    const char *name = p.nops ? p.ops[0] : NULL;
    output_input(name);
    if ((rc = output_check("bake", out)) || (rc = report_check("bake", &d)))
        return rc;
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    nrm_scene *s;
    if ((rc = scene_open("bake", name, &no, &s)))
        return rc;
    static target_costs tc;
    static target_plan tp;
    if (costs && ((rc = target_costs_open("bake", &co, &tc)) || (rc = target_plan_build("bake", &tc, tolerance, s, &tp)))) {
        nrm_scene_destroy(s);
        return rc;
    }
    nrm_baked *b;
    nrm_status st = nrm_bake(s, w, h, &b);
    nrm_scene_destroy(s);
    if (st != NRM_OK)
        return cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, "bake", "%s: the scene does not fit the integer pipeline: %s",
                        name ? name : "the built-in sphere", nrm_strerror(st));
    target_choice ch = {0, {0, 0, 0}, 0, 0};
    if (costs && (rc = target_plan_settle("bake", &tc, tolerance, b, &tp, &ch))) {
        nrm_baked_destroy(b);
        return rc;
    }
    nrm_method single = {(nrm_span_kind)ch.kernel.span, (nrm_normalizer)ch.kernel.norm};
    char plan_text[160] = "";
    if (costs && ch.single)
        snprintf(plan_text, sizeof plan_text, ", a plan of one method: %s %s (its spans %.3f of the plan's with its picks, in the target's costs)",
                 nrm_format_name((nrm_format)ch.kernel.format), nrm_method_name(single), ch.single_cost / ch.plan_cost);
    else if (costs)
        snprintf(plan_text, sizeof plan_text, ", a plan");
    char cmdline[1024];
    command_line(argc, argv, cmdline, sizeof cmdline);
    bake_source bs = {b, costs ? &tp.plan : NULL, name ? name : "sphere", cmdline};
    rc = output_commit("bake", out, bake_source_write, &bs);
    unsigned triangles = b->scene.mesh_count ? b->scene.meshes[b->scene.mesh_count - 1].first +
                                                   b->scene.meshes[b->scene.mesh_count - 1].count : 0;
    if (!rc && report_text_wanted(&d))
        printf("%dx%d, %u vertices, %u triangles, %u materials, %u lights%s -> %s\n", w, h, b->scene.vertex_count,
               triangles, b->scene.material_count, b->scene.light_count, plan_text, out);
    if (!rc && (d.json || d.csv)) {
        cJSON *o = cJSON_CreateObject();
        json_string(o, "scene", name);
        cJSON_AddStringToObject(o, "output", out);
        cJSON_AddNumberToObject(o, "width", w);
        cJSON_AddNumberToObject(o, "height", h);
        cJSON_AddNumberToObject(o, "vertices", b->scene.vertex_count);
        cJSON_AddNumberToObject(o, "triangles", triangles);
        cJSON_AddNumberToObject(o, "materials", b->scene.material_count);
        cJSON_AddNumberToObject(o, "lights", b->scene.light_count);
        cJSON_AddBoolToObject(o, "plan", costs);
        json_string(o, "plan_method", ch.single ? nrm_method_name(single) : NULL);
        json_string(o, "plan_format", ch.single ? nrm_format_name((nrm_format)ch.kernel.format) : NULL);
        json_string(o, "tolerance", costs ? tolerance : NULL);
        json_string(o, "target", co.target);
        rc = report_write("bake", &d, o, NULL, NULL);
    }
    nrm_baked_destroy(b);
    return rc;
}
