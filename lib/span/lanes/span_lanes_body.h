/* span_lanes_body.h - internal: the incremental span methods in a form that
 * vectorizes across pixels.  Each file span_lanes_*.c compiles this one body
 * for its instruction set (plain C loops over NRM_LANES_ pixels, which the
 * compiler turns into SSE2, AVX2 or AVX-512 code; span_lanes_portable.c is the
 * scalar twin).  Lane j carries pixels j, j+W, j+2W, ... (W = NRM_LANES_), so
 * each lane runs the paper's recurrence with step W h, and rounding
 * accumulates over M/W steps instead of M.
 *
 * quadratic (seed eqs. 10, 11): per lane N(t) by forward differences with
 * step H = W h:  D1 = G(2tH + H^2) + P H,  D2 = 2 G H^2.
 * angular-recurrence (seed eq. 13): per lane N(t + W phi) = 2cos(W phi) N(t) - N(t - W phi),
 * started from a cos(j phi) + k sin(j phi) and its rotation by W phi, which
 * come from one cos/sin pair and complex products in double. */
#include "span/span_internal.h"

#define W_ NRM_LANES_

static void LANES_QUADRATIC(const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    nrm_vec3 g, p, q = arc->a;
    nrm_parabola_(arc, &g, &p);
    float h = 1.0f / (float)(M - 1), H = (float)W_ * h;
    float nx[W_], ny[W_], nz[W_], dx[W_], dy[W_], dz[W_];
    float ex = 2.0f * g.x * H * H, ey = 2.0f * g.y * H * H, ez = 2.0f * g.z * H * H;
    for (unsigned j = 0; j < W_; j++) {
        float t = (float)j * h, s = 2.0f * t * H + H * H;
        nx[j] = (g.x * t + p.x) * t + q.x; dx[j] = g.x * s + p.x * H;
        ny[j] = (g.y * t + p.y) * t + q.y; dy[j] = g.y * s + p.y * H;
        nz[j] = (g.z * t + p.z) * t + q.z; dz[j] = g.z * s + p.z * H;
    }
    size_t i = 0;
    for (; i + W_ <= M; i += W_) {
        for (unsigned j = 0; j < W_; j++) {
            x[i + j] = nx[j]; y[i + j] = ny[j]; z[i + j] = nz[j];
        }
        for (unsigned j = 0; j < W_; j++) {
            nx[j] += dx[j]; ny[j] += dy[j]; nz[j] += dz[j];
            dx[j] += ex; dy[j] += ey; dz[j] += ez;
        }
    }
    for (unsigned j = 0; i + j < M; j++) {
        x[i + j] = nx[j]; y[i + j] = ny[j]; z[i + j] = nz[j];
    }
}

static void LANES_RECURRENCE(const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    double phi = (double)(arc->psi / (float)(M - 1)), c1 = cos(phi), s1 = sin(phi), c = 1, s = 0;
    nrm_vec3 a = arc->a, k = arc->k;
    float px[W_], py[W_], pz[W_], cx[W_], cy[W_], cz[W_];
    double cj[W_], sj[W_];
    for (unsigned j = 0; j < W_; j++) { /* (cos j phi, sin j phi) */
        cj[j] = c; sj[j] = s;
        double cn = c * c1 - s * s1;
        s = s * c1 + c * s1;
        c = cn;
    }
    float c2 = (float)(2 * c); /* c, s = cos, sin of W phi */
    for (unsigned j = 0; j < W_; j++) {
        float c0 = (float)cj[j], s0 = (float)sj[j];
        float cw = (float)(cj[j] * c - sj[j] * s), sw = (float)(sj[j] * c + cj[j] * s);
        px[j] = a.x * c0 + k.x * s0; cx[j] = a.x * cw + k.x * sw;
        py[j] = a.y * c0 + k.y * s0; cy[j] = a.y * cw + k.y * sw;
        pz[j] = a.z * c0 + k.z * s0; cz[j] = a.z * cw + k.z * sw;
    }
    size_t i = 0;
    for (; i + W_ <= M; i += W_) {
        for (unsigned j = 0; j < W_; j++) {
            x[i + j] = px[j]; y[i + j] = py[j]; z[i + j] = pz[j];
        }
        for (unsigned j = 0; j < W_; j++) {
            float nx = c2 * cx[j] - px[j], ny = c2 * cy[j] - py[j], nz = c2 * cz[j] - pz[j];
            px[j] = cx[j]; py[j] = cy[j]; pz[j] = cz[j];
            cx[j] = nx; cy[j] = ny; cz[j] = nz;
        }
    }
    for (unsigned j = 0; i + j < M; j++) {
        x[i + j] = px[j]; y[i + j] = py[j]; z[i + j] = pz[j];
    }
}

int LANES_ENTRY(nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    switch (kind) {
    case NRM_SPAN_QUADRATIC: LANES_QUADRATIC(arc, M, x, y, z); return 1;
    case NRM_SPAN_ANGULAR_RECURRENCE: LANES_RECURRENCE(arc, M, x, y, z); return 1;
    default: return 0;
    }
}
