/* cmd_diff.c - `shellrender diff A B`: OpenImageIO's idiff for PNG and EXR,
 * its report, its verdict and its exit codes by its rules (those of Debian
 * 12's idiff, OpenImageIO 2.4), its option names and defaults; idiff's
 * single-dash spellings (-warn, -fail, ...) work as the GNU ones do.  What
 * still differs is in docs/diff.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "compare/image_compare.h"
#include "io/image_io.h"
#include "io/json_out.h"
#include "io/output_file.h"
#include "io/report.h"
#include "opts/cli_opts.h"

enum {
    OPT_WARN = 0x200, OPT_FAIL, OPT_WARNPERCENT, OPT_FAILPERCENT, OPT_HARDWARN, OPT_HARDFAIL, OPT_WARNRELATIVE,
    OPT_FAILRELATIVE, OPT_ALLOWFAILURES, OPT_ABS, OPT_SCALE, OPT_OD
};

static const cli_opt opts[] = {
    {OPT_FAIL, 0, "fail", CLI_ARG, "T", "a pixel fails when a channel differs by more than T", "1e-06", NULL},
    {OPT_FAILRELATIVE, 0, "failrelative", CLI_ARG, "R", "... and by more than R times the mean of the two values", "0", NULL},
    {OPT_FAILPERCENT, 0, "failpercent", CLI_ARG, "P", "FAILURE when more than P percent of the pixels fail", "0", NULL},
    {OPT_HARDFAIL, 0, "hardfail", CLI_ARG, "T", "FAILURE when a value differs by more than T (if any fail)", "inf", NULL},
    {OPT_ALLOWFAILURES, 0, "allowfailures", CLI_ARG, "N", "PASS whatever else when at most N pixels fail", "0", NULL},
    {OPT_WARN, 0, "warn", CLI_ARG, "T", "a pixel warns when a channel differs by more than T", "1e-06", NULL},
    {OPT_WARNRELATIVE, 0, "warnrelative", CLI_ARG, "R", "... and by more than R times the mean of the two values", "0", NULL},
    {OPT_WARNPERCENT, 0, "warnpercent", CLI_ARG, "P", "WARNING when more than P percent of the pixels warn", "0", NULL},
    {OPT_HARDWARN, 0, "hardwarn", CLI_ARG, "T", "WARNING when a value differs by more than T (if any fail)", "inf", NULL},
    {'o', 'o', "output", CLI_ARG, "FILE", "write the heatmap (.png) or each pixel's largest error (.exr)", NULL, NULL},
    {OPT_ABS, 0, "abs", CLI_NOARG, NULL, "-o writes |A - B| itself instead", NULL, NULL},
    {OPT_SCALE, 0, "scale", CLI_ARG, "S", "-o --abs writes |A - B| times S", "1", NULL},
    {OPT_OD, 0, "od", CLI_NOARG, NULL, "-o writes only when the images differ", NULL, NULL},
    {'v', 'v', "verbose", CLI_NOARG, NULL, "the figures even on PASS", NULL, NULL},
    {'q', 'q', "quiet", CLI_NOARG, NULL, "nothing on stdout; FAILURE on stderr (idiff's -q); no notes", NULL, NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_diff = {
    "diff", "A B", "Compare two PNG or EXR images as OpenImageIO's idiff does: PASS, WARNING or FAILURE.",
    "Values are read as idiff reads them: 8- and 16-bit PNG as v/255 and v/65535, a PNG's colour\n"
    "multiplied by its alpha; images of different sizes or channel counts compare over their union,\n"
    "black where only one has a pixel or channel.  The verdict is idiff's: PASS when at most\n"
    "--allowfailures pixels fail, else FAILURE when over --failpercent of them fail or a value is over\n"
    "--hardfail, else WARNING when over --warnpercent of the pixels warn or a value is over --hardwarn,\n"
    "else PASS.  The figures show with -v or when the result is not PASS.  idiff's single-dash spellings\n"
    "(-warn, -fail, -od, ...) mean the same.  The PNG heatmap: black 0, then blue, red, yellow, white at\n"
    "8 levels (8/255) and above.  What still differs from idiff: docs/diff.md.\n",
    opts, CLI_EXITS_DIFF, CLI_SINGLE_DASH | CLI_OWN_QUIET};

typedef struct diff_opts {
    double warn, fail, warnpct, failpct, hardwarn, hardfail, warnrel, failrel, scale;
    size_t allowfailures;
    int abs, od, verbose, quiet;
    const char *out;
    report_dest d;
} diff_opts;

static int number(const char *what, const char *s, double lo, double hi, double *out)
{
    size_t n;
    if (strcmp(s, "inf") == 0 && hi == INFINITY) {
        *out = INFINITY;
        return 0;
    }
    return cli_parse_list("diff", what, s, lo, hi < 1e30 ? hi : 1e30, out, 1, &n);
}

static int parse(int argc, char **argv, diff_opts *o, cli_parser *p)
{
    const char *arg;
    int c, rc = 0;
    cli_parse_begin(p, &cli_cmd_diff, argc, argv);
    while ((c = cli_next(p, &arg)) > 0) {
        switch (c) {
        case OPT_WARN: rc = number("--warn", arg, 0, INFINITY, &o->warn); break;
        case OPT_FAIL: rc = number("--fail", arg, 0, INFINITY, &o->fail); break;
        case OPT_WARNPERCENT: rc = number("--warnpercent", arg, 0, 100, &o->warnpct); break;
        case OPT_FAILPERCENT: rc = number("--failpercent", arg, 0, 100, &o->failpct); break;
        case OPT_HARDWARN: rc = number("--hardwarn", arg, 0, INFINITY, &o->hardwarn); break;
        case OPT_HARDFAIL: rc = number("--hardfail", arg, 0, INFINITY, &o->hardfail); break;
        case OPT_WARNRELATIVE: rc = number("--warnrelative", arg, 0, INFINITY, &o->warnrel); break;
        case OPT_FAILRELATIVE: rc = number("--failrelative", arg, 0, INFINITY, &o->failrel); break;
        case OPT_SCALE: rc = number("--scale", arg, 0, INFINITY, &o->scale); break;
        case OPT_ALLOWFAILURES: rc = cli_parse_size("diff", "--allowfailures", arg, 0, (size_t)1 << 40, &o->allowfailures); break;
        case OPT_ABS: o->abs = 1; break;
        case OPT_OD: o->od = 1; break;
        case 'v': o->verbose = 1; break;
        case 'q': o->quiet = cli_quiet = 1; break;
        case 'o': o->out = arg; break;
        case CLI_ID_JSON: o->d.json = arg; break;
        case CLI_ID_CSV: o->d.csv = arg; break;
        }
        if (rc)
            return rc;
    }
    if (c < 0)
        return p->rc ? p->rc : -1;
    if ((rc = cli_operands(p, 2, 2)))
        return rc;
    if (o->out && !cli_ends_with(o->out, ".png") && !cli_ends_with(o->out, ".exr"))
        return cli_fail(EXIT_USAGE, "diff", "bad -o '%s': the name must end in .png or .exr", o->out);
    return 0;
}

/* -o: the heatmap (PNG colours, or the errors in an EXR), or with --abs
 * |A - B| times --scale itself (8-bit as v*255 in a PNG, float in an EXR),
 * the first three channels. */
static int write_output(const diff_opts *o, const image_any *a, const image_any *b, const float *heat, int w, int h)
{
    size_t n = (size_t)w * (size_t)h;
    int exr = cli_ends_with(o->out, ".exr"), rc;
    float *f = exr ? malloc(3 * n * sizeof *f) : NULL;
    unsigned char *px = exr ? NULL : malloc(3 * n);
    if (!f && !px)
        return cli_fail(EXIT_INTERNAL, "diff", "out of memory for %s", o->out);
    for (size_t i = 0; (exr || o->abs) && i < n; i++)
        for (int c = 0; c < 3; c++) {
            int x = (int)(i % (size_t)w), y = (int)(i / (size_t)w);
            float av = x < a->w && y < a->h && c < a->nch ? a->px[((size_t)y * a->w + x) * a->nch + c] : 0;
            float bv = x < b->w && y < b->h && c < b->nch ? b->px[((size_t)y * b->w + x) * b->nch + c] : 0;
            double d = o->abs ? fabs((double)av - bv) * o->scale : heat[i];
            if (exr) f[3 * i + c] = (float)d;
            else px[3 * i + c] = (unsigned char)lrint(255 * fmin(1.0, fmax(0.0, d)));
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

/* idiff's verdict (OpenImageIO 2.4): nothing fails past --allowfailures is PASS. */
static int decide(const diff_opts *o, const idiff_stats *s, size_t npels)
{
    if (s->nfail <= o->allowfailures)
        return 0;
    /* idiff holds its options as floats */
    if ((double)s->nfail > (float)o->failpct / 100.0 * (double)npels || s->max > (float)o->hardfail)
        return 2;
    if ((double)s->nwarn > (float)o->warnpct / 100.0 * (double)npels || s->max > (float)o->hardwarn)
        return 1;
    return 0;
}

/* A float as C++'s fmt prints it: the shortest decimal that reads back as it. */
static void shortest(FILE *f, float v)
{
    char buf[32];
    if (isnan(v)) { fputs("nan", f); return; }
    if (isinf(v)) { fputs(v > 0 ? "inf" : "-inf", f); return; }
    for (int p = 1; p <= 9; p++) {
        snprintf(buf, sizeof buf, "%.*g", p, v);
        if (strtof(buf, NULL) == v)
            break;
    }
    fputs(buf, f);
}

static void print_double(const char *label, double v)
{
    if (isnan(v)) printf("  %s = nan\n", label);
    else if (isinf(v)) printf("  %s = inf\n", label);
    else printf("  %s = %g\n", label, v);
}

static const char *channel_name(const image_any *a, const image_any *b, int c, char *buf, size_t len)
{
    if (c < a->nch) return a->names[c];
    if (c < b->nch) return b->names[c];
    snprintf(buf, len, "channel %d", c);
    return buf;
}

static float pixel_value(const image_any *im, int x, int y, int c)
{
    return x < im->w && y < im->h ? im->px[((size_t)y * im->w + x) * im->nch + c] : 0.0f;
}

/* idiff's report, figure for figure. */
static void print_report(const image_any *a, const image_any *b, const diff_opts *o, const idiff_stats *s, size_t npels)
{
    print_double("Mean error", s->mean);
    print_double("RMS error", s->rms);
    print_double("Peak SNR", s->psnr);
    printf("  Max error  = %g", s->max);
    if (s->max != 0) {
        char buf[32];
        printf(" @ (%d, %d, %s)  values are ", s->max_x, s->max_y, channel_name(a, b, s->max_c, buf, sizeof buf));
        for (int c = 0; c < a->nch; c++) {
            fputs(c ? ", " : "", stdout);
            shortest(stdout, pixel_value(a, s->max_x, s->max_y, c));
        }
        fputs(" vs ", stdout);
        for (int c = 0; c < b->nch; c++) {
            fputs(c ? ", " : "", stdout);
            shortest(stdout, pixel_value(b, s->max_x, s->max_y, c));
        }
    }
    putchar('\n');
    printf("  %zu pixels (%.3g%%) over %g\n", s->nwarn, 100.0 * (double)s->nwarn / (double)npels, (float)o->warn);
    printf("  %zu pixels (%.3g%%) over %g\n", s->nfail, 100.0 * (double)s->nfail / (double)npels, (float)o->fail);
}

static cJSON *values_at(const image_any *im, int x, int y)
{
    double v[4];
    for (int c = 0; c < im->nch; c++)
        v[c] = pixel_value(im, x, y, c);
    return json_numbers(v, (size_t)im->nch);
}

static cJSON *to_json(const char *pa, const char *pb, const image_any *a, const image_any *b, const diff_opts *o,
                      const idiff_stats *s, size_t npels, int result)
{
    cJSON *j = cJSON_CreateObject(), *at = cJSON_CreateArray();
    char buf[32];
    cJSON_AddStringToObject(j, "a", pa);
    cJSON_AddStringToObject(j, "b", pb);
    cJSON_AddNumberToObject(j, "width", s->w);
    cJSON_AddNumberToObject(j, "height", s->h);
    cJSON_AddNumberToObject(j, "channels", s->nch);
    cJSON_AddNumberToObject(j, "a_width", a->w);
    cJSON_AddNumberToObject(j, "a_height", a->h);
    cJSON_AddNumberToObject(j, "a_channels", a->nch);
    cJSON_AddNumberToObject(j, "b_width", b->w);
    cJSON_AddNumberToObject(j, "b_height", b->h);
    cJSON_AddNumberToObject(j, "b_channels", b->nch);
    json_number(j, "mean_error", s->mean);
    json_number(j, "rms_error", s->rms);
    json_number(j, "peak_snr", s->psnr);
    json_number(j, "peak", s->peak);
    json_number(j, "max_error", s->max);
    cJSON_AddItemToArray(at, cJSON_CreateNumber(s->max_x));
    cJSON_AddItemToArray(at, cJSON_CreateNumber(s->max_y));
    cJSON_AddItemToArray(at, cJSON_CreateString(channel_name(a, b, s->max_c, buf, sizeof buf)));
    cJSON_AddItemToObject(j, "max_at", at);
    cJSON_AddItemToObject(j, "max_a", values_at(a, s->max_x, s->max_y));
    cJSON_AddItemToObject(j, "max_b", values_at(b, s->max_x, s->max_y));
    json_number(j, "warn", o->warn);
    json_number(j, "fail", o->fail);
    json_number(j, "warnpercent", o->warnpct);
    json_number(j, "failpercent", o->failpct);
    json_number(j, "hardwarn", o->hardwarn);
    json_number(j, "hardfail", o->hardfail);
    json_number(j, "warnrelative", o->warnrel);
    json_number(j, "failrelative", o->failrel);
    json_count(j, "allowfailures", o->allowfailures);
    json_count(j, "pixels", npels);
    json_count(j, "pixels_over_warn", s->nwarn);
    json_number(j, "percent_over_warn", 100.0 * (double)s->nwarn / (double)npels);
    json_count(j, "pixels_over_fail", s->nfail);
    json_number(j, "percent_over_fail", 100.0 * (double)s->nfail / (double)npels);
    cJSON_AddStringToObject(j, "result", verdict[result]);
    cJSON_AddNumberToObject(j, "exit_code", result);
    return j;
}

int cmd_diff(int argc, char **argv)
{
    diff_opts o = {1e-6, 1e-6, 0, 0, INFINITY, INFINITY, 0, 0, 1, 0, 0, 0, 0, 0, NULL, {NULL, NULL}};
    cli_parser p;
    int rc = parse(argc, argv, &o, &p);
    if (rc)
        return rc < 0 ? 0 : rc;
    if ((rc = report_check("diff", &o.d)))
        return rc;
    if (cli_args_only)
        return 0;
    const char *pa = p.ops[0], *pb = p.ops[1];
    image_any a = {0}, b = {0};
    char err[256];
    if (image_read_any(pa, &a, err, sizeof err))
        return cli_fail(EXIT_DIFF_UNREADABLE, "diff", "%s: %s", pa, err);
    if (image_read_any(pb, &b, err, sizeof err)) {
        free(a.px);
        return cli_fail(EXIT_DIFF_UNREADABLE, "diff", "%s: %s", pb, err);
    }
    if (a.w != b.w || a.h != b.h)
        cli_note("diff", "%s is %dx%d but %s is %dx%d: compared over %dx%d, black where only one has pixels (as idiff)", pa,
                 a.w, a.h, pb, b.w, b.h, a.w > b.w ? a.w : b.w, a.h > b.h ? a.h : b.h);
    if (a.nch != b.nch)
        cli_note("diff", "%s has %d channels but %s has %d: the missing ones read as 0 (as idiff)", pa, a.nch, pb, b.nch);
    int w = a.w > b.w ? a.w : b.w, h = a.h > b.h ? a.h : b.h;
    size_t npels = (size_t)a.w * (size_t)a.h; /* idiff's percentages are of A's pixels */
    float *heat = o.out ? malloc((size_t)w * (size_t)h * sizeof *heat) : NULL;
    idiff_stats s;
    image_idiff(&a, &b, (float)o.fail, (float)o.warn, (float)o.failrel, (float)o.warnrel, &s, heat);
    int result = decide(&o, &s, npels);
    if (report_text_wanted(&o.d)) { /* as idiff: -v shows the figures even under -q */
        if (!o.quiet)
            printf("Comparing \"%s\" and \"%s\"\n", pa, pb);
        if (o.verbose || (result && !o.quiet))
            print_report(&a, &b, &o, &s, npels);
        if (!o.quiet)
            puts(verdict[result]);
        fflush(stdout);
    }
    if (o.quiet && result == 2 && report_text_wanted(&o.d))
        fputs("FAILURE\n", stderr);
    if (o.out && (s.max != 0 || !o.od))
        rc = heat ? write_output(&o, &a, &b, heat, w, h) : cli_fail(EXIT_INTERNAL, "diff", "out of memory for the heatmap");
    if (!rc && (o.d.json || o.d.csv))
        rc = report_write("diff", &o.d, to_json(pa, pb, &a, &b, &o, &s, npels, result), NULL, NULL);
    if (!rc)
        rc = result;
    free(a.px);
    free(b.px);
    free(heat);
    return rc;
}
