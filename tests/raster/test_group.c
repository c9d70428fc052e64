/* test_group.c - the group kernels (raster/3_pass1/group.h,
 * raster/4_pass2/group_queue.h): AVX-512's
 * depth test, owners and queue give the portable twins' bits, on random
 * groups of 1 to 16 spans against depth buffers with ties, NaN and
 * infinities, any pattern of ownership, planes of any scale, with and
 * without the near-unit scale of the lerp's ends; and the twins are the
 * span path's own (a group of one span queues what nrm_queue_portable_()
 * queues for it).  Frames with and without groups are compared whole in
 * test_frame_invariance.c. */
#include <math.h>
#include <string.h>
#include "raster/3_pass1/planes.h"
#include "raster/4_pass2/group_queue.h"
#include "queue_compare.h"
#include "testing.h"

#define W 64 /* a group's rows W cells apart, in a buffer of NRM_GROUP_LANES_ + 1 rows */
#define CELLS (W * (NRM_GROUP_LANES_ + 1))

/* Random spans on rows 0 .. spans - 1 of a W-wide buffer, lanes up to 16, anywhere in their rows; a
 * quarter of the groups of one-pixel spans, so that many have over 8 (the kernels' upper half of span starts). */
static void make_group(nrm_group_ *g, uint64_t *r)
{
    memset(g, 0, sizeof *g);
    g->id = 7 + (uint32_t)(nrm_rand01(r) * 1000);
    uint32_t want = 1 + (uint32_t)(nrm_rand01(r) * 16), longest = nrm_rand01(r) < 0.25 ? 1 : 5;
    while (g->n < want) {
        uint32_t left = want - g->n, M = 1 + (uint32_t)(nrm_rand01(r) * (left < longest ? left : longest)), k = g->spans++;
        g->x0[k] = (int32_t)(nrm_rand01(r) * (W - 16));
        g->row[k] = (int32_t)k;
        g->M[k] = (uint8_t)M;
        g->first[k] = (uint8_t)g->n;
        g->n += M;
    }
}

/* Planes of random coefficients, scaled by 10^scale (depth's not), anchored anywhere. */
static void make_planes(nrm_planes_ *pl, int scale, uint64_t *r)
{
    double s = pow(10.0, scale);
    for (int k = 0; k < A_COUNT; k++) {
        double sk = k == A_Z ? 1 : s;
        pl->c0[k] = rand_range(r, -2, 2) * sk;
        pl->c1[k] = rand_range(r, -1e-3f, 1e-3f) * sk;
        pl->c2[k] = rand_range(r, -1e-3f, 1e-3f) * sk;
        pl->step[k] = 256.0 * pl->c1[k];
    }
    pl->c0[A_Z] = rand_range(r, 0, 1);
    pl->x0 = rand_range(r, 0, 3000);
    pl->y0 = rand_range(r, 0, 3000);
    pl->finite_normals = 1;
}

/* Depths at random, some special, some ties: a cell at its span's own depth (not in front). */
static void make_depth(float *d, const nrm_group_ *g, const nrm_planes_ *pl, uint64_t *r)
{
    const float special[5] = {NAN, INFINITY, -INFINITY, 0.0f, -0.0f};
    for (size_t i = 0; i < CELLS; i++) {
        double u = nrm_rand01(r);
        d[i] = u < 0.1 ? special[(size_t)(nrm_rand01(r) * 5)] : rand_range(r, -0.2f, 1.2f);
    }
    for (uint32_t k = 0; k < g->spans; k++)
        if (nrm_rand01(r) < 0.3) {
            double dx, dy;
            d[g->row[k] * W + g->x0[k]] = (float)nrm_planes_start_(pl, g->x0[k], g->row[k], &dx, &dy);
        }
}

static void test_avx512_matches_the_portable_twins(void **state)
{
    (void)state;
    nrm_group_kernels_ k = nrm_group_kernels_on_(NRM_SIMD_AVX512);
    if (!nrm_simd_supported(NRM_SIMD_AVX512)) {
        assert_null(k.depth);
        skip();
    }
    assert_non_null(k.depth);
    static float d1[CELLS], d2[CELLS];
    static uint32_t o1[CELLS], o2[CELLS];
    static nrm_shade_batch_ q1, q2;
    static nrm_group_ g;
    uint64_t r = 41;
    size_t lanes = 0, queued = 0, in_front = 0, owned = 0, wide = 0;
    for (int round = 0; round < 4000; round++) {
        make_group(&g, &r);
        uint32_t off = (uint32_t)(nrm_rand01(&r) * 2) * W; /* the strip's first row: row 0 or 1 */
        for (uint32_t k = 0; off && k < g.spans; k++) /* the spans below it */
            g.row[k]++;
        nrm_planes_ pl;
        make_planes(&pl, round % 7 == 0 ? -30 : round % 7 == 1 ? 30 : 0, &r);
        make_depth(d1, &g, &pl, &r);
        memcpy(d2, d1, sizeof d1);
        for (size_t i = 0; i < CELLS; i++)
            o1[i] = o2[i] = (uint32_t)(nrm_rand01(&r) * 4) + g.id - 2; /* some already g's */
        size_t p1 = nrm_group_depth_portable_(&g, &pl, W, d1, o1, off), p2 = k.depth(&g, &pl, W, d2, o2, off);
        assert_int_equal(p1, p2);
        in_front += p1;
        assert_memory_equal(d1, d2, sizeof d1);
        assert_memory_equal(o1, o2, sizeof o1);
        uint32_t own = nrm_group_owned_portable_(&g, W, o1, off);
        assert_int_equal(own, k.owned(&g, W, o2, off));
        owned += (size_t)__builtin_popcount(own);
        if (round % 3 == 0) /* any subset of the lanes, not only what the depth test left */
            own = (uint32_t)(nrm_rand01(&r) * 65536) & ((1u << g.n) - 1u);
        int scale = round & 1;
        size_t from = (size_t)(nrm_rand01(&r) * 100);
        q1.n = q2.n = from;
        nrm_group_queue_portable_(&g, &pl, W, scale, own, &q1);
        k.queue(&g, &pl, W, scale, own, &q2);
        if (!same_entries(&q1, &q2, from))
            fail_msg("round %d: %u spans, %u lanes, owned %#x, scale %d: the queues differ", round, g.spans, g.n, own, scale);
        lanes += g.n;
        wide += g.spans > 8; /* the kernels' upper half of span starts */
        queued += q1.n - from;
    }
    print_message("%zu lanes, %zu in front, %zu owned, %zu queued, %zu groups of over 8 spans\n", lanes, in_front, owned,
                  queued, wide);
    /* the kernels did the work they were compared on: no twin that tests, owns or queues nothing passes */
    assert_true(in_front > lanes / 4 && in_front < lanes && owned >= in_front && queued > lanes / 4 && wide > 200);
}

/* A group of one span queues what the span path's twin queues for it:
 * nrm_planes_span_portable_() then nrm_queue_portable_(). */
static void test_one_span_is_the_span_path(void **state)
{
    (void)state;
    static nrm_shade_batch_ q1, q2;
    static nrm_group_ g;
    uint64_t r = 43;
    for (int round = 0; round < 500; round++) {
        memset(&g, 0, sizeof g);
        uint32_t M = 1 + (uint32_t)(nrm_rand01(&r) * 16);
        g.spans = 1;
        g.n = g.M[0] = (uint8_t)M;
        g.x0[0] = (int32_t)(nrm_rand01(&r) * 40);
        g.row[0] = 3;
        nrm_planes_ pl;
        make_planes(&pl, 0, &r);
        uint32_t owner[NRM_GROUP_LANES_], own = 0;
        for (uint32_t i = 0; i < M; i++) {
            int mine = nrm_rand01(&r) < 0.7;
            owner[i] = mine ? 5 : 4;
            own |= (uint32_t)mine << i;
        }
        double dx, dy;
        nrm_planes_start_(&pl, g.x0[0], g.row[0], &dx, &dy);
        nrm_queue_span_ s = {.M = M, .owner = owner, .id = 5, .px0 = 3 * W + (uint32_t)g.x0[0]};
        nrm_planes_span_portable_(&pl, dx, dy, &s);
        q1.n = q2.n = 0;
        nrm_queue_portable_(&s, 0, M, &q1);
        nrm_group_queue_portable_(&g, &pl, W, 0, own, &q2);
        assert_true(same_entries(&q1, &q2, 0));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_avx512_matches_the_portable_twins),
        cmocka_unit_test(test_one_span_is_the_span_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
