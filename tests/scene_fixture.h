/* scene_fixture.h - what the renderer tests share: a scene from data/ (or
 * any glTF) with the command line's defaults for a missing camera or light. */
#ifndef NRM_TESTS_SCENE_FIXTURE_H
#define NRM_TESTS_SCENE_FIXTURE_H

#include "../cli/gltf_io.h"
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

#endif
