/* scene_source.h - where a command's scene comes from: the built-in default,
 * a name from data/ ("torus" is data/torus.gltf), or a path to a .gltf or
 * .glb; then the --normals override and the defaults for a scene that has no
 * camera or no lights (each said on stderr). */
#ifndef SHELLRENDER_SCENE_SOURCE_H
#define SHELLRENDER_SCENE_SOURCE_H

#include "nrm/mesh_normals.h"

/* --normals keep|flat|smooth[=DEG] and --weight uniform|area|angle|max. */
typedef struct normals_opt {
    enum { NORMALS_KEEP, NORMALS_FLAT, NORMALS_SMOOTH } mode;
    double crease_deg; /* smooth: 180 = no crease */
    nrm_normal_weight weight;
} normals_opt;

/* Parse the option values; print a one-line error and return EXIT_USAGE on a bad one. */
int scene_parse_normals(const char *cmd, const char *s, normals_opt *out);
int scene_parse_weight(const char *cmd, const char *s, normals_opt *out);

/* Open name (NULL: the default scene) for command cmd.  0 and *out, or an
 * exit code after printing one line that names the input. */
int scene_open(const char *cmd, const char *name, const normals_opt *opt, nrm_scene **out);

/* The drawing's budget: the screen bounding boxes of s's triangles in a w x
 * h frame, added (a triangle at or behind the eye counts the whole frame),
 * at most SCENE_MAX_FILL, which bounds the pixels either renderer visits.
 * 0, or EXIT_DATA after one line naming the scene (name: NULL the default). */
#define SCENE_MAX_FILL 2147483648.0
int scene_check_fill(const char *cmd, const char *name, const nrm_scene *s, int w, int h);

/* The directory the named scenes live in: $SHELLRENDER_DATA, else data/
 * beside the executable, else ../share/shellrender/data beside it. */
const char *scene_data_dir(void);

#endif
