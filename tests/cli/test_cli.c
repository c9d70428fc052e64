/* test_cli.c - shellrender's commands run as a user would run them
 * ($SHELLRENDER, default ./shellrender): formats, exit codes, one-line
 * errors that name the input; GNU-style help on every command; the old
 * spellings and their notes; --json and --csv to stdout and to files, and
 * the JSON's types; the defaults; progress only on a terminal. */
#define _GNU_SOURCE /* O_TMPFILE */
#include <math.h>
#include <png.h>
#include <stdlib.h>
#include <fcntl.h>
#include <string.h>
#include <unistd.h>
#include "nrm/methods.h"
#include <cjson/cJSON.h>
#include "nrm/version.h"
#include "testing.h"

static char out[1 << 20], err[4096];

/* Run shellrender with args; capture stdout and stderr; return the exit code. */
static int run(const char *args)
{
    const char *bin = getenv("SHELLRENDER") ? getenv("SHELLRENDER") : "./shellrender";
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s %s 2>build/test_cli.err", bin, args);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    int st = pclose(p);
    FILE *e = fopen("build/test_cli.err", "r");
    n = e ? fread(err, 1, sizeof err - 1, e) : 0;
    err[n] = '\0';
    if (e) fclose(e);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int count_lines(const char *s)
{
    int n = 0;
    for (; *s; s++) n += *s == '\n';
    return n;
}

static void test_methods_lists_every_method(void **state)
{
    (void)state;
    assert_int_equal(run("methods --csv"), 0);
    assert_int_equal(count_lines(out), 1 + (int)nrm_method_count());
    for (size_t i = 0; i < nrm_method_count(); i++) {
        char key[64];
        snprintf(key, sizeof key, "\n%s,", nrm_method_at(i)->name);
        assert_non_null(strstr(out, key));
    }
}

static void test_normalize_prints_nine_digits(void **state)
{
    (void)state;
    assert_int_equal(run("normalize --method classical 3,4,0"), 0);
    assert_string_equal(out, "0.600000024,0.800000012,0\n");
    assert_int_equal(run("normalize --method robust -- -1e38,1e38,-1e38"), 0);
    assert_string_equal(out, "-0.577350259,0.577350259,-0.577350259\n");
    assert_int_equal(run("normalize -2,0,0 --method newton"), 0); /* a leading minus is a number */
    assert_string_equal(out, "-1,0,0\n");
    assert_int_equal(run("normalize --method fastinv 0,0,0"), 0);
    assert_string_equal(out, "0,0,0\n");
    assert_int_equal(run("normalize --method rsqrt --simd portable 0,1e-30,0"), 0);
    assert_string_equal(out, "0,1,0\n");
}

static void test_span_rows_and_header(void **state)
{
    (void)state;
    assert_int_equal(run("span --method angular --from 2,0,0 --to 0,0,3 --pixels 3 --csv"), 0);
    const char *head = "i,t,x,y,z\n0,0,1,0,0\n1,0.5,0.707106";
    assert_true(strncmp(out, head, strlen(head)) == 0);
    assert_non_null(strstr(out, "\n2,1,"));
    assert_int_equal(count_lines(out), 4);
    assert_int_equal(run("span --method newton --from 1,0,0 --to 0,1,0 --pixels 8192"), 0);
    assert_int_equal(count_lines(out), 8192);
    assert_true(strncmp(out, "0,0,1,0,0\n", 10) == 0);
}

static void test_bad_input_one_line_and_exit_code(void **state)
{
    (void)state;
    const char *bad[] = {"normalize --method classical 1,2", "normalize --method nope 1,2,3",
                         "normalize --method slerp 1,2,3", "normalize --method classical 1,2,nanx",
                         "normalize --method classical 1,2,1e39", "span --method angular --from 1,0,0 --to 0,1,0",
                         "span --method angular --from 1,0,0 --to 0,1,0 --pixels 0",
                         "span --method angular --from 1,0,0 --to 0,1,0 --pixels 99999999999999999999",
                         "span --method angular --from 1,0 --to 0,1,0 --pixels 4", "frobnicate", "methods --bogus",
                         "table --angles 200"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = run(bad[i]);
        if (rc != 64 || count_lines(err) != 1 || out[0] != '\0' || strncmp(err, "shellrender", 11) != 0)
            fail_msg("'%s': exit %d, stderr '%s', stdout '%.40s'", bad[i], rc, err, out);
    }
    assert_int_equal(run("span --method angular --from 0,0,0 --to 0,1,0 --pixels 4"), 65);
    assert_non_null(strstr(err, "--from"));
    FILE *f = fopen("build/bad.exr", "wb"); /* an EXR magic number, then garbage: one line, from us */
    fputs("v/1\001garbage-garbage", f);
    fclose(f);
    assert_int_equal(run("diff build/bad.exr build/bad.exr"), 4);
    assert_int_equal(count_lines(err), 1);
    remove("build/bad.exr");
}

/* Fixed formats: exact decimal of the raw result, and their ranges enforced. */
static void test_fixed_formats(void **state)
{
    (void)state;
    assert_int_equal(run("normalize --format q2.13 0.3,0.4,0"), 0);
    /* (2458, 3277)/8192 normalized: 4915.56 and 6553.4 round to 4916 and 6553 */
    assert_string_equal(out, "0.60009765625,0.7999267578125,0\n");
    assert_int_equal(run("normalize --format q16.16 --method classical 300,-400,0"), 0);
    assert_string_equal(out, "0.600006103515625,-0.8000030517578125,0\n"); /* 39321.6, -52428.8 rounded */
    assert_int_equal(run("normalize --format q2.13 4,0,0"), 64); /* 4 is outside [-4, 4) */
    assert_non_null(strstr(err, "outside q2.13's range [-4, 4)"));
    /* the top of q16.16's range is no value of it: the message's range says so (it read [-32768, 32768]) */
    assert_int_equal(run("normalize --format q16.16 32768,0,0"), 64);
    assert_non_null(strstr(err, "component 32768 is outside q16.16's range [-32768, 32768)"));
    assert_int_equal(run("normalize --format q2.13 3.99999,0,0"), 64); /* in range, but rounds to its top */
    assert_non_null(strstr(err, "component 3.99998999 rounds to 4, outside q2.13's range [-4, 4)"));
    assert_int_equal(run("normalize --format q16.16 -32768,0,0"), 0);
    assert_string_equal(out, "-1,0,0\n");
    assert_int_equal(run("normalize --format q2.13 --method fastinv 1,0,0"), 64);
    assert_int_equal(run("span --format q2.13 --method angular-stable --from 1,0,0 --to 0,1,0 --pixels 3"), 0);
    assert_string_equal(out, "0,0,1,0,0\n1,0.5,0.7071533203125,0.7071533203125,0\n2,1,0,1,0\n");
    assert_int_equal(run("methods --csv"), 0);
    assert_non_null(strstr(out, "\nangular-stable,slerp,f32|q2.13|q16.16,"));
    assert_non_null(strstr(out, "\nrsqrt,nlerp,f32,"));
}

/* The seed paper's analytic example, with sqrt(96) exact. */
static void test_surface_example(void **state)
{
    (void)state;
    assert_int_equal(run("surface --x 2*s --y t^2 --z 4+2*s*t --at 2,1"), 0);
    assert_string_equal(out, "point 4,1,8\ndV/ds 2,0,2\ndV/dt 0,2,4\ncross -4,-8,4\nlength 9.79795897\n"
                             "normal -0.40824829,-0.816496581,0.40824829\n");
    assert_int_equal(run("surface --x 2*s --y 'sin(' --z 1 --at 2,1"), 64);
    assert_non_null(strstr(err, "--y"));
    assert_int_equal(run("surface --x s --y s --z 1 --at 0,0"), 65); /* dV/ds x dV/dt = 0 */
}

/* Scenes by name, by path, built in; bad ones fail in one line naming the file. */
static void test_scene_command(void **state)
{
    (void)state;
    assert_int_equal(run("scene"), 0);
    assert_non_null(strstr(out, "triangles 9024\n"));
    assert_int_equal(run("scene torus"), 0);
    assert_non_null(strstr(out, "triangles 4096\n"));
    assert_int_equal(run("scene data/Box.glb"), 0);
    assert_non_null(strstr(err, "has no camera"));
    assert_int_equal(run("scene cube-hard --normals smooth"), 0);
    assert_non_null(strstr(out, "vertices 8\n"));
    assert_int_equal(run("scene cube-hard --normals flat"), 0);
    assert_non_null(strstr(out, "vertices 24\n"));
    assert_int_equal(run("scene tests/malformed/invalid-primitive-indices.gltf"), 65);
    assert_int_equal(count_lines(err), 1);
    assert_non_null(strstr(err, "invalid-primitive-indices.gltf"));
    assert_int_equal(run("scene no-such-scene"), 66);
    assert_int_equal(run("scene torus --normals wobbly"), 64);
    assert_int_equal(run("scene 'bad name!'"), 64);
}

/* render: PNG and EXR that standard readers open, a summary line, and no
 * file at all when anything fails. */
static void test_render_command(void **state)
{
    (void)state;
    remove("build/cli.png");
    assert_int_equal(run("render -o build/cli.png --size 160x120 --threads 2"), 0);
    assert_non_null(strstr(out, "160x120, "));
    assert_non_null(strstr(out, " pixels shaded ("));
    assert_non_null(strstr(out, " passed the depth test), "));
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    assert_true(png_image_begin_read_from_file(&im, "build/cli.png"));
    assert_true(im.width == 160 && im.height == 120);
    im.format = PNG_FORMAT_RGB;
    unsigned char *px = malloc(PNG_IMAGE_SIZE(im));
    assert_true(png_image_finish_read(&im, NULL, px, 0, NULL));
    assert_true(px[0] == 0 && px[3 * (60 * 160 + 80)] > 50); /* black corner, lit centre */
    free(px);
    assert_int_equal(run("render torus -o build/cli.exr --size 64x48 --normals-out build/cli-n.exr --method angular-stable --format q2.13"), 0);
    assert_int_equal(system("exrheader build/cli.exr >/dev/null && exrheader build/cli-n.exr >/dev/null"), 0);
    const char *bad[] = {"render --size 100000x10 -o build/bad.png", "render --size 0x10 -o build/bad.png",
                         "render -o build/bad.jpg", "render --method rsqrt --format q2.13 -o build/bad.png",
                         "render --threads 0 -o build/bad.png", "render no-such-scene -o build/bad.png"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = run(bad[i]);
        if ((rc != 64 && rc != 66) || count_lines(err) != 1 || access("build/bad.png", F_OK) == 0)
            fail_msg("'%s': exit %d, stderr '%s'", bad[i], rc, err);
    }
    /* render loads no GL library (glref/ loads its backend only where a command draws with GL); ref does */
    const char *bin = getenv("SHELLRENDER") ? getenv("SHELLRENDER") : "./shellrender";
    char cmd[512];
    const char *loaded = "2>&1 | grep 'file=' | grep -q -E 'libOSMesa|libLLVM|libEGL|libgallium'";
    snprintf(cmd, sizeof cmd, "LD_DEBUG=files %s render --size 8x8 -o build/cli.png %s", bin, loaded);
    assert_int_not_equal(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "LD_DEBUG=files %s ref --size 8x8 -o build/cli.png %s", bin, loaded);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(run("render -o build/no-such-dir/x.png --size 8x8"), 73);
    assert_non_null(strstr(err, "build/no-such-dir/x.png"));
    assert_int_equal(system("ls build/no-such-dir 2>/dev/null | grep -q ."), 256);
}

/* The integer pipeline: render --pipeline integer and bake, their bad input;
 * and render --pipeline fpu, the float pipeline on the same baked scene. */
static void test_integer_pipeline_commands(void **state)
{
    (void)state;
    remove("build/cli-fx.png");
    remove("build/cli-bake.c");
    assert_int_equal(run("render sphere-coarse --pipeline integer -o build/cli-fx.png"), 0);
    assert_non_null(strstr(out, "160x128, integer pipeline, "));
    assert_non_null(strstr(out, "0 triangles not drawable (classical, q2.13)"));
    unsigned spans = 0, skipped = 0; /* the highlight bound: sphere-coarse's lit side away from its highlight */
    const char *sp = strstr(out, "pipeline, ");
    assert_true(sp && sscanf(sp, "pipeline, %u spans (%u skipped the specular)", &spans, &skipped) == 2);
    assert_true(skipped > spans / 4 && skipped < spans);
    assert_int_equal(run("bake sphere-coarse --size 96x64 -o build/cli-bake.c"), 0);
    assert_non_null(strstr(out, "96x64, 45 vertices, 48 triangles"));
    assert_int_equal(system("cc -std=c11 -Wall -Wextra -Wpedantic -Werror -Ilib -c build/cli-bake.c -o build/cli-bake.o"), 0);
    assert_int_equal(run("render sphere-coarse --pipeline fpu --method fastinv -o build/cli-fx.png"), 0);
    assert_non_null(strstr(out, "160x128, fpu pipeline, "));
    assert_non_null(strstr(out, "0 triangles not drawable (fastinv, f32)"));
    assert_non_null(strstr(out, " spans (0 skipped the specular), ")); /* the float pipeline takes every highlight */
    const char *bad[] = {"render --pipeline integer -o build/bad.exr", "render --pipeline fast -o build/bad.png",
                         "render --pipeline fpu --method quadratic -o build/bad.png",
                         "render --pipeline fpu --format q2.13 -o build/bad.png",
                         "render --pipeline fpu --method auto --tolerance 0.5lv --target m4f -o build/bad.png",
                         "render --pipeline integer --size 640x480 -o build/bad.png",
                         "render --pipeline integer --method rsqrt -o build/bad.png",
                         "render --pipeline integer --method auto --tolerance 0.5lv -o build/bad.png",
                         "render --costs build/x -o build/bad.png", "render --pipeline integer --method auto --tolerance 0.5lv "
                                                                     "--costs build/no-such-costs -o build/bad.png",
                         "bake sphere-coarse -o build/bad.txt", "bake sphere-coarse", "bake sphere-coarse --size 600x10 -o build/bad.c",
                         "bake sphere-coarse --costs build/x -o build/bad.c", "bake no-such-scene -o build/bad.c"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = run(bad[i]);
        if ((rc != 64 && rc != 66) || count_lines(err) != 1 || out[0] || access("build/bad.png", F_OK) == 0 ||
            access("build/bad.c", F_OK) == 0)
            fail_msg("'%s': exit %d, stderr '%s'", bad[i], rc, err);
    }
}

/* --method auto on render and compare: the shares it chose, and its budget kept. */
static void test_auto_commands(void **state)
{
    (void)state;
    assert_int_equal(run("render torus --method auto --tolerance 0.1deg -o build/auto.png --size 96x72"), 0);
    assert_non_null(strstr(out, "\nauto: "));
    assert_non_null(strstr(out, "% of spans"));
    assert_int_equal(run("compare torus --method auto --tolerance 0.5lv --size 64x48 --rounds 1 --method classical,newton"), 0);
    assert_non_null(strstr(out, "\nauto "));
    assert_non_null(strstr(out, "fastest single method within the budget"));
    const char *row = strstr(out, "\nauto "), *eol = row ? strchr(row + 1, '\n') : NULL;
    assert_true(row && eol && strncmp(eol - 13, "within budget", 13) == 0);
    const char *bad[] = {"render --tolerance 1deg -o build/x.png",
                         "render --method auto --tolerance 1 -o build/x.png", "render --method auto --tolerance -1deg -o build/x.png"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        assert_int_equal(run(bad[i]), 64);
}

static void test_table_runs(void **state)
{
    (void)state;
    assert_int_equal(run("table --angles 45 --pixels 64 --pairs 2 --csv"), 0);
    assert_int_equal(count_lines(out), 1 + (int)nrm_method_count());
    assert_non_null(strstr(out, "\nangular-stable,f32,64,45,"));
    assert_int_equal(run("table --angles 45 --pixels 64 --pairs 2 --csv --format q2.13"), 0);
    assert_non_null(strstr(out, "\nangular-stable,q2.13,64,45,"));
    assert_null(strstr(out, "\nrsqrt,"));
}

/* bench: a short run writes its CSV and JSON (one row per method, format,
 * angle and span, the baselines included); bad options write nothing. */
static void test_bench_outputs(void **state)
{
    (void)state;
    unlink("build/test_bench.csv");
    unlink("build/test_bench.json");
    assert_int_equal(run("bench --method classical,quadratic --format f32,q16.16 --pixels 8,16 --angles 10,45 --rounds 1 "
                         "--csv build/test_bench.csv --json build/test_bench.json"), 0);
    assert_non_null(strstr(out, "headlines"));
    FILE *f = fopen("build/test_bench.csv", "r");
    assert_non_null(f);
    char line[1024];
    int rows = 0, quadratic_fixed = 0;
    double classical45 = -1, quadratic45 = -1; /* worst angle to nlerp at 45 deg, 16 px */
    while (fgets(line, sizeof line, f)) {
        rows++;
        quadratic_fixed += strncmp(line, "quadratic,q16.16,method,", 24) == 0;
        char *fld[24], *p = line;
        int nf = 0;
        while (nf < 24 && (fld[nf] = strsep(&p, ",")) != NULL) /* empty fields kept */
            nf++;
        if (rows > 1 && nf >= 13) {
            const char *name = fld[0], *fmt = fld[1];
            double psi = atof(fld[3]), px = atof(fld[4]), ns = atof(fld[5]);
            assert_true(ns > 0); /* a time, and finite ratios to every baseline */
            assert_true(fld[6][0] == '\0' || atof(fld[6]) > 0); /* the setup-free time: positive, or not measured */
            for (int k = 7; k <= 10; k++)
                assert_true(isfinite(atof(fld[k])));
            if (psi == 45 && px == 16 && strcmp(fmt, "f32") == 0) {
                if (strcmp(name, "classical") == 0) classical45 = atof(fld[12]);
                if (strcmp(name, "quadratic") == 0) quadratic45 = atof(fld[12]);
            }
        }
    }
    fclose(f);
    /* measured in the run: nlerp itself is within rounding of nlerp, the parabola is not */
    assert_true(classical45 >= 0 && classical45 < 1e-3);
    assert_true(quadratic45 > 0.05);
    /* header + (2 methods x 2 formats + classical-3div + 3 baselines) x 2 angles x 2 spans */
    assert_int_equal(rows, 1 + 8 * 2 * 2);
    assert_int_equal(quadratic_fixed, 4);
    assert_int_equal(access("build/test_bench.json", F_OK), 0);
    assert_int_equal(run("bench --plot build/test_bench.jpg"), 64);
    char *path = strdup(getenv("PATH") ? getenv("PATH") : "/usr/bin:/bin");
    setenv("PATH", "/nonexistent", 1); /* no gnuplot: refused before the run, nothing written */
    unlink("build/test_bench_nogp.svg");
    assert_int_equal(run("bench --plot build/test_bench_nogp.svg"), 69);
    setenv("PATH", path, 1);
    free(path);
    assert_non_null(strstr(err, "gnuplot"));
    assert_int_equal(access("build/test_bench_nogp.svg", F_OK), -1);
    assert_int_equal(run("bench --method classical,nope"), 64);
    assert_int_equal(run("bench --format f32,q9.9"), 64);
    assert_int_equal(run("bench --pixels 1"), 64);
    assert_int_equal(run("bench --angles 200"), 64);
    assert_int_equal(count_lines(err), 1);
}

/* --version, help COMMAND, extensions in any case, the thread count's grammar. */
static void test_conventions(void **state)
{
    (void)state;
    assert_int_equal(run("--version"), 0);
    assert_true(strncmp(out, "shellrender " NRM_VERSION_STRING " (libnormal ", 20) == 0 && count_lines(out) == 1);
    static char help[sizeof out];
    assert_int_equal(run("render --help"), 0);
    memcpy(help, out, sizeof out);
    assert_int_equal(run("help render"), 0);
    assert_string_equal(out, help);
    assert_int_equal(run("help no-such-command"), 64);
    assert_true(count_lines(err) == 1 && strstr(err, "no-such-command"));
    assert_int_equal(run("render sphere-coarse --size 40x30 --threads 1 -o build/cli-upper.PNG"), 0);
    assert_non_null(strstr(out, "(classical, f32, 1 thread) -> build/cli-upper.PNG"));
    FILE *f = fopen("build/cli-upper.PNG", "rb");
    unsigned char sig[8] = {0};
    assert_non_null(f);
    assert_int_equal(fread(sig, 1, 8, f), 8);
    fclose(f);
    assert_memory_equal(sig, "\x89PNG\r\n\x1a\n", 8);
    assert_int_equal(run("render sphere-coarse --size 40x30 --threads 2 -o build/cli-upper.EXR"), 0);
    assert_non_null(strstr(out, "2 threads)"));
    assert_int_equal(system("exrheader build/cli-upper.EXR >/dev/null"), 0);
    /* a named method in a format it lacks is refused, as normalize and span refuse it */
    assert_int_equal(run("compare --format q2.13 --method fastinv"), 64);
    assert_true(count_lines(err) == 1 && strstr(err, "fastinv does not run in q2.13") && out[0] == '\0');
    assert_int_equal(run("bench --format f32,q16.16 --method classical,rsqrt --rounds 1"), 64);
    assert_true(count_lines(err) == 1 && strstr(err, "rsqrt does not run in q16.16"));
    /* an output that cannot be written fails before the run, with nothing on stdout */
    assert_int_equal(run("bench --csv /nonexistent/x.csv --pixels 8 --angles 30 --rounds 1"), 73);
    assert_true(count_lines(err) == 1 && strstr(err, "/nonexistent/x.csv") && out[0] == '\0');
    assert_int_equal(run("render ./data --size 40x30 -o build/never.png"), 66); /* a directory is no scene */
    assert_true(count_lines(err) == 1 && strstr(err, "not a regular file") && access("build/never.png", F_OK) != 0);
    assert_int_equal(run("render tests/malformed/huge-positions.gltf --size 40x30 -o build/never.png"), 65);
    assert_true(strstr(err, "positions reach 3.4e+38") != NULL && access("build/never.png", F_OK) != 0);
    assert_int_equal(run("render sphere-coarse --size 40x30 -o /nonexistent/x.png"), 73);
    assert_true(count_lines(err) == 1 && strstr(err, "/nonexistent/x.png") && out[0] == '\0');
}

/* Every --json output parses (cJSON), whatever the names in it. */
static void test_json_outputs_parse(void **state)
{
    (void)state;
    assert_int_equal(run("compare sphere-coarse --method classical,quadratic --size 40x30 --rounds 1 --json"), 0);
    cJSON *o = cJSON_Parse(out);
    assert_non_null(o);
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(o, "rows");
    assert_int_equal(cJSON_GetArraySize(rows), 2);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(rows, 0), "method")->valuestring, "classical");
    const cJSON *psnr = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(rows, 0), "own"), "psnr");
    assert_true(cJSON_IsNumber(psnr) || cJSON_IsNull(psnr));
    cJSON_Delete(o);
    assert_int_equal(run("bench --method classical --format f32 --pixels 8 --angles 30 --rounds 1 --json build/cli-bench.json"), 0);
    FILE *f = fopen("build/cli-bench.json", "r");
    assert_non_null(f);
    size_t n = fread(out, 1, sizeof out - 1, f);
    out[n] = '\0';
    fclose(f);
    o = cJSON_Parse(out);
    assert_non_null(o);
    assert_true(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(o, "cells")) >= 4);
    cJSON_Delete(o);
}

/* The GL race: compare's JSON says how it timed; --threads ties llvmpipe's
 * threads; --gl egl draws what --gl osmesa draws, with no display; a bad
 * --gl is a usage error that writes nothing. */
static void test_gl_backends_and_race(void **state)
{
    (void)state;
    const char *backends[] = {"osmesa", "egl"};
    for (int b = 0; b < 2; b++) {
        char args[256];
        snprintf(args, sizeof args, "compare sphere-coarse --method classical --size 64x48 --rounds 2 --threads 1 --gl %s --json",
                 backends[b]);
        assert_int_equal(run(args), 0);
        cJSON *o = cJSON_Parse(out);
        assert_non_null(o);
        assert_string_equal(cJSON_GetObjectItemCaseSensitive(o, "gl_backend")->valuestring, backends[b]);
        assert_true(cJSON_GetObjectItemCaseSensitive(o, "llvmpipe_threads")->valuedouble == 1); /* a number */
        assert_true(cJSON_IsNumber(cJSON_GetObjectItemCaseSensitive(o, "llvmpipe_threads")));
        assert_true(cJSON_IsBool(cJSON_GetObjectItemCaseSensitive(o, "perspective")));
        assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(o, "clear_timed")));
        assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(o, "readback_timed")));
        assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(o, "interleaved")));
        assert_true(cJSON_GetObjectItemCaseSensitive(o, "gl_timed_vs_error_max_levels")->valuedouble <= 1);
        assert_true(cJSON_GetObjectItemCaseSensitive(o, "gl_frame_ms")->valuedouble > 0);
        assert_true(cJSON_GetObjectItemCaseSensitive(o, "gl_error_path_frame_ms")->valuedouble > 0);
        cJSON_Delete(o);
        snprintf(args, sizeof args, "ref torus --size 64x48 --gl %s -o build/cli-ref-%s.png", backends[b], backends[b]);
        assert_int_equal(run(args), 0);
    }
    assert_int_equal(system("cmp -s build/cli-ref-osmesa.png build/cli-ref-egl.png"), 0);
    remove("build/bad.png");
    assert_int_equal(run("ref --gl glx -o build/bad.png"), 64);
    assert_true(count_lines(err) == 1 && strstr(err, "glx") && access("build/bad.png", F_OK) != 0);
}

/* normalize takes the special inputs of README's table, as words. */
static void test_normalize_special_inputs(void **state)
{
    (void)state;
    assert_int_equal(run("normalize nan,0,0"), 0);
    assert_string_equal(out, "nan,nan,nan\n");
    assert_int_equal(run("normalize inf,0,0"), 0);
    assert_string_equal(out, "1,0,0\n");
    assert_int_equal(run("normalize -inf,1,2"), 0);
    assert_string_equal(out, "-1,0,0\n");
    assert_int_equal(run("normalize max,max,max"), 0);
    assert_string_equal(out, "0.577350259,0.577350259,0.577350259\n");
    assert_int_equal(run("normalize --method newton max,0,0"), 0);
    assert_int_equal(run("normalize nanx,0,0"), 64);
    assert_int_equal(run("span --method classical --from nan,0,0 --to 0,1,0 --pixels 3"), 64); /* only normalize */
}

/* A KILL during the final write leaves nothing: the output is an unnamed file
 * until it is complete (O_TMPFILE). */
static void test_kill_leaves_nothing(void **state)
{
    (void)state;
    const char *bin = getenv("SHELLRENDER") ? getenv("SHELLRENDER") : "./shellrender";
    char cmd[1024];
    assert_int_equal(system("rm -rf build/killed && mkdir -p build/killed"), 0);
    int probe = open("build/killed", O_TMPFILE | O_WRONLY, 0600);
    if (probe < 0) { /* a filesystem without unnamed files: the temporary-name scheme, which a KILL can leave */
        print_message("skipped: build/ has no O_TMPFILE\n");
        return;
    }
    close(probe);
    snprintf(cmd, sizeof cmd,
             "%s render sphere-16k --size 6000x6000 -o build/killed/big.png >/dev/null 2>&1 & p=$!; sleep 1.5; kill -9 $p; "
             "wait $p 2>/dev/null; test -z \"$(ls -A build/killed | grep -v '^big.png$')\"", bin);
    assert_int_equal(system(cmd), 0);
}


/* An output over what is not a regular file is refused (exit 73, one line
 * naming it, nothing changed) unless --force, which replaces a symbolic link
 * itself, never its target; a temporary that a KILL left (OUT.tmpPID, that
 * PID gone) is removed by the next run, another's that still runs is not. */
static void test_outputs_not_regular(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf build/outs && mkdir -p build/outs && echo target > build/outs/target.png && "
                            "ln -s target.png build/outs/link.png && mkfifo build/outs/fifo.png"), 0);
    assert_int_equal(run("render --size 8x8 -o build/outs/link.png"), 73);
    assert_non_null(strstr(err, "build/outs/link.png: is a symbolic link"));
    assert_int_equal(count_lines(err), 1);
    assert_int_equal(run("render --size 8x8 -o build/outs/fifo.png"), 73);
    assert_non_null(strstr(err, "is a FIFO"));
    assert_int_equal(run("normalize --json=/dev/null 1,0,0"), 73);
    assert_non_null(strstr(err, "/dev/null: is a character device"));
    assert_int_equal(system("test -L build/outs/link.png && test \"$(cat build/outs/target.png)\" = target"), 0);
    assert_int_equal(run("render --size 8x8 -q --force -o build/outs/link.png"), 0);
    assert_int_equal(system("test -f build/outs/link.png && ! test -L build/outs/link.png && "
                            "test \"$(cat build/outs/target.png)\" = target"), 0);
    char cmd[256];
    snprintf(cmd, sizeof cmd, "touch build/outs/out.png build/outs/out.png.tmp99999999 build/outs/out.png.tmp%ld",
             (long)getpid());
    assert_int_equal(system(cmd), 0);
    assert_int_equal(run("render --size 8x8 -q -o build/outs/out.png"), 0);
    snprintf(cmd, sizeof cmd, "! test -e build/outs/out.png.tmp99999999 && test -e build/outs/out.png.tmp%ld", (long)getpid());
    assert_int_equal(system(cmd), 0);
}


/* The command names, from `shellrender --help`'s Commands section. */
static int command_names(char names[][32], int cap)
{
    assert_int_equal(run("--help"), 0);
    const char *p = strstr(out, "\nCommands:\n");
    assert_non_null(p);
    p += strlen("\nCommands:\n");
    int n = 0;
    while (n < cap && strncmp(p, "  ", 2) == 0 && p[2] != ' ') {
        int len = (int)strcspn(p + 2, " ");
        snprintf(names[n++], 32, "%.*s", len, p + 2);
        p = strchr(p, '\n') + 1;
    }
    return n;
}

/* GNU-style help on every command, -h and --help alike: a synopsis, one
 * line of description, the options one a line (the shared ones too), the
 * exit codes; `help CMD` prints the same, and no line runs past 100
 * columns.  A command without -h fails here. */
static void test_help_on_every_command(void **state)
{
    (void)state;
    char names[32][32], args[128];
    static char help[sizeof out];
    int n = command_names(names, 32);
    assert_true(n >= 13);
    for (int i = 0; i <= n; i++) {
        const char *cmd = i < n ? names[i] : "bench --frames";
        snprintf(args, sizeof args, "%s --help", cmd);
        if (run(args) != 0 || err[0])
            fail_msg("'%s': exit non-zero or stderr '%s'", args, err);
        memcpy(help, out, sizeof out);
        snprintf(args, sizeof args, "%s -h", cmd);
        if (run(args) != 0 || strcmp(out, help) != 0)
            fail_msg("'%s' is not '%s --help'", args, cmd);
        char usage[64];
        snprintf(usage, sizeof usage, "Usage: shellrender %s ", cmd);
        if (strncmp(help, usage, strlen(usage)) != 0 || !strstr(help, "\nOptions:\n") || !strstr(help, "\n  -h, --help ") ||
            !strstr(help, "\nExit status:\n  0   ") || !strstr(help, "\n  64  usage: "))
            fail_msg("'%s --help' is not GNU style:\n%s", cmd, help);
        const char *second = strchr(help, '\n') + 1;
        if (*second == '\n' || *second == ' ')
            fail_msg("'%s --help' has no one-line description", cmd);
        for (const char *l = help; *l; l = strchr(l, '\n') + 1)
            if (strcspn(l, "\n") > 100)
                fail_msg("'%s --help': a line of %zu columns: %.60s...", cmd, strcspn(l, "\n"), l);
        if (i < n) {
            snprintf(args, sizeof args, "help %s", cmd);
            assert_int_equal(run(args), 0);
            assert_string_equal(out, help);
        }
    }
    assert_int_equal(run(""), 64); /* no command: one line, and where to look */
    assert_true(count_lines(err) == 1 && strstr(err, "--help") && out[0] == '\0');
}

/* The old spellings work for this release, each with a one-line note on
 * stderr after the options are read; --quiet silences the notes. */
static void test_old_spellings(void **state)
{
    (void)state;
    static const struct { const char *old, *now, *note; } cases[] = {
        {"bench --methods classical --formats f32 --spans 8 --angles 30 --rounds 1 --csv",
         "bench --method classical --format f32 --pixels 8 --angles 30 --rounds 1 --csv", "--spans"},
        {"bench --frames --scenes sphere-coarse --sizes 16x12 --methods classical --threads 1 --rounds 1 --csv",
         "bench --frames sphere-coarse --size 16x12 --method classical --threads 1 --rounds 1 --csv", "--scenes"},
        {"compare sphere-coarse --methods classical --formats f32 --repeat 1 --size 16x12 --csv",
         "compare sphere-coarse --method classical --format f32 --rounds 1 --size 16x12 --csv", "--repeat"},
    };
    static char now[sizeof out];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        assert_int_equal(run(cases[i].now), 0);
        assert_string_equal(err, "");
        memcpy(now, out, sizeof out);
        assert_int_equal(run(cases[i].old), 0);
        if (!strstr(err, cases[i].note) || !strstr(err, "old spelling") || count_lines(err) != 3)
            fail_msg("'%s': notes '%s'", cases[i].old, err);
        assert_int_equal(count_lines(out), count_lines(now)); /* the same rows (timings apart) */
        for (const char *l = err; *l; l = strchr(l, '\n') + 1)
            assert_true(strncmp(l, "shellrender ", 12) == 0);
        char quiet[512];
        snprintf(quiet, sizeof quiet, "%s --quiet", cases[i].old);
        assert_int_equal(run(quiet), 0);
        assert_string_equal(err, "");
    }
}

static char *slurp(const char *path)
{
    static char buf[1 << 20];
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

/* --json and --csv: to stdout bare, with -, or into a FILE (then the text
 * stays on stdout); a FILE after a space only when it ends in .json or .csv,
 * so that diff's images are not taken for it; both on stdout is a usage
 * error; an unwritable FILE is refused before the work, with nothing
 * written. */
static void test_json_and_csv_destinations(void **state)
{
    (void)state;
    assert_int_equal(run("methods --json"), 0);
    static char first[sizeof out];
    memcpy(first, out, sizeof out);
    cJSON *o = cJSON_Parse(out);
    assert_non_null(o);
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(o, "rows")), (int)nrm_method_count());
    cJSON_Delete(o);
    assert_int_equal(run("methods --json -"), 0);
    assert_string_equal(out, first);
    remove("build/cli-m.json");
    assert_int_equal(run("methods --json build/cli-m.json"), 0);
    assert_true(strncmp(out, "classical ", 10) == 0); /* the text, on stdout */
    assert_string_equal(slurp("build/cli-m.json"), first);
    assert_int_equal(system("ls build | grep -q 'cli-m.json.tmp'"), 256); /* no temporary left */
    remove("build/cli-m.data");
    assert_int_equal(run("methods --json=build/cli-m.data"), 0);
    assert_string_equal(slurp("build/cli-m.data"), first);
    assert_int_equal(run("methods --json build/cli-m.data"), 64); /* not .json: an operand, which methods takes none of */
    assert_true(count_lines(err) == 1 && strstr(err, "--json=FILE"));
    assert_int_equal(run("methods --csv"), 0);
    assert_true(strncmp(out, "name,model,formats,", 19) == 0 && count_lines(out) == 1 + (int)nrm_method_count());
    assert_int_equal(run("methods --csv build/cli-m.csv"), 0);
    assert_true(strncmp(slurp("build/cli-m.csv"), "name,model,formats,", 19) == 0);
    assert_int_equal(run("methods --json - --csv"), 64);
    assert_true(count_lines(err) == 1 && out[0] == '\0');
    assert_int_equal(run("methods --json /nonexistent/x.json"), 73);
    assert_true(count_lines(err) == 1 && strstr(err, "/nonexistent/x.json") && out[0] == '\0');
    remove("build/cli-r.png");
    assert_int_equal(run("render sphere-coarse --size 16x12 -o build/cli-r.png --json /nonexistent/x.json"), 73);
    assert_int_equal(access("build/cli-r.png", F_OK), -1); /* refused before anything was drawn */
    /* diff: --json before the images takes none of them */
    assert_int_equal(run("render sphere-coarse --size 16x12 --threads 1 -o build/cli-r.png"), 0);
    assert_int_equal(run("diff --json build/cli-r.png build/cli-r.png"), 0);
    o = cJSON_Parse(out);
    assert_non_null(o);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(o, "result")->valuestring, "PASS");
    cJSON_Delete(o);
    assert_int_equal(run("diff --csv build/cli-r.png build/cli-r.png"), 0);
    assert_int_equal(count_lines(out), 2);
    assert_true(strncmp(out, "a,b,width,height,channels,", 26) == 0);
}

/* No string that is a number, in any JSON: numbers are numbers. */
static void no_numeric_strings(const cJSON *v, const char *where)
{
    for (const cJSON *c = v->child; c; c = c->next) {
        size_t kl = c->string ? strlen(c->string) : 0;
        if (cJSON_IsString(c) && c->valuestring[0] && !(kl > 3 && strcmp(c->string + kl - 3, "_is") == 0)) {
            char *end;
            strtod(c->valuestring, &end);
            if (*end == '\0')
                fail_msg("%s: \"%s\": \"%s\" is a number in a string", where, c->string ? c->string : "[]", c->valuestring);
        }
        no_numeric_strings(c, where);
    }
}

static cJSON *json_of(const char *args)
{
    if (run(args) > 2)
        fail_msg("'%s': exit code, stderr %s", args, err);
    cJSON *o = cJSON_Parse(out);
    if (!o)
        fail_msg("'%s': not JSON: %.200s", args, out);
    no_numeric_strings(o, args);
    return o;
}

static const cJSON *get(const cJSON *o, const char *k) { return cJSON_GetObjectItemCaseSensitive(o, k); }

/* One convention: numbers as numbers, booleans as booleans, null for what
 * was not measured (and for an infinite value, with KEY_is beside it). */
static void test_json_types(void **state)
{
    (void)state;
    const char *every[] = {"methods --json", "normalize 3,4,0 --json", "span --method quadratic --from 1,0,0 --to 0,1,0 --pixels 4 --json",
                           "table --angles 30 --pixels 8 --pairs 2 --json", "scene torus --json", "scene --list --json",
                           "surface --x 2*s --y t^2 --z 4+2*s*t --at 2,1 --json",
                           "render sphere-coarse --size 32x24 -o build/cli-t.png --json",
                           "render sphere-coarse --size 32x24 --pipeline integer -o build/cli-t.png --json",
                           "ref sphere-coarse --size 32x24 -o build/cli-t2.png --json",
                           "bake sphere-coarse --size 32x24 -o build/cli-t.c --json",
                           "diff build/cli-t.png build/cli-t2.png --json",
                           "bench --method classical --format f32 --pixels 8 --angles 30 --rounds 1 --json",
                           "bench --frames sphere-coarse --size 16x12 --method classical --threads 1 --rounds 1 --json",
                           "compare sphere-coarse --method classical --size 16x12 --rounds 1 --json"};
    for (size_t i = 0; i < sizeof every / sizeof every[0]; i++)
        cJSON_Delete(json_of(every[i]));
    cJSON *o = json_of("compare sphere-coarse --method classical --size 16x12 --rounds 1 --threads 2 --json");
    assert_true(cJSON_IsBool(get(o, "perspective")) && cJSON_IsTrue(get(o, "perspective")));
    assert_true(cJSON_IsNumber(get(o, "llvmpipe_threads")) && get(o, "llvmpipe_threads")->valuedouble == 2);
    assert_true(cJSON_IsNumber(get(o, "threads")) && cJSON_IsNumber(get(o, "rounds")));
    assert_true(cJSON_IsNull(get(get(get(o, "rows")->child, "own"), "psnr")) ||
                cJSON_IsNumber(get(get(get(o, "rows")->child, "own"), "psnr")));
    assert_true(cJSON_IsNull(get(get(o, "rows")->child, "within_budget"))); /* no budget, nothing measured */
    cJSON_Delete(o);
    o = json_of("render sphere-coarse --size 32x24 --method auto -o build/cli-t.png --json");
    assert_string_equal(get(o, "method")->valuestring, "auto");
    assert_string_equal(get(o, "tolerance")->valuestring, "0.5lv");
    assert_true(cJSON_IsNull(get(o, "format")) && cJSON_IsBool(get(o, "perspective")));
    assert_true(cJSON_IsNumber(get(o, "pixels_shaded")) && cJSON_GetArraySize(get(o, "auto")) >= 1);
    cJSON_Delete(o);
    o = json_of("diff build/cli-t.png build/cli-t.png --json");
    assert_true(cJSON_IsNull(get(o, "peak_snr")) && strcmp(get(o, "peak_snr_is")->valuestring, "inf") == 0);
    assert_true(cJSON_IsNull(get(o, "hardfail")) && strcmp(get(o, "hardfail_is")->valuestring, "inf") == 0);
    assert_true(cJSON_IsNumber(get(o, "exit_code")) && cJSON_IsNumber(get(o, "fail")));
    cJSON_Delete(o);
    o = json_of("bench --method classical --format f32 --pixels 8 --angles 30 --rounds 1 --json");
    for (const cJSON *c = get(o, "cells")->child; c; c = c->next) {
        const cJSON *st = get(c, "ns_per_pixel_steady");
        assert_true(cJSON_IsNumber(st) || (cJSON_IsNull(st) && !get(c, "ns_per_pixel_steady_is"))); /* null: not measured */
        assert_true(cJSON_IsBool(get(c, "baseline")));
    }
    cJSON_Delete(o);
}

/* Defaults that work: a named method runs in the formats it has; a format
 * named for it that it lacks stays an error, one line naming both; auto's
 * budget is 0.5 levels unless given, and the output says which. */
static void test_defaults(void **state)
{
    (void)state;
    assert_int_equal(run("bench --method classical-3div,classical --pixels 8 --angles 30 --rounds 1 --csv"), 0);
    assert_string_equal(err, "");
    assert_non_null(strstr(out, "\nclassical-3div,f32,method,"));
    assert_null(strstr(out, "\nclassical-3div,q2.13,"));
    assert_non_null(strstr(out, "\nclassical,q2.13,method,"));
    assert_non_null(strstr(out, "\nclassical,q16.16,method,"));
    assert_int_equal(run("bench --method classical-3div --format q2.13 --rounds 1"), 64);
    assert_true(count_lines(err) == 1 && strstr(err, "classical-3div does not run in q2.13") && out[0] == '\0');
    assert_int_equal(run("bench --method all --format q2.13 --pixels 8 --angles 30 --rounds 1 --csv"), 0);
    assert_null(strstr(out, "\nrsqrt,")); /* all: each method in the formats it has */
    assert_int_equal(run("compare sphere-coarse --method rsqrt,quadratic --format f32,q2.13 --size 16x12 --rounds 1"), 64);
    assert_true(count_lines(err) == 1 && strstr(err, "rsqrt does not run in q2.13"));
    assert_int_equal(run("render sphere-coarse --size 48x36 --method auto -o build/cli-auto.png"), 0);
    assert_non_null(strstr(out, "(auto, tolerance 0.5lv, "));
    assert_non_null(strstr(out, "\nauto: "));
    assert_int_equal(run("render sphere-coarse --size 48x36 --method auto --tolerance 0.1deg -o build/cli-auto.png"), 0);
    assert_non_null(strstr(out, "(auto, tolerance 0.1deg, "));
    assert_int_equal(run("render sphere-coarse --size 48x36 --tolerance 0.1deg -o build/cli-auto.png"), 64);
    assert_true(count_lines(err) == 1 && strstr(err, "--tolerance goes with --method auto"));
    assert_int_equal(run("render sphere-coarse --method auto --pipeline integer -o build/cli-auto.png"), 64); /* needs --costs */
}

/* Bad input: one line on stderr naming the input, the documented code,
 * nothing on stdout and no file. */
static void test_exit_codes(void **state)
{
    (void)state;
    static const struct { const char *args; int code; const char *named; } cases[] = {
        {"frobnicate", 64, "frobnicate"},
        {"render --bogus", 64, "--bogus"},
        {"render --size", 64, "--size"},
        {"render --noperspective=1 -o build/cli-x.png", 64, "--noperspective"},
        {"render --size 0x10 -o build/cli-x.png", 64, "0x10"},
        {"render no-such-scene -o build/cli-x.png", 66, "no-such-scene"},
        {"render tests/malformed/invalid-primitive-indices.gltf -o build/cli-x.png", 65, "invalid-primitive-indices"},
        {"render tests/malformed/empty.gltf -o build/cli-x.png", 65, "empty.gltf"},
        {"render sphere-coarse --size 8x8 -o /nonexistent/cli-x.png", 73, "/nonexistent/cli-x.png"},
        {"render sphere-coarse -o build/cli-x.png extra", 64, "extra"},
        {"diff build/cli-x.png", 64, "A B"},
        {"diff build/no-such-a.png build/no-such-b.png", 4, "build/no-such-a.png"},
        {"diff -p build/cli-t.png build/cli-t.png", 64, "-p"},
        {"table --json - --csv -", 64, "--csv"},
        {"bench --method classical --rounds 0", 64, "0"},
        {"normalize 1,2", 64, "1,2"},
        {"span --method classical --from 0,0,0 --to 0,1,0 --pixels 3", 65, "--from"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        remove("build/cli-x.png");
        int rc = run(cases[i].args);
        if (rc != cases[i].code || count_lines(err) != 1 || out[0] || !strstr(err, cases[i].named) ||
            strncmp(err, "shellrender", 11) != 0 || access("build/cli-x.png", F_OK) == 0)
            fail_msg("'%s': exit %d (want %d), stderr '%s', stdout '%.60s'", cases[i].args, rc, cases[i].code, err, out);
    }
}

/* The kernels a committed table holds: its distinct "span FORMAT METHOD 16" records. */
static int table_kernels(const char *table)
{
    char path[128], line[256], seen[128][64];
    int n = 0;
    snprintf(path, sizeof path, "data/targets/%s.costs", table);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    while (fgets(line, sizeof line, f) && n < 128) {
        char fmt[16], name[40];
        unsigned m, c;
        if (sscanf(line, "span %15s %39s %u %u", fmt, name, &m, &c) != 4 || m != 16)
            continue;
        snprintf(seen[n], sizeof seen[n], "%s %s", fmt, name);
        int dup = 0;
        for (int i = 0; i < n; i++) dup |= strcmp(seen[i], seen[n]) == 0;
        n += !dup;
    }
    fclose(f);
    return n;
}

/* A copy of a costs file at out where every shade record but newton's and
 * taylor's counts 100 times over and the pick costs nothing: there no single
 * method within the budget costs a frame less than the plan's picks. */
static void write_cheap_picks(const char *in, const char *out)
{
    FILE *f = fopen(in, "r"), *g = fopen(out, "w");
    assert_non_null(f);
    assert_non_null(g);
    char line[256];
    while (fgets(line, sizeof line, f)) {
        char pre[160] = "", fmt[32], name[64];
        unsigned long m, n;
        const char *rec = strncmp(line, "cycles ", 7) == 0 ? strchr(line + 7, ' ') + 1 : line;
        memcpy(pre, line, (size_t)(rec - line));
        pre[rec - line] = '\0';
        if (sscanf(rec, "shade %31s %63s %lu %lu", fmt, name, &m, &n) == 4 && strcmp(name, "newton") && strcmp(name, "taylor"))
            fprintf(g, "%sshade %s %s %lu %lu\n", pre, fmt, name, m, 100 * n);
        else if (strncmp(rec, "pick ", 5) == 0)
            fprintf(g, "%spick - - 1 0\n", pre);
        else
            fputs(line, g);
    }
    fclose(f);
    fclose(g);
}

/* What plan a baked file holds: from its plan's table to the end. */
static char *baked_plan(const char *path)
{
    static char buf[2][1 << 18];
    static int which;
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char *b = buf[which ^= 1];
    size_t n = fread(b, 1, sizeof buf[0] - 1, f);
    b[n] = '\0';
    fclose(f);
    char *p = strstr(b, "plan_d_upper");
    assert_non_null(p);
    return p;
}

/* methods --target: a row for each kernel of the target's committed table
 * (its kernel's cycles and instructions, and its spans' as the pipeline
 * shades them), every target side by side; bake and render plan from a
 * target's table in its cycles; a bad target is one line and exit 64. */
static void test_targets(void **state)
{
    (void)state;
    static const struct { const char *name, *table; } t[] = {{"m0", "m0"}, {"m0plus", "m0"}, {"rv32", "rv32"}, {"m4f", "m4f"}};
    char args[256];
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        snprintf(args, sizeof args, "methods --target %s --csv", t[i].name);
        assert_int_equal(run(args), 0);
        assert_int_equal(count_lines(out), 1 + table_kernels(t[i].table));
        assert_non_null(strstr(out, ",q2.13,newton,"));
        snprintf(args, sizeof args, "methods --target %s", t[i].name);
        assert_int_equal(run(args), 0);
        assert_int_equal(count_lines(out), 3 + table_kernels(t[i].table));
    }
    assert_non_null(strstr(out, "\nf32      fastinv ")); /* the float methods, on the M4F */
    cJSON *o = json_of("methods --target m0 --json");
    const cJSON *c = get(get(o, "rows")->child, "cycles");
    assert_string_equal(get(o, "model")->valuestring, "cortex-m0,muls=1");
    assert_true(cJSON_IsNumber(get(c, "normalize")) && cJSON_IsNumber(get(c, "pixel_16")));
    const cJSON *sc = get(get(o, "rows")->child, "shaded_cycles"); /* q2.13 classical: its kernel, then the shader */
    assert_true(cJSON_IsNumber(get(sc, "pixel_16")) && get(sc, "pixel_16")->valuedouble > get(c, "pixel_16")->valuedouble);
    cJSON_Delete(o);
    assert_int_equal(run("methods --target all"), 0);
    assert_int_equal(count_lines(out), 2 + table_kernels("m4f")); /* the m4f's kernels are every target's and its float ones */
    assert_non_null(strstr(out, "m0  m0plus    rv32     m4f\n"));
    assert_int_equal(run("methods --target m0,m4f --csv"), 0);
    assert_non_null(strstr(out, "format,method,cycles_pixel_16_m0,cycles_pixel_16_m4f\n"));
    const char *bad[] = {"methods --target z80", "methods --target m0,z80", "bake sphere-coarse --target z80 -o build/bad.c",
                         "render --pipeline integer --method auto --target z80 -o build/bad.png"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = run(bad[i]);
        if (rc != 64 || count_lines(err) != 1 || out[0] || !strstr(err, "'z80'") || !strstr(err, "m0, m0plus, rv32, m4f"))
            fail_msg("'%s': exit %d, stderr '%s'", bad[i], rc, err);
    }
    assert_int_equal(run("render sphere-coarse --method auto --target m0 -o build/bad.png"), 64); /* the float pipeline */
    assert_non_null(strstr(err, "--target goes with --pipeline integer"));
    assert_int_equal(run("render sphere-coarse --pipeline integer --target m0 -o build/bad.png"), 64); /* not auto */
    /* at 0.5 levels bake settles mixed-curvature's plan on one method, and says at what modelled cost against
     * the picks: each target's own, in its cycles (an angle budget keeps the picking plan, the same on each) */
    static char settled[4][200];
    const char *bakes[4] = {"bake mixed-curvature --target m0 -o build/cli-m0.c", "bake mixed-curvature --target m4f -o build/cli-m4f.c",
                            "bake mixed-curvature --costs data/targets/m4f.costs --target m4f -o build/cli-m4f-file.c",
                            "bake mixed-curvature --costs data/targets/m4f.costs -o build/cli-m4f-ins.c"};
    for (int i = 0; i < 4; i++) {
        assert_int_equal(run(bakes[i]), 0);
        const char *a = strstr(out, ", a plan of one method: q2.13 newton-3 (its spans 0."), *e = a ? strstr(a, " -> ") : NULL;
        if (!a || !e || e - a >= (ptrdiff_t)sizeof settled[i])
            fail_msg("'%s': %s", bakes[i], out);
        memcpy(settled[i], a, (size_t)(e - a));
    }
    assert_string_equal(baked_plan("build/cli-m4f.c"), baked_plan("build/cli-m4f-file.c"));
    assert_string_equal(settled[1], settled[2]);     /* the m4f's own table */
    assert_string_not_equal(settled[0], settled[1]); /* its cycles, not the m0's */
    assert_string_not_equal(settled[1], settled[3]); /* cycles, not instructions */
    assert_int_equal(run("bake mixed-curvature --target m0 --tolerance 0.3deg -o build/cli-m0-deg.c"), 0);
    assert_non_null(strstr(out, ", a plan -> "));
    write_cheap_picks("data/targets/m0.costs", "build/cli-cheap-picks.costs"); /* and where the picks pay, the plan stays */
    assert_int_equal(run("bake mixed-curvature --costs build/cli-cheap-picks.costs --target m0 -o build/cli-m0-picks.c"), 0);
    assert_non_null(strstr(out, ", a plan -> "));
    assert_int_equal(run("render mixed-curvature --pipeline integer --method auto --target rv32 -o build/cli-rv32.png"), 0);
    assert_non_null(strstr(out, "\nauto: "));
    assert_int_equal(run("bake sphere-coarse --costs build/no-such-costs --target m0 -o build/bad.c"), 66);
}

/* Progress on stderr when it is a terminal (script(1) gives one), after the
 * delay (0 here); none under --quiet, none when stderr is not a terminal. */
static void test_progress(void **state)
{
    (void)state;
    if (system("command -v script >/dev/null 2>&1") != 0) {
        print_message("skipped: no script(1)\n");
        return;
    }
    const char *bin = getenv("SHELLRENDER") ? getenv("SHELLRENDER") : "./shellrender";
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "script -qec 'SHELLRENDER_PROGRESS_DELAY=0 %s table --pairs 20 >/dev/null' /dev/null "
                              "2>&1 | grep -q 'shellrender table: '", bin);
    assert_int_equal(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "script -qec 'SHELLRENDER_PROGRESS_DELAY=0 %s table -q --pairs 20 >/dev/null' /dev/null "
                              "2>&1 | grep -q 'shellrender table: '", bin);
    assert_int_equal(system(cmd), 256);
    setenv("SHELLRENDER_PROGRESS_DELAY", "0", 1);
    assert_int_equal(run("table --pairs 20"), 0);
    unsetenv("SHELLRENDER_PROGRESS_DELAY");
    assert_string_equal(err, ""); /* not a terminal: silent */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_methods_lists_every_method),
        cmocka_unit_test(test_normalize_prints_nine_digits),
        cmocka_unit_test(test_span_rows_and_header),
        cmocka_unit_test(test_bad_input_one_line_and_exit_code),
        cmocka_unit_test(test_fixed_formats),
        cmocka_unit_test(test_surface_example),
        cmocka_unit_test(test_scene_command),
        cmocka_unit_test(test_render_command),
        cmocka_unit_test(test_integer_pipeline_commands),
        cmocka_unit_test(test_auto_commands),
        cmocka_unit_test(test_table_runs),
        cmocka_unit_test(test_bench_outputs),
        cmocka_unit_test(test_conventions),
        cmocka_unit_test(test_json_outputs_parse),
        cmocka_unit_test(test_gl_backends_and_race),
        cmocka_unit_test(test_normalize_special_inputs),
        cmocka_unit_test(test_kill_leaves_nothing),
        cmocka_unit_test(test_outputs_not_regular),
        cmocka_unit_test(test_help_on_every_command),
        cmocka_unit_test(test_old_spellings),
        cmocka_unit_test(test_json_and_csv_destinations),
        cmocka_unit_test(test_json_types),
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_exit_codes),
        cmocka_unit_test(test_targets),
        cmocka_unit_test(test_progress),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
