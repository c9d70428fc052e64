/* cmd_diff.c - `shellrender diff A B [--warn T] [--fail T] [--failpercent P]
 * [--warnpercent P] [--hardfail T] [-o DIFF.png|.exr] [--abs] [--scale S]
 * [--od] [--json]`, a drop-in for OpenImageIO's idiff, whose single-dash
 * spellings (-warn, -fail, ...) it takes too.  Exit codes: 0 PASS, 1 WARNING,
 * 2 FAILURE (and images of different sizes, as idiff), 4 a file is
 * unreadable, 64 usage. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "compare/image_compare.h"
#include "io/image_io.h"
#include "io/json_out.h"
#include "io/output_file.h"

static const char *const help =
    "usage: shellrender diff A B [--warn T] [--fail T] [--failpercent P] [--warnpercent P] [--hardfail T]\n"
    "                        [-o DIFF.png|DIFF.exr] [--abs] [--scale S] [--od] [--json]\n"
    "Compare two PNG or EXR images channel by channel, as stored (8- and 16-bit PNG\n"
    "values as v/255 and v/65535), alpha too when either image has it.\n"
    "A pixel warns when a channel differs by more than --warn (default 0.5/255:\n"
    "any 8-bit difference) and fails above --fail (default 1/255: more than one\n"
    "level); the result fails when more than --failpercent (default 0) percent of\n"
    "the pixels fail, or any pixel is over --hardfail; it warns when more than\n"
    "--warnpercent (default 0) percent warn.  -o writes a heatmap: in PNG black 0,\n"
    "blue, red, yellow, white at 8 levels (8/255) and above; in EXR each pixel's\n"
    "largest error.  --abs writes |A - B| itself instead, times --scale (default\n"
    "1); --od writes it only when the result is not PASS.  Images of different\n"
    "sizes FAIL (exit 2).  idiff's single-dash spellings (-warn, -fail, -failpercent,\n"
    "-warnpercent, -hardfail, -abs, -scale, -od) mean the same.\n";

static const char chan[4] = {'R', 'G', 'B', 'A'};

typedef struct diff_opts {
    double warn, fail, failpct, warnpct, hardfail, scale;
    int abs, od, json;
    const char *out;
} diff_opts;

/* idiff's single-dash spellings, for getopt as ours. */
static const char *const idiff_flags[][2] = {{"-warn", "--warn"}, {"-fail", "--fail"}, {"-failpercent", "--failpercent"},
                                             {"-warnpercent", "--warnpercent"}, {"-hardfail", "--hardfail"},
                                             {"-abs", "--abs"}, {"-scale", "--scale"}, {"-od", "--od"}};

static int parse(int argc, char **argv, diff_opts *o, int *first)
{
    static const struct option opts[] = {
        {"warn", required_argument, 0, 'w'}, {"fail", required_argument, 0, 'f'}, {"failpercent", required_argument, 0, 'p'},
        {"warnpercent", required_argument, 0, 'W'}, {"hardfail", required_argument, 0, 'H'}, {"abs", no_argument, 0, 'a'},
        {"scale", required_argument, 0, 's'}, {"od", no_argument, 0, 'd'}, {"json", no_argument, 0, 'j'},
        {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    for (int i = 1; i < argc; i++)
        for (size_t k = 0; k < sizeof idiff_flags / sizeof idiff_flags[0]; k++)
            if (strcmp(argv[i], idiff_flags[k][0]) == 0)
                argv[i] = (char *)idiff_flags[k][1];
    double v;
    size_t nv;
    int c, rc;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "o:", opts, NULL)) != -1) {
        switch (c) {
        case 'w': if ((rc = cli_parse_list("diff", "--warn", optarg, 0, 1e30, &v, 1, &nv))) return rc; o->warn = v; break;
        case 'f': if ((rc = cli_parse_list("diff", "--fail", optarg, 0, 1e30, &v, 1, &nv))) return rc; o->fail = v; break;
        case 'p': if ((rc = cli_parse_list("diff", "--failpercent", optarg, 0, 100, &v, 1, &nv))) return rc; o->failpct = v; break;
        case 'W': if ((rc = cli_parse_list("diff", "--warnpercent", optarg, 0, 100, &v, 1, &nv))) return rc; o->warnpct = v; break;
        case 'H': if ((rc = cli_parse_list("diff", "--hardfail", optarg, 0, 1e30, &v, 1, &nv))) return rc; o->hardfail = v; break;
        case 's': if ((rc = cli_parse_list("diff", "--scale", optarg, 0, 1e30, &v, 1, &nv))) return rc; o->scale = v; break;
        case 'a': o->abs = 1; break;
        case 'd': o->od = 1; break;
        case 'o': o->out = optarg; break;
        case 'j': o->json = 1; break;
        case 'h': fputs(help, stdout); return -1;
        default: return cli_bad_option("diff", argv, optind);
        }
    }
    *first = optind;
    if (argc - optind != 2)
        return cli_fail(EXIT_USAGE, "diff", "needs two images A and B (try --help)");
    if (o->out && !cli_ends_with(o->out, ".png") && !cli_ends_with(o->out, ".exr"))
        return cli_fail(EXIT_USAGE, "diff", "bad -o '%s': the name must end in .png or .exr", o->out);
    return 0;
}

/* -o: the heatmap (PNG colours, or the errors in an EXR), or with --abs
 * |A - B| times --scale itself (8-bit as v*255 in a PNG, float in an EXR). */
static int write_output(const diff_opts *o, const float *a, const float *b, const float *heat, int w, int h)
{
    size_t n = (size_t)w * (size_t)h;
    int exr = cli_ends_with(o->out, ".exr"), rc;
    float *f = exr ? malloc(3 * n * sizeof *f) : NULL;
    unsigned char *px = exr ? NULL : malloc(3 * n);
    if (!f && !px)
        return cli_fail(EXIT_INTERNAL, "diff", "out of memory for %s", o->out);
    for (size_t i = 0; (exr || o->abs) && i < n; i++)
        for (int c = 0; c < 3; c++) {
            double d = o->abs ? fabs((double)a[4 * i + c] - b[4 * i + c]) * o->scale : heat[i];
            if (exr) f[3 * i + c] = (float)d;
            else if (o->abs) px[3 * i + c] = (unsigned char)lrint(255 * fmin(1.0, fmax(0.0, d)));
        }
    if (!exr && !o->abs)
        image_heatmap(heat, n, 8.0 / 255, px);
    if (exr) {
        image_rgbf im = {w, h, f};
        rc = output_commit("diff", o->out, image_write_exr, &im);
    } else {
        image_rgb8 im = {w, h, px};
        rc = output_commit("diff", o->out, image_write_png, &im);
    }
    free(f);
    free(px);
    return rc;
}

static const char *const verdict[3] = {"PASS", "WARNING", "FAILURE"};

static int print_json(const char *pa, const char *pb, int w, int h, int nch, const diff_opts *o, const image_diff_stats *s,
                      double pw, double pf, int result)
{
    cJSON *j = cJSON_CreateObject(), *at = cJSON_CreateArray();
    char ch[2] = {chan[s->max_c], '\0'};
    cJSON_AddStringToObject(j, "a", pa);
    cJSON_AddStringToObject(j, "b", pb);
    cJSON_AddNumberToObject(j, "width", w);
    cJSON_AddNumberToObject(j, "height", h);
    cJSON_AddNumberToObject(j, "channels", nch);
    json_number(j, "mean_error", s->mean);
    json_number(j, "rms_error", s->rms);
    json_number(j, "peak_snr", s->psnr);
    json_number(j, "max_error", s->max);
    cJSON_AddItemToArray(at, cJSON_CreateNumber(s->max_x));
    cJSON_AddItemToArray(at, cJSON_CreateNumber(s->max_y));
    cJSON_AddItemToArray(at, cJSON_CreateString(ch));
    cJSON_AddItemToObject(j, "max_at", at);
    cJSON_AddItemToObject(j, "max_a", cJSON_CreateFloatArray(s->max_a, nch));
    cJSON_AddItemToObject(j, "max_b", cJSON_CreateFloatArray(s->max_b, nch));
    json_number(j, "warn", o->warn);
    json_number(j, "fail", o->fail);
    cJSON_AddNumberToObject(j, "pixels_over_warn", (double)s->over_warn);
    json_number(j, "percent_over_warn", pw);
    cJSON_AddNumberToObject(j, "pixels_over_fail", (double)s->over_fail);
    json_number(j, "percent_over_fail", pf);
    cJSON_AddStringToObject(j, "result", verdict[result]);
    return json_print(stdout, j) ? cli_fail(EXIT_INTERNAL, "diff", "out of memory for the JSON") : 0;
}

static void print_text(const char *pa, const char *pb, int nch, const diff_opts *o, const image_diff_stats *s, double pw,
                       double pf, int result)
{
    printf("Comparing \"%s\" and \"%s\"\n", pa, pb);
    printf("  Mean error = %.6g\n  RMS error = %.6g\n  Peak SNR = %.6g\n", s->mean, s->rms, s->psnr);
    printf("  Max error  = %.6g @ (%d, %d, %c)  values are", s->max, s->max_x, s->max_y, chan[s->max_c]);
    for (int k = 0; k < 2 * nch; k++)
        printf("%s %.6g", k == nch ? " vs" : k ? "," : "", k < nch ? s->max_a[k] : s->max_b[k - nch]);
    putchar('\n');
    printf("  %zu pixels (%.4g%%) over %.6g\n  %zu pixels (%.4g%%) over %.6g\n%s\n", s->over_warn, pw, o->warn,
           s->over_fail, pf, o->fail, verdict[result]);
}

int cmd_diff(int argc, char **argv)
{
    diff_opts o = {0.5 / 255, 1.0 / 255, 0, 0, INFINITY, 1, 0, 0, 0, NULL};
    int first = 0, rc = parse(argc, argv, &o, &first);
    if (rc)
        return rc < 0 ? 0 : rc;
    if (cli_args_only)
        return 0;
    const char *pa = argv[first], *pb = argv[first + 1];
    int wa, ha, wb, hb, alpha_a, alpha_b;
    float *a = NULL, *b = NULL;
    char err[256];
    if (image_read_rgba(pa, &wa, &ha, &a, &alpha_a, err, sizeof err))
        return cli_fail(4, "diff", "%s: %s", pa, err);
    if (image_read_rgba(pb, &wb, &hb, &b, &alpha_b, err, sizeof err)) {
        free(a);
        return cli_fail(4, "diff", "%s: %s", pb, err);
    }
    if (wa != wb || ha != hb) { /* FAILURE, as idiff */
        free(a); free(b);
        return cli_fail(2, "diff", "%s is %dx%d but %s is %dx%d: FAILURE", pa, wa, ha, pb, wb, hb);
    }
    size_t n = (size_t)wa * (size_t)ha;
    float *heat = o.out ? malloc(n * sizeof *heat) : NULL;
    image_diff_stats s;
    int nch = alpha_a || alpha_b ? 4 : 3; /* alpha compared when either image has it */
    image_diff(a, b, wa, ha, nch, NULL, o.warn, o.fail, &s, heat);
    double pw = 100.0 * s.over_warn / (double)n, pf = 100.0 * s.over_fail / (double)n;
    int result = pf > o.failpct || s.max > o.hardfail ? 2 : pw > o.warnpct ? 1 : 0;
    rc = 0;
    if (o.out && !(o.od && result == 0))
        rc = heat ? write_output(&o, a, b, heat, wa, ha) : cli_fail(EXIT_INTERNAL, "diff", "out of memory for the heatmap");
    if (!rc && o.json)
        rc = print_json(pa, pb, wa, ha, nch, &o, &s, pw, pf, result);
    else if (!rc)
        print_text(pa, pb, nch, &o, &s, pw, pf, result);
    if (!rc)
        rc = result;
    free(a); free(b); free(heat);
    return rc;
}
