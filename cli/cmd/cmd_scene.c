/* cmd_scene.c - `shellrender scene [SCENE]`: load a scene as every renderer
 * will and describe it: meshes, vertices, triangles, materials, lights and
 * camera; or --list the named scenes. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "input/scene_shapes.h"
#include "input/scene_source.h"
#include "io/json_out.h"
#include "io/report.h"
#include "nrm/mat4.h"
#include "opts/cli_opts.h"

enum { OPT_NORMALS = 0x200, OPT_WEIGHT, OPT_LIST };

static const cli_opt opts[] = {
    {OPT_NORMALS, 0, "normals", CLI_ARG, "MODE", "the normals: keep, flat, or smooth[=DEG] (a crease angle)", "keep", NULL},
    {OPT_WEIGHT, 0, "weight", CLI_ARG, "W", "smooth normals' weights: uniform, area, angle or max", "angle", NULL},
    {OPT_LIST, 0, "list", CLI_NOARG, NULL, "list the named scenes (data/, or $SHELLRENDER_DATA) instead", NULL, NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_ALLOW_OUTSIDE,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_scene = {
    "scene", "[SCENE]", "Load SCENE as every renderer will and describe it.",
    "SCENE: a name from data/ (shellrender scene --list), a .gltf or .glb file; default: a sphere.\n",
    opts, CLI_EXITS_SCENE, 0};

static int cmp_names(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static int list(const report_dest *d)
{
    const char *dir = scene_data_dir();
    DIR *dd = opendir(dir);
    if (!dd)
        return cli_fail(EXIT_NOINPUT, "scene", "%s: cannot list the scene directory", dir);
    char *names[512];
    size_t n = 0;
    struct dirent *e;
    while ((e = readdir(dd)) != NULL && n < sizeof names / sizeof names[0]) {
        size_t len = strlen(e->d_name);
        size_t ext = cli_ends_with(e->d_name, ".gltf") ? 5 : cli_ends_with(e->d_name, ".glb") ? 4 : 0;
        if (ext && (names[n] = strndup(e->d_name, len - ext)) != NULL)
            n++;
    }
    closedir(dd);
    qsort(names, n, sizeof names[0], cmp_names); /* readdir's order is the filesystem's */
    if (report_text_wanted(d))
        for (size_t i = 0; i < n; i++)
            puts(names[i]);
    int rc = 0;
    if (d->json || d->csv) {
        cJSON *o = cJSON_CreateObject(), *rows = cJSON_AddArrayToObject(o, "rows");
        for (size_t i = 0; rows && i < n; i++) {
            cJSON *r = cJSON_CreateObject();
            cJSON_AddStringToObject(r, "name", names[i]);
            cJSON_AddItemToArray(rows, r);
        }
        rc = report_write("scene", d, o, NULL, NULL);
    }
    for (size_t i = 0; i < n; i++)
        free(names[i]);
    return rc;
}

static cJSON *vec(nrm_vec3 v)
{
    double a[3] = {v.x, v.y, v.z};
    return json_numbers(a, 3);
}

int cmd_scene(int argc, char **argv)
{
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    report_dest d = {0};
    cli_parser p;
    const char *arg;
    int c, rc, listing = 0;
    cli_parse_begin(&p, &cli_cmd_scene, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case OPT_NORMALS: if ((rc = scene_parse_normals("scene", arg, &no))) return rc; break;
        case OPT_WEIGHT: if ((rc = scene_parse_weight("scene", arg, &no))) return rc; break;
        case OPT_LIST: listing = 1; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, listing ? 0 : 1)) || (rc = report_check("scene", &d)))
        return rc;
    if (cli_args_only)
        return 0;
    if (listing)
        return list(&d);
    const char *name = p.nops ? p.ops[0] : NULL;
    nrm_scene *s;
    if ((rc = scene_open("scene", name, &no, &s)))
        return rc;
    size_t nv = 0;
    for (size_t i = 0; i < s->mesh_count; i++)
        nv += s->meshes[i].vertex_count;
    nrm_vec3 lo, hi;
    nrm_scene_bounds(s, &lo, &hi);
    float inv[16];
    nrm_vec3 eye = nrm_mat4_invert(inv, s->camera.view) ? nrm_mat4_point(inv, nrm_v3(0, 0, 0)) : nrm_v3(0, 0, 0);
    if (report_text_wanted(&d)) {
        printf("meshes %zu\nvertices %zu\ntriangles %zu\nmaterials %zu\nlights %zu\n", s->mesh_count, nv,
               nrm_scene_triangle_count(s), s->material_count, s->light_count);
        printf("bounds %.6g,%.6g,%.6g %.6g,%.6g,%.6g\n", lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
        printf("camera eye %.6g,%.6g,%.6g yfov %.6g deg near %.6g far %.6g\n", eye.x, eye.y, eye.z,
               s->camera.yfov * 180 / M_PI, s->camera.znear, s->camera.zfar);
        for (size_t i = 0; i < s->light_count; i++) {
            const nrm_light *l = &s->lights[i];
            nrm_vec3 v = l->type == NRM_LIGHT_POINT ? l->position : l->direction;
            printf("light %s %.6g,%.6g,%.6g color %.6g,%.6g,%.6g\n", l->type == NRM_LIGHT_POINT ? "point" : "directional",
                   v.x, v.y, v.z, l->color[0], l->color[1], l->color[2]);
        }
    }
    if (d.json || d.csv) {
        cJSON *o = cJSON_CreateObject();
        json_string(o, "scene", name);
        json_count(o, "meshes", s->mesh_count);
        json_count(o, "vertices", nv);
        json_count(o, "triangles", nrm_scene_triangle_count(s));
        json_count(o, "materials", s->material_count);
        json_count(o, "light_count", s->light_count);
        cJSON_AddItemToObject(o, "bounds_min", vec(lo));
        cJSON_AddItemToObject(o, "bounds_max", vec(hi));
        cJSON_AddItemToObject(o, "camera_eye", vec(eye));
        json_number(o, "camera_yfov_deg", s->camera.yfov * 180 / M_PI);
        json_number(o, "camera_near", s->camera.znear);
        json_number(o, "camera_far", s->camera.zfar);
        cJSON *lights = cJSON_AddArrayToObject(o, "lights");
        for (size_t i = 0; lights && i < s->light_count; i++) {
            const nrm_light *l = &s->lights[i];
            double col[3] = {l->color[0], l->color[1], l->color[2]};
            cJSON *j = cJSON_CreateObject();
            cJSON_AddStringToObject(j, "type", l->type == NRM_LIGHT_POINT ? "point" : "directional");
            cJSON_AddItemToObject(j, l->type == NRM_LIGHT_POINT ? "position" : "direction",
                                  vec(l->type == NRM_LIGHT_POINT ? l->position : l->direction));
            cJSON_AddItemToObject(j, "color", json_numbers(col, 3));
            cJSON_AddItemToArray(lights, j);
        }
        rc = report_write("scene", &d, o, NULL, NULL);
    }
    nrm_scene_destroy(s);
    return rc;
}
