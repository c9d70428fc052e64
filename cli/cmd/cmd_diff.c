/* cmd_diff.c - `shellrender diff A B [--warn T] [--fail T] [--failpercent P]
 * [-o DIFF.png] [--json]`, after OpenImageIO's idiff.  Exit codes: 0 PASS,
 * 1 WARNING, 2 FAILURE, 3 the sizes differ, 4 a file is unreadable, 64 usage. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "compare/image_compare.h"
#include "io/image_io.h"
#include "io/json_out.h"
#include "io/output_file.h"

static const char *const help =
    "usage: shellrender diff A B [--warn T] [--fail T] [--failpercent P] [-o DIFF.png|DIFF.exr] [--json]\n"
    "Compare two PNG or EXR images channel by channel, as stored (8- and 16-bit PNG\n"
    "values as v/255 and v/65535), alpha too when either image has it.\n"
    "A pixel warns when a channel differs by more than --warn (default 0.5/255:\n"
    "any 8-bit difference) and fails above --fail (default 1/255: more than one\n"
    "level); the result fails when more than --failpercent (default 0) percent of\n"
    "the pixels fail.  -o writes a heatmap: in PNG black 0, blue, red, yellow,\n"
    "white at 8 levels (8/255) and above; in EXR each pixel's largest error.\n";

static const char chan[4] = {'R', 'G', 'B', 'A'};

/* The heatmap as -o's extension asks: 8-bit PNG colours, or the errors
 * themselves in an EXR (each pixel's largest channel error, in R, G and B). */
static int write_heat(const char *path, const float *heat, int w, int h)
{
    size_t n = (size_t)w * (size_t)h;
    int exr = cli_ends_with(path, ".exr"), rc;
    void *px = malloc(3 * n * (exr ? sizeof(float) : 1));
    if (!px)
        return cli_fail(EXIT_INTERNAL, "diff", "out of memory for the heatmap");
    if (exr) {
        float *f = px;
        for (size_t i = 0; i < n; i++)
            f[3 * i] = f[3 * i + 1] = f[3 * i + 2] = heat[i];
        image_rgbf im = {w, h, f};
        rc = output_commit("diff", path, image_write_exr, &im);
    } else {
        image_heatmap(heat, n, 8.0 / 255, px);
        image_rgb8 im = {w, h, px};
        rc = output_commit("diff", path, image_write_png, &im);
    }
    free(px);
    return rc;
}

int cmd_diff(int argc, char **argv)
{
    static const struct option opts[] = {{"warn", required_argument, 0, 'w'}, {"fail", required_argument, 0, 'f'},
                                         {"failpercent", required_argument, 0, 'p'}, {"json", no_argument, 0, 'j'},
                                         {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    double warn = 0.5 / 255, fail = 1.0 / 255, failpct = 0, v;
    const char *heat_out = NULL;
    int json = 0, c, rc;
    size_t nv;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "o:", opts, NULL)) != -1) {
        switch (c) {
        case 'w': if ((rc = cli_parse_list("diff", "--warn", optarg, 0, 1e30, &v, 1, &nv))) return rc; warn = v; break;
        case 'f': if ((rc = cli_parse_list("diff", "--fail", optarg, 0, 1e30, &v, 1, &nv))) return rc; fail = v; break;
        case 'p': if ((rc = cli_parse_list("diff", "--failpercent", optarg, 0, 100, &v, 1, &nv))) return rc; failpct = v; break;
        case 'o': heat_out = optarg; break;
        case 'j': json = 1; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("diff", argv, optind);
        }
    }
    if (argc - optind != 2)
        return cli_fail(EXIT_USAGE, "diff", "needs two images A and B (try --help)");
    if (heat_out && !cli_ends_with(heat_out, ".png") && !cli_ends_with(heat_out, ".exr"))
        return cli_fail(EXIT_USAGE, "diff", "bad -o '%s': the name must end in .png or .exr", heat_out);
    if (cli_args_only)
        return 0;
    const char *pa = argv[optind], *pb = argv[optind + 1];
    int wa, ha, wb, hb, alpha_a, alpha_b;
    float *a = NULL, *b = NULL;
    char err[256];
    if (image_read_rgba(pa, &wa, &ha, &a, &alpha_a, err, sizeof err))
        return cli_fail(4, "diff", "%s: %s", pa, err);
    if (image_read_rgba(pb, &wb, &hb, &b, &alpha_b, err, sizeof err)) {
        free(a);
        return cli_fail(4, "diff", "%s: %s", pb, err);
    }
    if (wa != wb || ha != hb) {
        free(a); free(b);
        return cli_fail(3, "diff", "%s is %dx%d but %s is %dx%d", pa, wa, ha, pb, wb, hb);
    }
    size_t n = (size_t)wa * (size_t)ha;
    float *heat = heat_out ? malloc(n * sizeof *heat) : NULL;
    image_diff_stats s;
    int nch = alpha_a || alpha_b ? 4 : 3; /* alpha compared when either image has it */
    image_diff(a, b, wa, ha, nch, NULL, warn, fail, &s, heat);
    double pw = 100.0 * s.over_warn / (double)n, pf = 100.0 * s.over_fail / (double)n;
    int result = pf > failpct ? 2 : s.over_warn > 0 ? 1 : 0;
    const char *verdict[3] = {"PASS", "WARNING", "FAILURE"};
    rc = 0;
    if (heat_out)
        rc = heat ? write_heat(heat_out, heat, wa, ha) : cli_fail(EXIT_INTERNAL, "diff", "out of memory for the heatmap");
    if (!rc) {
        if (json) {
            cJSON *o = cJSON_CreateObject(), *at = cJSON_CreateArray();
            char ch[2] = {chan[s.max_c], '\0'};
            cJSON_AddStringToObject(o, "a", pa);
            cJSON_AddStringToObject(o, "b", pb);
            cJSON_AddNumberToObject(o, "width", wa);
            cJSON_AddNumberToObject(o, "height", ha);
            cJSON_AddNumberToObject(o, "channels", nch);
            json_number(o, "mean_error", s.mean);
            json_number(o, "rms_error", s.rms);
            json_number(o, "peak_snr", s.psnr);
            json_number(o, "max_error", s.max);
            cJSON_AddItemToArray(at, cJSON_CreateNumber(s.max_x));
            cJSON_AddItemToArray(at, cJSON_CreateNumber(s.max_y));
            cJSON_AddItemToArray(at, cJSON_CreateString(ch));
            cJSON_AddItemToObject(o, "max_at", at);
            float va[4], vb[4];
            for (int k = 0; k < 4; k++) { va[k] = s.max_a[k]; vb[k] = s.max_b[k]; }
            cJSON_AddItemToObject(o, "max_a", cJSON_CreateFloatArray(va, nch));
            cJSON_AddItemToObject(o, "max_b", cJSON_CreateFloatArray(vb, nch));
            json_number(o, "warn", warn);
            json_number(o, "fail", fail);
            cJSON_AddNumberToObject(o, "pixels_over_warn", (double)s.over_warn);
            json_number(o, "percent_over_warn", pw);
            cJSON_AddNumberToObject(o, "pixels_over_fail", (double)s.over_fail);
            json_number(o, "percent_over_fail", pf);
            cJSON_AddStringToObject(o, "result", verdict[result]);
            if (json_print(stdout, o))
                rc = cli_fail(EXIT_INTERNAL, "diff", "out of memory for the JSON");
        } else {
            printf("Comparing \"%s\" and \"%s\"\n", pa, pb);
            printf("  Mean error = %.6g\n  RMS error = %.6g\n  Peak SNR = %.6g\n", s.mean, s.rms, s.psnr);
            printf("  Max error  = %.6g @ (%d, %d, %c)  values are", s.max, s.max_x, s.max_y, chan[s.max_c]);
            for (int k = 0; k < 2 * nch; k++)
                printf("%s %.6g", k == nch ? " vs" : k ? "," : "", k < nch ? s.max_a[k] : s.max_b[k - nch]);
            putchar('\n');
            printf("  %zu pixels (%.4g%%) over %.6g\n  %zu pixels (%.4g%%) over %.6g\n%s\n", s.over_warn, pw, warn,
                   s.over_fail, pf, fail, verdict[result]);
        }
        if (!rc)
            rc = result;
    }
    free(a); free(b); free(heat);
    return rc;
}
