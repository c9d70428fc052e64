/* test_diff.c - `shellrender diff` on images made for the purpose, with
 * known differences: every reported figure checked, and every exit code. */
#include <stdlib.h>
#include <string.h>
#include "io/image_io.h"
#include "testing.h"

static char out[8192];

static int run(const char *args)
{
    const char *bin = getenv("SHELLRENDER") ? getenv("SHELLRENDER") : "./shellrender";
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s %s 2>/dev/null", bin, args);
    FILE *p = popen(cmd, "r");
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void write_png(const char *path, int w, int h, const unsigned char *rgb)
{
    image_rgb8 im = {w, h, rgb};
    char err[128];
    assert_int_equal(image_write_png(path, &im, err, sizeof err), 0);
}

/* 4x3 images: pixel (1, 2) differs by 3 levels in G, pixel (3, 0) by 1 in R. */
static void make_pair(void)
{
    unsigned char a[36], b[36];
    for (int i = 0; i < 36; i++) a[i] = b[i] = (unsigned char)(10 * i);
    b[3 * (2 * 4 + 1) + 1] += 3;
    b[3 * (0 * 4 + 3) + 0] -= 1;
    write_png("build/diff-a.png", 4, 3, a);
    write_png("build/diff-b.png", 4, 3, b);
}

static double field(const char *key)
{
    char k[64];
    snprintf(k, sizeof k, "\"%s\": ", key);
    const char *p = strstr(out, k);
    if (!p) fail_msg("no %s in %s", key, out);
    return atof(p + strlen(k));
}

static void test_figures(void **state)
{
    (void)state;
    make_pair();
    assert_int_equal(run("diff build/diff-a.png build/diff-b.png --json -o build/diff-heat.png"), 2);
    double rms = sqrt((9.0 + 1.0) / (255.0 * 255.0) / 36.0);
    assert_le(fabs(field("mean_error") - 4.0 / 255 / 36), 1e-8, "mean");
    assert_le(fabs(field("rms_error") - rms), 1e-8, "rms");
    assert_le(fabs(field("peak_snr") - 20 * log10(1 / rms)), 1e-3, "psnr");
    assert_le(fabs(field("max_error") - 3.0 / 255), 1e-7, "max");
    assert_non_null(strstr(out, "\"max_at\": [1, 2, \"G\"]"));
    assert_true(field("pixels_over_warn") == 2 && field("pixels_over_fail") == 1);
    assert_non_null(strstr(out, "\"result\": \"FAILURE\""));
    int w, h;
    float *heat;
    char err[128];
    assert_int_equal(image_read("build/diff-heat.png", &w, &h, &heat, err, sizeof err), 0);
    assert_true(w == 4 && h == 3 && heat[0] == 0 && heat[3 * (2 * 4 + 1) + 2] > 0); /* black, and blue at 3 levels */
    free(heat);
    /* the human form names the worst pixel and both values, as idiff does */
    assert_int_equal(run("diff build/diff-a.png build/diff-b.png"), 2);
    assert_non_null(strstr(out, "Comparing \"build/diff-a.png\" and \"build/diff-b.png\""));
    assert_non_null(strstr(out, "@ (1, 2, G)"));
    assert_non_null(strstr(out, "\nFAILURE\n"));
}

static void test_verdicts_and_exit_codes(void **state)
{
    (void)state;
    make_pair();
    assert_int_equal(run("diff build/diff-a.png build/diff-a.png"), 0);           /* PASS */
    assert_non_null(strstr(out, "\nPASS\n"));
    assert_int_equal(run("diff build/diff-a.png build/diff-b.png --failpercent 10"), 1); /* 1 of 12 fails: 8.3% */
    assert_int_equal(run("diff build/diff-a.png build/diff-b.png --fail 0.02"), 1);      /* 3 levels < 0.02 */
    assert_int_equal(run("diff build/diff-a.png build/diff-b.png --warn 0.02 --fail 0.02"), 0);
    unsigned char c[27] = {0};
    write_png("build/diff-c.png", 3, 3, c);
    assert_int_equal(run("diff build/diff-a.png build/diff-c.png"), 3);
    assert_int_equal(run("diff build/diff-a.png build/no-such.png"), 4);
    assert_int_equal(run("diff build/diff-a.png tests/malformed/simpleTriangle.bin"), 4);
    assert_int_equal(run("diff build/diff-a.png"), 64);
    assert_int_equal(run("diff build/diff-a.png build/diff-b.png --fail x"), 64);
}

/* EXR in, float precision kept. */
static void test_exr(void **state)
{
    (void)state;
    float a[12] = {0.25f, 0.5f, 0.75f, 1, 2, 3, 0, 0, 0, 1e-3f, 0, 0}, b[12];
    memcpy(b, a, sizeof a);
    b[9] += 1e-4f;
    image_rgbf ia = {2, 2, a}, ib = {2, 2, b};
    char err[128];
    assert_int_equal(image_write_exr("build/diff-a.exr", &ia, err, sizeof err), 0);
    assert_int_equal(image_write_exr("build/diff-b.exr", &ib, err, sizeof err), 0);
    int w, h;
    float *back;
    assert_int_equal(image_read("build/diff-a.exr", &w, &h, &back, err, sizeof err), 0);
    assert_true(w == 2 && h == 2);
    assert_memory_equal(back, a, sizeof a);
    free(back);
    assert_int_equal(run("diff build/diff-a.exr build/diff-b.exr --json"), 0); /* 1e-4 is under the 8-bit warn level */
    assert_int_equal(run("diff build/diff-a.exr build/diff-b.exr --json --warn 1e-5"), 1);
    assert_le(fabs(field("max_error") - 1e-4), 1e-9, "EXR max");
    assert_non_null(strstr(out, "\"max_at\": [1, 1, \"R\"]"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_figures),
        cmocka_unit_test(test_verdicts_and_exit_codes),
        cmocka_unit_test(test_exr),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
