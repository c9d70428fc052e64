/* scene_fixture.h - what the renderer tests share: a scene from data/ (or
 * any glTF) with the command line's defaults for a missing camera or light. */
#ifndef NRM_TESTS_SCENE_FIXTURE_H
#define NRM_TESTS_SCENE_FIXTURE_H

#include <dirent.h>
#include <string.h>
#include "io/gltf_io.h"
#include "testing.h"

static inline nrm_scene *load_scene(const char *path)
{
    nrm_scene *s;
    gltf_report r;
    char err[256];
    if (gltf_load(path, &s, &r, err, sizeof err) != NRM_OK)
        fail_msg("%s: %s", path, err);
    if (!s->has_camera) nrm_scene_frame_camera(s);
    if (!s->light_count) nrm_scene_add_default_light(s);
    return s;
}

/* The next scene file (.gltf or .glb) of the folder dir, open as d, as a
 * path in path[300]; 0 at the end. */
static inline int next_scene_in(DIR *d, const char *dir, char path[300])
{
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        if ((n > 5 && strcmp(e->d_name + n - 5, ".gltf") == 0) || (n > 4 && strcmp(e->d_name + n - 4, ".glb") == 0)) {
            snprintf(path, 300, "%s/%s", dir, e->d_name);
            return 1;
        }
    }
    return 0;
}

/* The next scene file of data/. */
static inline int next_data_scene(DIR *d, char path[300]) { return next_scene_in(d, "data", path); }

#endif
