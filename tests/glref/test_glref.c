/* test_glref.c - the OpenGL reference (OSMesa and EGL surfaceless on
 * llvmpipe, software: no GPU needed) against the software rasterizer, its
 * timed path against its error path, and its two backends against each
 * other. */
#include <stdlib.h>
#include <string.h>
#include "glref.h"
#include "nrm/color.h"
#include "nrm/raster.h"
#include "scene_fixture.h"

static const glref_config osmesa = {GLREF_OSMESA, 0};
static const glref_config egl = {GLREF_EGL, 0};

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

/* What a check of one scene needs: the reference (the scene loaded), its
 * size, and scratch of w x h pixels. */
typedef struct scene_check { glref *g; int w, h; float *rc, *rn; uint8_t *img; } scene_check;

/* check(c, scene, path) for every scene in data/, loaded into c->g; at least 12 of them. */
static void for_every_data_scene(scene_check *c, void (*check)(scene_check *, const nrm_scene *, const char *))
{
    char path[300];
    DIR *d = opendir("data");
    assert_non_null(d);
    int scenes = 0;
    while (next_data_scene(d, path)) {
        nrm_scene *s = load_scene(path);
        assert_int_equal(glref_load(c->g, s), NRM_OK);
        check(c, s, path);
        nrm_scene_destroy(s);
        scenes++;
    }
    closedir(d);
    assert_true(scenes >= 12);
}

/* A 320x240 reference with its scratch; NULL-safe to free. */
static scene_check make_check(void)
{
    char err[300];
    scene_check c = {glref_create(&osmesa, 320, 240, err, sizeof err), 320, 240, NULL, NULL, NULL};
    if (!c.g) fail_msg("no GL: %s", err);
    c.rc = malloc(3 * sizeof(float) * 320 * 240);
    c.rn = malloc(3 * sizeof(float) * 320 * 240);
    c.img = malloc(3 * 320 * 240);
    return c;
}

static void free_check(scene_check *c)
{
    free(c->rc);
    free(c->rn);
    free(c->img);
    glref_destroy(c->g);
}

static void classical_matches(scene_check *c, const nrm_scene *s, const char *path)
{
    for (int persp = 0; persp < 2; persp++)
        assert_matches_gl(c->g, s, path, NRM_SPAN_NLERP, NRM_MODEL_NLERP, persp, c->w, c->h, c->rc, c->rn);
}

/* Every scene in data/: software classical within one 8-bit level of GL's
 * nlerp on at least 99.9% of the pixels either covers. */
static void test_classical_matches_gl_on_every_scene(void **state)
{
    (void)state;
    scene_check c = make_check();
    for_every_data_scene(&c, classical_matches);
    free_check(&c);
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
    glref *g = glref_create(&osmesa, W, H, err, sizeof err);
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
    assert_null(glref_create(&osmesa, 0, 10, err, sizeof err));
    glref *g = glref_create(&osmesa, 16, 16, err, sizeof err);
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

static void timed_matches(scene_check *c, const nrm_scene *s, const char *path)
{
    (void)s;
    size_t n = 3 * (size_t)c->w * (size_t)c->h;
    for (int persp = 0; persp < 2; persp++) {
        assert_int_equal(glref_draw(c->g, NRM_MODEL_NLERP, persp, NULL), NRM_OK);
        glref_read(c->g, c->rc, NULL);
        memset(c->img, 0xAB, n);
        assert_int_equal(glref_draw_timed(c->g, persp, NULL), NRM_OK);
        glref_read_timed(c->g, c->img);
        int worst = 0;
        size_t lit = 0;
        for (size_t i = 0; i < n; i++) {
            int e = abs((int)c->img[i] - (int)nrm_srgb8(c->rc[i]));
            worst = e > worst ? e : worst;
            lit += c->img[i] > 0;
        }
        assert_true(lit > 0); /* two empty images would agree too */
        print_message("%-28s %s: timed path within %d level(s) of the error path\n", path, persp ? "smooth" : "noperspective",
                      worst);
        assert_true(worst <= 1);
    }
    assert_non_null(strstr(glref_timed_describe(c->g), "RGBA8 sRGB + depth 24"));
}

/* Every scene in data/, both interpolations: the timed path's sRGB RGBA8
 * image within 1 level of the error path's nlerp colour, encoded as
 * nrm/color.h encodes it, at every pixel. */
static void test_timed_path_matches_error_path(void **state)
{
    (void)state;
    scene_check c = make_check();
    assert_string_equal(glref_timed_describe(c.g), "");
    for_every_data_scene(&c, timed_matches);
    free_check(&c);
}

/* The real models (issue 37's target): every Khronos sample model the
 * project holds (tests/models/, and data/'s BoxVertexColors and
 * RiggedSimple, SOURCES.md) and the models made for it beside them, at 512x512,
 * 333x777 and 1920x1080: software classical and GL's nlerp differ by more
 * than one 8-bit level on at most 1e-5 of the pixels. */
static void test_real_models_match_gl_at_three_sizes(void **state)
{
    (void)state;
    static const int sizes[3][2] = {{512, 512}, {333, 777}, {1920, 1080}};
    char paths[16][300], err[300];
    int n = 0;
    DIR *d = opendir("tests/models");
    assert_non_null(d);
    while (n < 14 && next_scene_in(d, "tests/models", paths[n]))
        n++;
    closedir(d);
    assert_true(n >= 7);
    snprintf(paths[n++], 300, "data/BoxVertexColors.gltf");
    snprintf(paths[n++], 300, "data/RiggedSimple.gltf");
    for (int z = 0; z < 3; z++) {
        int w = sizes[z][0], h = sizes[z][1];
        glref *g = glref_create(&osmesa, w, h, err, sizeof err);
        if (!g) fail_msg("no GL: %s", err);
        float *rc = malloc(3 * sizeof(float) * (size_t)w * h), *rn = malloc(3 * sizeof(float) * (size_t)w * h);
        for (int i = 0; i < n; i++) {
            nrm_scene *s = load_scene(paths[i]);
            assert_int_equal(glref_load(g, s), NRM_OK);
            assert_int_equal(glref_draw(g, NRM_MODEL_NLERP, 1, NULL), NRM_OK);
            glref_read(g, rc, rn);
            nrm_framebuffer *fb = nrm_framebuffer_create(w, h);
            nrm_raster_options o = {.kernel = {{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}, .perspective = 1, .threads = 2, .plan = NULL};
            assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
            size_t covered;
            int worst;
            size_t off = levels_off(nrm_framebuffer_color(fb), nrm_framebuffer_normals(fb), rc, rn, w * h, &covered, &worst);
            print_message("%-34s %4dx%-4d %8zu covered, %zu more than 1 level off (worst %d)\n", paths[i], w, h, covered, off, worst);
            if (covered == 0 || off * 100000 > (size_t)w * h)
                fail_msg("%s at %dx%d: %zu pixels more than 1 level off GL", paths[i], w, h, off);
            nrm_framebuffer_destroy(fb);
            nrm_scene_destroy(s);
        }
        free(rc);
        free(rn);
        glref_destroy(g);
    }
}

/* EGL's surfaceless platform gives OSMesa's images bit for bit on llvmpipe:
 * both paths, nlerp and a span model; skipped, and said, where EGL has no
 * surfaceless platform. */
static void test_egl_matches_osmesa(void **state)
{
    (void)state;
    const int W = 160, H = 120;
    char err[300];
    glref *e = glref_create(&egl, W, H, err, sizeof err);
    if (!e) {
        print_message("skipped: %s\n", err);
        skip();
    }
    assert_non_null(strstr(glref_describe(e), "EGL surfaceless"));
    glref *o = glref_create(&osmesa, W, H, err, sizeof err);
    assert_non_null(o);
    const char *scenes[] = {"data/torus.gltf", "data/cube-hard.gltf"};
    float *c[2], *n[2];
    uint8_t *t[2];
    for (int k = 0; k < 2; k++) {
        c[k] = malloc(3 * W * H * sizeof(float));
        n[k] = malloc(3 * W * H * sizeof(float));
        t[k] = malloc(3 * W * H);
    }
    for (size_t sc = 0; sc < 2; sc++) {
        nrm_scene *s = load_scene(scenes[sc]);
        glref *gs[2] = {o, e};
        for (int k = 0; k < 2; k++) {
            assert_int_equal(glref_load(gs[k], s), NRM_OK);
            assert_int_equal(glref_draw_timed(gs[k], 1, NULL), NRM_OK);
            glref_read_timed(gs[k], t[k]);
        }
        assert_memory_equal(t[0], t[1], 3 * W * H);
        size_t lit = 0;
        for (int i = 0; i < 3 * W * H; i++)
            lit += t[0][i] > 0;
        assert_true(lit > 0); /* two empty images would agree too */
        for (nrm_model md = NRM_MODEL_NLERP; md <= NRM_MODEL_SLERP; md++) {
            for (int k = 0; k < 2; k++) {
                assert_int_equal(glref_draw(gs[k], md, 1, NULL), NRM_OK);
                glref_read(gs[k], c[k], n[k]);
            }
            assert_memory_equal(c[0], c[1], 3 * W * H * sizeof(float));
            assert_memory_equal(n[0], n[1], 3 * W * H * sizeof(float));
        }
        nrm_scene_destroy(s);
    }
    for (int k = 0; k < 2; k++) {
        free(c[k]);
        free(n[k]);
        free(t[k]);
    }
    glref_destroy(e);
    glref_destroy(o);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_classical_matches_gl_on_every_scene),
        cmocka_unit_test(test_span_models_match_their_methods),
        cmocka_unit_test(test_models_and_errors),
        cmocka_unit_test(test_timed_path_matches_error_path),
        cmocka_unit_test(test_egl_matches_osmesa),
        cmocka_unit_test(test_real_models_match_gl_at_three_sizes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
