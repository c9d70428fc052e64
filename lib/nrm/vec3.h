/* nrm/vec3.h - the 3-vector value type and the few operations every method shares.
 *
 * Plain struct passed by value; all functions are exact IEEE float operations
 * (no reassociation, no FMA contraction is assumed). */
#ifndef NRM_VEC3_H
#define NRM_VEC3_H

#include <float.h>
#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nrm_vec3 { float x, y, z; } nrm_vec3;

static inline nrm_vec3 nrm_v3(float x, float y, float z) { nrm_vec3 v = {x, y, z}; return v; }
static inline nrm_vec3 nrm_v3_add(nrm_vec3 a, nrm_vec3 b) { return nrm_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline nrm_vec3 nrm_v3_sub(nrm_vec3 a, nrm_vec3 b) { return nrm_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline nrm_vec3 nrm_v3_scale(nrm_vec3 a, float s) { return nrm_v3(a.x * s, a.y * s, a.z * s); }
static inline float nrm_v3_dot(nrm_vec3 a, nrm_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/* Whether every component is finite (NaN compares false, +-Inf lie beyond FLT_MAX). */
static inline int nrm_v3_finite(nrm_vec3 v)
{
    return fabsf(v.x) <= FLT_MAX && fabsf(v.y) <= FLT_MAX && fabsf(v.z) <= FLT_MAX;
}
static inline nrm_vec3 nrm_v3_cross(nrm_vec3 a, nrm_vec3 b)
{
    /* seed eq. (1) */
    return nrm_v3(a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y);
}

#ifdef __cplusplus
}
#endif

#endif
