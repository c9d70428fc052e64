/* cmd_scene.c - `shellrender scene [SCENE] [--normals MODE] [--weight W] [--list]`:
 * load a scene as every renderer will and describe it: meshes, vertices,
 * triangles, materials, lights and camera. */
#include <dirent.h>
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "nrm/mat4.h"
#include "input/scene_shapes.h"
#include "input/scene_source.h"

static const char *const help =
    "usage: shellrender scene [SCENE] [--normals keep|flat|smooth[=DEG]] [--weight uniform|area|angle|max]\n"
    "       shellrender scene --list\n"
    "Load SCENE (a name from data/, a .gltf or .glb path; default: the built-in\n"
    "sphere) and describe it.  --normals replaces the file's normals: flat, or\n"
    "smooth with a crease angle in degrees (default 180: no crease), weighted by\n"
    "--weight (default angle).\n";

static int list(void)
{
    const char *dir = scene_data_dir();
    DIR *d = opendir(dir);
    if (!d)
        return cli_fail(66, "scene", "%s: cannot list the scene directory", dir);
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        int n = (int)strlen(e->d_name);
        if (cli_ends_with(e->d_name, ".gltf"))
            printf("%.*s\n", n - 5, e->d_name);
        else if (cli_ends_with(e->d_name, ".glb"))
            printf("%.*s\n", n - 4, e->d_name);
    }
    closedir(d);
    return 0;
}

int cmd_scene(int argc, char **argv)
{
    static const struct option opts[] = {{"normals", required_argument, 0, 'n'}, {"weight", required_argument, 0, 'w'},
                                         {"list", no_argument, 0, 'l'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    int c, rc;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'n': if ((rc = scene_parse_normals("scene", optarg, &no))) return rc; break;
        case 'w': if ((rc = scene_parse_weight("scene", optarg, &no))) return rc; break;
        case 'l': return list();
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("scene", argv, optind);
        }
    }
    if (argc - optind > 1)
        return cli_fail(EXIT_USAGE, "scene", "takes at most one scene (try --help)");
    if (cli_args_only)
        return 0;
    nrm_scene *s;
    if ((rc = scene_open("scene", optind < argc ? argv[optind] : NULL, &no, &s)))
        return rc;
    size_t nv = 0;
    for (size_t i = 0; i < s->mesh_count; i++)
        nv += s->meshes[i].vertex_count;
    nrm_vec3 lo, hi;
    nrm_scene_bounds(s, &lo, &hi);
    float inv[16];
    nrm_vec3 eye = nrm_mat4_invert(inv, s->camera.view) ? nrm_mat4_point(inv, nrm_v3(0, 0, 0)) : nrm_v3(0, 0, 0);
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
    nrm_scene_destroy(s);
    return 0;
}
