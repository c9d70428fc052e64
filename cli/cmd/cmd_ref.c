/* cmd_ref.c - `shellrender ref [SCENE]`: the OpenGL reference (glref/) of a
 * scene under an interpolation model evaluated exactly per pixel, written
 * like `render`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "glref.h"
#include "input/scene_source.h"
#include "io/image_io.h"
#include "io/json_out.h"
#include "io/output_file.h"
#include "io/report.h"
#include "nrm/raster.h"
#include "opts/cli_opts.h"
#include "opts/render_request.h"
#include "progress.h"

enum { OPT_MODEL = 0x200, OPT_NORMALS_OUT, OPT_NORMALS, OPT_WEIGHT, OPT_GL };

static const cli_opt opts[] = {
    {'o', 'o', "output", CLI_ARG, "FILE", "the image: .png (8-bit sRGB) or .exr (float, linear)", "ref.png", NULL},
    {OPT_MODEL, 0, "model", CLI_ARG, "M", "the model: nlerp (Phong), slerp, dyadic-slerp or parabola", "nlerp", NULL},
    REQ_OPT_SIZE,
    {OPT_NORMALS_OUT, 0, "normals-out", CLI_ARG, "FILE", "also the shaded normals, as an EXR", NULL, NULL},
    REQ_OPT_NOPERSPECTIVE,
    {OPT_NORMALS, 0, "normals", CLI_ARG, "MODE", "the normals: keep, flat, or smooth[=DEG] (a crease angle)", "keep", NULL},
    {OPT_WEIGHT, 0, "weight", CLI_ARG, "W", "smooth normals' weights: uniform, area, angle or max", "angle", NULL},
    {OPT_GL, 0, "gl", CLI_ARG, "BACKEND", "OpenGL: osmesa, or egl (EGL's surfaceless platform)", "osmesa", NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_ALLOW_OUTSIDE,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_ref = {
    "ref", "[SCENE]", "Draw SCENE with OpenGL, its interpolation model evaluated exactly per pixel.",
    "SCENE: a name from data/ (shellrender scene --list), a .gltf or .glb file; default: a sphere.\n",
    opts, CLI_EXITS_SCENE | CLI_EXITS_SERVICE, 0};

int cli_parse_model(const char *cmd, const char *s, nrm_model *out)
{
    for (int m = 0; m < NRM_MODEL_COUNT; m++)
        if (strcmp(s, nrm_model_name((nrm_model)m)) == 0) { *out = (nrm_model)m; return 0; }
    return cli_fail(EXIT_USAGE, cmd, "unknown model '%s' (nlerp, slerp, dyadic-slerp, parabola)", s);
}

int cmd_ref(int argc, char **argv)
{
    const char *out = "ref.png", *normals_out = NULL, *arg;
    nrm_model model = NRM_MODEL_NLERP;
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    int w = 640, h = 480, persp = 1, c, rc;
    glref_config gc = {GLREF_OSMESA, 0};
    report_dest d = {0};
    cli_parser p;
    cli_parse_begin(&p, &cli_cmd_ref, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case 'o': out = arg; break;
        case OPT_MODEL: if ((rc = cli_parse_model("ref", arg, &model))) return rc; break;
        case REQ_SIZE: if ((rc = cli_parse_image_size("ref", arg, &w, &h))) return rc; break;
        case OPT_NORMALS_OUT: normals_out = arg; break;
        case REQ_NOPERSPECTIVE: persp = 0; break;
        case OPT_GL: if ((rc = cli_parse_gl("ref", arg, &gc.backend))) return rc; break;
        case OPT_NORMALS: if ((rc = scene_parse_normals("ref", arg, &no))) return rc; break;
        case OPT_WEIGHT: if ((rc = scene_parse_weight("ref", arg, &no))) return rc; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 1)))
        return rc;
    const char *scene = p.nops ? p.ops[0] : NULL;
    if ((rc = cli_check_color_names("ref", out, normals_out)))
        return rc;
    if (cli_args_only)
        return 0;
    output_input(scene);
    if ((rc = output_check("ref", out)) || (normals_out && (rc = output_check("ref", normals_out))) ||
        (rc = report_check("ref", &d)))
        return rc;
    nrm_scene *s;
    if ((rc = scene_open("ref", scene, &no, &s)))
        return rc;
    if ((rc = scene_check_fill("ref", scene, s, w, h))) {
        nrm_scene_destroy(s);
        return rc;
    }
    char err[300];
    glref *g = glref_create(&gc, w, h, err, sizeof err);
    nrm_framebuffer *fb = g ? nrm_framebuffer_create(w, h) : NULL;
    float *nb = fb ? malloc(3 * sizeof(float) * (size_t)w * (size_t)h) : NULL;
    double ms = 0;
    progress_begin("ref", "drawing with OpenGL");
    nrm_status st = g && fb && nb ? glref_load(g, s) : NRM_E_NOMEM;
    if (st == NRM_OK)
        st = glref_draw(g, model, persp, &ms);
    if (st == NRM_OK) {
        glref_read(g, nrm_framebuffer_color_for_writing(fb), nb);
        rc = cli_write_color("ref", out, fb);
        if (!rc && normals_out) {
            image_rgbf im = {w, h, nb};
            rc = output_commit("ref", normals_out, image_write_exr, &im);
        }
        progress_end();
        if (!rc && report_text_wanted(&d))
            printf("%dx%d, %.2f ms (%s, %s) -> %s\n", w, h, ms, nrm_model_name(model), glref_describe(g), out);
        if (!rc && (d.json || d.csv)) {
            cJSON *o = cJSON_CreateObject();
            json_string(o, "scene", scene);
            cJSON_AddStringToObject(o, "output", out);
            cJSON_AddNumberToObject(o, "width", w);
            cJSON_AddNumberToObject(o, "height", h);
            cJSON_AddStringToObject(o, "model", nrm_model_name(model));
            cJSON_AddBoolToObject(o, "perspective", persp);
            cJSON_AddStringToObject(o, "gl_backend", glref_backend_name(gc.backend));
            cJSON_AddStringToObject(o, "gl", glref_describe(g));
            json_number(o, "ms", ms);
            rc = report_write("ref", &d, o, NULL, NULL);
        }
    } else {
        rc = cli_fail(g ? EXIT_INTERNAL : EXIT_UNAVAILABLE, "ref", "%s", g ? nrm_strerror(st) : err);
    }
    free(nb);
    nrm_framebuffer_destroy(fb);
    glref_destroy(g);
    nrm_scene_destroy(s);
    return rc;
}
