/* queue_body.h - internal: the queue's entry, V_W lanes a block, that the
 * SIMD paths with FMA instantiate (queue_kernels.h) in their vector
 * vocabulary (simd/vec_*.h, included first), with QUEUE_ENTRY, the kernel's
 * name.  The lanes do the portable twin's operations in its order
 * (queue_portable.c), so every path gives its bits. */
#include "raster/4_pass2/queue_kernels.h"

/* The normal of each lane (pixel i, i as float fi): the span stage's, or
 * Phong's lerp as nrm_span_t_() times it: t = 1 at the last pixel, fi h
 * before; below s->fma_end (lanes fused), t e + u a with one rounding. */
static inline void lane_normals(const nrm_queue_span_ *s, size_t i, v_i iv, v_f fi, v_m in, v_f n[3])
{
    if (s->nx) {
        n[0] = v_load_in(s->nx + i, in); n[1] = v_load_in(s->ny + i, in); n[2] = v_load_in(s->nz + i, in);
        return;
    }
    v_f t = v_sel(v_i_eq(iv, (int32_t)s->M - 1), v_set(1.0f), v_mul(fi, v_set(s->h)));
    v_f u = v_sub(v_set(1.0f), t);
    if (i < s->fma_end) {
        v_m fused = v_i_lt(iv, (int32_t)s->fma_end);
#pragma GCC unroll 3 /* n[] in registers, not in memory */
        for (int k = 0; k < 3; k++) {
            v_f ua = v_mul(u, v_set(s->a[k]));
            n[k] = v_sel(fused, v_fma(t, v_set(s->e[k]), ua), v_add(ua, v_mul(t, v_set(s->e[k]))));
        }
        return;
    }
#pragma GCC unroll 3
    for (int k = 0; k < 3; k++)
        n[k] = v_add(v_mul(u, v_set(s->a[k])), v_mul(t, v_set(s->e[k])));
}

/* Each lane's entry in the queue: the pixel's index and flags, NRM_PX_FMA_
 * in place of NRM_PX_BLOCK_ below s->fma_end. */
static inline v_i lane_px(const nrm_queue_span_ *s, size_t i, v_i iv)
{
    v_i px = v_i_add(iv, (int32_t)s->px0);
    return i < s->fma_end ? v_i_xor_below(px, iv, (int32_t)s->fma_end, (int32_t)(NRM_PX_BLOCK_ | NRM_PX_FMA_)) : px;
}

QUEUE_ENTRY
{
    for (size_t i = from; i < to; i += V_W) {
        v_i iv = v_iota((int32_t)i);
        v_f fi = v_i2f(iv);
        v_m in = v_i_lt(iv, (int32_t)to);
        v_m front = v_and(in, v_i_eq_at(s->owner + i, in, s->id));
        if (!v_any(front))
            continue;
        v_c c = v_pack_plan(front);
        size_t k = q->n;
        v_f n[3];
        lane_normals(s, i, iv, fi, in, n);
        v_pack_i(q->px + k, c, lane_px(s, i, iv));
        v_pack_f(q->nx + k, c, n[0]); v_pack_f(q->ny + k, c, n[1]); v_pack_f(q->nz + k, c, n[2]);
        v_pack_f(q->qx + k, c, v_add(v_set(s->q0[0]), v_mul(v_set(s->dq[0]), fi)));
        v_pack_f(q->qy + k, c, v_add(v_set(s->q0[1]), v_mul(v_set(s->dq[1]), fi)));
        v_pack_f(q->qz + k, c, v_add(v_set(s->q0[2]), v_mul(v_set(s->dq[2]), fi)));
        v_pack_f(q->qw + k, c, v_add(v_set(s->q0[3]), v_mul(v_set(s->dq[3]), fi)));
        q->n = k + v_count(front);
    }
    v_done();
    return 1;
}
