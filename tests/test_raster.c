/* test_raster.c - the rasterizer against independent computation: coverage
 * by a point-in-polygon count in double, shading in closed form, the depth
 * test, near-plane clipping, thread-count invariance, and every method on
 * every scene without a NaN. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <time.h>
#include "nrm/bake.h"
#include "nrm/color.h"
#include "nrm/fixed_raster.h"
#include "nrm/kernel.h"
#include "nrm/mat4.h"
#include "nrm/methods.h"
#include "nrm/raster.h"
#include "raster/raster_internal.h"
#include "raster/raster_planes.h"
#include "scene_fixture.h"

/* A scene of one mesh seen by a camera at the origin looking down -z (90 deg). */
static nrm_scene *scene_of(const float *pos, const float *nrm, size_t nv, const uint32_t *ix, size_t nt,
                           nrm_material mat, nrm_vec3 light_dir)
{
    nrm_scene *s = nrm_scene_create();
    float id[16];
    nrm_mat4_identity(id);
    nrm_scene_add_material(s, &mat);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, nv, ix, nt, id, 0), NRM_OK);
    nrm_light l = {NRM_LIGHT_DIRECTIONAL, {1, 1, 1}, nrm_v3(0, 0, 0), light_dir};
    nrm_scene_add_light(s, &l);
    nrm_mat4_identity(s->camera.view);
    s->camera.yfov = (float)(M_PI / 2);
    s->camera.znear = 0.1f;
    s->camera.zfar = 10.0f;
    s->has_camera = 1;
    return s;
}

static const nrm_raster_options classical = {.kernel = {{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}, .perspective = 1, .threads = 1, .plan = NULL};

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
                nrm_fxr_stats fst = {0, 0, 0, {{0}}};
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

/* A full-screen quad at z = -1 whose normals tilt from -a to +a across x:
 * at every pixel, nlerp's normal and Blinn-Phong have a closed form, which
 * o's frame is held to; under o->unnormalized 1 with nlerp's lerp N as it
 * comes, under 2 with V and H unnormalized too.  The quad's scene is left
 * in *sp and a frame of it in *fbp. */
static void check_tilted_quad(const nrm_raster_options *o, float shininess, nrm_scene **sp, nrm_framebuffer **fbp)
{
    const int W = 40, H = 30;
    const double a = 0.6, aspect = (double)W / H;
    float ax = (float)aspect * 1.2f;
    const float pos[] = {-ax, -1.2f, -1, ax, -1.2f, -1, ax, 1.2f, -1, -ax, 1.2f, -1};
    const float sa = (float)sin(a), ca = (float)cos(a);
    const float nrm[] = {-sa, 0, ca, sa, 0, ca, sa, 0, ca, -sa, 0, ca};
    const uint32_t ix[] = {0, 1, 2, 0, 2, 3};
    nrm_material mat = {{0.05f, 0.04f, 0.03f}, {0.6f, 0.5f, 0.4f}, {0.3f, 0.3f, 0.3f}, shininess, 0};
    nrm_vec3 ld = nrm_normalize_robust(nrm_v3(0.3f, -0.2f, -1.0f));
    nrm_scene *s = scene_of(pos, nrm, 4, ix, 2, mat, ld);
    nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
    assert_int_equal(nrm_render(s, o, fb, NULL), NRM_OK);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double xn = (2.0 * (x + 0.5) / W - 1), yn = 1 - 2.0 * (y + 0.5) / H;
            double px = xn * aspect, py = yn, pz = -1;             /* the eye-space point (z = -1) */
            double u = (px + 1.2 * aspect) / (2.4 * aspect);       /* its place between the quad's sides */
            double nx = -sin(a) + 2 * u * sin(a), nz = cos(a), nl = o->unnormalized ? 1 : sqrt(nx * nx + nz * nz);
            nx /= nl; nz /= nl;
            double vl = o->unnormalized == 2 ? 1 : sqrt(px * px + py * py + 1), V[3] = {-px / vl, -py / vl, -pz / vl};
            double L[3] = {-ld.x, -ld.y, -ld.z}, Hh[3] = {L[0] + V[0], L[1] + V[1], L[2] + V[2]};
            double hl = o->unnormalized == 2 ? 1 : sqrt(Hh[0] * Hh[0] + Hh[1] * Hh[1] + Hh[2] * Hh[2]);
            double nd = nx * L[0] + nz * L[2], nh = (nx * Hh[0] + nz * Hh[2]) / hl;
            for (int k = 0; k < 3; k++) {
                double want = mat.ambient[k] + (nd > 0 ? mat.diffuse[k] * nd + mat.specular[k] * pow(fmax(nh, 0), shininess) : 0);
                double got = nrm_framebuffer_color(fb)[3 * (y * W + x) + k];
                if (!(fabs(got - want) <= 2e-5 * fmax(1, fabs(want))))
                    fail_msg("unnormalized %d, pixel (%d, %d) channel %d: %.7f, closed form %.7f", o->unnormalized, x, y, k,
                             got, want);
            }
        }
    *sp = s;
    *fbp = fb;
}

static void test_full_screen_shading_closed_form(void **state)
{
    (void)state;
    nrm_scene *s;
    nrm_framebuffer *fb;
    check_tilted_quad(&classical, 20, &s, &fb);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}

/* The benchmarks' frames without normalization, in closed form on the same
 * quad (shininess 1, as N.H passes 1 with H unnormalized); other values of
 * unnormalized, or another kernel, are refused. */
static void test_unnormalized_frames_closed_form(void **state)
{
    (void)state;
    nrm_scene *s;
    nrm_framebuffer *fb;
    nrm_raster_options o = classical;
    o.unnormalized = 1;
    check_tilted_quad(&o, 1, &s, &fb);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
    o.unnormalized = 2;
    check_tilted_quad(&o, 1, &s, &fb);
    o.unnormalized = 3;
    assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_E_ARG);
    o.unnormalized = 2;
    o.kernel.method.norm = NRM_RSQRT;
    assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_E_ARG);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}

/* Two overlapping squares: the nearer wins whatever the drawing order. */
static void test_depth(void **state)
{
    (void)state;
    const float pos[] = {-1, -1, -2, 1, -1, -2, 1, 1, -2, -1, 1, -2, -0.5f, -0.5f, -1.5f, 1.5f, -0.5f, -1.5f, 1.5f, 1.5f, -1.5f, -0.5f, 1.5f, -1.5f};
    float nrm[24];
    for (int i = 0; i < 8; i++) { nrm[3 * i] = 0; nrm[3 * i + 1] = 0; nrm[3 * i + 2] = 1; }
    const uint32_t far_first[] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7}, near_first[] = {4, 5, 6, 4, 6, 7, 0, 1, 2, 0, 2, 3};
    const uint32_t *orders[2] = {far_first, near_first};
    for (int o = 0; o < 2; o++) {
        nrm_scene *s = scene_of(pos, nrm, 8, orders[o], 4, (nrm_material){{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, 0}, nrm_v3(0, 0, -1));
        nrm_framebuffer *fb = nrm_framebuffer_create(32, 32);
        assert_int_equal(nrm_render(s, &classical, fb, NULL), NRM_OK);
        /* pixel (20, 12) is in both squares: its depth is the near square's */
        float z = nrm_framebuffer_depth(fb)[12 * 32 + 20];
        /* gluPerspective (n = 0.1, f = 10) at z = -1.5: z_clip = A z + B, w = 1.5 */
        double A = (10.0 + 0.1) / (0.1 - 10.0), B = 2 * 10.0 * 0.1 / (0.1 - 10.0), zn = ((A * -1.5 + B) / 1.5 + 1) * 0.5;
        assert_le(fabs(z - zn), 1e-5, "nearer depth wins");
        nrm_framebuffer_destroy(fb);
        nrm_scene_destroy(s);
    }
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


/* Pass 1's depth-only planes (nrm_planes_make_depth_()) are the full
 * planes' anchor and depth plane bit for bit, with and without perspective,
 * on every triangle sphere-16k and torus set up; that plane gives each
 * vertex its own depth (to rounding); and its finite_normals says whether
 * every vertex's N/w is finite. */
static void test_depth_planes_are_the_planes(void **state)
{
    (void)state;
    const char *scenes[2] = {"data/sphere-16k.gltf", "data/torus.gltf"};
    size_t checked = 0;
    for (int sc = 0; sc < 2; sc++) {
        nrm_scene *s = load_scene(scenes[sc]);
        nrm_framebuffer *fb = nrm_framebuffer_create(160, 120);
        nrm_setup_cursor_ cur;
        nrm_raster_setup_begin_(s, 160, 120, &cur);
        while (!nrm_raster_setup_done_(s, &cur)) {
            nrm_rtri_ *t;
            size_t n;
            assert_int_equal(nrm_raster_setup_(s, fb, &cur, &t, &n), NRM_OK);
            for (size_t i = 0; i < n; i++)
                for (int persp = 0; persp < 2; persp++) {
                    nrm_planes_ full, depth;
                    nrm_planes_make_(&t[i], persp, &full);
                    nrm_planes_make_depth_(&t[i], persp, &depth);
                    assert_memory_equal(&full.x0, &depth.x0, sizeof full.x0);
                    assert_memory_equal(&full.y0, &depth.y0, sizeof full.y0);
                    assert_memory_equal(&full.c0[A_Z], &depth.c0[A_Z], sizeof(double));
                    assert_memory_equal(&full.c1[A_Z], &depth.c1[A_Z], sizeof(double));
                    assert_memory_equal(&full.c2[A_Z], &depth.c2[A_Z], sizeof(double));
                    assert_memory_equal(&full.step[A_Z], &depth.step[A_Z], sizeof(double));
                    for (int k = 0; k < 3; k++) { /* through the vertices, whichever positions it took (a sliver's snapped ones) */
                        double dx = t[i].v[k].fx - depth.x0, dy = t[i].v[k].fy - depth.y0;
                        double z = depth.c0[A_Z] + depth.c1[A_Z] * dx + depth.c2[A_Z] * dy;
                        double scale = fabs(depth.c0[A_Z]) + fabs(depth.c1[A_Z] * dx) + fabs(depth.c2[A_Z] * dy);
                        if (!(fabs(z - t[i].v[k].z) <= 1e-12 * scale))
                            fail_msg("triangle %zu, vertex %d: the depth plane gives %.17g, the vertex %.17g", i, k, z,
                                     t[i].v[k].z);
                    }
                    assert_true(depth.finite_normals);
                    nrm_rtri_ bad = t[i];
                    bad.v[2].n.y = NAN;
                    nrm_planes_make_depth_(&bad, persp, &depth);
                    assert_false(depth.finite_normals);
                    checked++;
                }
        }
        nrm_framebuffer_destroy(fb);
        nrm_scene_destroy(s);
    }
    assert_true(checked > 10000);
}

static void test_thread_count_invariance(void **state)
{
    (void)state;
    nrm_scene *s = load_scene("data/torus.gltf");
    const nrm_span_kind kinds[2] = {NRM_SPAN_NLERP, NRM_SPAN_ANGULAR_STABLE}; /* fused in the kernel, and not */
    const int threads[4] = {1, 2, 3, 4}, W = 203, H = 151;
    const unsigned all = NRM_FB_COLOR_FLOAT | NRM_FB_COLOR_SRGB8 | NRM_FB_NORMALS;
    for (int m = 0; m < 2; m++) {
        nrm_framebuffer *fb[4];
        for (int i = 0; i < 4; i++) {
            nrm_raster_options o = nrm_raster_defaults();
            o.kernel.method.span = kinds[m];
            o.threads = threads[i];
            fb[i] = nrm_framebuffer_create_with(W, H, all);
            assert_int_equal(nrm_render(s, &o, fb[i], NULL), NRM_OK);
        }
        for (int i = 1; i < 4; i++) {
            assert_memory_equal(nrm_framebuffer_color(fb[0]), nrm_framebuffer_color(fb[i]), 3 * W * H * sizeof(float));
            assert_memory_equal(nrm_framebuffer_srgb8(fb[0]), nrm_framebuffer_srgb8(fb[i]), 3 * W * H);
            assert_memory_equal(nrm_framebuffer_normals(fb[0]), nrm_framebuffer_normals(fb[i]), 3 * W * H * sizeof(float));
            assert_memory_equal(nrm_framebuffer_depth(fb[0]), nrm_framebuffer_depth(fb[i]), W * H * sizeof(float));
        }
        /* the 8-bit buffer is the float one encoded by nrm_srgb8() */
        for (int i = 0; i < 3 * W * H; i++)
            assert_int_equal(nrm_framebuffer_srgb8(fb[0])[i], nrm_srgb8(nrm_framebuffer_color(fb[0])[i]));
        for (int i = 0; i < 4; i++) nrm_framebuffer_destroy(fb[i]);
    }
    nrm_scene_destroy(s);
}

/* The pixel pipeline on each SIMD path (nrm_raster_path_) draws the portable
 * twin's frame: the same sRGB bytes, normals and depths for every nlerp
 * normalizer but rsqrt, whose vector forms take each path's own estimate,
 * and for it the same depths and colours within 1 level; its normals
 * differ somewhere, which shows that the path was taken. */
static void test_every_path_draws_the_portable_frame(void **state)
{
    (void)state;
    const char *scenes[] = {"data/torus.gltf", "data/big-triangles.gltf", "data/near-antiparallel.gltf",
                            "data/paper-surface.gltf"};
    const int W = 240, H = 180;
    const unsigned flags = NRM_FB_COLOR_SRGB8 | NRM_FB_NORMALS;
    size_t compared = 0, off_by_one = 0, rsqrt_normals_off = 0;
    for (size_t si = 0; si < sizeof scenes / sizeof scenes[0]; si++) {
        nrm_scene *s = load_scene(scenes[si]);
        for (int n = 0; n < NRM_NORMALIZER_COUNT; n++) {
            nrm_raster_options o = nrm_raster_defaults();
            o.kernel.method = (nrm_method){NRM_SPAN_NLERP, (nrm_normalizer)n};
            o.threads = 2;
            nrm_framebuffer *twin = nrm_framebuffer_create_with(W, H, flags);
            nrm_raster_path_ = NRM_SIMD_PORTABLE;
            assert_int_equal(nrm_render(s, &o, twin, NULL), NRM_OK);
            for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
                if (!nrm_simd_supported((nrm_simd)p))
                    continue;
                nrm_framebuffer *fb = nrm_framebuffer_create_with(W, H, flags);
                nrm_raster_path_ = (nrm_simd)p;
                assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
                assert_memory_equal(nrm_framebuffer_depth(twin), nrm_framebuffer_depth(fb), (size_t)W * H * sizeof(float));
                const uint8_t *a = nrm_framebuffer_srgb8(twin), *b = nrm_framebuffer_srgb8(fb);
                for (size_t i = 0; i < 3 * (size_t)W * H; i++) {
                    int d = abs((int)a[i] - (int)b[i]);
                    if (d > (n == NRM_RSQRT))
                        fail_msg("%s, %s on %s: byte %zu is %d, the portable twin's %d", scenes[si],
                                 nrm_method_name(o.kernel.method), nrm_simd_name((nrm_simd)p), i, b[i], a[i]);
                    off_by_one += d != 0;
                }
                const float *na = nrm_framebuffer_normals(twin), *nb = nrm_framebuffer_normals(fb);
                if (n != NRM_RSQRT)
                    assert_memory_equal(na, nb, 3 * (size_t)W * H * sizeof(float));
                else
                    for (size_t i = 0; i < 3 * (size_t)W * H; i++)
                        rsqrt_normals_off += memcmp(&na[i], &nb[i], sizeof(float)) != 0;
                compared++;
                nrm_framebuffer_destroy(fb);
            }
            nrm_framebuffer_destroy(twin);
        }
        nrm_scene_destroy(s);
    }
    nrm_raster_path_ = NRM_SIMD_COUNT;
    print_message("%zu frames against the portable twin's, %zu bytes 1 level off and %zu normal components "
                  "otherwise (rsqrt)\n", compared, off_by_one, rsqrt_normals_off);
    assert_true(compared >= 4 * NRM_NORMALIZER_COUNT);
    assert_true(rsqrt_normals_off > 0 || !nrm_simd_supported(NRM_SIMD_SSE2));
}

/* A framebuffer keeps its render threads between renders (crew.h): one
 * framebuffer drawn at 3, 1, 12, 2, 5, 2 and 4 threads in turn, its crew
 * growing and its workers sitting out a render, gives the one-thread image
 * each time, whether each thread sets up the frame (up to
 * NRM_RASTER_SETUP_COPIES_ threads, within nrm_setup_copies_bytes_) or one
 * does, in one chunk or in chunks of 7, and whether its workers still look
 * for the next render (crew.c's SPIN_NS) or sleep, 1 ms after the last. */
static void test_kept_threads_any_count(void **state)
{
    (void)state;
    nrm_scene *s = load_scene("data/torus.gltf");
    const int threads[7] = {3, 1, 12, 2, 5, 2, 4}, W = 120, H = 397;
    assert_true(12 > NRM_RASTER_SETUP_COPIES_ && 12 <= (H + NRM_STRIP_ROWS_ - 1) / NRM_STRIP_ROWS_); /* 12 bands, one setup */
    nrm_raster_options o = nrm_raster_defaults();
    nrm_framebuffer *one = nrm_framebuffer_create_with(W, H, NRM_FB_COLOR_SRGB8),
                    *fb = nrm_framebuffer_create_with(W, H, NRM_FB_COLOR_SRGB8);
    assert_int_equal(nrm_render(s, &o, one, NULL), NRM_OK);
    for (int i = 0; i < 14; i++) {
        nrm_setup_chunk_ = i < 7 ? NRM_SETUP_CHUNK_ : 7;
        o.threads = threads[i % 7];
        o.clear = 1;
        if (i % 2)
            thrd_sleep(&(struct timespec){.tv_nsec = 1000000}, NULL);
        nrm_render_stats st;
        assert_int_equal(nrm_render(s, &o, fb, &st), NRM_OK);
        assert_true(st.pixels_shaded > 1000);
        assert_memory_equal(nrm_framebuffer_srgb8(one), nrm_framebuffer_srgb8(fb), 3 * W * H);
        assert_memory_equal(nrm_framebuffer_depth(one), nrm_framebuffer_depth(fb), W * H * sizeof(float));
    }
    nrm_setup_chunk_ = NRM_SETUP_CHUNK_;
    /* past the copies' memory budget, two threads share one setup */
    nrm_setup_copies_bytes_ = 0;
    nrm_framebuffer *shared = nrm_framebuffer_create_with(W, H, NRM_FB_COLOR_SRGB8);
    o.threads = 2;
    assert_int_equal(nrm_render(s, &o, shared, NULL), NRM_OK);
    nrm_setup_copies_bytes_ = NRM_SETUP_COPIES_BYTES_;
    assert_memory_equal(nrm_framebuffer_srgb8(one), nrm_framebuffer_srgb8(shared), 3 * W * H);
    assert_true(shared->setup_scratch[0][NRM_SCR_TRIS_].cap == 0 && shared->scratch[NRM_SCR_TRIS_].cap > 0);
    assert_true(fb->setup_scratch[0][NRM_SCR_TRIS_].cap > 0);
    nrm_framebuffer_destroy(shared);
    nrm_framebuffer_destroy(one);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}

/* The setup runs in chunks (raster_internal.h): the images do not depend on
 * the chunk size (sphere-16k's 15.9k triangles in one chunk, or in chunks of
 * 1000 and 7), and the triangles' scratch is the chunk's, not the scene's. */
static void test_chunks_change_nothing(void **state)
{
    (void)state;
    nrm_scene *s = load_scene("data/sphere-16k.gltf");
    const size_t chunks[3] = {NRM_SETUP_CHUNK_, 1000, 7};
    const int W = 160, H = 120;
    nrm_framebuffer *fb[3];
    size_t drawn[3];
    for (int i = 0; i < 3; i++) {
        nrm_setup_chunk_ = chunks[i];
        nrm_raster_options o = nrm_raster_defaults();
        o.threads = 2;
        fb[i] = nrm_framebuffer_create(W, H);
        nrm_render_stats st;
        assert_int_equal(nrm_render(s, &o, fb[i], &st), NRM_OK);
        drawn[i] = st.triangles_drawn;
        assert_true(drawn[i] > 1000 && drawn[i] == drawn[0]);
        assert_true(fb[i]->scratch[NRM_SCR_TRIS_].cap <= (chunks[i] + NRM_CLIP_MAXV_) * sizeof(nrm_rtri_));
    }
    nrm_setup_chunk_ = NRM_SETUP_CHUNK_;
    for (int i = 1; i < 3; i++) {
        assert_memory_equal(nrm_framebuffer_color(fb[0]), nrm_framebuffer_color(fb[i]), 3 * W * H * sizeof(float));
        assert_memory_equal(nrm_framebuffer_normals(fb[0]), nrm_framebuffer_normals(fb[i]), 3 * W * H * sizeof(float));
        assert_memory_equal(nrm_framebuffer_depth(fb[0]), nrm_framebuffer_depth(fb[i]), W * H * sizeof(float));
    }
    for (int i = 0; i < 3; i++) nrm_framebuffer_destroy(fb[i]);
    nrm_scene_destroy(s);
}

/* The bands' clear (o.clear) leaves what a clear before the frame does: on a
 * frame drawn over with another scene, at 1 and 2 threads, in chunks of 7
 * triangles (only the first chunk's bands clear), in 8-bit and float
 * buffers, and where nothing is drawn at all. */
static void test_band_clear_is_a_clear(void **state)
{
    (void)state;
    nrm_scene *s = load_scene("data/sphere-16k.gltf"), *other = load_scene("data/torus.gltf");
    const int W = 160, H = 120;
    const unsigned flags[2] = {NRM_FB_COLOR_SRGB8, NRM_FB_COLOR_FLOAT | NRM_FB_NORMALS};
    for (int f = 0; f < 2; f++)
        for (int threads = 1; threads <= 2; threads++)
            for (int chunked = 0; chunked < 2; chunked++) {
                nrm_setup_chunk_ = chunked ? 7 : NRM_SETUP_CHUNK_;
                nrm_raster_options o = nrm_raster_defaults();
                o.threads = threads;
                nrm_framebuffer *a = nrm_framebuffer_create_with(W, H, flags[f]), *b = nrm_framebuffer_create_with(W, H, flags[f]);
                assert_int_equal(nrm_render(other, &o, a, NULL), NRM_OK); /* something to clear */
                assert_int_equal(nrm_render(other, &o, b, NULL), NRM_OK);
                nrm_framebuffer_clear(a);
                assert_int_equal(nrm_render(s, &o, a, NULL), NRM_OK);
                o.clear = 1;
                assert_int_equal(nrm_render(s, &o, b, NULL), NRM_OK);
                size_t n = (size_t)W * H;
                assert_memory_equal(nrm_framebuffer_depth(a), nrm_framebuffer_depth(b), n * sizeof(float));
                if (f == 0)
                    assert_memory_equal(nrm_framebuffer_srgb8(a), nrm_framebuffer_srgb8(b), 3 * n);
                else
                    assert_memory_equal(nrm_framebuffer_color(a), nrm_framebuffer_color(b), 3 * n * sizeof(float));
                nrm_framebuffer_destroy(a);
                nrm_framebuffer_destroy(b);
            }
    nrm_setup_chunk_ = NRM_SETUP_CHUNK_;
    /* nothing drawn: a scene whose camera looks away still clears */
    nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
    nrm_raster_options o = nrm_raster_defaults();
    assert_int_equal(nrm_render(other, &o, fb, NULL), NRM_OK);
    for (int k = 0; k < 16; k++) s->camera.view[k] = k % 5 == 0 ? 1.0f : 0.0f;
    s->camera.view[14] = 1000.0f; /* the sphere far behind the eye */
    o.clear = 1;
    assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
    for (size_t i = 0; i < (size_t)W * H; i++)
        assert_true(nrm_framebuffer_depth(fb)[i] == 1.0f && nrm_framebuffer_color(fb)[3 * i] == 0.0f);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(other);
    nrm_scene_destroy(s);
}

/* Deferred shading (raster_internal.h) changes no pixel: batches of one
 * span (every pixel that passes is shaded, as forward shading does), of 7
 * (with ids starting again every 50 spans) and of the most give the same
 * images, with the fused kernel, a span-stage nlerp and a slerp-type
 * method; the default shades each covered pixel once, far fewer than pass. */
static void test_deferral_changes_nothing(void **state)
{
    (void)state;
    nrm_scene *s = load_scene("data/sphere-16k.gltf");
    s->materials[0].single_sided = 0; /* both faces: the far side, drawn first for half the sphere, to overdraw */
    const size_t limits[3] = {1, 7, NRM_DEFER_SPANS_};
    const char *methods[3] = {"classical", "newton", "quadratic"};
    const int W = 160, H = 120;
    for (int m = 0; m < 3; m++) {
        nrm_framebuffer *fb[3];
        nrm_render_stats st[3];
        for (int i = 0; i < 3; i++) {
            nrm_defer_spans_ = limits[i];
            nrm_defer_ids_ = i == 1 ? 50 : UINT32_MAX;
            nrm_raster_options o = nrm_raster_defaults();
            assert_int_equal(nrm_method_parse(methods[m], &o.kernel.method), NRM_OK);
            o.threads = 2;
            fb[i] = nrm_framebuffer_create(W, H);
            assert_int_equal(nrm_render(s, &o, fb[i], &st[i]), NRM_OK);
        }
        nrm_defer_spans_ = NRM_DEFER_SPANS_;
        nrm_defer_ids_ = UINT32_MAX;
        size_t covered = 0;
        for (int p = 0; p < W * H; p++)
            covered += nrm_framebuffer_depth(fb[0])[p] < 1.0f;
        assert_int_equal(st[0].pixels_shaded, st[0].pixels_passed);
        assert_int_equal(st[2].pixels_shaded, covered);
        assert_true(st[2].pixels_passed > covered * 3 / 2); /* the far side drawn first: overdraw to save */
        for (int i = 1; i < 3; i++) {
            assert_int_equal(st[i].pixels_passed, st[0].pixels_passed);
            assert_memory_equal(nrm_framebuffer_color(fb[0]), nrm_framebuffer_color(fb[i]), 3 * W * H * sizeof(float));
            assert_memory_equal(nrm_framebuffer_normals(fb[0]), nrm_framebuffer_normals(fb[i]), 3 * W * H * sizeof(float));
            assert_memory_equal(nrm_framebuffer_depth(fb[0]), nrm_framebuffer_depth(fb[i]), W * H * sizeof(float));
        }
        for (int i = 0; i < 3; i++) nrm_framebuffer_destroy(fb[i]);
    }
    nrm_scene_destroy(s);
}

/* Every span the pixel loop shaded (the probe's records), for the pixels only one span covers. */
typedef struct span_rec { int row, x0; size_t M; nrm_kernel k; nrm_vec3 a, b; } span_rec;
typedef struct span_log { span_rec *r; size_t n, cap; } span_log;

static void record_span(void *ctx, int row, int x0, size_t M, nrm_kernel k, nrm_vec3 ea, nrm_vec3 eb)
{
    span_log *l = ctx;
    if (l->n == l->cap) {
        l->cap = l->cap ? 2 * l->cap : 1024;
        l->r = realloc(l->r, l->cap * sizeof *l->r);
        assert_non_null(l->r);
    }
    l->r[l->n++] = (span_rec){row, x0, M, k, ea, eb};
}

/* The pixel loop's normals are nrm_span_any()'s for the same span, bit for
 * bit, in every method and format, fused or not: checked on every pixel that
 * one span alone covers.  Returns how many pixels were checked. */
static size_t check_span_normals(const nrm_scene *s, nrm_kernel k, int W, int H)
{
    span_log log = {0};
    nrm_raster_options o = nrm_raster_defaults();
    o.kernel = k;
    o.probe = record_span;
    o.probe_ctx = &log;
    nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
    assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
    unsigned char *cover = calloc((size_t)W * H, 1);
    float *buf = malloc(3 * (size_t)W * sizeof *buf);
    int32_t *raw = malloc(3 * (size_t)W * sizeof *raw);
    for (size_t i = 0; i < log.n; i++)
        for (size_t j = 0; j < log.r[i].M; j++) {
            unsigned char *c = &cover[(size_t)log.r[i].row * W + log.r[i].x0 + j];
            *c = *c < 2 ? *c + 1 : 2;
        }
    const float *n = nrm_framebuffer_normals(fb);
    size_t checked = 0;
    for (size_t i = 0; i < log.n; i++) {
        const span_rec *r = &log.r[i];
        assert_int_equal(nrm_span_any(r->k, r->a, r->b, r->M, buf, buf + r->M, buf + 2 * r->M, raw), NRM_OK);
        for (size_t j = 0; j < r->M; j++) {
            size_t px = (size_t)r->row * W + r->x0 + j;
            const float *got = n + 3 * px, want[3] = {buf[j], buf[r->M + j], buf[2 * r->M + j]};
            if (cover[px] != 1 || (got[0] == 0 && got[1] == 0 && got[2] == 0))
                continue; /* overdrawn, or behind the far plane */
            if (memcmp(got, want, sizeof want) != 0)
                fail_msg("%s/%s: row %d pixel %d: pixel loop (%.9g %.9g %.9g), nrm_span_any (%.9g %.9g %.9g)",
                         nrm_method_name(r->k.method), nrm_format_name(r->k.format), r->row, r->x0 + (int)j, got[0],
                         got[1], got[2], want[0], want[1], want[2]);
            checked++;
        }
    }
    free(cover); free(buf); free(raw); free(log.r);
    nrm_framebuffer_destroy(fb);
    return checked;
}

static void test_pixel_loop_normals_are_nrm_span(void **state)
{
    (void)state;
    const char *scenes[] = {"data/torus.gltf", "data/sphere-coarse.gltf", "data/paper-surface.gltf", "data/cube-hard.gltf",
                            "data/near-antiparallel.gltf"};
    const char *methods[] = {"classical", "classical-3div", "rsqrt", "newton", "taylor", "fastinv", "fastinv-wm",
                             "robust", "quadratic", "angular-stable", "dichotomy-cheb2"};
    size_t checked = 0;
    for (size_t si = 0; si < sizeof scenes / sizeof scenes[0]; si++) {
        nrm_scene *s = load_scene(scenes[si]);
        for (size_t mi = 0; mi < sizeof methods / sizeof methods[0]; mi++)
            for (int f = 0; f < NRM_FORMAT_COUNT; f++) {
                nrm_kernel k = {{NRM_SPAN_NLERP, NRM_CLASSICAL}, (nrm_format)f};
                assert_int_equal(nrm_method_parse(methods[mi], &k.method), NRM_OK);
                if (nrm_format_supports(k.format, k.method))
                    checked += check_span_normals(s, k, 160, 120);
            }
        nrm_scene_destroy(s);
    }
    /* spans past NRM_FUSE_MAX_PX_, which classical and rsqrt take to the span stage, and rsqrt's fused blocks */
    nrm_scene *s = load_scene("data/big-triangles.gltf");
    for (int m = 0; m < 2; m++) {
        nrm_kernel k = {{NRM_SPAN_NLERP, m ? NRM_RSQRT : NRM_CLASSICAL}, NRM_FORMAT_F32};
        checked += check_span_normals(s, k, 400, 300);
    }
    nrm_scene_destroy(s);
    print_message("%zu pixels checked\n", checked);
    assert_true(checked > 100000);
}

static void test_every_method_every_scene(void **state)
{
    (void)state;
    DIR *d = opendir("data");
    assert_non_null(d);
    int scenes = 0;
    char path[300];
    while (next_data_scene(d, path)) {
        nrm_scene *s = load_scene(path);
        scenes++;
        for (int f = 0; f < NRM_FORMAT_COUNT; f++)
            for (size_t mi = 0; mi < nrm_method_count(); mi++) {
                nrm_raster_options o = {.kernel = {nrm_method_at(mi)->method, (nrm_format)f}, .perspective = 1, .threads = 2, .plan = NULL};
                if (!nrm_format_supports(o.kernel.format, o.kernel.method))
                    continue;
                nrm_framebuffer *fb = nrm_framebuffer_create(96, 72);
                nrm_render_stats st;
                assert_int_equal(nrm_render(s, &o, fb, &st), NRM_OK);
                const float *nb = nrm_framebuffer_normals(fb);
                for (int i = 0; i < 3 * 96 * 72; i++)
                    if (!isfinite(nb[i]))
                        fail_msg("%s with %s in %s: a non-finite normal", path, nrm_method_at(mi)->name, nrm_format_name(o.kernel.format));
                if (st.pixels_shaded == 0)
                    fail_msg("%s: nothing drawn", path);
                nrm_framebuffer_destroy(fb);
            }
        nrm_scene_destroy(s);
    }
    closedir(d);
    assert_true(scenes >= 11);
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
        cmocka_unit_test(test_full_screen_shading_closed_form),
        cmocka_unit_test(test_unnormalized_frames_closed_form),
        cmocka_unit_test(test_depth),
        cmocka_unit_test(test_near_plane_clipping),
        cmocka_unit_test(test_thread_count_invariance),
        cmocka_unit_test(test_depth_planes_are_the_planes),
        cmocka_unit_test(test_kept_threads_any_count),
        cmocka_unit_test(test_every_path_draws_the_portable_frame),
        cmocka_unit_test(test_chunks_change_nothing),
        cmocka_unit_test(test_back_faces),
        cmocka_unit_test(test_band_clear_is_a_clear),
        cmocka_unit_test(test_deferral_changes_nothing),
        cmocka_unit_test(test_pixel_loop_normals_are_nrm_span),
        cmocka_unit_test(test_every_method_every_scene),
        cmocka_unit_test(test_sizes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
