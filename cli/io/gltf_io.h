/* gltf_io.h - glTF 2.0 in and out through Debian's tinygltf, behind a C
 * interface (gltf_io.cpp is the project's one C++ translation unit).
 *
 * Loading reads .gltf (embedded or external buffers) and .glb: the default
 * scene's node tree with its transforms, indexed and non-indexed triangle
 * primitives (others are skipped and counted), POSITION and NORMAL, the first
 * perspective camera, KHR_lights_punctual lights and materials.
 * Materials map to Phong: extras.phong {ambient, diffuse, specular, shininess}
 * when present (this project writes it); otherwise from metallic-roughness:
 *   diffuse = base (1 - metallic), specular = 0.04 (1 - metallic) + base metallic,
 *   shininess = 2/alpha^2 - 2 with alpha = roughness^2 (Walter et al. 2007),
 *   clamped to [1, 1024]; ambient = 0.05 base.  Textures are ignored.
 * A primitive without a material gets grey (diffuse 0.8, specular 0.2, 32).
 * Spot lights become point lights.  Point lights are not attenuated per
 * pixel: their intensity (cd) is divided once by the squared distance to the
 * scene's centre.  A primitive without normals gets flat normals (as the
 * glTF specification requires).  Every accessor is checked against its
 * buffer before it is read; any inconsistency is an error, never a crash. */
#ifndef SHELLRENDER_GLTF_IO_H
#define SHELLRENDER_GLTF_IO_H

#include <stddef.h>
#include "io/gltf_check.h"
#include "nrm/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gltf_report {
    int camera_from_file;       /* 0: no perspective camera in the file */
    size_t lights_from_file;
    size_t primitives_skipped;  /* not triangles */
    size_t normals_generated;   /* primitives that had no NORMAL */
    size_t primitives_degenerate; /* triangles, each with a vertex twice: nothing to draw */
} gltf_report;

/* Load path into *out (a new scene, or NULL on error), after gltf_check()
 * (gltf_check.h) under policy (NULL: buffers inside the model's directory
 * only).  On error, err holds a one-line message (without the file name)
 * and the status is NRM_E_ARG for malformed input or a path refused,
 * NRM_E_RANGE past a budget, NRM_E_NOMEM.  gltf_load(): the default policy. */
nrm_status gltf_load_with(const char *path, const gltf_policy *policy, nrm_scene **out, gltf_report *report, char *err,
                          size_t errlen);
nrm_status gltf_load(const char *path, nrm_scene **out, gltf_report *report, char *err, size_t errlen);

/* Write s as a .gltf with one embedded buffer, to path (the caller renames). */
nrm_status gltf_save(const char *path, const nrm_scene *s, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
