/* test_vertex_stage.c - the vertex stage (raster/1_setup/vertex_kernels.h):
 * every SIMD path gives the portable twin's outcodes and window vertices,
 * bit for bit, and leaves the window vertices of the rest as they were:
 * for vertices inside, outside, behind the eye and on the planes, w at the
 * drawable limit (1e-30) and either side of it, products that overflow,
 * random cameras and models, any count (whole steps and tails) and any
 * first vertex. */
#include <string.h>
#include "nrm/mat4.h"
#include "raster/1_setup/vertex_kernels.h"
#include "testing.h"

#define MAX_V 1024

/* One of the positions the stage must treat alike on every path. */
static void make_position(float *p, int kind, uint64_t *r)
{
    const float t = 1e-30f; /* the float nearest the limit: above it (w > 1e-30 in double) */
    const float w_edge[] = {t, nextafterf(t, 0), nextafterf(t, 1), nextafterf(nextafterf(t, 0), 0), 0.0f, -0.0f, 1e-45f, -t};
    switch (kind % 6) {
    case 0: /* in front of the camera, mostly inside */
        p[0] = rand_range(r, -2, 2); p[1] = rand_range(r, -2, 2); p[2] = rand_range(r, -2, 2);
        break;
    case 1: /* far out, behind the eye included */
        p[0] = rand_range(r, -1e4f, 1e4f); p[1] = rand_range(r, -1e4f, 1e4f); p[2] = rand_range(r, -1e4f, 1e4f);
        break;
    case 2: /* products that overflow */
        p[0] = rand_range(r, -3e38f, 3e38f); p[1] = rand_range(r, -1, 1); p[2] = rand_range(r, -3e38f, 3e38f);
        break;
    case 3: /* on a plane or a vertex of the unit box */
        for (int k = 0; k < 3; k++) p[k] = (float)((int)(nrm_rand01(r) * 3) - 1);
        break;
    default: /* w (the camera matrix's z below) at the drawable limit or either side of it */
        p[0] = rand_range(r, -1e-30f, 1e-30f); p[1] = 0;
        p[2] = w_edge[(size_t)(nrm_rand01(r) * 8) % 8];
        break;
    }
}

/* A camera: a perspective view from a random eye, or (every third) clip = (x, y, z, z) as is. */
static void make_camera(float vp[16], int k, uint64_t *r)
{
    if (k % 3 == 2) {
        static const float pass[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0};
        memcpy(vp, pass, sizeof pass);
        return;
    }
    float proj[16], view[16];
    nrm_mat4_perspective(proj, rand_range(r, 0.3f, 1.5f), rand_range(r, 0.5f, 2.0f), rand_range(r, 0.01f, 1), 100);
    nrm_mat4_look_at(view, nrm_v3(rand_range(r, -1, 1), rand_range(r, -1, 1), rand_range(r, 2, 6)), nrm_v3(0, 0, 0),
                     nrm_v3(0, 1, 0));
    nrm_mat4_mul(vp, proj, view);
}

static void test_every_path_matches_the_portable_twin(void **state)
{
    (void)state;
    static float pos[3 * MAX_V];
    static uint8_t oc_want[MAX_V], oc_got[MAX_V];
    static nrm_rvert_ wv_want[MAX_V], wv_got[MAX_V];
    uint64_t r = 29;
    size_t inside = 0, outside = 0, undrawable = 0, paths = 0;
    for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        paths++;
        nrm_vertex_fn_ f = nrm_vertex_kernel_((nrm_simd)p);
        /* AVX2 and AVX-512 take the AVX2 kernel, not the twin (whether that file was
         * built with its -m flags the kernel does not say: it is a void function) */
        if (p == NRM_SIMD_AVX2 || p == NRM_SIMD_AVX512)
            assert_true(f == nrm_vertices_avx2_);
        for (int k = 0; k < 120; k++) {
            size_t count = k < 40 ? (size_t)k : k < 110 ? 40 + (size_t)(nrm_rand01(&r) * 200) : MAX_V;
            size_t first = k % 4 == 3 && count > 0 ? (size_t)(nrm_rand01(&r) * (double)count) : 0;
            for (size_t i = 0; i < count; i++)
                make_position(pos + 3 * i, (int)(nrm_rand01(&r) * 6) + k, &r);
            nrm_mesh m = {.positions = pos, .vertex_count = count};
            nrm_mat4_identity(m.model);
            if (k % 2) { /* a model matrix: translation, rotation, scale */
                float t[3] = {rand_range(&r, -1, 1), rand_range(&r, -1, 1), rand_range(&r, -1, 1)};
                float q[4] = {rand_range(&r, -1, 1), rand_range(&r, -1, 1), rand_range(&r, -1, 1), 1};
                float n = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                for (int i = 0; i < 4; i++) q[i] /= n;
                float sc[3] = {rand_range(&r, 0.1f, 3), rand_range(&r, 0.1f, 3), rand_range(&r, 0.1f, 3)};
                nrm_mat4_trs(m.model, t, q, sc);
            }
            float vp[16];
            make_camera(vp, k, &r);
            int w = 1 + (int)(nrm_rand01(&r) * NRM_RASTER_MAX_SIZE), h = 1 + (int)(nrm_rand01(&r) * NRM_RASTER_MAX_SIZE);
            memset(wv_want, 0xa5, sizeof wv_want);
            memset(wv_got, 0xa5, sizeof wv_got);
            memset(oc_want, 0xee, sizeof oc_want);
            memset(oc_got, 0xee, sizeof oc_got);
            nrm_vertices_portable_(&m, vp, w, h, first, oc_want, wv_want);
            f(&m, vp, w, h, first, oc_got, wv_got);
            for (size_t i = 0; i < MAX_V; i++) {
                if (oc_got[i] != oc_want[i])
                    fail_msg("%s: vertex %zu of %zu (first %zu): outcode 0x%x, the twin's 0x%x", nrm_simd_name((nrm_simd)p), i,
                             count, first, oc_got[i], oc_want[i]);
                if (memcmp(&wv_got[i], &wv_want[i], sizeof wv_got[i]))
                    fail_msg("%s: vertex %zu of %zu (first %zu, outcode 0x%x): not the twin's window vertex",
                             nrm_simd_name((nrm_simd)p), i, count, first, oc_want[i]);
                if (i >= first && i < count) {
                    inside += oc_want[i] == 0;
                    outside += (oc_want[i] & NRM_OUTCODES_) != 0;
                    undrawable += (oc_want[i] & NRM_NOT_DRAWABLE_) != 0;
                }
            }
        }
    }
    if (paths) { /* every kind of vertex was met */
        assert_true(inside > 1000);
        assert_true(outside > 1000);
        assert_true(undrawable > 100);
    }
    printf("vertex stage: %zu paths, %zu inside, %zu outside, %zu not drawable, all the twin's bits\n", paths, inside,
           outside, undrawable);
}

/* The twin itself: a vertex at the centre of the view lands on the
 * screen's centre, snapped; one behind the eye is not drawable. */
static void test_portable_window_vertex(void **state)
{
    (void)state;
    float pos[6] = {0, 0, 0.5f, 0, 0, 0}, vp[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0};
    nrm_mesh m = {.positions = pos, .vertex_count = 2};
    nrm_mat4_identity(m.model);
    uint8_t oc[2];
    nrm_rvert_ wv[2];
    nrm_vertices_portable_(&m, vp, 64, 32, 0, oc, wv);
    assert_int_equal(oc[0], 0);
    assert_int_equal(wv[0].x, 256 * 32);      /* x = 32 pixels: (32 - 1/2) 256 + 128 */
    assert_int_equal(wv[0].y, 256 * 16);
    assert_true(wv[0].z == 1.0 && wv[0].inv_w == 2.0); /* on the far plane: clip z = w = 1/2 */
    assert_int_equal(oc[1] & NRM_NOT_DRAWABLE_, NRM_NOT_DRAWABLE_); /* w = 0 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_path_matches_the_portable_twin),
        cmocka_unit_test(test_portable_window_vertex),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
