/* test_glref.c - the OpenGL reference (OSMesa, software: no GPU needed)
 * against the software rasterizer and against closed forms. */
#include <stdlib.h>
#include <string.h>
#include "glref.h"
#include "nrm/color.h"
#include "nrm/raster.h"
#include "scene_fixture.h"


/* Pixels either image covers, and those of them more than one 8-bit level off
 * (the worst difference in *worst). */
static size_t levels_off(const float *c, const float *n, const float *rc, const float *rn, int px, size_t *covered, int *worst)
{
    size_t off = 0;
    *covered = 0;
    *worst = 0;
    for (int i = 0; i < px; i++) {
        int a = n[3 * i] || n[3 * i + 1] || n[3 * i + 2], b = rn[3 * i] || rn[3 * i + 1] || rn[3 * i + 2];
        if (!a && !b) continue;
        (*covered)++;
        int d = 0;
        for (int ch = 0; ch < 3; ch++) {
            int e = abs((int)nrm_srgb8(c[3 * i + ch]) - (int)nrm_srgb8(rc[3 * i + ch]));
            d = e > d ? e : d;
        }
        off += d > 1;
        *worst = d > *worst ? d : *worst;
    }
    return off;
}

/* Software method m against GL's model md on scene s: more than 99.9% of
 * the pixels either covers within one 8-bit level (rc, rn: w x h scratch). */
static void assert_matches_gl(glref *g, const nrm_scene *s, const char *name, nrm_span_kind m, nrm_model md,
                              int persp, int w, int h, float *rc, float *rn)
{
    assert_int_equal(glref_draw(g, md, persp, NULL), NRM_OK);
    glref_read(g, rc, rn);
    nrm_framebuffer *fb = nrm_framebuffer_create(w, h);
    nrm_raster_options o = {.kernel = {{m, NRM_CLASSICAL}, NRM_FORMAT_F32}, .perspective = persp, .threads = 2, .plan = NULL};
    assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
    size_t covered;
    int worst;
    size_t off = levels_off(nrm_framebuffer_color(fb), nrm_framebuffer_normals(fb), rc, rn, w * h, &covered, &worst);
    print_message("%-28s %-13s %s: %zu covered, %zu more than 1 level off (worst %d)\n", name, nrm_model_name(md),
                  persp ? "smooth" : "noperspective", covered, off, worst);
    assert_true(covered > 0 && off * 1000 <= covered);
    nrm_framebuffer_destroy(fb);
}

/* Every scene in data/: software classical within one 8-bit level of GL's
 * nlerp on at least 99.9% of the pixels either covers. */
static void test_classical_matches_gl_on_every_scene(void **state)
{
    (void)state;
    const int W = 320, H = 240;
    char err[300], path[300];
    glref *g = glref_create(W, H, err, sizeof err);
    if (!g) fail_msg("no GL: %s", err);
    float *rc = malloc(3 * W * H * sizeof(float)), *rn = malloc(3 * W * H * sizeof(float));
    DIR *d = opendir("data");
    assert_non_null(d);
    int scenes = 0;
    while (next_data_scene(d, path)) {
        nrm_scene *s = load_scene(path);
        assert_int_equal(glref_load(g, s), NRM_OK);
        for (int persp = 0; persp < 2; persp++)
            assert_matches_gl(g, s, path, NRM_SPAN_NLERP, NRM_MODEL_NLERP, persp, W, H, rc, rn);
        nrm_scene_destroy(s);
        scenes++;
    }
    closedir(d);
    assert_true(scenes >= 12);
    free(rc);
    free(rn);
    glref_destroy(g);
}

/* The span models' exact GL evaluation against the software methods that
 * approximate them closely: within one level on 99.9% of covered pixels. */
static void test_span_models_match_their_methods(void **state)
{
    (void)state;
    const struct { nrm_model md; nrm_span_kind k; } pairs[] = {
        {NRM_MODEL_SLERP, NRM_SPAN_ANGULAR}, {NRM_MODEL_DYADIC, NRM_SPAN_DICHOTOMY}, {NRM_MODEL_PARABOLA, NRM_SPAN_QUADRATIC_HORNER}};
    const char *scenes[] = {"data/torus.gltf", "data/sphere-fine.gltf", "data/big-triangles.gltf"};
    const int W = 320, H = 240;
    char err[300];
    glref *g = glref_create(W, H, err, sizeof err);
    assert_non_null(g);
    float *rc = malloc(3 * W * H * sizeof(float)), *rn = malloc(3 * W * H * sizeof(float));
    for (size_t sc = 0; sc < 3; sc++) {
        nrm_scene *s = load_scene(scenes[sc]);
        assert_int_equal(glref_load(g, s), NRM_OK);
        for (size_t p = 0; p < 3; p++)
            assert_matches_gl(g, s, scenes[sc], pairs[p].k, pairs[p].md, 1, W, H, rc, rn);
        nrm_scene_destroy(s);
    }
    free(rc);
    free(rn);
    glref_destroy(g);
}

static void test_models_and_errors(void **state)
{
    (void)state;
    char err[300];
    assert_null(glref_create(0, 10, err, sizeof err));
    glref *g = glref_create(16, 16, err, sizeof err);
    assert_non_null(g);
    assert_int_equal(glref_draw(g, NRM_MODEL_NLERP, 1, NULL), NRM_E_ARG); /* nothing loaded */
    nrm_scene *s = load_scene("data/cube-hard.gltf");
    assert_int_equal(glref_load(g, s), NRM_OK);
    assert_int_equal(glref_draw(g, (nrm_model)99, 1, NULL), NRM_E_ARG);
    double ms = -1;
    assert_int_equal(glref_draw(g, NRM_MODEL_NLERP, 1, &ms), NRM_OK);
    assert_true(ms >= 0 && glref_timings(g)->compile_ms > 0);
    assert_non_null(strstr(glref_describe(g), "OSMesa"));
    nrm_scene_destroy(s);
    glref_destroy(g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_classical_matches_gl_on_every_scene),
        cmocka_unit_test(test_span_models_match_their_methods),
        cmocka_unit_test(test_models_and_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
