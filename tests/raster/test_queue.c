/* test_queue.c - pass 2's queue entry (raster/4_pass2/queue_kernels.h): every
 * SIMD path queues exactly what the portable twin queues, bit for bit, for
 * every span length, start and end, both sources of normals, with and
 * without rsqrt's fused lanes, and any pattern of ownership, the queue
 * filled to its room; an rsqrt span queued and shaded on a path is
 * nrm_span()'s on that path; and every path makes a triangle's planes and
 * completes a deferred span from them (nrm_planes_kernels_on_()) with the
 * twins' bits. */
#include <math.h>
#include <string.h>
#include "nrm/reference.h"
#include "nrm/span.h"
#include "raster/3_pass1/planes.h"
#include "raster/4_pass2/queue_kernels.h"
#include "queue_compare.h"
#include "raster/5_shade/shade_kernels.h"
#include "testing.h"

#define MAX_M 80

/* A span of M pixels, owned by it where the bit pattern says (all, none, alternate or random). */
static void make_span(nrm_queue_span_ *s, uint32_t *owner, float *n, size_t M, int pooled, int pattern, uint64_t *r)
{
    s->M = M;
    s->owner = owner;
    s->id = 1000 + (uint32_t)M;
    s->px0 = (uint32_t)(nrm_rand01(r) * 1e6);
    /* rsqrt's vector forms on a third of the spans: fused lanes below either width's end, or below M/2 */
    size_t ends[3] = {(M - 1) / 16 * 16, (M - 1) / 8 * 8, M / 2}, pick = (size_t)(nrm_rand01(r) * 9);
    s->fma_end = pick < 3 ? (uint32_t)ends[pick] : 0;
    if (pick < 3)
        s->px0 |= NRM_PX_BLOCK_;
    for (int k = 0; k < 4; k++) {
        s->q0[k] = rand_range(r, -3, 3);
        s->dq[k] = rand_range(r, -0.1f, 0.1f);
    }
    for (int k = 0; k < 3; k++) {
        s->a[k] = rand_range(r, -1, 1);
        s->e[k] = rand_range(r, -1, 1);
    }
    s->h = 1.0f / (float)(M > 1 ? M - 1 : 1);
    s->nx = pooled ? n : NULL;
    s->ny = pooled ? n + M : NULL;
    s->nz = pooled ? n + 2 * M : NULL;
    for (size_t i = 0; i < 3 * M; i++)
        n[i] = rand_range(r, -2, 2);
    for (size_t i = 0; i < M; i++) {
        int own = pattern == 0 ? 1 : pattern == 1 ? 0 : pattern == 2 ? (int)(i & 1) : nrm_rand01(r) < 0.6;
        owner[i] = own ? s->id : s->id - 1 - (uint32_t)(i % 3);
    }
}

static void test_every_path_matches_the_portable_twin(void **state)
{
    (void)state;
    static nrm_shade_batch_ want, got;
    static uint32_t owner[MAX_M];
    static float n[3 * MAX_M];
    uint64_t r = 11;
    size_t checked = 0, queued = 0;
    for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
        nrm_queue_fn_ f = nrm_queue_kernel_((nrm_simd)p);
        /* the path's own code where the CPU has it (a build without its -m flags
         * falls back to the twin, which would compare the twin with itself) */
        if (p == NRM_SIMD_AVX2 && nrm_simd_supported(NRM_SIMD_AVX2))
            assert_true(f == nrm_queue_avx2_ && nrm_queue_avx2_(NULL, 0, 0, NULL) == 1);
        if (p == NRM_SIMD_AVX512 && nrm_simd_supported(NRM_SIMD_AVX512))
            assert_true(f == nrm_queue_avx512_ && nrm_queue_avx512_(NULL, 0, 0, NULL) == 1);
        for (size_t M = 1; M <= MAX_M; M++)
            for (int pooled = 0; pooled < 2; pooled++)
                for (int pattern = 0; pattern < 4; pattern++)
                    for (size_t start = 0; start < 3; start++) {
                        nrm_queue_span_ s;
                        make_span(&s, owner, n, M, pooled, pattern, &r);
                        size_t from = start < M ? start : 0, to = M - (M > 5 && start == 2 ? 3 : 0);
                        size_t before = start * 110; /* entries already queued */
                        if (to - from > nrm_queue_room_(before))
                            to = from + nrm_queue_room_(before);
                        want.n = got.n = before;
                        nrm_queue_portable_(&s, from, to, &want);
                        assert_int_equal(f(&s, from, to, &got), 1);
                        if (!same_entries(&want, &got, before))
                            fail_msg("%s: M %zu, pixels %zu..%zu, pooled %d, pattern %d: %zu entries, portable %zu",
                                     nrm_simd_name((nrm_simd)p), M, from, to, pooled, pattern, got.n, want.n);
                        checked++;
                        queued += want.n - before;
                    }
    }
    assert_true(checked > 1000 && queued > 10000); /* the spans did queue pixels */
}

/* The portable twin itself: the pixels it owns, in order, each with the lerp nrm_span() would give. */
/* A double over many magnitudes and both signs, zeros (of either sign) now and then. */
static double wide(uint64_t *r)
{
    double u = nrm_rand01(r), m = pow(10.0, -30.0 + 60.0 * nrm_rand01(r));
    return u < 0.05 ? 0.0 : u < 0.1 ? -0.0 : u < 0.55 ? m : -m;
}

/* Path p's planes kernels (nrm_planes_kernels_on_()), which are the path's
 * own wherever the CPU has it and this build has code for it: the tests
 * below compare that code with the twin, not the twin with itself. */
static nrm_planes_kernels_ path_planes(nrm_simd p)
{
    nrm_planes_kernels_ k = nrm_planes_kernels_on_(p);
    nrm_planes_kernels_ own = p == NRM_SIMD_AVX512 ? nrm_planes_avx512_()
                              : p == NRM_SIMD_AVX2  ? nrm_planes_avx2_()
                                                    : (nrm_planes_kernels_){NULL, NULL};
    if (own.make && nrm_simd_supported(p)) {
        assert_true(k.make == own.make);
        assert_true(k.span == own.span);
    } else {
        assert_true(k.make == nrm_planes_make_);
        assert_true(k.span == nrm_planes_span_portable_);
    }
    return k;
}

static void test_every_path_completes_spans_as_the_twin(void **state)
{
    (void)state;
    uint64_t r = 23;
    size_t checked = 0;
    for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
        nrm_planes_kernels_ k = path_planes((nrm_simd)p);
        for (int trial = 0; trial < 4000; trial++) {
            nrm_planes_ pl = {0};
            int mild = trial % 2; /* a triangle's usual planes, or any magnitudes */
            for (int k = 0; k < A_COUNT; k++) {
                pl.c0[k] = mild ? rand_range(&r, -4, 4) : wide(&r);
                pl.c1[k] = mild ? rand_range(&r, -1e-3f, 1e-3f) : wide(&r);
                pl.c2[k] = mild ? rand_range(&r, -1e-3f, 1e-3f) : wide(&r);
                pl.step[k] = 256.0 * pl.c1[k];
            }
            double dx = mild ? rand_range(&r, -2e5f, 2e5f) : wide(&r), dy = mild ? rand_range(&r, -2e5f, 2e5f) : wide(&r);
            nrm_queue_span_ want = {.M = 1 + (size_t)(nrm_rand01(&r) * 300)}, got = want;
            nrm_planes_span_portable_(&pl, dx, dy, &want);
            k.span(&pl, dx, dy, &got);
            assert_memory_equal(want.q0, got.q0, sizeof want.q0);
            assert_memory_equal(want.dq, got.dq, sizeof want.dq);
            assert_memory_equal(want.a, got.a, sizeof want.a);
            assert_memory_equal(want.e, got.e, sizeof want.e);
            assert_memory_equal(&want.h, &got.h, sizeof want.h);
            checked++;
        }
    }
    assert_true(checked == 4000 * (NRM_SIMD_COUNT - NRM_SIMD_SSE2));
}

/* Every path makes a triangle's planes (nrm_planes_kernels_on_()) with
 * nrm_planes_make_()'s bits, perspective or not, for triangles of any shape. */
static void test_every_path_makes_the_twins_planes(void **state)
{
    (void)state;
    uint64_t r = 31;
    size_t checked = 0;
    for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
        nrm_planes_kernels_ k = path_planes((nrm_simd)p);
        for (int trial = 0; trial < 3000; trial++) {
            nrm_rtri_ t = {0};
            int mild = trial % 2;
            for (int i = 0; i < 3; i++) {
                nrm_rvert_ *v = &t.v[i];
                v->fx = mild ? rand_range(&r, 0, 4e5f) : wide(&r);
                v->fy = mild ? rand_range(&r, 0, 4e5f) : wide(&r);
                v->z = mild ? rand_range(&r, 0, 1) : wide(&r);
                v->inv_w = mild ? rand_range(&r, 0.01f, 2) : wide(&r);
                v->n = nrm_v3(rand_range(&r, -1, 1), rand_range(&r, -1, 1), mild ? rand_range(&r, -1, 1) : (float)wide(&r));
                v->p = nrm_v3(rand_range(&r, -9, 9), rand_range(&r, -9, 9), mild ? rand_range(&r, -9, 9) : (float)wide(&r));
            }
            t.inv_area2 = mild ? 1.0 / rand_range(&r, 1e3f, 1e9f) : wide(&r);
            for (int persp = 0; persp < 2; persp++) {
                nrm_planes_ want, got;
                memset(&want, 0, sizeof want);
                memset(&got, 0, sizeof got);
                nrm_planes_make_(&t, persp, &want);
                k.make(&t, persp, &got);
                assert_memory_equal(&want.x0, &got.x0, sizeof want.x0);
                assert_memory_equal(&want.y0, &got.y0, sizeof want.y0);
                assert_memory_equal(want.c0, got.c0, sizeof want.c0);
                assert_memory_equal(want.c1, got.c1, sizeof want.c1);
                assert_memory_equal(want.c2, got.c2, sizeof want.c2);
                assert_memory_equal(want.step, got.step, sizeof want.step);
                checked++;
            }
        }
    }
    assert_true(checked == 6000 * (NRM_SIMD_COUNT - NRM_SIMD_SSE2));
}

static void test_portable_queues_the_owned_pixels(void **state)
{
    (void)state;
    static nrm_shade_batch_ q;
    uint32_t owner[9];
    float n[27];
    uint64_t r = 5;
    nrm_queue_span_ s;
    make_span(&s, owner, n, 9, 0, 2, &r); /* pixels 1, 3, 5, 7 */
    q.n = 0;
    nrm_queue_portable_(&s, 0, 9, &q);
    assert_int_equal(q.n, 4);
    for (size_t k = 0; k < 4; k++) {
        size_t i = 2 * k + 1;
        float t = (float)i * s.h, u = 1.0f - t;
        assert_int_equal(q.px[k], s.px0 + i);
        assert_true(q.nx[k] == u * s.a[0] + t * s.e[0] && q.nz[k] == u * s.a[2] + t * s.e[2]);
        assert_true(q.qw[k] == s.q0[3] + s.dq[3] * (float)i);
    }
    make_span(&s, owner, n, 1, 0, 0, &r); /* M = 1: the end a */
    q.n = 0;
    nrm_queue_portable_(&s, 0, 1, &q);
    assert_int_equal(q.n, 1);
    assert_true(q.nx[0] == s.e[0] && q.ny[0] == s.e[1] && q.nz[0] == s.e[2]); /* 0 a + 1 e */
}

/* rsqrt's spans of NRM_SPAN_SIMD_MIN_ pixels or more, queued and shaded on
 * each SIMD path as the rasterizer flags them (nrm_shade_fuse_(),
 * nrm_rsqrt_fma_end_()), get nrm_span_on()'s normals on that path, bit for
 * bit: ends of any length, near-opposite ones, and ones whose lerp leaves
 * the estimate's domain (robust lanes). */
static void test_rsqrt_spans_shade_to_nrm_span(void **state)
{
    (void)state;
    static nrm_shade_batch_ q;
    static uint32_t owner[MAX_M];
    static float x[MAX_M], y[MAX_M], z[MAX_M];
    nrm_material mt = {{0.05f, 0.05f, 0.06f}, {0.6f, 0.5f, 0.4f}, {0.5f, 0.5f, 0.5f}, 37.5f, 0};
    nrm_shade_light_ light = {0, {0.267f, 0.535f, 0.802f}, {1, 0.9f, 0.8f}};
    nrm_shade_params_ prm = {{0, 0, 5}, &mt, 1, &light, 1, 1};
    const nrm_method rsqrt = {NRM_SPAN_NLERP, NRM_RSQRT};
    uint64_t r = 29;
    size_t fused = 0;
    for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        for (size_t M = NRM_SPAN_SIMD_MIN_; M <= MAX_M; M++)
            for (int kind = 0; kind < 4; kind++) {
                assert_int_equal(nrm_shade_fuse_((nrm_simd)p, NRM_RSQRT, M), NRM_FUSE_BLOCK_);
                nrm_queue_span_ s = {.M = M, .owner = owner, .id = 7, .px0 = NRM_PX_BLOCK_ | 100,
                                     .fma_end = (uint32_t)nrm_rsqrt_fma_end_((nrm_simd)p, M), .h = 1.0f / (float)(M - 1)};
                float scale = kind == 2 ? 1e-21f : kind == 3 ? 2e19f : rand_range(&r, 0.8f, 1.25f);
                for (int k = 0; k < 3; k++) {
                    s.a[k] = rand_range(&r, -1, 1) * scale;
                    s.e[k] = kind == 1 ? -s.a[k] * 0.999f : rand_range(&r, -1, 1) * scale;
                }
                for (size_t i = 0; i < M; i++) owner[i] = 7;
                q.n = 0;
                q.normalize = 1;
                q.norm = NRM_RSQRT;
                assert_int_equal(nrm_queue_kernel_((nrm_simd)p)(&s, 0, M, &q), 1);
                assert_int_equal(q.n, M);
                nrm_shade_batch_on_((nrm_simd)p, &prm, &q);
                nrm_vec3 a = nrm_v3(s.a[0], s.a[1], s.a[2]), e = nrm_v3(s.e[0], s.e[1], s.e[2]);
                assert_int_equal(nrm_span_on((nrm_simd)p, rsqrt, a, e, M, x, y, z), NRM_OK);
                for (size_t i = 0; i < M; i++) {
                    fused += (q.px[i] & NRM_PX_FMA_) != 0;
                    if (memcmp(&q.nx[i], &x[i], 4) || memcmp(&q.ny[i], &y[i], 4) || memcmp(&q.nz[i], &z[i], 4))
                        fail_msg("%s: M %zu, kind %d, pixel %zu (%s): %.9g %.9g %.9g, nrm_span_on %.9g %.9g %.9g",
                                 nrm_simd_name((nrm_simd)p), M, kind, i, q.px[i] & NRM_PX_FMA_ ? "fused" : "block",
                                 q.nx[i], q.ny[i], q.nz[i], x[i], y[i], z[i]);
                }
            }
    }
    assert_true(fused > 0 || !nrm_simd_supported(NRM_SIMD_AVX2));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_path_matches_the_portable_twin),
        cmocka_unit_test(test_portable_queues_the_owned_pixels),
        cmocka_unit_test(test_every_path_completes_spans_as_the_twin),
        cmocka_unit_test(test_every_path_makes_the_twins_planes),
        cmocka_unit_test(test_rsqrt_spans_shade_to_nrm_span),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
