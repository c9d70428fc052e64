/* scene_source.c - open a command's scene (see scene_source.h). */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "cli.h"
#include "opts/cli_opts.h"
#include "io/gltf_io.h"
#include "input/scene_shapes.h"
#include "input/scene_source.h"
#include "nrm/mat4.h"
#include "nrm/raster.h"

int scene_parse_normals(const char *cmd, const char *s, normals_opt *out)
{
    char *end;
    if (strcmp(s, "keep") == 0) { out->mode = NORMALS_KEEP; return 0; }
    if (strcmp(s, "flat") == 0) { out->mode = NORMALS_FLAT; return 0; }
    if (strcmp(s, "smooth") == 0) { out->mode = NORMALS_SMOOTH; out->crease_deg = 180; return 0; }
    if (strncmp(s, "smooth=", 7) == 0) {
        double a = strtod(s + 7, &end);
        if (s[7] >= '0' && s[7] <= '9' && end != s + 7 && !*end && a >= 0 && a <= 180) { out->mode = NORMALS_SMOOTH; out->crease_deg = a; return 0; }
    }
    return cli_fail(EXIT_USAGE, cmd, "bad --normals '%s': expected keep, flat, smooth or smooth=DEG (0 to 180)", s);
}

int scene_parse_weight(const char *cmd, const char *s, normals_opt *out)
{
    static const char *const names[] = {"uniform", "area", "angle", "max"};
    for (int i = 0; i < 4; i++)
        if (strcmp(s, names[i]) == 0) { out->weight = (nrm_normal_weight)i; return 0; }
    return cli_fail(EXIT_USAGE, cmd, "bad --weight '%s': expected uniform, area, angle or max", s);
}

const char *scene_data_dir(void)
{
    static char dir[PATH_MAX + 32];
    const char *env = getenv("SHELLRENDER_DATA");
    if (env && *env)
        return env;
    char exe[PATH_MAX - 64];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0)
        return "data";
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (slash) *slash = '\0';
    snprintf(dir, sizeof dir, "%s/data", exe);
    if (access(dir, R_OK) == 0)
        return dir;
    snprintf(dir, sizeof dir, "%s/../share/shellrender/data", exe);
    return dir;
}

int scene_open(const char *cmd, const char *name, const normals_opt *opt, nrm_scene **out)
{
    nrm_scene *s = NULL;
    const char *shown = name ? name : SHAPE_DEFAULT_SCENE " (built in)";
    if (!name) {
        s = shape_scene(SHAPE_DEFAULT_SCENE);
        if (!s)
            return cli_fail(EXIT_INTERNAL, cmd, "out of memory building the default scene");
    } else {
        char path[PATH_MAX + 16];
        if (strchr(name, '/') || cli_ends_with(name, ".gltf") || cli_ends_with(name, ".glb"))
            snprintf(path, sizeof path, "%s", name);
        else if (!*name || strlen(name) > 64 ||
                 strspn(name, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") != strlen(name))
            return cli_fail(EXIT_USAGE, cmd, "bad scene name '%s' (a name from 'shellrender scene --list', or a path)", name);
        else {
            snprintf(path, sizeof path, "%s/%s.gltf", scene_data_dir(), name);
            if (access(path, R_OK) != 0)
                snprintf(path, sizeof path, "%s/%s.glb", scene_data_dir(), name);
        }
        struct stat sb;
        if (access(path, R_OK) != 0)
            return cli_fail(EXIT_NOINPUT, cmd, "%s: %s", path, strerror(errno));
        if (stat(path, &sb) != 0 || !S_ISREG(sb.st_mode))
            return cli_fail(EXIT_NOINPUT, cmd, "%s: not a regular file (a scene is a .gltf or .glb file)", path);
        gltf_report rep;
        char err[256];
        gltf_policy policy = {cli_allow_outside_paths};
        nrm_status st = gltf_load_with(path, &policy, &s, &rep, err, sizeof err);
        if (st != NRM_OK)
            return cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, cmd, "%s: %s", path, err);
        if (rep.primitives_degenerate)
            cli_note(cmd, "%s: skipped %zu primitives whose every triangle has a vertex twice (no area)", name,
                     rep.primitives_degenerate);
        if (rep.primitives_skipped)
            cli_note(cmd, "%s: skipped %zu primitives that are not triangles", name, rep.primitives_skipped);
        if (rep.normals_generated && opt->mode == NORMALS_KEEP)
            cli_note(cmd, "%s: %zu primitives have no normals; using flat normals", name, rep.normals_generated);
    }
    nrm_status st = NRM_OK;
    for (size_t i = 0; i < s->mesh_count && st == NRM_OK; i++)
        st = opt->mode == NORMALS_FLAT ? nrm_mesh_flat_normals(&s->meshes[i])
           : opt->mode == NORMALS_SMOOTH ? nrm_mesh_smooth_normals(&s->meshes[i], opt->weight, opt->crease_deg * M_PI / 180)
           : NRM_OK;
    if (st == NRM_OK && !s->has_camera) {
        cli_note(cmd, "%s has no camera; framing its bounds", shown);
        nrm_vec3 lo, hi;
        if ((st = nrm_scene_frame_camera(s)) != NRM_OK && nrm_scene_bounds(s, &lo, &hi)) {
            double reach = fmax(fmax(fmax(fabs(lo.x), fabs(hi.x)), fmax(fabs(lo.y), fabs(hi.y))), fmax(fabs(lo.z), fabs(hi.z)));
            nrm_scene_destroy(s);
            return cli_fail(EXIT_DATA, cmd, "%s: its positions reach %.3g, too far for a float camera to frame (keep them "
                                            "within about 1e18)", shown, reach);
        }
    }
    if (st == NRM_OK && s->light_count == 0) {
        cli_note(cmd, "%s has no lights; adding one over the camera's shoulder", shown);
        st = nrm_scene_add_default_light(s);
    }
    if (st != NRM_OK) {
        nrm_scene_destroy(s);
        return cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, cmd, "%s: %s", shown, nrm_strerror(st));
    }
    *out = s;
    return 0;
}

int scene_check_fill(const char *cmd, const char *name, const nrm_scene *s, int w, int h)
{
    float proj[16], vp[16];
    nrm_render_projection(s, w, h, proj);
    nrm_mat4_mul(vp, proj, s->camera.view);
    double total = 0;
    for (size_t i = 0; i < s->mesh_count && total <= SCENE_MAX_FILL; i++) {
        const nrm_mesh *m = &s->meshes[i];
        float mvp[16], *xy = malloc(2 * m->vertex_count * sizeof *xy);
        if (!xy)
            return cli_fail(EXIT_INTERNAL, cmd, "out of memory");
        nrm_mat4_mul(mvp, vp, m->model);
        for (size_t v = 0; v < m->vertex_count; v++) { /* column-major (nrm/mat4.h) */
            const float *p = m->positions + 3 * v;
            double c[4];
            for (int r = 0; r < 4; r++)
                c[r] = (double)mvp[r] * p[0] + (double)mvp[4 + r] * p[1] + (double)mvp[8 + r] * p[2] + mvp[12 + r];
            xy[2 * v] = c[3] > 0 ? (float)((c[0] / c[3] * 0.5 + 0.5) * w) : NAN; /* NaN: at or behind the eye */
            xy[2 * v + 1] = c[3] > 0 ? (float)((c[1] / c[3] * 0.5 + 0.5) * h) : NAN;
        }
        for (size_t t = 0; t < m->triangle_count; t++) {
            const uint32_t *ix = m->indices + 3 * t;
            double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
            int behind = 0;
            for (int k = 0; k < 3; k++) {
                double x = xy[2 * ix[k]], y = xy[2 * ix[k] + 1];
                behind |= !(x == x);
                x0 = fmin(x0, x); x1 = fmax(x1, x); y0 = fmin(y0, y); y1 = fmax(y1, y);
            }
            if (behind) { /* clipped at the near plane: count the whole frame */
                total += (double)w * h;
                continue;
            }
            x0 = fmax(floor(x0), 0); x1 = fmin(ceil(x1), w); y0 = fmax(floor(y0), 0); y1 = fmin(ceil(y1), h);
            if (x1 > x0 && y1 > y0)
                total += (x1 - x0) * (y1 - y0);
        }
        free(xy);
    }
    if (total > SCENE_MAX_FILL)
        return cli_fail(EXIT_DATA, cmd, "%s: its triangles' bounding boxes cover %.0f pixels of the %dx%d frame (overdraw); "
                                        "the budget is %.0f (docs/input-limits.md)",
                        name ? name : SHAPE_DEFAULT_SCENE, total, w, h, SCENE_MAX_FILL);
    return 0;
}
