/* scene_shapes.h - the project's procedural scenes (data/ is written from
 * these by tools/make_scenes; the default scene is built from them in memory).
 * Each has its material, a framing camera and one directional light. */
#ifndef SHELLRENDER_SCENE_SHAPES_H
#define SHELLRENDER_SCENE_SHAPES_H

#include "nrm/scene.h"

/* Build the named procedural scene; NULL for an unknown name or out of memory. */
nrm_scene *shape_scene(const char *name);
/* The names, NULL-terminated. */
extern const char *const shape_scene_names[];
/* The scene drawn when none is named. */
#define SHAPE_DEFAULT_SCENE "sphere-fine"

#endif
