/* mat4.c - the few 4x4 matrix operations a renderer needs (GL conventions). */
#include <math.h>
#include <string.h>
#include "nrm/mat4.h"
#include "nrm/normalize.h"

void nrm_mat4_identity(float m[16])
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = m[5] = m[10] = m[15] = 1.0f;
}

void nrm_mat4_mul(float out[16], const float a[16], const float b[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += (double)a[k * 4 + r] * b[c * 4 + k];
            out[c * 4 + r] = (float)s;
        }
}

int nrm_mat4_invert(float out[16], const float m[16])
{
    /* Gauss-Jordan in double with partial pivoting */
    double a[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            if (!isfinite(m[c * 4 + r]))
                return 0;
            a[r][c] = m[c * 4 + r];
            a[r][c + 4] = r == c;
        }
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[p][c])) p = r;
        if (!(fabs(a[p][c]) > 1e-30))
            return 0;
        for (int k = 0; k < 8; k++) { double t = a[c][k]; a[c][k] = a[p][k]; a[p][k] = t; }
        double inv = 1.0 / a[c][c];
        for (int k = 0; k < 8; k++) a[c][k] *= inv;
        for (int r = 0; r < 4; r++) {
            if (r == c) continue;
            double f = a[r][c];
            for (int k = 0; k < 8; k++) a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out[c * 4 + r] = (float)a[r][c + 4];
    return 1;
}

int nrm_mat4_look_at(float out[16], nrm_vec3 eye, nrm_vec3 target, nrm_vec3 up)
{
    if (!nrm_v3_finite(eye) || !nrm_v3_finite(target) || !nrm_v3_finite(up))
        return 0;
    nrm_vec3 f = nrm_normalize_robust(nrm_v3_sub(target, eye));
    nrm_vec3 s = nrm_normalize_robust(nrm_v3_cross(f, up));
    if (nrm_v3_dot(f, f) == 0.0f || nrm_v3_dot(s, s) == 0.0f)
        return 0;
    nrm_vec3 u = nrm_v3_cross(s, f);
    nrm_mat4_identity(out);
    out[0] = s.x; out[4] = s.y; out[8] = s.z;
    out[1] = u.x; out[5] = u.y; out[9] = u.z;
    out[2] = -f.x; out[6] = -f.y; out[10] = -f.z;
    out[12] = -nrm_v3_dot(s, eye);
    out[13] = -nrm_v3_dot(u, eye);
    out[14] = nrm_v3_dot(f, eye);
    return 1;
}

void nrm_mat4_perspective(float out[16], float yfov, float aspect, float znear, float zfar)
{
    float f = 1.0f / tanf(0.5f * yfov);
    memset(out, 0, 16 * sizeof *out);
    out[0] = f / aspect;
    out[5] = f;
    out[10] = (zfar + znear) / (znear - zfar);
    out[11] = -1.0f;
    out[14] = 2.0f * zfar * znear / (znear - zfar);
}

void nrm_mat4_trs(float out[16], const float t[3], const float q[4], const float s[3])
{
    float x = q[0], y = q[1], z = q[2], w = q[3];
    float r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
                  2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                  2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)};
    nrm_mat4_identity(out);
    for (int c = 0; c < 3; c++)
        for (int rr = 0; rr < 3; rr++)
            out[c * 4 + rr] = r[c * 3 + rr] * s[c];
    out[12] = t[0]; out[13] = t[1]; out[14] = t[2];
}

nrm_vec3 nrm_mat4_point(const float m[16], nrm_vec3 p)
{
    return nrm_v3(m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
                  m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]);
}

nrm_vec3 nrm_mat4_dir(const float m[16], nrm_vec3 d)
{
    return nrm_v3(m[0] * d.x + m[4] * d.y + m[8] * d.z, m[1] * d.x + m[5] * d.y + m[9] * d.z,
                  m[2] * d.x + m[6] * d.y + m[10] * d.z);
}

nrm_vec3 nrm_mat3_apply(const float nm[9], const float n[3])
{
    return nrm_v3(nm[0] * n[0] + nm[3] * n[1] + nm[6] * n[2], nm[1] * n[0] + nm[4] * n[1] + nm[7] * n[2],
                  nm[2] * n[0] + nm[5] * n[1] + nm[8] * n[2]);
}

double nrm_mat4_det3(const float m[16])
{
    return (double)m[0] * ((double)m[5] * m[10] - (double)m[9] * m[6]) -
           (double)m[4] * ((double)m[1] * m[10] - (double)m[9] * m[2]) +
           (double)m[8] * ((double)m[1] * m[6] - (double)m[5] * m[2]);
}

int nrm_mat4_normal_matrix(float out[9], const float m[16])
{
    float inv[16];
    if (!nrm_mat4_invert(inv, m))
        return 0;
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            out[c * 3 + r] = inv[r * 4 + c]; /* transpose */
    return 1;
}
