/* cmd_diff.c - `shellrender diff A B`: OpenImageIO's idiff for PNG and EXR,
 * its report, its verdict and its exit codes by its rules (those of Debian
 * 12's idiff, OpenImageIO 2.4), its option names and defaults; idiff's
 * single-dash spellings (-warn, -fail, ...) work as the GNU ones do.  What
 * still differs is in docs/diff.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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
    opts, CLI_EXITS_DIFF | CLI_EXITS_INPUT, CLI_SINGLE_DASH | CLI_OWN_QUIET};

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
 * the first three channels; over the compared region, its top-left pixel
 * the output's first. */
static int write_output(const diff_opts *o, const float *heat, const double *absd, int w, int h)
{
    size_t n = (size_t)w * (size_t)h;
    int exr = cli_ends_with(o->out, ".exr"), rc;
    float *f = exr ? malloc(3 * n * sizeof *f) : NULL;
    unsigned char *px = exr ? NULL : malloc(3 * n);
    if (!f && !px)
        return cli_fail(EXIT_INTERNAL, "diff", "out of memory for %s", o->out);
    for (size_t i = 0; (exr || o->abs) && i < n; i++)
        for (int c = 0; c < 3; c++) {
            double d = o->abs ? absd[3 * i + (size_t)c] * o->scale : heat[i];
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

/* -o's image: the heatmap and the differences are held whole. */
#define DIFF_MAX_OUTPUT_PIXELS ((size_t)1 << 25)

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
/* A float as idiff prints it ({fmt} 9's "{}"): the fewest digits that read
 * back as v, fixed where the exponent is -4 to 15, else as 1.5e+20. */
static void shortest(FILE *f, float v)
{
    char buf[48], digits[16];
    if (isnan(v)) { fputs("nan", f); return; }
    if (isinf(v)) { fputs(v > 0 ? "inf" : "-inf", f); return; }
    int p = 1;
    for (; p < 9; p++) {
        snprintf(buf, sizeof buf, "%.*e", p - 1, v);
        if (strtof(buf, NULL) == v)
            break;
    }
    snprintf(buf, sizeof buf, "%.*e", p - 1, v);
    const char *m = buf + (buf[0] == '-'), *e = strchr(buf, 'e');
    int exp = atoi(e + 1), n = 0;
    if (exp < -4 || exp >= 16) {
        fputs(buf, f);
        return;
    }
    for (const char *c = m; c < e; c++)
        if (*c != '.')
            digits[n++] = *c;
    if (buf[0] == '-')
        fputc('-', f);
    if (exp < 0) {
        fputs("0.", f);
        for (int i = -1; i > exp; i--)
            fputc('0', f);
        fwrite(digits, 1, (size_t)n, f);
    } else {
        for (int i = 0; i <= exp || i < n; i++) {
            if (i == exp + 1)
                fputc('.', f);
            fputc(i < n ? digits[i] : '0', f);
        }
    }
}

static void print_double(const char *label, double v)
{
    if (isnan(v)) printf("  %s = nan\n", label);
    else if (isinf(v)) printf("  %s = inf\n", label);
    else printf("  %s = %g\n", label, v);
}

static const char *channel_name(const image_info *a, const image_info *b, int c, char *buf, size_t len)
{
    if (c < a->nch) return a->names[c];
    if (c < b->nch) return b->names[c];
    snprintf(buf, len, "channel %d", c);
    return buf;
}

/* The values where the largest error is, as the comparison kept them. */
typedef struct at_max { float a[IMAGE_MAX_CHANNELS], b[IMAGE_MAX_CHANNELS]; } at_max;

/* idiff's report, figure for figure. */
static void print_report(const image_info *a, const image_info *b, const at_max *m, const diff_opts *o, const idiff_stats *s,
                         size_t npels)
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
            shortest(stdout, m->a[c]);
        }
        fputs(" vs ", stdout);
        for (int c = 0; c < b->nch; c++) {
            fputs(c ? ", " : "", stdout);
            shortest(stdout, m->b[c]);
        }
    }
    putchar('\n');
    printf("  %zu pixels (%.3g%%) over %g\n", s->nwarn, 100.0 * (double)s->nwarn / (double)npels, (float)o->warn);
    printf("  %zu pixels (%.3g%%) over %g\n", s->nfail, 100.0 * (double)s->nfail / (double)npels, (float)o->fail);
}

static cJSON *values(const float *v, int n)
{
    double d[IMAGE_MAX_CHANNELS];
    for (int c = 0; c < n; c++)
        d[c] = v[c];
    return json_numbers(d, (size_t)n);
}

static cJSON *to_json(const char *pa, const char *pb, const image_info *a, const image_info *b, const at_max *m,
                      const diff_opts *o, const idiff_stats *s, size_t npels, int result)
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
    cJSON_AddItemToObject(j, "max_a", values(m->a, a->nch));
    cJSON_AddItemToObject(j, "max_b", values(m->b, b->nch));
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
    const char *pa = p.ops[0], *pb = p.ops[1];
    output_input(pa);
    output_input(pb);
    if (cli_args_only)
        return 0;
    if ((rc = report_check("diff", &o.d)) || (o.out && (rc = output_check("diff", o.out))))
        return rc;
    for (int i = 0; i < 2; i++) { /* a FIFO or a device would be read without end */
        struct stat st;
        if (stat(p.ops[i], &st) == 0 && !S_ISREG(st.st_mode))
            return cli_fail(EXIT_NOINPUT, "diff", "%s: not a regular file (an image is a PNG or EXR file)", p.ops[i]);
    }
    image_info a, b;
    image_rows *ra = NULL, *rb = NULL;
    char err[256];
    if (image_rows_open(pa, &ra, &a, err, sizeof err))
        return cli_fail(EXIT_DIFF_UNREADABLE, "diff", "%s: %s", pa, err);
    if (image_rows_open(pb, &rb, &b, err, sizeof err)) {
        image_rows_close(ra);
        return cli_fail(EXIT_DIFF_UNREADABLE, "diff", "%s: %s", pb, err);
    }
    int x0 = a.x < b.x ? a.x : b.x, y0 = a.y < b.y ? a.y : b.y;
    int w = (a.x + a.w > b.x + b.w ? a.x + a.w : b.x + b.w) - x0, h = (a.y + a.h > b.y + b.h ? a.y + a.h : b.y + b.h) - y0;
    if (w > IMAGE_MAX_SIZE || h > IMAGE_MAX_SIZE) { /* placed apart: the union walked would be all black */
        image_rows_close(ra);
        image_rows_close(rb);
        return cli_fail(EXIT_DIFF_UNREADABLE, "diff", "%s at (%d, %d) and %s at (%d, %d) span %dx%d, past %d a side", pa, a.x,
                        a.y, pb, b.x, b.y, w, h, IMAGE_MAX_SIZE);
    }
    size_t npels = (size_t)a.w * (size_t)a.h; /* idiff's percentages are of A's pixels */
    size_t region = (size_t)w * (size_t)h;
    float *heat = NULL;
    double *absd = NULL;
    if (o.out && region > DIFF_MAX_OUTPUT_PIXELS) {
        image_rows_close(ra);
        image_rows_close(rb);
        return cli_fail(EXIT_CANTCREAT, "diff", "-o %s: %s and %s cover %dx%d, past the %zu pixels -o writes", o.out, pa, pb,
                        w, h, (size_t)DIFF_MAX_OUTPUT_PIXELS);
    }
    if (o.out && (o.abs ? !(absd = malloc(3 * region * sizeof *absd)) : !(heat = malloc(region * sizeof *heat)))) {
        free(heat);
        image_rows_close(ra);
        image_rows_close(rb);
        return cli_fail(EXIT_INTERNAL, "diff", "out of memory for the heatmap");
    }
    idiff_stats s;
    at_max m;
    int bad = image_idiff_rows(ra, &a, rb, &b, (float)o.fail, (float)o.warn, (float)o.failrel, (float)o.warnrel, &s, heat,
                               absd, m.a, m.b, err, sizeof err);
    image_rows_close(ra);
    image_rows_close(rb);
    if (bad) {
        free(heat);
        free(absd);
        if (bad == 3)
            return cli_fail(EXIT_INTERNAL, "diff", "%s", err);
        return cli_fail(EXIT_DIFF_UNREADABLE, "diff", "%s: %s", bad == 1 ? pa : pb, err);
    }
    /* the notes once both have been read: an image that cannot be read gets its one line alone */
    if (a.x != b.x || a.y != b.y)
        cli_note("diff", "%s's data window starts at (%d, %d) but %s's at (%d, %d): compared as placed, over %dx%d from "
                         "(%d, %d), black where only one has pixels (as idiff)", pa, a.x, a.y, pb, b.x, b.y, w, h, x0, y0);
    else if (a.w != b.w || a.h != b.h)
        cli_note("diff", "%s is %dx%d but %s is %dx%d: compared over %dx%d, black where only one has pixels (as idiff)", pa,
                 a.w, a.h, pb, b.w, b.h, w, h);
    if (a.nch != b.nch)
        cli_note("diff", "%s has %d channels but %s has %d: the missing ones read as 0 (as idiff)", pa, a.nch, pb, b.nch);
    int result = decide(&o, &s, npels);
    if (report_text_wanted(&o.d)) { /* as idiff: -v shows the figures even under -q */
        if (!o.quiet)
            printf("Comparing \"%s\" and \"%s\"\n", pa, pb);
        if (o.verbose || (result && !o.quiet))
            print_report(&a, &b, &m, &o, &s, npels);
        if (!o.quiet)
            puts(verdict[result]);
        fflush(stdout);
    }
    if (o.quiet && result == 2 && report_text_wanted(&o.d))
        fputs("FAILURE\n", stderr);
    if (o.out && (s.max != 0 || !o.od))
        rc = write_output(&o, heat, absd, w, h);
    if (!rc && (o.d.json || o.d.csv))
        rc = report_write("diff", &o.d, to_json(pa, pb, &a, &b, &m, &o, &s, npels, result), NULL, NULL);
    if (!rc)
        rc = result;
    free(heat);
    free(absd);
    return rc;
}
