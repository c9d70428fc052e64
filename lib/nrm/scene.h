/* nrm/scene.h - what both renderers draw: triangle meshes with their node
 * transforms, Phong materials, directional and point lights, a perspective
 * camera.  Nothing here that no renderer reads.
 *
 * A scene owns its arrays; build it with nrm_scene_create() and the _add_
 * functions (which copy their input), free it with nrm_scene_destroy(). */
#ifndef NRM_SCENE_H
#define NRM_SCENE_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/status.h"
#include "nrm/vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Limits checked before any allocation (raise them in a build if you must). */
#define NRM_SCENE_MAX_VERTICES ((size_t)1 << 26)
#define NRM_SCENE_MAX_TRIANGLES ((size_t)1 << 26)

typedef struct nrm_mesh {
    float *positions;   /* 3 per vertex, object space, finite */
    float *normals;     /* 3 per vertex, unit */
    uint32_t *indices;  /* 3 per triangle, each < vertex_count */
    size_t vertex_count, triangle_count;
    float model[16];    /* object to world, column-major (nrm/mat4.h) */
    uint32_t material;  /* index into the scene's materials */
} nrm_mesh;

/* Phong: ambient + diffuse max(N.L, 0) + specular max(N.H, 0)^shininess (Blinn). */
typedef struct nrm_material {
    float ambient[3], diffuse[3], specular[3];
    float shininess;
    int single_sided; /* 1: back faces are not drawn (glTF's doubleSided false, GL_CULL_FACE): a closed
                         surface's far side, which its near side hides; 0: both faces are drawn */
} nrm_material;

/* Whether m has a specular term at all (a colour not all zero; NaN counts):
 * renderers skip H and pow where it has none. */
static inline int nrm_material_has_specular(const nrm_material *m)
{
    return m->specular[0] != 0 || m->specular[1] != 0 || m->specular[2] != 0;
}

typedef enum nrm_light_type { NRM_LIGHT_DIRECTIONAL, NRM_LIGHT_POINT } nrm_light_type;

typedef struct nrm_light {
    nrm_light_type type;
    float color[3];     /* linear RGB times intensity */
    nrm_vec3 position;  /* world, point lights */
    nrm_vec3 direction; /* world, unit, the way the light travels (directional) */
} nrm_light;

typedef struct nrm_camera {
    float view[16];     /* world to eye */
    float yfov;         /* radians */
    float znear, zfar;  /* 0 < znear < zfar */
} nrm_camera;

typedef struct nrm_scene {
    nrm_mesh *meshes;
    size_t mesh_count;
    nrm_material *materials;
    size_t material_count;
    nrm_light *lights;
    size_t light_count;
    nrm_camera camera;
    int has_camera;     /* 0 until a camera is set or framed */
} nrm_scene;

nrm_scene *nrm_scene_create(void);
void nrm_scene_destroy(nrm_scene *s); /* NULL is a no-op */

/* Copy a mesh in.  normals may be NULL (then zero: generate them with
 * nrm/mesh_normals.h); they need not be unit (nrm_render() normalizes
 * them), but must be finite.  NRM_E_ARG for NULL arrays, a count of zero,
 * out-of-range indices, non-finite positions, normals or model, or a
 * material index not yet added; NRM_E_RANGE past the limits above;
 * NRM_E_NOMEM. */
nrm_status nrm_scene_add_mesh(nrm_scene *s, const float *positions, const float *normals, size_t vertex_count,
                              const uint32_t *indices, size_t triangle_count, const float model[16],
                              uint32_t material);
/* Copy a material in: NRM_E_ARG for NULL, a colour component that is not
 * finite, or a shininess that is negative or not finite; NRM_E_NOMEM. */
nrm_status nrm_scene_add_material(nrm_scene *s, const nrm_material *m);
/* Copy a light in: NRM_E_ARG for NULL, an unknown type, a colour component
 * that is not finite, a directional light's direction that is zero or not
 * finite (it is used as given: pass it unit), or a point light's position
 * that is not finite; NRM_E_NOMEM. */
nrm_status nrm_scene_add_light(nrm_scene *s, const nrm_light *l);

/* Which faces of mesh m are culled: 0 when its material draws both;
 * else the sign (1 or -1) of a back face's orientation (b - a) x (c - a),
 * its vertices in order, in window coordinates whose rows run top-down.
 * Counter-clockwise in object space is the front (glTF, GL_CCW), and a
 * model transform of negative determinant mirrors it (glTF: the winding
 * reverses, GL_CW): 1 for an unmirrored mesh, -1 for a mirrored one. */
int nrm_mesh_back_sign(const nrm_scene *s, const nrm_mesh *m);

/* World-space bounding box of every vertex; 0 if the scene has no vertices
 * (lo and hi untouched).  The positions are finite (nrm_scene_add_mesh());
 * a model transform can still carry one past float's range, to Inf. */
int nrm_scene_bounds(const nrm_scene *s, nrm_vec3 *lo, nrm_vec3 *hi);
/* The triangles of every mesh (each below NRM_SCENE_MAX_TRIANGLES). */
size_t nrm_scene_triangle_count(const nrm_scene *s);

/* The defaults for a scene that brings none: a camera at 45 deg field of
 * view looking at the bounding sphere from (+x, +y, +z) / 3 of the way up,
 * framing it; one white directional light from over the camera's left
 * shoulder.  NRM_E_ARG for an empty scene; NRM_E_RANGE when the bounds are
 * too large for a float camera to frame (positions beyond about 1e18). */
nrm_status nrm_scene_frame_camera(nrm_scene *s);
nrm_status nrm_scene_add_default_light(nrm_scene *s);

#ifdef __cplusplus
}
#endif

#endif
