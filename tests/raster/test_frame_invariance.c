/* test_frame_invariance.c - what must not change a frame: the thread count,
 * the SIMD path (and with it whether small triangles' spans are grouped:
 * raster/3_pass1/group.h), kept threads, the setup's chunks, the bands'
 * clear and the deferral; the pixel loop's normals are nrm_span_any()'s;
 * every method draws every scene without a NaN.  (Run under ThreadSanitizer
 * too.) */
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

/* The pixel pipeline on each SIMD path (nrm_raster_tuning.simd) draws the portable
 * twin's frame: the same sRGB bytes, normals and depths for every nlerp
 * normalizer but rsqrt, whose vector forms take each path's own estimate,
 * and for it the same depths and colours within 1 level; its normals
 * differ somewhere, which shows that the path was taken. */
static void test_every_path_draws_the_portable_frame(void **state)
{
    (void)state;
    /* sphere-16k's small triangles: AVX-512 groups their spans (raster/3_pass1/group.h), the other paths do not */
    const char *scenes[] = {"data/torus.gltf", "data/big-triangles.gltf", "data/near-antiparallel.gltf",
                            "data/paper-surface.gltf", "data/sphere-16k.gltf"};
    const int W = 240, H = 180;
    const unsigned flags = NRM_FB_COLOR_SRGB8 | NRM_FB_NORMALS;
    size_t compared = 0, off_by_one = 0, rsqrt_normals_off = 0;
    for (size_t si = 0; si < sizeof scenes / sizeof scenes[0]; si++) {
        nrm_scene *s = load_scene(scenes[si]);
        for (int n = 0; n < NRM_NORMALIZER_COUNT; n++) {
            nrm_raster_tuning t = nrm_raster_tuning_default();
            nrm_raster_options o = nrm_raster_defaults();
            o.kernel.method = (nrm_method){NRM_SPAN_NLERP, (nrm_normalizer)n};
            o.threads = 2;
            o.tuning = &t;
            nrm_framebuffer *twin = nrm_framebuffer_create_with(W, H, flags);
            t.simd = NRM_SIMD_PORTABLE;
            assert_int_equal(nrm_render(s, &o, twin, NULL), NRM_OK);
            for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
                if (!nrm_simd_supported((nrm_simd)p))
                    continue;
                nrm_framebuffer *fb = nrm_framebuffer_create_with(W, H, flags);
                t.simd = (nrm_simd)p;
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
    print_message("%zu frames against the portable twin's, %zu bytes 1 level off and %zu normal components "
                  "otherwise (rsqrt)\n", compared, off_by_one, rsqrt_normals_off);
    assert_true(compared >= 5 * NRM_NORMALIZER_COUNT);
    assert_true(rsqrt_normals_off > 0 || !nrm_simd_supported(NRM_SIMD_SSE2));
}

/* A framebuffer keeps its render threads between renders (crew.h): one
 * framebuffer drawn at 3, 1, 12, 2, 5, 2 and 4 threads in turn, its crew
 * growing and its workers sitting out a render, gives the one-thread image
 * each time, whether each thread sets up the frame (up to
 * NRM_RASTER_SETUP_COPIES_ threads, within the tuning's setup_copies_bytes) or one
 * does, in one chunk or in chunks of 7, and whether its workers still look
 * for the next render (crew.c's SPIN_NS) or sleep, 1 ms after the last. */
static void test_kept_threads_any_count(void **state)
{
    (void)state;
    nrm_scene *s = load_scene("data/torus.gltf");
    const int threads[7] = {3, 1, 12, 2, 5, 2, 4}, W = 120, H = 397;
    assert_true(12 > NRM_RASTER_SETUP_COPIES_ && 12 <= (H + NRM_STRIP_ROWS_ - 1) / NRM_STRIP_ROWS_); /* 12 bands, one setup */
    nrm_raster_tuning t = nrm_raster_tuning_default();
    nrm_raster_options o = nrm_raster_defaults();
    o.tuning = &t;
    nrm_framebuffer *one = nrm_framebuffer_create_with(W, H, NRM_FB_COLOR_SRGB8),
                    *fb = nrm_framebuffer_create_with(W, H, NRM_FB_COLOR_SRGB8);
    assert_int_equal(nrm_render(s, &o, one, NULL), NRM_OK);
    for (int i = 0; i < 14; i++) {
        t.setup_chunk = i < 7 ? NRM_SETUP_CHUNK_ : 7;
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
    t.setup_chunk = NRM_SETUP_CHUNK_;
    /* past the copies' memory budget, two threads share one setup */
    t.setup_copies_bytes = 0;
    nrm_framebuffer *shared = nrm_framebuffer_create_with(W, H, NRM_FB_COLOR_SRGB8);
    o.threads = 2;
    assert_int_equal(nrm_render(s, &o, shared, NULL), NRM_OK);
    assert_memory_equal(nrm_framebuffer_srgb8(one), nrm_framebuffer_srgb8(shared), 3 * W * H);
    assert_true(shared->setup_scratch[0][NRM_SCR_TRIS_].cap == 0 && shared->scratch[NRM_SCR_TRIS_].cap > 0);
    assert_true(fb->setup_scratch[0][NRM_SCR_TRIS_].cap > 0);
    nrm_framebuffer_destroy(shared);
    nrm_framebuffer_destroy(one);
    nrm_framebuffer_destroy(fb);
    nrm_scene_destroy(s);
}

/* Every thread count draws a strip's triangles in scene order: two
 * coplanar quads, a red mesh then a green one, draw red where they overlap
 * (the depth test passes the nearer only, and neither is), at 1 to 4
 * threads, in one chunk and in chunks of 1 and 3 triangles. */
static void test_threads_keep_scene_order(void **state)
{
    (void)state;
    nrm_scene *s = nrm_scene_create();
    const float pos[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, nrm[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const float id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const uint32_t ix[6] = {0, 1, 2, 0, 2, 3};
    const nrm_material red = {{1, 0, 0}, {0, 0, 0}, {0, 0, 0}, 1, 0}, green = {{0, 1, 0}, {0, 0, 0}, {0, 0, 0}, 1, 0};
    assert_int_equal(nrm_scene_add_material(s, &red), NRM_OK);
    assert_int_equal(nrm_scene_add_material(s, &green), NRM_OK);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 4, ix, 2, id, 0), NRM_OK);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 4, ix, 2, id, 1), NRM_OK);
    assert_int_equal(nrm_scene_frame_camera(s), NRM_OK);
    assert_int_equal(nrm_scene_add_default_light(s), NRM_OK);
    const int W = 64, H = 64;
    const size_t chunks[3] = {NRM_SETUP_CHUNK_, 1, 3};
    nrm_framebuffer *fb = nrm_framebuffer_create_with(W, H, NRM_FB_COLOR_SRGB8);
    for (int c = 0; c < 3; c++)
        for (int threads = 1; threads <= 4; threads++) {
            nrm_raster_tuning t = nrm_raster_tuning_default();
            t.setup_chunk = chunks[c];
            nrm_raster_options o = nrm_raster_defaults();
            o.threads = threads;
            o.tuning = &t;
            o.clear = 1;
            assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
            const uint8_t *px = nrm_framebuffer_srgb8(fb);
            size_t covered = 0;
            for (int i = 0; i < W * H; i++) {
                if (px[3 * i + 1] != 0)
                    fail_msg("threads %d, chunks of %zu: pixel %d is green", threads, chunks[c], i);
                covered += px[3 * i] != 0;
            }
            assert_true(covered > (size_t)(W * H / 8));
        }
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
        nrm_raster_tuning t = nrm_raster_tuning_default();
        t.setup_chunk = chunks[i];
        nrm_raster_options o = nrm_raster_defaults();
        o.threads = 2;
        o.tuning = &t;
        fb[i] = nrm_framebuffer_create(W, H);
        nrm_render_stats st;
        assert_int_equal(nrm_render(s, &o, fb[i], &st), NRM_OK);
        drawn[i] = st.triangles_drawn;
        assert_true(drawn[i] > 1000 && drawn[i] == drawn[0]);
        assert_true(fb[i]->scratch[NRM_SCR_TRIS_].cap <= (chunks[i] + NRM_CLIP_MAXV_) * sizeof(nrm_rtri_));
    }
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
                nrm_raster_tuning t = nrm_raster_tuning_default();
                t.setup_chunk = chunked ? 7 : NRM_SETUP_CHUNK_;
                nrm_raster_options o = nrm_raster_defaults();
                o.threads = threads;
                o.tuning = &t;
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
            nrm_raster_tuning t = nrm_raster_tuning_default();
            t.defer_spans = limits[i];
            t.defer_ids = i == 1 ? 50 : UINT32_MAX;
            nrm_raster_options o = nrm_raster_defaults();
            o.tuning = &t;
            assert_int_equal(nrm_method_parse(methods[m], &o.kernel.method), NRM_OK);
            o.threads = 2;
            fb[i] = nrm_framebuffer_create(W, H);
            assert_int_equal(nrm_render(s, &o, fb[i], &st[i]), NRM_OK);
        }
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
    /* spans of hundreds of pixels: fused, but rsqrt's past NRM_FUSE_RSQRT_MAX_PX_ (the span stage's) */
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_thread_count_invariance),
        cmocka_unit_test(test_kept_threads_any_count),
        cmocka_unit_test(test_every_path_draws_the_portable_frame),
        cmocka_unit_test(test_threads_keep_scene_order),
        cmocka_unit_test(test_chunks_change_nothing),
        cmocka_unit_test(test_band_clear_is_a_clear),
        cmocka_unit_test(test_deferral_changes_nothing),
        cmocka_unit_test(test_pixel_loop_normals_are_nrm_span),
        cmocka_unit_test(test_every_method_every_scene),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
