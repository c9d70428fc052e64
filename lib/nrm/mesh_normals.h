/* nrm/mesh_normals.h - normals of polygon meshes.
 *
 * Face normals by the cross product of two edges (seed eq. 3).  Vertex
 * normals average the faces around a position, weighted:
 *   uniform  every face alike: the seed paper's n1 + n2 + n4 + n5 (Gouraud 1971)
 *   area     by the face's area (the unnormalized cross product)
 *   angle    by the face's angle at the vertex (Thurmer & Wuthrich 1998):
 *            independent of how the faces are triangulated
 *   max      sin(angle) / (|e1| |e2|) (Max 1999): exact on spheres
 * A crease angle keeps hard edges (the seed's point R): a face takes no
 * contribution from a neighbour whose normal is more than the crease angle
 * away from its own, and the vertex is split.  Degenerate faces (zero area,
 * relative to their edge lengths) get no vote; their corners take the
 * smooth normal of the position, or +z if no face there has an area. */
#ifndef NRM_MESH_NORMALS_H
#define NRM_MESH_NORMALS_H

#include "nrm/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nrm_normal_weight { NRM_WEIGHT_UNIFORM, NRM_WEIGHT_AREA, NRM_WEIGHT_ANGLE, NRM_WEIGHT_MAX } nrm_normal_weight;

/* (v1 - v2) x (v2 - v3): perpendicular to the face, length twice its area;
 * in float: Inf for edges beyond about 1e19, subnormal (fewer bits) for
 * edges below about 1e-19 and 0 below about 1e-23, NaN where a coordinate
 * is NaN. */
nrm_vec3 nrm_face_normal(nrm_vec3 v1, nrm_vec3 v2, nrm_vec3 v3);

/* Replace the mesh's normals (and vertices, which split where normals differ)
 * with face normals: every triangle gets its own three vertices.  NRM_E_ARG
 * for a NULL mesh, NRM_E_NOMEM when out of memory. */
nrm_status nrm_mesh_flat_normals(nrm_mesh *m);
/* Smooth normals with weighting w and crease angle crease_rad (pi or more:
 * no crease; 0: only faces of one normal join).  Vertices at the same
 * position are joined first, then split by normal.  NRM_E_ARG for a NULL
 * mesh, an unknown w, or a negative or NaN crease_rad. */
nrm_status nrm_mesh_smooth_normals(nrm_mesh *m, nrm_normal_weight w, double crease_rad);

#ifdef __cplusplus
}
#endif

#endif
