/* test_edges.c - coverage against an independent count: pixel centres inside
 * the projected polygon in double, the tie rules, back faces, near-plane
 * clipping and the framebuffer's size limits. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <time.h>
#include "nrm/bake.h"
#include "nrm/color.h"
#include "nrm/fixed_raster.h"
#include "nrm/kernel.h"
#include "nrm/methods.h"
#include "raster/raster_internal.h"
#include "raster/3_pass1/planes.h"
#include "raster_fixture.h"

/* The oracle: pixel centres strictly inside the eye-space polygon (z < 0)
 * projected with the same camera, by the sign of every edge, in double. */
static int inside(double (*q)[2], int n, double x, double y)
{
    int pos = 0, neg = 0;
    for (int i = 0; i < n; i++) {
        const double *a = q[i], *b = q[(i + 1) % n];
        double e = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
        pos |= e > 0;
        neg |= e < 0;
    }
    return !(pos && neg);
}

static void project(const float *p, int W, int H, double out[2])
{
    double xn = p[0] / (-p[2]) / ((double)W / H), yn = p[1] / (-p[2]);
    out[0] = (xn + 1) * 0.5 * W;
    out[1] = (1 - yn) * 0.5 * H;
}

static void test_triangle_coverage(void **state)
{
    (void)state;
    const int W = 64, H = 48;
    const float pos[] = {-0.93f, 0.71f, -1.3f, 0.87f, 0.33f, -1.1f, -0.21f, -0.77f, -0.9f};
    const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    const uint32_t ix[] = {0, 1, 2};
    nrm_scene *s = scene_of(pos, nrm, 3, ix, 1, (nrm_material){{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, 0}, nrm_v3(0, 0, -1));
    nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
    nrm_render_stats st;
    assert_int_equal(nrm_render(s, &classical, fb, &st), NRM_OK);
    double q[3][2];
    for (int i = 0; i < 3; i++) project(pos + 3 * i, W, H, q[i]);
    size_t expected = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int want = inside(q, 3, x + 0.5, y + 0.5), got = nrm_framebuffer_depth(fb)[y * W + x] < 1.0f;
            if (want != got)
                fail_msg("pixel (%d, %d): covered %d, expected %d", x, y, got, want);
            expected += (size_t)want;
        }
    assert_int_equal(st.pixels_shaded, expected);
    assert_int_equal(st.triangles_drawn, 1);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}

/* A single-sided material draws a triangle counter-clockwise on screen
 * (glTF's front) and not its reverse, unless the model mirrors, which swaps
 * the two; a double-sided one draws both.  The integer pipeline, from the
 * bake, the same. */
static void test_back_faces(void **state)
{
    (void)state;
    const int W = 64, H = 48;
    const float pos[] = {-0.5f, -0.5f, -1.5f, 0.5f, -0.5f, -1.5f, 0.0f, 0.5f, -1.5f}; /* counter-clockwise seen from the eye */
    const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    const uint32_t ccw[] = {0, 1, 2}, cw[] = {0, 2, 1};
    for (int single = 0; single < 2; single++)
        for (int mirror = 0; mirror < 2; mirror++)
            for (int order = 0; order < 2; order++) {
                nrm_material mat = {{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, single};
                nrm_scene *s = scene_of(pos, nrm, 3, order ? cw : ccw, 1, mat, nrm_v3(0, 0, -1));
                if (mirror) { /* x -> -x: the same triangle on screen, its winding reversed */
                    s->meshes[0].model[0] = -1.0f;
                    for (int k = 0; k < 3; k++) s->meshes[0].positions[3 * k] *= -1.0f;
                }
                int front = (order == 0) != mirror, want = !single || front;
                nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
                nrm_render_stats st;
                assert_int_equal(nrm_render(s, &classical, fb, &st), NRM_OK);
                if ((int)st.triangles_drawn != want)
                    fail_msg("single-sided %d, mirrored %d, %s: %zu drawn, expected %d", single, mirror, order ? "cw" : "ccw",
                             st.triangles_drawn, want);
                nrm_baked *b;
                assert_int_equal(nrm_bake(s, W, H, &b), NRM_OK);
                nrm_fxr_screen_vertex sv[3];
                assert_int_equal(nrm_fxr_transform(&b->scene, sv), NRM_OK);
                uint16_t color[64 * 48], depth[64 * 48];
                int32_t x[64], y[64], z[64];
                nrm_fxr_strip buf = {color, depth, x, y, z, NULL, NULL};
                nrm_fxr_stats fst = {0, 0, 0, {{0}}, {{0}}, 0};
                nrm_fxr_kernel k = {NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_CLASSICAL};
                assert_int_equal(nrm_fxr_draw_strip(&b->scene, sv, k, NULL, 0, H, &buf, &fst), NRM_OK);
                if ((fst.pixels > 0) != want)
                    fail_msg("integer pipeline: single-sided %d, mirrored %d, %s: %u pixels", single, mirror,
                             order ? "cw" : "ccw", (unsigned)fst.pixels);
                nrm_baked_destroy(b);
                nrm_framebuffer_destroy(fb);
                nrm_scene_destroy(s);
            }
}

/* Exact ties: the tie rule.  Two triangles sharing the diagonal of a
 * square cover every pixel of it exactly once. */
static void test_top_left_rule_shared_edge(void **state)
{
    (void)state;
    const int W = 8, H = 8; /* at z = -1 with 90 deg, window = 4x + 4, 4 - 4y */
    const float pos[] = {-1, 1, -1, 1, 1, -1, 1, -1, -1, -1, -1, -1};
    const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const uint32_t one[] = {0, 1, 3}, both[] = {0, 1, 3, 1, 2, 3};
    nrm_scene *s = scene_of(pos, nrm, 4, one, 1, (nrm_material){{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, 0}, nrm_v3(0, 0, -1));
    nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
    nrm_render_stats st;
    assert_int_equal(nrm_render(s, &classical, fb, &st), NRM_OK);
    /* centres with x + y + 1 < 8 are strictly inside; on the diagonal (a right edge) they are out */
    assert_int_equal(st.pixels_shaded, 28);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
    s = scene_of(pos, nrm, 4, both, 2, (nrm_material){{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, 0}, nrm_v3(0, 0, -1));
    fb = nrm_framebuffer_create(W, H);
    assert_int_equal(nrm_render(s, &classical, fb, &st), NRM_OK);
    assert_int_equal(st.pixels_shaded, 64); /* no gap, no pixel twice */
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}

/* Horizontal edges through pixel centres, llvmpipe's rule for a GL
 * framebuffer (rows bottom-up there): a quad from window y 2.5 to 5.5 covers
 * rows 3, 4 and 5 (the centre row on its bottom edge, not the one on its
 * top), every column. */
static void test_horizontal_edge_rule(void **state)
{
    (void)state;
    const int W = 8, H = 8; /* at z = -1 with 90 deg, window = 4x + 4, 4 - 4y */
    const float pos[] = {-1, 0.375f, -1, 1, 0.375f, -1, 1, -0.375f, -1, -1, -0.375f, -1};
    const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const uint32_t quad[] = {0, 1, 2, 0, 2, 3};
    nrm_scene *s = scene_of(pos, nrm, 4, quad, 2, (nrm_material){{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, 0}, nrm_v3(0, 0, -1));
    nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
    nrm_render_stats st;
    assert_int_equal(nrm_render(s, &classical, fb, &st), NRM_OK);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            if ((nrm_framebuffer_depth(fb)[y * W + x] < 1.0f) != (y >= 3 && y <= 5))
                fail_msg("pixel (%d, %d) %s", x, y, y >= 3 && y <= 5 ? "not covered" : "covered");
    assert_int_equal(st.pixels_shaded, 24);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}

/* A floor triangle reaching behind the camera: clipped at the near plane, its
 * visible part is exactly the clipped polygon's coverage. */
static void test_near_plane_clipping(void **state)
{
    (void)state;
    const int W = 48, H = 36;
    const float pos[] = {-3.1f, -1.0f, -6.3f, 2.7f, -1.0f, -5.9f, 0.13f, -1.0f, 2.2f};
    const float nrm[] = {0, 1, 0, 0, 1, 0, 0, 1, 0};
    const uint32_t ix[] = {0, 1, 2};
    nrm_scene *s = scene_of(pos, nrm, 3, ix, 1, (nrm_material){{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, 0}, nrm_v3(0, -1, 0));
    nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
    nrm_render_stats st;
    assert_int_equal(nrm_render(s, &classical, fb, &st), NRM_OK);
    /* the oracle clips at z = -znear by hand: two edges cross it */
    double q[4][2];
    float c1[3], c2[3];
    const float *A = pos, *B = pos + 3, *C = pos + 6;
    double t1 = (-0.1 - A[2]) / (C[2] - A[2]), t2 = (-0.1 - B[2]) / (C[2] - B[2]);
    for (int k = 0; k < 3; k++) { c1[k] = (float)(A[k] + t1 * (C[k] - A[k])); c2[k] = (float)(B[k] + t2 * (C[k] - B[k])); }
    project(A, W, H, q[0]);
    project(B, W, H, q[1]);
    project(c2, W, H, q[2]);
    project(c1, W, H, q[3]);
    size_t want = 0, diff = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int in = inside(q, 4, x + 0.5, y + 0.5);
            want += (size_t)in;
            diff += (size_t)(in != (nrm_framebuffer_depth(fb)[y * W + x] < 1.0f));
        }
    print_message("clipped floor: %zu pixels, %zu differ from the oracle\n", want, diff);
    assert_true(want > 300); /* a quarter of the image, at least */
    assert_int_equal(diff, 0);
    assert_int_equal(st.pixels_shaded, want);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}


static void test_sizes(void **state)
{
    (void)state;
    assert_null(nrm_framebuffer_create(0, 10));
    assert_null(nrm_framebuffer_create(NRM_RASTER_MAX_SIZE + 1, 10));
    nrm_framebuffer *fb = nrm_framebuffer_create(NRM_RASTER_MAX_SIZE, 1);
    assert_non_null(fb);
    nrm_framebuffer_destroy(fb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_triangle_coverage),
        cmocka_unit_test(test_top_left_rule_shared_edge),
        cmocka_unit_test(test_horizontal_edge_rule),
        cmocka_unit_test(test_back_faces),
        cmocka_unit_test(test_near_plane_clipping),
        cmocka_unit_test(test_sizes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
