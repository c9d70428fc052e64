/* test_pixel_floor.c - the pixel floor (tools/bench/pixel_floor.h) does the
 * frame's work: on every path this CPU has, its sRGB levels are
 * nrm_srgb8()'s at and beside every threshold and on a sweep of the floats,
 * and its colours on real frames are the rasterizer's but for a level's
 * rounding (a floor that skipped the pow, a normalization or the encode
 * would be levels off); and it refuses a scene it does not stand for. */
#include <stdlib.h>
#include <string.h>
#include "bench/pixel_floor_frame.h"
#include "nrm/color.h"
#include "scene_fixture.h"

static float float_of(uint32_t b) { float f; memcpy(&f, &b, sizeof f); return f; }
static uint32_t bits_of(float f) { uint32_t b; memcpy(&b, &f, sizeof b); return b; }

static void test_levels(void **state)
{
    (void)state;
    floor_params p;
    float thr[257];
    memset(&p, 0, sizeof p);
    floor_srgb_tables(&p, thr);
    size_t cap = 1u << 21, n = 0;
    float *v = malloc(cap * sizeof *v);
    int32_t *out = malloc(cap * sizeof *out);
    assert_non_null(v);
    assert_non_null(out);
    for (int k = 1; k <= 255; k++) { /* each threshold and its neighbours, 3 floats each side */
        uint32_t b = bits_of(thr[k]);
        for (int d = -3; d <= 3; d++)
            v[n++] = float_of(b + (uint32_t)d);
    }
    for (uint32_t b = 0; b <= 0x3f800000u && n < cap - 64; b += 1031) /* a sweep of [0, 1] */
        v[n++] = float_of(b);
    const float odd[] = {-0.0f, -1.0f, NAN, INFINITY, -INFINITY, 1.0f, 2.0f, FLT_MIN, 1e-40f, 0.0031308f};
    for (size_t i = 0; i < sizeof odd / sizeof *odd; i++)
        v[n++] = odd[i];
    while (n % 16)
        v[n++] = 0.5f;
    for (int path = 0; path <= floor_best_path(); path++) {
        floor_levels(path, &p, v, out, n);
        for (size_t i = 0; i < n; i++)
            if (out[i] != nrm_srgb8(v[i]))
                fail_msg("%s: %.9g (0x%08x) gives %d, nrm_srgb8 %d", floor_path_name(path), (double)v[i], (unsigned)bits_of(v[i]),
                         out[i], nrm_srgb8(v[i]));
    }
    free(v);
    free(out);
}

/* On each path: at least 99.5% of the covered pixels equal to the frame's, none over a level off. */
static void check_scene(const char *path, int w, int h)
{
    nrm_scene *s = load_scene(path);
    floor_frame f;
    assert_int_equal(floor_frame_make(path, s, w, h, &f), 0);
    assert_true(f.covered > 100);
    uint8_t *rgb = malloc(3 * f.px.n + 16);
    assert_non_null(rgb);
    for (int p = 0; p <= floor_best_path(); p++) {
        floor_run(p, &f.prm, &f.px, rgb);
        int worst;
        size_t equal = floor_frame_equal(&f, rgb, &worst);
        if (worst > 1 || (double)equal < 0.995 * (double)f.covered)
            fail_msg("%s at %dx%d, %s: %zu of %zu pixels equal to the frame's, %d levels off at most", path, w, h,
                     floor_path_name(p), equal, f.covered, worst);
    }
    free(rgb);
    floor_frame_free(&f);
    nrm_scene_destroy(s);
}

static void test_frames(void **state)
{
    (void)state;
    const char *scenes[] = {"data/sphere-coarse.gltf", "data/torus.gltf", "data/big-triangles.gltf", "data/sphere-16k.gltf"};
    for (size_t i = 0; i < sizeof scenes / sizeof *scenes; i++) {
        check_scene(scenes[i], 160, 120);
        check_scene(scenes[i], 333, 197);
    }
}

static void test_refuses_what_it_does_not_stand_for(void **state)
{
    (void)state;
    nrm_scene *s = load_scene("data/torus.gltf");
    nrm_light l = s->lights[0];
    assert_int_equal(nrm_scene_add_light(s, &l), NRM_OK);
    floor_frame f;
    assert_int_equal(floor_frame_make("two lights", s, 64, 48, &f), -1);
    nrm_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_levels),
        cmocka_unit_test(test_frames),
        cmocka_unit_test(test_refuses_what_it_does_not_stand_for),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
