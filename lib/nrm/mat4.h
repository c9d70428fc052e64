/* nrm/mat4.h - 4x4 matrices as GL uses them: column-major float[16], m[col*4+row].
 * The software rasterizer and the OpenGL reference build the same matrices here.
 * Products (mul, point, dir, det3, mat3_apply, trs, perspective) check
 * nothing: NaN and Inf pass through them as IEEE arithmetic takes them, and a
 * float result beyond float's range becomes infinite (mul sums in double); the
 * functions that return 0 say when. */
#ifndef NRM_MAT4_H
#define NRM_MAT4_H

#include "nrm/vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

void nrm_mat4_identity(float m[16]);
/* out = a * b (out may alias neither). */
void nrm_mat4_mul(float out[16], const float a[16], const float b[16]);
/* Inverse of a general matrix, by Gauss-Jordan in double with partial
 * pivoting; returns 0 and leaves out untouched if m holds a NaN or an
 * infinity, or is singular: a pivot at or below 1e-30 in magnitude (an
 * absolute test: 1e-31 I counts as singular).  An inverse entry beyond
 * float's range becomes infinite. */
int nrm_mat4_invert(float out[16], const float m[16]);
/* glm::lookAt: eye looks at target, up projects to +y.  Returns 0 for a
 * degenerate frame (eye = target, or up along the view) or a component that
 * is not finite. */
int nrm_mat4_look_at(float out[16], nrm_vec3 eye, nrm_vec3 target, nrm_vec3 up);
/* gluPerspective: yfov in radians, aspect = width/height, 0 < znear < zfar. */
void nrm_mat4_perspective(float out[16], float yfov, float aspect, float znear, float zfar);
/* glTF node transform: T * R * S, quaternion (x, y, z, w). */
void nrm_mat4_trs(float out[16], const float t[3], const float q[4], const float s[3]);
/* m applied to the point p (w = 1), and to the direction d (w = 0). */
nrm_vec3 nrm_mat4_point(const float m[16], nrm_vec3 p);
nrm_vec3 nrm_mat4_dir(const float m[16], nrm_vec3 d);
/* The normal matrix: inverse transpose of m's upper 3x3, column-major
 * float[9]; 0 where nrm_mat4_invert() returns 0. */
int nrm_mat4_normal_matrix(float out[9], const float m[16]);
/* The determinant of m's upper 3x3, in double: negative where m mirrors,
 * and so reverses a triangle's winding (glTF, meshes). */
double nrm_mat4_det3(const float m[16]);
/* nm (column-major 3x3, as above) applied to the normal n[3], not normalized. */
nrm_vec3 nrm_mat3_apply(const float nm[9], const float n[3]);

#ifdef __cplusplus
}
#endif

#endif
