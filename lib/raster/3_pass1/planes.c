/* planes.c - a triangle's attribute planes (planes.h). */
#include <float.h>
#include <math.h>
#include "raster/3_pass1/planes.h"

/* A triangle's edges from vertex 0, in 1/256 pixel, before the snap. */
typedef struct edges { double dx1, dy1, dx2, dy2, inv_area2; } edges;

static edges edges_of(const nrm_rtri_ *t)
{
    const nrm_rvert_ *v = t->v;
    return (edges){v[1].fx - v[0].fx, v[1].fy - v[0].fy, v[2].fx - v[0].fx, v[2].fy - v[0].fy, t->inv_area2};
}

/* Attribute k's plane from its values a0, a1, a2 at the vertices. */
static void plane(const edges *e, int k, double a0, double a1, double a2, nrm_planes_ *pl)
{
    double d1 = a1 - a0, d2 = a2 - a0;
    pl->c0[k] = a0;
    pl->c1[k] = (d1 * e->dy2 - d2 * e->dy1) * e->inv_area2;
    pl->c2[k] = (e->dx1 * d2 - e->dx2 * d1) * e->inv_area2;
    pl->step[k] = 256.0 * pl->c1[k];
}

static int finite_normals(const nrm_rtri_ *t, int persp)
{
    int finite = 1;
    for (int i = 0; i < 3; i++) {
        double w = persp ? t->v[i].inv_w : 1.0;
        finite &= fabs(t->v[i].n.x * w) <= FLT_MAX && fabs(t->v[i].n.y * w) <= FLT_MAX &&
                  fabs(t->v[i].n.z * w) <= FLT_MAX; /* NaN compares false */
    }
    return finite;
}

void nrm_planes_make_depth_(const nrm_rtri_ *t, int persp, nrm_planes_ *pl)
{
    pl->x0 = t->v[0].fx;
    pl->y0 = t->v[0].fy;
    edges e = edges_of(t);
    plane(&e, A_Z, t->v[0].z, t->v[1].z, t->v[2].z, pl);
    pl->finite_normals = finite_normals(t, persp);
}

void nrm_planes_make_(const nrm_rtri_ *t, int persp, nrm_planes_ *pl)
{
    const nrm_rvert_ *v = t->v;
    double a[3][A_COUNT];
    for (int i = 0; i < 3; i++) {
        double w = persp ? v[i].inv_w : 1.0;
        a[i][A_Z] = v[i].z;
        a[i][A_W] = w;
        a[i][A_NX] = v[i].n.x * w; a[i][A_NY] = v[i].n.y * w; a[i][A_NZ] = v[i].n.z * w;
        a[i][A_PX] = v[i].p.x * w; a[i][A_PY] = v[i].p.y * w; a[i][A_PZ] = v[i].p.z * w;
    }
    pl->x0 = v[0].fx;
    pl->y0 = v[0].fy;
    edges e = edges_of(t); /* once, for every attribute */
    for (int k = 0; k < A_COUNT; k++)
        plane(&e, k, a[0][k], a[1][k], a[2][k], pl);
}

void nrm_planes_span_portable_(const nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q)
{
    double at[A_COUNT];
    nrm_planes_at_(pl, dx, dy, at);
    nrm_vec3 ends[2];
    nrm_planes_ends_(at, pl->step, q->M, ends);
    nrm_planes_queue_span_(q, at, pl->step, ends);
}

nrm_planes_kernels_ nrm_planes_kernels_on_(nrm_simd p)
{
    nrm_planes_kernels_ k = {NULL, NULL};
    if (p == NRM_SIMD_AVX512 && nrm_simd_supported(p))
        k = nrm_planes_avx512_();
    else if (p == NRM_SIMD_AVX2 && nrm_simd_supported(p))
        k = nrm_planes_avx2_();
    return k.make ? k : (nrm_planes_kernels_){nrm_planes_make_, nrm_planes_span_portable_};
}
