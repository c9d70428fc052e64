/* test_fxraster.c - the integer pipeline (nrm/fixed_raster.h) and the
 * bake (nrm/bake.h): its tables against double, its images against the
 * float rasterizer on every scene in data/, strips that change nothing,
 * and bad input.  The firmware's images equal these bytes: tests/
 * test_target.sh runs it under qemu beside its host twin. */
#include <math.h>
#include <stdlib.h>
#include "fixed/fixed_frame.h"
#include "fxraster/edges.h"
#include "fxraster/fxraster_span.h"
#include "fxraster/srgb565.h"
#include "nrm/bake.h"
#include "nrm/color.h"
#include "nrm/raster.h"
#include "scene_fixture.h"
#include "nrm/methods.h"

#define W 160
#define H 128

static double lin(double s) { return s <= 0.04045 ? s / 12.92 : pow((s + 0.055) / 1.055, 2.4); }

static void test_srgb565_thresholds(void **state)
{
    (void)state;
    for (int k = 1; k <= 31; k++)
        assert_int_equal(nrm_fxr_srgb5_[k - 1], (int)ceil(65536 * lin((k - 0.5) / 31)));
    for (int k = 1; k <= 63; k++)
        assert_int_equal(nrm_fxr_srgb6_[k - 1], (int)ceil(65536 * lin((k - 0.5) / 63)));
    for (unsigned j = 0; j < 1024; j++) { /* from a cell's level at 64 j and its threshold less 1 (65535: none) */
        unsigned c = 64 * j, l5 = 0, l6 = 0, u5 = 65535, u6 = 65535;
        while (l5 < 31 && c >= nrm_fxr_srgb5_[l5]) l5++;
        while (l6 < 63 && c >= nrm_fxr_srgb6_[l6]) l6++;
        for (int k = 0; k < 31; k++)
            if (nrm_fxr_srgb5_[k] > c && nrm_fxr_srgb5_[k] < c + 64) u5 = nrm_fxr_srgb5_[k] - 1u;
        for (int k = 0; k < 63; k++)
            if (nrm_fxr_srgb6_[k] > c && nrm_fxr_srgb6_[k] < c + 64) u6 = nrm_fxr_srgb6_[k] - 1u;
        assert_int_equal(nrm_fxr_srgb5_cell_[j], 65536 * (l5 + 1) - u5 - 1);
        assert_int_equal(nrm_fxr_srgb6_cell_[j], 65536 * (l6 + 1) - u6 - 1);
    }
    for (unsigned c = 0, l5 = 0, l6 = 0; c < 65536; c++) { /* every value: one threshold a cell at most */
        while (l5 < 31 && c >= nrm_fxr_srgb5_[l5]) l5++;
        while (l6 < 63 && c >= nrm_fxr_srgb6_[l6]) l6++;
        assert_int_equal(nrm_fxr_srgb_level_(nrm_fxr_srgb5_cell_, c), l5);
        assert_int_equal(nrm_fxr_srgb_level_(nrm_fxr_srgb6_cell_, c), l6);
    }
}

static nrm_baked *bake(const char *path)
{
    nrm_scene *s = load_scene(path);
    nrm_baked *b;
    assert_int_equal(nrm_bake(s, W, H, &b), NRM_OK);
    nrm_scene_destroy(s);
    return b;
}

/* The pow tables' worst error as the shader reads them: h^2/8 max|f''| + 2^-16. */
static void test_pow_table_bound(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/sphere-coarse.gltf");
    double s = b->shininess[0], bound = s * (s - 1) / (8.0 * NRM_FXR_POW_N * NRM_FXR_POW_N) + 2.0 / 65536;
    double e = nrm_baked_pow_error(b, 0);
    assert_true(e <= bound);
    assert_true(e > 0);
    nrm_baked_destroy(b);
}

/* Against the float rasterizer (classical, f32), the scene at path drawn
 * w x h, in RGB565 levels (the float's 8 bits rounded to 5 and 6).  Where
 * both cover a pixel, more than 1 level apart on at most 0.5% of them
 * (z-fights and crease pixels, where the two pick different faces, make the
 * few large ones); coverage differs on at most 1% (edges: 1/16 pixel
 * snapping here, 1/256 there).  The one exception is stated in
 * nrm/fixed_raster.h: V and H come from each span's middle pixel, and
 * big-triangles (one quad at 90 degrees of view filling the frame) moves its
 * highlights by up to 12 levels on 14% of its pixels at 160 x 128; it is
 * held to wide_worst levels and 15%.  0 where the scene is too big for
 * 16-bit indices (stated, not drawn); else its spans. */
static uint32_t against_float(const char *path, int w, int h, int wide_worst)
{
    nrm_scene *s = load_scene(path);
    nrm_baked *b;
    nrm_status st = nrm_bake(s, w, h, &b);
    if (st == NRM_E_RANGE) {
        nrm_scene_destroy(s);
        return 0;
    }
    assert_int_equal(st, NRM_OK);
    nrm_framebuffer *fb = nrm_framebuffer_create_with(w, h, NRM_FB_COLOR_SRGB8);
    nrm_raster_options o = nrm_raster_defaults();
    assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
    fixed_frame f;
    assert_int_equal(fixed_frame_draw(b, (nrm_fxr_kernel){NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_CLASSICAL}, NULL, 0, &f), NRM_OK);
    const uint8_t *ref = nrm_framebuffer_srgb8(fb);
    size_t both = 0, over1 = 0, differ = 0;
    int worst = 0;
    for (size_t i = 0; i < (size_t)w * h; i++) {
        unsigned v = f.rgb565[i], got[3] = {v >> 11, (v >> 5) & 63, v & 31}, n[3] = {31, 63, 31};
        int a = ref[3 * i] | ref[3 * i + 1] | ref[3 * i + 2], bgot = v != NRM_FXR_BACKGROUND;
        if (a && bgot) {
            int m = 0;
            for (int k = 0; k < 3; k++) {
                int want = (int)((ref[3 * i + k] * n[k] + 127) / 255);
                m = abs(want - (int)got[k]) > m ? abs(want - (int)got[k]) : m;
            }
            both++;
            over1 += m > 1;
            worst = m > worst ? m : worst;
        } else {
            differ += (a != 0) != bgot;
        }
    }
    int wide = strstr(path, "big-triangles") != NULL;
    if ((wide && (worst > wide_worst || over1 * 100 > 15 * both)) || (!wide && over1 * 200 > both) || differ * 100 > both + 100)
        fail_msg("%s at %dx%d: worst %d levels, %zu of %zu pixels over 1, coverage differs on %zu", path, w, h, worst,
                 over1, both, differ);
    uint32_t spans = f.stats.spans;
    fixed_frame_free(&f);
    nrm_framebuffer_destroy(fb);
    nrm_baked_destroy(b);
    nrm_scene_destroy(s);
    return spans;
}

/* Every scene in data/ at W x H. */
static void test_against_float(void **state)
{
    (void)state;
    DIR *d = opendir("data");
    assert_non_null(d);
    char path[300];
    while (next_data_scene(d, path))
        against_float(path, W, H, 16);
    closedir(d);
}

/* Rows longer than NRM_FXR_SPAN_MAX are drawn as pieces (each within the
 * depth DDA's exact range) and still hold to the float rasterizer, in the
 * widest frame: mixed-curvature's floor to the bounds of every scene;
 * big-triangles, whose two triangles' rows are a span or two of up to 512
 * pixels each, to 15% and 24 levels (20 measured): a piece's H is its
 * middle pixel's, up to 128 pixels from a highlight that in the unsplit
 * span of 512 lay nearer its middle (12 levels, on 14% of the pixels). */
static void test_wide_rows(void **state)
{
    (void)state;
    const int w = NRM_FXR_MAX_SIZE, h = NRM_FXR_MAX_SIZE;
    assert_true(against_float("data/big-triangles.gltf", w, h, 24) > 2 * (uint32_t)h); /* more than a span a triangle a row */
    assert_true(against_float("data/mixed-curvature.gltf", w, h, 16) > 0);
}

/* Strips of any height draw the same frame. */
static void test_strips_change_nothing(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/mixed-curvature.gltf");
    const nrm_fxr_scene *s = &b->scene;
    nrm_fxr_screen_vertex *sv = malloc(s->vertex_count * sizeof *sv);
    uint16_t *full = malloc((size_t)W * H * 2), *img = malloc((size_t)W * H * 2), *depth = malloc((size_t)W * H * 2);
    int32_t xyz[3 * W];
    assert_int_equal(nrm_fxr_transform(s, sv), NRM_OK);
    assert_int_equal(nrm_fxr_undrawable(s, sv), 0);
    static const int heights[] = {128, 1, 3, 8};
    for (int h = 0; h < 4; h++) {
        for (int y0 = 0; y0 < H; y0 += heights[h]) {
            nrm_fxr_strip buf = {img + (size_t)y0 * W, depth, xyz, xyz + W, xyz + 2 * W, NULL, NULL};
            assert_int_equal(nrm_fxr_draw_strip(s, sv, (nrm_fxr_kernel){NRM_FORMAT_Q2_13, NRM_SPAN_QUADRATIC, 0}, NULL, y0,
                                                heights[h], &buf, NULL), NRM_OK);
        }
        if (h == 0) {
            size_t lit = 0;
            for (size_t i = 0; i < (size_t)W * H; i++)
                lit += img[i] != NRM_FXR_BACKGROUND;
            assert_true(lit > (size_t)W * H / 2); /* the floor and both spheres: most of the frame */
            memcpy(full, img, (size_t)W * H * 2);
        } else {
            assert_memory_equal(full, img, (size_t)W * H * 2);
        }
    }
    free(sv); free(full); free(img); free(depth);
    nrm_baked_destroy(b);
}

/* The highlight bound skips V, H and the pow only where no pixel takes a
 * highlight: each kernel it holds for draws the same frame in strips of 1
 * row (where no triangle has the CULL_ROWS rows that the bound takes) as
 * in one strip, which skips most spans' highlights. */
static void test_highlight_skip_changes_nothing(void **state)
{
    (void)state;
    static const char *scenes[] = {"data/sphere-coarse.gltf", "data/mixed-curvature.gltf", "data/cube-hard.gltf",
                                   "data/torus-1k.gltf"};
    static const nrm_fxr_kernel kernels[] = {
        {NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_NEWTON2}, {NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_TAYLOR},
        {NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_NEWTON},  {NRM_FORMAT_Q16_16, NRM_SPAN_NLERP, NRM_CLASSICAL},
        {NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_CLASSICAL}};
    uint16_t *one = malloc((size_t)W * H * 2), *rows = malloc((size_t)W * H * 2), *depth = malloc((size_t)W * H * 2);
    int32_t xyz[3 * W];
    for (size_t n = 0; n < sizeof scenes / sizeof *scenes; n++) {
        nrm_baked *b = bake(scenes[n]);
        const nrm_fxr_scene *s = &b->scene;
        nrm_fxr_screen_vertex *sv = malloc(s->vertex_count * sizeof *sv);
        assert_int_equal(nrm_fxr_transform(s, sv), NRM_OK);
        for (size_t k = 0; k < sizeof kernels / sizeof *kernels; k++) {
            nrm_fxr_stats st = {0, 0, 0, {{0}}, {{0}}, 0};
            nrm_fxr_strip whole = {one, depth, xyz, xyz + W, xyz + 2 * W, NULL, NULL};
            assert_int_equal(nrm_fxr_draw_strip(s, sv, kernels[k], NULL, 0, H, &whole, &st), NRM_OK);
            for (int y0 = 0; y0 < H; y0++) {
                nrm_fxr_strip buf = {rows + (size_t)y0 * W, depth, xyz, xyz + W, xyz + 2 * W, NULL, NULL};
                nrm_fxr_stats st1 = {0, 0, 0, {{0}}, {{0}}, 0};
                assert_int_equal(nrm_fxr_draw_strip(s, sv, kernels[k], NULL, y0, 1, &buf, &st1), NRM_OK);
                assert_int_equal(st1.specular_skipped, 0);
            }
            if (st.specular_skipped * 4 < st.spans) /* every scene has most of its surface past the highlight */
                fail_msg("%s, kernel %zu: %u of %u spans skipped their highlight", scenes[n], k, st.specular_skipped, st.spans);
            if (memcmp(one, rows, (size_t)W * H * 2) != 0)
                fail_msg("%s, kernel %zu: the frame changes where the highlight is skipped", scenes[n], k);
        }
        free(sv);
        nrm_baked_destroy(b);
    }
    free(one); free(rows); free(depth);
}

/* The vertex stage against its 64-bit divides (the code as it was), for
 * rows that put w from 1 to past 16 (the 32-bit path's end) and points
 * from the centre to far off screen. */
static int64_t ref_round(int64_t n, int64_t d) { return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d); }
static int64_t ref_row(const int32_t r[4], const int16_t p[3])
{
    return (int64_t)r[0] * p[0] + (int64_t)r[1] * p[1] + (int64_t)r[2] * p[2] + (int64_t)r[3] * 4096;
}
static void test_transform_divides(void **state)
{
    (void)state;
    uint64_t r = 29;
    enum { NV = 256 };
    static nrm_fxr_vertex v[NV];
    static nrm_fxr_screen_vertex sv[NV];
    nrm_fxr_scene s = {0};
    s.width = W;
    s.height = H;
    s.vertices = v;
    s.vertex_count = NV;
    for (int trial = 0; trial < 400; trial++) {
        int wbits = 12 + trial % 10; /* r3's scale: w up to about 2^(28 + wbits - 12 + 3) */
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                int bits = i == 3 ? wbits : 14 + trial % 17;
                s.m[i][j] = (int32_t)((nrm_rand01(&r) * 2 - 1) * (double)(1 << bits));
            }
        s.m[3][3] = (int32_t)((1 << wbits) * (4 + 12 * nrm_rand01(&r)));
        for (int k = 0; k < NV; k++)
            for (int j = 0; j < 3; j++)
                v[k].p[j] = (int16_t)((nrm_rand01(&r) * 2 - 1) * (k % 3 ? 32767 : 4096));
        assert_int_equal(nrm_fxr_transform(&s, sv), NRM_OK);
        for (int k = 0; k < NV; k++) {
            const int16_t *p = v[k].p;
            int64_t w = ref_row(s.m[3], p);
            nrm_fxr_screen_vertex o = {0, 0, 0, 0, 0};
            if (w >= (int64_t)1 << 28) {
                int64_t x = ref_round(16 * ref_row(s.m[0], p) - 8 * (int64_t)W * w, w);
                int64_t y = ref_round(16 * ref_row(s.m[1], p) - 8 * (int64_t)H * w, w);
                int64_t z = ref_round(ref_row(s.m[2], p) * 65535, w);
                if (x > -NRM_FXR_GUARD && x < NRM_FXR_GUARD && y > -NRM_FXR_GUARD && y < NRM_FXR_GUARD && z >= 0 &&
                    z <= 65535)
                    o = (nrm_fxr_screen_vertex){(int16_t)x, (int16_t)y, (uint16_t)z, 1,
                                                (uint32_t)(((int64_t)1 << 58) / w)};
            }
            if (sv[k].x != o.x || sv[k].y != o.y || sv[k].z != o.z || sv[k].drawable != o.drawable || sv[k].iw != o.iw)
                fail_msg("trial %d vertex %d", trial, k);
        }
    }
}

/* The edges' floor division (edges.h) against 64-bit floors, at and beside
 * the multiples of d and at the ends of the 32-bit range. */
static int64_t ref_floor(int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
static void test_floor_div(void **state)
{
    (void)state;
    static const int32_t ds[] = {2, 3, 16, 17, 240, 4096, 65535, 1 << 20, INT32_MAX};
    uint64_t r = 7;
    for (size_t i = 0; i < sizeof ds / sizeof ds[0]; i++) {
        int32_t d = ds[i];
        int64_t D = d, ns[] = {0, 1, -1, D - 1, D, D + 1, -D + 1, -D, -D - 1, INT32_MAX, INT32_MIN, INT32_MIN + 1,
                               7 * D, -7 * D - 1};
        for (size_t j = 0; j < sizeof ns / sizeof ns[0]; j++) {
            int64_t n = ns[j] < INT32_MIN ? INT32_MIN : ns[j] > INT32_MAX ? INT32_MAX : ns[j];
            assert_int_equal(nrm_fxr_floor_div_((int32_t)n, d), ref_floor(n, d));
        }
        for (int k = 0; k < 10000; k++) {
            int64_t n = (int64_t)((nrm_rand01(&r) * 2 - 1) * 2147483647.0);
            assert_int_equal(nrm_fxr_floor_div_((int32_t)n, d), ref_floor(n, d));
        }
    }
}

/* A span's q2.13 end (nrm_fxr_to_q13_, fxraster_span.h): within 0.63 of a
 * unit of |n| s / 2^45 with its sign, for Q28 ends within 1 and every
 * scale nrm_fxr_pair_scale_() gives, [1, 1.5] in Q30, the extremes
 * included. */
static void test_end_to_q13(void **state)
{
    (void)state;
    uint64_t r = 11;
    double worst = 0;
    for (int k = 0; k < 1 << 20; k++) {
        int32_t n = k < 4 ? (k & 1 ? -(1 << 28) : 1 << 28) : (int32_t)((nrm_rand01(&r) * 2 - 1) * (double)(1 << 28));
        uint32_t s = k < 4 ? (k & 2 ? 3u << 29 : 1u << 30) : (1u << 30) + (uint32_t)(nrm_rand01(&r) * (double)(1u << 29));
        uint32_t t = (s + (1u << 14)) >> 15;
        double e = fabs(nrm_fxr_to_q13_(n, t) - (double)n * (double)s / 35184372088832.0); /* 2^45 */
        worst = e > worst ? e : worst;
        if (e > 0.63)
            fail_msg("nrm_fxr_to_q13_(%d, round(%u / 2^15)) off by %.4f", n, s, e);
    }
    assert_true(worst > 0.5); /* two products: not always the exact rounding */
}

static void test_bad_input(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/sphere-coarse.gltf");
    const nrm_fxr_scene *s = &b->scene;
    nrm_fxr_screen_vertex sv[64];
    uint16_t c[W], d[W];
    int32_t xyz[3 * W];
    nrm_fxr_strip buf = {c, d, xyz, xyz + W, xyz + 2 * W, NULL, NULL};
    nrm_fxr_kernel ok = {NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_CLASSICAL};
    assert_int_equal(nrm_fxr_transform(NULL, sv), NRM_E_ARG);
    assert_int_equal(nrm_fxr_transform(s, sv), NRM_OK);
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, NULL, -1, 1, &buf, NULL), NRM_E_ARG);
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, NULL, H, 1, &buf, NULL), NRM_E_ARG);
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, NULL, 0, 0, &buf, NULL), NRM_E_ARG);
    assert_int_equal(nrm_fxr_draw_strip(s, sv, (nrm_fxr_kernel){NRM_FORMAT_F32, NRM_SPAN_NLERP, NRM_CLASSICAL}, NULL, 0, 1, &buf, NULL),
                     NRM_E_UNSUPPORTED);
    assert_int_equal(nrm_fxr_draw_strip(s, sv, (nrm_fxr_kernel){NRM_FORMAT_Q2_13, NRM_SPAN_NLERP, NRM_RSQRT}, NULL, 0, 1, &buf, NULL),
                     NRM_E_UNSUPPORTED);
    assert_int_equal(nrm_fxr_draw_strip(s, sv, (nrm_fxr_kernel){NRM_FORMAT_Q2_13, 200, 0}, NULL, 0, 1, &buf, NULL), NRM_E_UNSUPPORTED);
    /* a plan whose cells have no kernel: refused (one kernel in every cell: at the strip's start) */
    static const uint32_t d_upper[1] = {1u << 20};
    nrm_fxr_kernel cells[NRM_FXR_PLAN_RATIOS * 2 * 1];
    for (size_t i = 0; i < sizeof cells / sizeof cells[0]; i++)
        cells[i] = (nrm_fxr_kernel){NRM_FORMAT_F32, NRM_SPAN_NLERP, NRM_CLASSICAL}; /* nrm_fx_span() alone would take it for a zero end */
    nrm_fxr_plan bad_plan = {1, 1, 1, d_upper, NULL, cells};
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, &bad_plan, H / 2, 1, &buf, NULL), NRM_E_UNSUPPORTED);
    for (size_t i = 0; i < sizeof cells / sizeof cells[0]; i++)
        cells[i] = ok;
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, &bad_plan, H / 2, 1, &buf, NULL), NRM_OK);
    nrm_fxr_kernel one = {0, 0, 0}; /* a plan of one kernel says which; one that differs, or none, says none */
    assert_int_equal(nrm_fxr_plan_kernel(&bad_plan, &one), 1);
    assert_true(one.format == ok.format && one.span == ok.span && one.norm == ok.norm);
    cells[sizeof cells / sizeof cells[0] - 1].norm = NRM_NEWTON;
    assert_int_equal(nrm_fxr_plan_kernel(&bad_plan, &one), 0);
    assert_int_equal(nrm_fxr_plan_kernel(NULL, &one), 0);
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, &bad_plan, H / 2, 1, &buf, NULL), NRM_OK); /* two kernels: picked */
    cells[sizeof cells / sizeof cells[0] - 1].norm = NRM_CLASSICAL;
    nrm_fxr_plan no_edges = {1, 1, 2, d_upper, NULL, cells}; /* two highlight bins need their edge */
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, &no_edges, H / 2, 1, &buf, NULL), NRM_E_ARG);
    nrm_fxr_scene many = *s;
    many.light_count = NRM_FXR_MAX_LIGHTS + 1;
    assert_int_equal(nrm_fxr_draw_strip(&many, sv, ok, NULL, 0, 1, &buf, NULL), NRM_E_RANGE);
    buf.depth = NULL;
    assert_int_equal(nrm_fxr_draw_strip(s, sv, ok, NULL, 0, 1, &buf, NULL), NRM_E_ARG);
    nrm_baked_destroy(b);
    nrm_scene *sc = load_scene("data/sphere-coarse.gltf");
    nrm_baked *out = (nrm_baked *)1;
    assert_int_equal(nrm_bake(sc, 0, H, &out), NRM_E_ARG);
    assert_int_equal(nrm_bake(sc, NRM_FXR_MAX_SIZE + 1, H, &out), NRM_E_ARG);
    nrm_light l = sc->lights[0];
    for (int i = 0; i < NRM_FXR_MAX_LIGHTS; i++)
        assert_int_equal(nrm_scene_add_light(sc, &l), NRM_OK);
    assert_int_equal(nrm_bake(sc, W, H, &out), NRM_E_RANGE); /* nine lights */
    sc->light_count = 1;
    sc->materials[0].diffuse[0] = 16.0f; /* beyond Q12 */
    assert_int_equal(nrm_bake(sc, W, H, &out), NRM_E_RANGE);
    nrm_scene_destroy(sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_srgb565_thresholds),
        cmocka_unit_test(test_pow_table_bound),
        cmocka_unit_test(test_against_float),
        cmocka_unit_test(test_wide_rows),
        cmocka_unit_test(test_strips_change_nothing),
        cmocka_unit_test(test_highlight_skip_changes_nothing),
        cmocka_unit_test(test_transform_divides),
        cmocka_unit_test(test_floor_div),
        cmocka_unit_test(test_end_to_q13),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
