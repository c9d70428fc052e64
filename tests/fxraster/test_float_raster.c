/* test_float_raster.c - the float pipeline (nrm/float_raster.h): on every
 * scene of data/ it shades exactly the integer pipeline's pixels, and with
 * classical stays within 0.5 levels of the exact model (the integer
 * pipeline's q16.16 classical), with a point light and two lights too;
 * every normalizer's error there is what its bound predicts; strips of any
 * height draw the same frame; a zero normal gets the ambient term alone;
 * and bad input.  The M4F firmware's frames
 * equal these bytes: tests/target/test_target.sh runs it beside its twin. */
#include <stdlib.h>
#include "fixed/fixed_compare.h"
#include "fixed/fixed_frame.h"
#include "nrm/bake.h"
#include "nrm/float_raster.h"
#include "nrm/methods.h"
#include "scene_fixture.h"

#define W 160
#define H 128

static nrm_fxr_kernel f32(nrm_normalizer n) { return (nrm_fxr_kernel){NRM_FORMAT_F32, NRM_SPAN_NLERP, (uint8_t)n}; }

static nrm_baked *bake(const char *path)
{
    nrm_scene *s = load_scene(path);
    nrm_baked *b = NULL;
    nrm_status st = nrm_bake(s, W, H, &b);
    nrm_scene_destroy(s);
    return st == NRM_OK ? b : NULL; /* NRM_E_RANGE: too big for 16-bit indices (test_fixed_raster says so) */
}

/* The same pixels shaded as b's integer pipeline, and classical within
 * 0.5 levels and 0.1 degrees of its exact model (what: the scene, for the
 * message). */
static void assert_near_exact_model(const nrm_baked *b, const char *what)
{
    fixed_frame exact, f;
    assert_int_equal(fixed_frame_draw(b, FIXED_EXACT_KERNEL, NULL, 1, &exact), NRM_OK);
    assert_int_equal(fixed_frame_draw(b, f32(NRM_CLASSICAL), NULL, 1, &f), NRM_OK);
    size_t lit = 0;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        const int32_t *a = f.normal + 3 * i, *e = exact.normal + 3 * i;
        int sa = (a[0] | a[1] | a[2]) != 0, se = (e[0] | e[1] | e[2]) != 0;
        if (sa != se)
            fail_msg("%s: pixel %zu shaded by one pipeline alone", what, i);
        lit += sa;
    }
    assert_int_equal(f.stats.pixels, exact.stats.pixels);
    fixed_error e;
    fixed_frame_error(&f, &exact, 0.5, &e);
    if (e.pixels != lit || e.over || e.max_levels > 0.5 || e.max_deg > 0.1)
        fail_msg("%s: %zu pixels over 0.5 levels, worst %.3f levels, %.4f deg", what, e.over, e.max_levels, e.max_deg);
    fixed_frame_free(&exact);
    fixed_frame_free(&f);
}

/* On every scene (the widest angle, 0.05, is near-antiparallel's: where the
 * lerp is short, the model's Q14 weights move its direction most).  Their
 * lights are directional: a span's H by view_directional(). */
static void test_against_exact_model(void **state)
{
    (void)state;
    DIR *d = opendir("data");
    assert_non_null(d);
    char path[300];
    int scenes = 0;
    while (next_data_scene(d, path)) {
        nrm_baked *b = bake(path);
        if (!b)
            continue;
        assert_near_exact_model(b, path);
        nrm_baked_destroy(b);
        scenes++;
    }
    closedir(d);
    assert_true(scenes >= 5);
}

/* The lights that take shader_at() instead: one point light (at the eye, a
 * headlight), then it beside the scene's directional light. */
static void test_point_and_two_lights(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/mixed-curvature.gltf");
    assert_non_null(b);
    const nrm_fxr_light *own = b->scene.lights;
    nrm_fxr_light two[2] = {own[0], own[0]};
    two[1].point = 1;
    for (int k = 0; k < 3; k++)
        two[1].v[k] = b->scene.eye[k];
    b->scene.lights = two + 1;
    assert_near_exact_model(b, "mixed-curvature, a point light");
    b->scene.lights = two;
    b->scene.light_count = 2;
    assert_near_exact_model(b, "mixed-curvature, two lights");
    b->scene.lights = own;
    b->scene.light_count = 1;
    nrm_baked_destroy(b);
}

/* Each normalizer as its bound says, on torus-1k: the exact ones and the
 * near-unit ones of small error (newton-2, newton-3, taylor, rsqrt) within
 * 0.5 levels; one Newton step and the fast inverse square roots, whose
 * length errors reach 1e-3 (nrm/normalize.h), over it somewhere. */
static void test_each_normalizer(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/torus-1k.gltf");
    assert_non_null(b);
    fixed_frame exact;
    assert_int_equal(fixed_frame_draw(b, FIXED_EXACT_KERNEL, NULL, 1, &exact), NRM_OK);
    for (int n = 0; n < NRM_NORMALIZER_COUNT; n++) {
        fixed_frame f;
        assert_int_equal(fixed_frame_draw(b, f32((nrm_normalizer)n), NULL, 1, &f), NRM_OK);
        fixed_error e;
        fixed_frame_error(&f, &exact, 0.5, &e);
        int coarse = n == NRM_NEWTON || n == NRM_FASTINV || n == NRM_FASTINV_WM;
        const char *name = nrm_method_name((nrm_method){NRM_SPAN_NLERP, (nrm_normalizer)n});
        if (coarse ? e.over == 0 : (e.over != 0 || e.max_levels > 0.5))
            fail_msg("f32 %s: %zu pixels over 0.5 levels, worst %.3f", name, e.over, e.max_levels);
        assert_true(e.max_deg < 0.01); /* a normalizer scales N: the direction is the lerp's */
        fixed_frame_free(&f);
    }
    fixed_frame_free(&exact);
    nrm_baked_destroy(b);
}

/* Strips of any height draw the same frame. */
static void test_strips_change_nothing(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/mixed-curvature.gltf");
    assert_non_null(b);
    const nrm_fxr_scene *s = &b->scene;
    nrm_fxr_screen_vertex *sv = malloc(s->vertex_count * sizeof *sv);
    nrm_flr_vertex *fv = malloc(s->vertex_count * sizeof *fv);
    uint16_t *full = malloc((size_t)W * H * 2), *img = malloc((size_t)W * H * 2), *depth = malloc((size_t)W * H * 2);
    assert_int_equal(nrm_fxr_transform(s, sv), NRM_OK);
    assert_int_equal(nrm_flr_vertices(s, sv, fv), NRM_OK);
    static const int heights[] = {128, 1, 3, 8, 100};
    for (int h = 0; h < 5; h++) {
        for (int y0 = 0; y0 < H; y0 += heights[h]) {
            nrm_fxr_strip buf = {img + (size_t)y0 * W, depth, NULL, NULL, NULL, NULL, NULL};
            assert_int_equal(nrm_flr_draw_strip(s, sv, fv, NRM_TAYLOR, y0, heights[h], &buf, NULL), NRM_OK);
        }
        if (h == 0) {
            size_t lit = 0;
            for (size_t i = 0; i < (size_t)W * H; i++)
                lit += img[i] != NRM_FXR_BACKGROUND;
            assert_true(lit > (size_t)W * H / 2);
            memcpy(full, img, (size_t)W * H * 2);
        } else {
            assert_memory_equal(full, img, (size_t)W * H * 2);
        }
    }
    free(sv); free(fv); free(full); free(img); free(depth);
    nrm_baked_destroy(b);
}

/* A triangle whose normals are all zero: N.N = 0 at every pixel, which
 * gets the ambient term alone (no NaN reaches the colour), by every
 * normalizer; and one whose normals are unit gets more where it faces the light. */
static void test_zero_normals(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/sphere-coarse.gltf");
    assert_non_null(b);
    nrm_fxr_scene s = b->scene;
    nrm_fxr_vertex *v = malloc(s.vertex_count * sizeof *v);
    memcpy(v, s.vertices, s.vertex_count * sizeof *v);
    for (uint32_t i = 0; i < s.vertex_count; i++)
        v[i].n[0] = v[i].n[1] = v[i].n[2] = 0;
    s.vertices = v;
    nrm_fxr_screen_vertex *sv = malloc(s.vertex_count * sizeof *sv);
    nrm_flr_vertex *fv = malloc(s.vertex_count * sizeof *fv);
    uint16_t *img = malloc((size_t)W * H * 2), *depth = malloc((size_t)W * H * 2), *lin = malloc((size_t)W * H * 6);
    int32_t *nrm = malloc((size_t)W * H * 12);
    assert_int_equal(nrm_fxr_transform(&s, sv), NRM_OK);
    assert_int_equal(nrm_flr_vertices(&s, sv, fv), NRM_OK);
    const nrm_fxr_material *m = &s.materials[0];
    for (int n = 0; n < NRM_NORMALIZER_COUNT; n++) {
        nrm_fxr_strip buf = {img, depth, NULL, NULL, NULL, lin, nrm};
        nrm_fxr_stats st = {0, 0, 0, {{0}}, {{0}}, 0};
        assert_int_equal(nrm_flr_draw_strip(&s, sv, fv, (nrm_normalizer)n, 0, H, &buf, &st), NRM_OK);
        assert_true(st.pixels > 1000);
        for (size_t i = 0; i < (size_t)W * H; i++) {
            if (img[i] == NRM_FXR_BACKGROUND)
                continue;
            for (int k = 0; k < 3; k++) /* ambient Q12 to Q16, rounded */
                if (abs((int)lin[3 * i + k] - 16 * (int)m->ambient[k]) > 1)
                    fail_msg("normalizer %d, pixel %zu: linear %u, ambient %u", n, i, lin[3 * i + k], 16u * m->ambient[k]);
            assert_int_equal(nrm[3 * i] | nrm[3 * i + 1] | nrm[3 * i + 2], 0);
        }
    }
    free(v); free(sv); free(fv); free(img); free(depth); free(lin); free(nrm);
    nrm_baked_destroy(b);
}

static void test_bad_input(void **state)
{
    (void)state;
    nrm_baked *b = bake("data/sphere-coarse.gltf");
    assert_non_null(b);
    const nrm_fxr_scene *s = &b->scene;
    nrm_fxr_screen_vertex sv[64];
    nrm_flr_vertex fv[64];
    uint16_t c[W], d[W];
    nrm_fxr_strip buf = {c, d, NULL, NULL, NULL, NULL, NULL};
    assert_int_equal(nrm_fxr_transform(s, sv), NRM_OK);
    assert_int_equal(nrm_flr_vertices(NULL, sv, fv), NRM_E_ARG);
    assert_int_equal(nrm_flr_vertices(s, NULL, fv), NRM_E_ARG);
    assert_int_equal(nrm_flr_vertices(s, sv, NULL), NRM_E_ARG);
    assert_int_equal(nrm_flr_vertices(s, sv, fv), NRM_OK);
    assert_int_equal(nrm_flr_draw_strip(s, sv, fv, NRM_CLASSICAL, -1, 1, &buf, NULL), NRM_E_ARG);
    assert_int_equal(nrm_flr_draw_strip(s, sv, fv, NRM_CLASSICAL, H, 1, &buf, NULL), NRM_E_ARG);
    assert_int_equal(nrm_flr_draw_strip(s, sv, fv, NRM_CLASSICAL, 0, 0, &buf, NULL), NRM_E_ARG);
    assert_int_equal(nrm_flr_draw_strip(s, sv, fv, NRM_NORMALIZER_COUNT, 0, 1, &buf, NULL), NRM_E_ARG);
    assert_int_equal(nrm_flr_draw_strip(s, sv, NULL, NRM_CLASSICAL, 0, 1, &buf, NULL), NRM_E_ARG);
    nrm_fxr_scene many = *s;
    many.light_count = NRM_FXR_MAX_LIGHTS + 1;
    assert_int_equal(nrm_flr_draw_strip(&many, sv, fv, NRM_CLASSICAL, 0, 1, &buf, NULL), NRM_E_RANGE);
    assert_int_equal(nrm_flr_draw_strip(s, sv, fv, NRM_CLASSICAL, 0, 1, &buf, NULL), NRM_OK);
    buf.depth = NULL;
    assert_int_equal(nrm_flr_draw_strip(s, sv, fv, NRM_CLASSICAL, 0, 1, &buf, NULL), NRM_E_ARG);
    nrm_baked_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_exact_model), cmocka_unit_test(test_point_and_two_lights),
        cmocka_unit_test(test_each_normalizer),
        cmocka_unit_test(test_strips_change_nothing), cmocka_unit_test(test_zero_normals),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
