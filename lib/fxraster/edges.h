/* edges.h - internal: a triangle's coverage on the window's 1/16-pixel grid,
 * the integer pipeline's (fxraster.c), which the float pipeline
 * (flraster/flraster.c) shares so that the two shade the same pixels: the
 * edge functions (Pineda 1988), the tie rule that gives a pixel centre on a
 * shared edge to exactly one of its two triangles, and the rows whose
 * centres the triangle spans. */
#ifndef NRM_FXR_EDGES_H
#define NRM_FXR_EDGES_H

#include "fixed/fixed_internal.h"
#include "nrm/fixed_raster.h"

/* E_i = a_i X + b_i Y + c_i >= t_i inside, E_i opposite vertex i. */
typedef struct nrm_fxr_edges_ { int32_t a[3], b[3], c[3], t[3]; } nrm_fxr_edges_;

/* floor(n / 16), without a divide. */
NRM_FX_INLINE_ int32_t nrm_fxr_floor16_(int32_t n) { return n >= 0 ? n >> 4 : -((-n + 15) >> 4); }

/* The edges of v[0], v[1], v[2]: E_i runs v[i+1] -> v[i+2], E(P) = (qx -
 * px)(Py - py) - (qy - py)(Px - px), signed so that inside is E_i >= t_i for
 * either winding.  Returns twice the area, or 0 (e unset) for none, or for a
 * back face where back (nrm_fxr_mesh) says which: the sign of E_0 at v[0],
 * found first, so that a culled face costs no edges.  Window coordinates
 * within NRM_FXR_GUARD keep every product within 2^30. */
NRM_FX_INLINE_ uint32_t nrm_fxr_edges_set_(nrm_fxr_edges_ *e, const nrm_fxr_screen_vertex *const v[3], int32_t back)
{
    int32_t area2 = (v[2]->x - v[1]->x) * (v[0]->y - v[1]->y) - (v[2]->y - v[1]->y) * (v[0]->x - v[1]->x);
    if (area2 == 0 || (back && (area2 < 0 ? -1 : 1) == back))
        return 0;
    int32_t sg = area2 < 0 ? -1 : 1;
    NRM_FX_UNROLL3_
    for (int i = 0; i < 3; i++) {
        const nrm_fxr_screen_vertex *p = v[(i + 1) % 3], *q = v[(i + 2) % 3];
        e->a[i] = sg * (p->y - q->y);
        e->b[i] = sg * (q->x - p->x);
        e->c[i] = -e->b[i] * p->y - e->a[i] * p->x;
        /* the edge's functions on its two triangles are negatives of each other */
        e->t[i] = e->a[i] > 0 || (e->a[i] == 0 && e->b[i] > 0) ? 0 : 1;
    }
    return (uint32_t)(area2 * sg);
}

/* The rows [*lo, *hi] of the strip [y0, y0 + rows) of a frame `height` rows
 * high whose centres, 16 row + 8 - 8 height, lie within the triangle's
 * extent in y; 0 where there are none. */
NRM_FX_INLINE_ int nrm_fxr_rows_(const nrm_fxr_screen_vertex *const v[3], int32_t height, int y0, int rows, int *lo,
                                 int *hi)
{
    int32_t ymin = v[0]->y < v[1]->y ? v[0]->y : v[1]->y, ymax = v[0]->y > v[1]->y ? v[0]->y : v[1]->y;
    ymin = v[2]->y < ymin ? v[2]->y : ymin;
    ymax = v[2]->y > ymax ? v[2]->y : ymax;
    int ylo = -nrm_fxr_floor16_(-(ymin - 8 + 8 * height)), yhi = nrm_fxr_floor16_(ymax - 8 + 8 * height);
    *lo = ylo < y0 ? y0 : ylo;
    *hi = yhi > y0 + rows - 1 ? y0 + rows - 1 : yhi;
    return *lo <= *hi;
}

/* floor(n / d) for any n and d >= 2 (the callers' d = 16 |a|), by an
 * unsigned divide (in software on the M0 and the cheaper there: no signs to fix). */
NRM_FX_INLINE_ int32_t nrm_fxr_floor_div_(int32_t n, int32_t d)
{
    uint32_t q = n >= 0 ? (uint32_t)n / (uint32_t)d : ((uint32_t)(d - 1) - (uint32_t)n) / (uint32_t)d;
    return n >= 0 ? (int32_t)q : -(int32_t)q;
}

#endif
