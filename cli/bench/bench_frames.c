/* bench_frames.c - `shellrender bench --frames`: whole frames of the software
 * rasterizer, for every scene, size and thread count asked for, every nlerp
 * method and the fastest slerp-type one (angular-recurrence, 16 lanes), beside
 * the same frame with its normalization left out (nlerp's lerp shaded
 * unnormalized), which gives each method's normalization share of the frame,
 * and the frame with no normalization at all (V and H left unnormalized
 * too), which bounds that share: all three normalizations' share of
 * classical's frame.
 * A frame is a clear and a render into 8-bit sRGB colour and depth, what a
 * PNG render draws (the clear by the bands, strip by strip: o.clear); under --buffers float, a render into float colour,
 * normals and depth with the clear outside the timing (the frame that
 * compare timed until it raced GL on one footing, which
 * tools/bench/race_frames.sh times older builds on).  Rows are interleaved: every round draws every row once
 * at every thread count, after one untimed frame each; figures are medians, and each thread count's
 * classical frame is also given as a ratio to the first count's.  A share is the median over the
 * rounds of each round's own share (its rows drawn back to back), with the rounds' least and
 * greatest as its interval: one whose interval holds 0 is within the noise and is printed as
 * "~0 (+-spread)", not as a signed percentage (with one round there is no interval).  A benchmark,
 * not a test. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "bench/bench.h"
#include "cli.h"
#include "input/scene_source.h"
#include "nrm/raster.h"
#include "io/output_file.h"
#include "timing.h"

#define MAX_LIST 8
#define MAX_ROWS 64 /* at least nrm_method_count() + 1 */
#define MAX_ROUNDS 101

static const char *const help =
    "usage: shellrender bench --frames [--scenes LIST] [--sizes WxH,...] [--threads LIST] [--rounds N]\n"
    "                                  [--methods LIST|all] [--buffers srgb8|float] [--csv FILE]\n"
    "Time whole frames (clear + render to 8-bit sRGB and depth; --buffers float: render to float\n"
    "colour, normals and depth, the clear untimed) of every nlerp method and of\n"
    "angular-recurrence, beside the frame with the normalization left out and the frame with\n"
    "none at all (V and H unnormalized too; rows and thread counts interleaved, medians of N\n"
    "rounds, default 5); the share of classical's frame that its three normalizations (N, V,\n"
    "H) take, and classical's speedup over the first thread count.  A share is the median of the\n"
    "rounds' own, with their spread; one whose rounds disagree on its sign is within the noise:\n"
    "~0 (\u00b1spread).  Defaults: scenes sphere-16k,torus,big-triangles,sphere-fine;\n"
    "sizes 640x480,1024x1024,4096x4096; threads 1,2; methods: every nlerp one and\n"
    "angular-recurrence (--methods: those named, or all).\n";

typedef struct frame_row { const char *name; nrm_raster_options o; } frame_row;

/* The rows: the unnormalized lerp first, then the frame with no
 * normalization (NO_NORMALIZATION_ROW), then the methods (those of wanted,
 * or every nlerp method and angular-recurrence). */
#define NO_NORMALIZATION_ROW 1
static size_t make_rows(frame_row *rows, const unsigned char *wanted)
{
    size_t n = 0;
    rows[n] = (frame_row){"lerp (unnormalized)", nrm_raster_defaults()};
    rows[n++].o.unnormalized = 1;
    rows[n] = (frame_row){"none (N, V, H)", nrm_raster_defaults()};
    rows[n++].o.unnormalized = 2;
    for (size_t i = 0; i < nrm_method_count() && n < MAX_ROWS; i++) {
        const nrm_method_info *m = nrm_method_at(i);
        if (wanted ? wanted[i] : m->method.span == NRM_SPAN_NLERP || m->method.span == NRM_SPAN_ANGULAR_RECURRENCE) {
            rows[n] = (frame_row){m->name, nrm_raster_defaults()};
            rows[n++].o.kernel.method = m->method;
        }
    }
    return n;
}

/* A share of a frame over the rounds: (row - base) / row in each round. */
typedef struct share { double med, lo, hi; size_t rounds; } share;

static share share_of(const double *row, const double *base, size_t rounds)
{
    double v[MAX_ROUNDS];
    for (size_t j = 0; j < rounds; j++)
        v[j] = (row[j] - base[j]) / row[j];
    share r = {0, 0, 0, rounds};
    r.med = cli_median(v, rounds); /* sorts v */
    r.lo = v[0];
    r.hi = v[rounds - 1];
    return r;
}

/* Within the noise: the rounds disagree on its sign. */
static int share_in_noise(const share *s) { return s->rounds > 1 && s->lo <= 0 && s->hi >= 0; }
/* Half the interval, the spread printed beside a share. */
static double share_spread(const share *s) { return 0.5 * (s->hi - s->lo); }

/* "12.3% (+-0.4%)", or "~0 (+-1.2%)" within the noise; one round: the share alone. */
static const char *share_text(const share *s, char *buf, size_t n)
{
    if (s->rounds < 2)
        snprintf(buf, n, "%.1f%% (1 round)", 100 * s->med);
    else if (share_in_noise(s))
        snprintf(buf, n, "~0 (\u00b1%.1f%%)", 100 * fmax(-s->lo, s->hi));
    else
        snprintf(buf, n, "%.1f%% (\u00b1%.1f%%)", 100 * s->med, 100 * share_spread(s));
    return buf;
}

/* One scene and size: every row's median frame at every thread count, the
 * thread counts interleaved too (each round draws every row at each), so
 * that their ratios, like the rows', come from one stretch of the machine's
 * drift; ms[k][i] is row i's at thr[k], sh[k][i] its share over row 0
 * (the unnormalized lerp), nvh[k] the share of the classical row over the
 * frame with no normalization; the shaded pixel count. */
static int time_rows(const nrm_scene *s, int w, int h, const double *thr, size_t nt, size_t rounds, int float_buffers,
                     const frame_row *rows, size_t nr, size_t classical, double ms[][MAX_ROWS], share sh[][MAX_ROWS],
                     share *nvh, size_t *shaded)
{
    nrm_framebuffer *fb = float_buffers ? nrm_framebuffer_create(w, h) : nrm_framebuffer_create_with(w, h, NRM_FB_COLOR_SRGB8);
    static double t[MAX_LIST][MAX_ROWS][MAX_ROUNDS];
    if (!fb)
        return cli_fail(EXIT_INTERNAL, "bench", "out of memory for a %dx%d framebuffer", w, h);
    nrm_render_stats st = {0};
    nrm_status r = NRM_OK;
    for (size_t k = 0; k < nt; k++)
        for (size_t i = 0; i < nr && r == NRM_OK; i++) { /* one untimed frame a row */
            nrm_raster_options o = rows[i].o;
            o.threads = (int)thr[k];
            nrm_framebuffer_clear(fb);
            r = nrm_render(s, &o, fb, &st);
        }
    *shaded = st.pixels_shaded;
    for (size_t j = 0; j < rounds && r == NRM_OK; j++)
        for (size_t k = 0; k < nt; k++)
            for (size_t i = 0; i < nr && r == NRM_OK; i++) {
                nrm_raster_options o = rows[i].o;
                o.threads = (int)thr[k];
                if (float_buffers)
                    nrm_framebuffer_clear(fb);
                o.clear = !float_buffers; /* the 8-bit frame's clear, timed: by the bands, strip by strip */
                double t0 = cli_now_ms();
                r = nrm_render(s, &o, fb, NULL);
                t[k][i][j] = cli_now_ms() - t0;
            }
    for (size_t k = 0; k < nt && r == NRM_OK; k++) { /* the shares first: the medians sort the rounds */
        for (size_t i = 0; i < nr; i++)
            sh[k][i] = share_of(t[k][i], t[k][0], rounds);
        if (classical < nr)
            nvh[k] = share_of(t[k][classical], t[k][NO_NORMALIZATION_ROW], rounds);
    }
    for (size_t k = 0; k < nt; k++)
        for (size_t i = 0; i < nr; i++)
            ms[k][i] = cli_median(t[k][i], rounds);
    nrm_framebuffer_destroy(fb);
    return r == NRM_OK ? 0 : cli_fail(EXIT_DATA, "bench", "%s", nrm_strerror(r));
}

/* One measured row of one configuration, for the table and the CSV. */
typedef struct frame_result {
    const char *scene, *method;
    int w, h, threads;
    size_t shaded;
    double ms;
    share share; /* (ms - the unnormalized frame's) / ms, over the rounds */
} frame_result;

typedef struct frame_results { frame_result *r; size_t n, cap; } frame_results;

static int keep(frame_results *all, const frame_result *r)
{
    if (all->n == all->cap) {
        frame_result *g = realloc(all->r, (all->cap ? 2 * all->cap : 64) * sizeof *g);
        if (!g) return cli_fail(EXIT_INTERNAL, "bench", "out of memory");
        all->r = g;
        all->cap = all->cap ? 2 * all->cap : 64;
    }
    all->r[all->n++] = *r;
    return 0;
}

static double ns_px(const frame_result *r) { return 1e6 * r->ms / (double)(r->shaded ? r->shaded : 1); }

static void print_result(const frame_result *r, int baseline)
{
    char buf[64];
    printf("%-14s %5dx%-5d %2d  %-20s %9.3f %8.2f", r->scene, r->w, r->h, r->threads, r->method, r->ms, ns_px(r));
    if (baseline) printf("      -\n");
    else printf(" %s\n", share_text(&r->share, buf, sizeof buf));
}

static int write_csv(const char *tmp, const void *ctx, char *err, size_t errlen)
{
    const frame_results *all = ctx;
    FILE *f = bench_report_open(tmp, err, errlen);
    if (!f)
        return 1;
    /* the share's median, its interval over the rounds (least, greatest) and
     * 1 where that holds 0 (within the noise) */
    fputs("scene,width,height,threads,method,pixels_shaded,ms_per_frame,ns_per_shaded_pixel,normalization_share,"
          "share_min,share_max,share_in_noise\n", f);
    for (size_t i = 0; i < all->n; i++) {
        const frame_result *r = &all->r[i];
        fprintf(f, "%s,%d,%d,%d,%s,%zu,%.4f,%.3f,%.4f,%.4f,%.4f,%d\n", r->scene, r->w, r->h, r->threads, r->method,
                r->shaded, r->ms, ns_px(r), r->share.med, r->share.lo, r->share.hi, share_in_noise(&r->share));
    }
    return bench_report_close(f, err, errlen);
}

static int parse_sizes(const char *s, int *w, int *h, size_t *n)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", s);
    *n = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        if (*n == MAX_LIST)
            return cli_fail(EXIT_USAGE, "bench", "bad --sizes '%s': at most %d sizes", s, MAX_LIST);
        int rc = cli_parse_image_size("bench", tok, &w[*n], &h[*n]);
        if (rc) return rc;
        (*n)++;
    }
    return *n ? 0 : cli_fail(EXIT_USAGE, "bench", "bad --sizes '%s'", s);
}

int bench_frames(int argc, char **argv)
{
    static const struct option opts[] = {
        {"frames", no_argument, 0, 'F'}, {"scenes", required_argument, 0, 'S'}, {"sizes", required_argument, 0, 'z'},
        {"threads", required_argument, 0, 't'}, {"rounds", required_argument, 0, 'r'}, {"csv", required_argument, 0, 'c'},
        {"buffers", required_argument, 0, 'b'}, {"methods", required_argument, 0, 'm'}, {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    const char *scenes = "sphere-16k,torus,big-triangles,sphere-fine", *csv = NULL;
    int w[MAX_LIST], h[MAX_LIST], c, rc, float_buffers = 0;
    double thr[MAX_LIST] = {1, 2};
    size_t nsz, nt = 2, rounds = 5;
    unsigned char wanted[MAX_ROWS], *methods = NULL;
    if ((rc = parse_sizes("640x480,1024x1024,4096x4096", w, h, &nsz)))
        return rc;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'F': break;
        case 'S': scenes = optarg; break;
        case 'z': if ((rc = parse_sizes(optarg, w, h, &nsz))) return rc; break;
        case 't': if ((rc = cli_parse_list("bench", "--threads", optarg, 1, 256, thr, MAX_LIST, &nt))) return rc; break;
        case 'r': if ((rc = cli_parse_size("bench", "--rounds", optarg, 1, MAX_ROUNDS, &rounds))) return rc; break;
        case 'c': csv = optarg; break;
        case 'm':
            if ((rc = cli_parse_method_set("bench", optarg, wanted))) return rc;
            methods = wanted;
            break;
        case 'b':
            if (strcmp(optarg, "float") == 0 || strcmp(optarg, "srgb8") == 0) float_buffers = optarg[0] == 'f';
            else return cli_fail(EXIT_USAGE, "bench", "bad --buffers '%s': expected srgb8 or float", optarg);
            break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("bench", argv, optind);
        }
    }
    if (optind != argc)
        return cli_fail(EXIT_USAGE, "bench", "takes no positional arguments (try --help)");
    if (cli_args_only)
        return 0;
    if (csv && (rc = output_check("bench", csv)))
        return rc;
    printf("%-14s %-11s %2s  %-20s %9s %8s %7s\n", "scene", "size", "th", "method", "ms/frame", "ns/px", "normal.");
    frame_row rows[MAX_ROWS];
    size_t nr = make_rows(rows, methods), classical = 0;
    while (classical < nr && strcmp(rows[classical].name, "classical") != 0)
        classical++;
    frame_results all = {0};
    char list[512];
    snprintf(list, sizeof list, "%s", scenes);
    rc = 0;
    for (char *name = strtok(list, ","); name && !rc; name = strtok(NULL, ",")) {
        normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
        nrm_scene *s;
        if ((rc = scene_open("bench", name, &no, &s)))
            break;
        const char *scene = name; /* points into list, which outlives the results */
        for (size_t z = 0; z < nsz && !rc; z++) {
            size_t shaded = 0;
            static double ms[MAX_LIST][MAX_ROWS];
            static share sh[MAX_LIST][MAX_ROWS], nvh[MAX_LIST];
            if ((rc = time_rows(s, w[z], h[z], thr, nt, rounds, float_buffers, rows, nr, classical, ms, sh, nvh, &shaded)))
                break;
            for (size_t k = 0; k < nt && !rc; k++)
                for (size_t i = 0; i < nr && !rc; i++) {
                    frame_result r = {scene, rows[i].name, w[z], h[z], (int)thr[k], shaded, ms[k][i], sh[k][i]};
                    if (i == 0)
                        r.share = (share){0, 0, 0, 1}; /* the baseline itself */
                    print_result(&r, i <= NO_NORMALIZATION_ROW);
                    rc = keep(&all, &r);
                }
            for (size_t k = 0; k < nt && classical < nr; k++) {
                char buf[64];
                printf("%-14s %5dx%-5d %2d  classical: N, V and H take %s of the frame\n", scene, w[z], h[z],
                       (int)thr[k], share_text(&nvh[k], buf, sizeof buf));
            }
            for (size_t k = 1; k < nt && classical < nr; k++) /* the classical row against the first thread count's */
                printf("%-14s %5dx%-5d %2d  classical: %.2fx the frame at %d thread%s\n", scene, w[z], h[z], (int)thr[k],
                       ms[0][classical] / ms[k][classical], (int)thr[0], thr[0] == 1 ? "" : "s");
            fflush(stdout);
        }
        nrm_scene_destroy(s);
    }
    if (!rc && csv)
        rc = output_commit("bench", csv, write_csv, &all);
    free(all.r);
    return rc;
}
