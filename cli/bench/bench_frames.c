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
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench/bench.h"
#include "cli.h"
#include "input/scene_source.h"
#include "io/json_out.h"
#include "io/report.h"
#include "nrm/raster.h"
#include "opts/cli_opts.h"
#include "progress.h"
#include "timing.h"

#define MAX_LIST 8
#define MAX_ROWS 64 /* at least nrm_method_count() + 1 */
#define MAX_ROUNDS 101

enum { OPT_FRAMES = 0x200, OPT_SIZE, OPT_THREADS, OPT_ROUNDS, OPT_METHOD, OPT_BUFFERS, OPT_SCENES_OLD };

static const cli_opt opts[] = {
    {OPT_FRAMES, 0, "frames", CLI_NOARG, NULL, "the frame benchmark, this one (it must be given)", NULL, NULL},
    {OPT_SIZE, 0, "size", CLI_ARG, "LIST", "frame sizes WxH, comma-separated", "640x480,1024x1024,4096x4096", NULL},
    {OPT_THREADS, 0, "threads", CLI_ARG, "LIST", "render thread counts, comma-separated, 1 to 256", "1,2", NULL},
    {OPT_ROUNDS, 0, "rounds", CLI_ARG, "N", "interleaved rounds; a figure is their median", "5", NULL},
    {OPT_METHOD, 0, "method", CLI_ARG, "LIST", "methods, comma-separated, or all", "nlerp ones, angular-recurrence", NULL},
    {OPT_BUFFERS, 0, "buffers", CLI_ARG, "B", "srgb8 (timed clear, sRGB8 + depth) or float (untimed clear)", "srgb8", NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    {OPT_SCENES_OLD, 0, "scenes", CLI_ARG, "LIST", NULL, NULL, "SCENE arguments"},
    {OPT_SIZE, 0, "sizes", CLI_ARG, "LIST", NULL, NULL, "--size LIST"},
    {OPT_METHOD, 0, "methods", CLI_ARG, "LIST", NULL, NULL, "--method LIST"},
    CLI_OPT_ALLOW_OUTSIDE,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_bench_frames = {
    "bench --frames", "[SCENE]...", "Time whole frames of every method, beside the frame without normalization.",
    "SCENEs default to sphere-16k torus big-triangles sphere-fine.  Each method's frame is beside the\n"
    "frame with its normalization left out and the frame with none at all (V and H unnormalized too):\n"
    "the share of classical's frame that its three normalizations (N, V, H) take, and classical's\n"
    "speedup over the first thread count.  Rows and thread counts are interleaved; --buffers float\n"
    "renders to float colour, normals and depth.  A share is the median of the rounds' own, with\n"
    "their spread; one whose rounds disagree on its sign is within the noise: ~0 (\u00b1spread).\n"
    "A benchmark, not a test.\n",
    opts, CLI_EXITS_SCENE, 0};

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
    share share;  /* (ms - the unnormalized frame's) / ms, over the rounds */
    int baseline; /* the unnormalized and no-normalization rows, which have no share */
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

static void write_csv(FILE *f, const void *ctx)
{
    const frame_results *all = ctx;
    /* the share's median, its interval over the rounds (least, greatest) and
     * 1 where that holds 0 (within the noise) */
    fputs("scene,width,height,threads,method,pixels_shaded,ms_per_frame,ns_per_shaded_pixel,normalization_share,"
          "share_min,share_max,share_in_noise\n", f);
    for (size_t i = 0; i < all->n; i++) {
        const frame_result *r = &all->r[i];
        fprintf(f, "%s,%d,%d,%d,%s,%zu,%.4f,%.3f,%.4f,%.4f,%.4f,%d\n", r->scene, r->w, r->h, r->threads, r->method,
                r->shaded, r->ms, ns_px(r), r->share.med, r->share.lo, r->share.hi, share_in_noise(&r->share));
    }
}

static cJSON *to_json(const frame_results *all, size_t rounds, int float_buffers)
{
    cJSON *o = cJSON_CreateObject();
    json_count(o, "rounds", rounds);
    cJSON_AddStringToObject(o, "buffers", float_buffers ? "float" : "srgb8");
    cJSON *rows = cJSON_AddArrayToObject(o, "rows");
    for (size_t i = 0; rows && i < all->n; i++) {
        const frame_result *r = &all->r[i];
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "scene", r->scene);
        cJSON_AddNumberToObject(j, "width", r->w);
        cJSON_AddNumberToObject(j, "height", r->h);
        cJSON_AddNumberToObject(j, "threads", r->threads);
        cJSON_AddStringToObject(j, "method", r->method);
        json_count(j, "pixels_shaded", r->shaded);
        json_number(j, "ms_per_frame", r->ms);
        json_number(j, "ns_per_shaded_pixel", ns_px(r));
        json_number(j, "normalization_share", r->baseline ? NAN : r->share.med);
        json_number(j, "share_min", r->baseline ? NAN : r->share.lo);
        json_number(j, "share_max", r->baseline ? NAN : r->share.hi);
        cJSON_AddBoolToObject(j, "share_in_noise", !r->baseline && share_in_noise(&r->share));
        cJSON_AddItemToArray(rows, j);
    }
    return o;
}

int bench_frames(int argc, char **argv)
{
    const char *default_scenes[] = {"sphere-16k", "torus", "big-triangles", "sphere-fine"};
    const char *scenes[MAX_LIST], *arg;
    char scene_list[512] = "";
    size_t nscenes = 0;
    int w[MAX_LIST] = {640, 1024, 4096}, h[MAX_LIST] = {480, 1024, 4096}, c, rc, float_buffers = 0;
    double thr[MAX_LIST] = {1, 2};
    size_t nsz = 3, nt = 2, rounds = 5;
    method_selection sel;
    report_dest d = {0};
    cli_parser p;
    cli_selection_init(&sel, NULL, 0);
    cli_parse_begin(&p, &cli_cmd_bench_frames, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case OPT_FRAMES: break;
        case OPT_SCENES_OLD: snprintf(scene_list, sizeof scene_list, "%s", arg); break;
        case OPT_SIZE: if ((rc = cli_parse_image_sizes("bench", arg, w, h, MAX_LIST, &nsz))) return rc; break;
        case OPT_THREADS: if ((rc = cli_parse_whole_list("bench", "--threads", arg, 1, 256, thr, MAX_LIST, &nt))) return rc; break;
        case OPT_ROUNDS: if ((rc = cli_parse_size("bench", "--rounds", arg, 1, MAX_ROUNDS, &rounds))) return rc; break;
        case OPT_METHOD: if ((rc = cli_selection_add_methods("bench", &sel, arg, 0))) return rc; break;
        case OPT_BUFFERS:
            if (strcmp(arg, "float") == 0 || strcmp(arg, "srgb8") == 0) float_buffers = arg[0] == 'f';
            else return cli_fail(EXIT_USAGE, "bench", "bad --buffers '%s': expected srgb8 or float", arg);
            break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, MAX_LIST)))
        return rc;
    for (int i = 0; i < p.nops; i++)
        scenes[nscenes++] = p.ops[i];
    for (char *q = scene_list, *tok; nscenes < MAX_LIST && (tok = strsep(&q, ",")) != NULL;)
        if (*tok)
            scenes[nscenes++] = tok;
    if (!nscenes)
        for (size_t i = 0; i < sizeof default_scenes / sizeof default_scenes[0]; i++)
            scenes[nscenes++] = default_scenes[i];
    sel.nformats = 1; /* frames are drawn in f32 */
    sel.formats[0] = NRM_FORMAT_F32;
    if ((rc = cli_selection_finish("bench", &sel, 0)))
        return rc;
    unsigned char wanted[MAX_ROWS];
    for (size_t i = 0; i < nrm_method_count() && i < MAX_ROWS; i++)
        wanted[i] = (unsigned char)cli_selection_runs(&sel, i, NRM_FORMAT_F32);
    if (cli_args_only)
        return 0;
    if ((rc = report_check("bench", &d)))
        return rc;
    static nrm_scene *loaded[MAX_LIST];
    for (size_t si = 0; si < nscenes; si++) { /* every scene before any timing: a bad one fails alone */
        normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
        if ((rc = scene_open("bench", scenes[si], &no, &loaded[si]))) {
            while (si--)
                nrm_scene_destroy(loaded[si]);
            return rc;
        }
    }
    int text = report_text_wanted(&d);
    if (text)
        printf("%-14s %-11s %2s  %-20s %9s %8s %7s\n", "scene", "size", "th", "method", "ms/frame", "ns/px", "normal.");
    frame_row rows[MAX_ROWS];
    size_t nr = make_rows(rows, sel.any_named || sel.all ? wanted : NULL), classical = 0;
    while (classical < nr && strcmp(rows[classical].name, "classical") != 0)
        classical++;
    frame_results all = {0};
    rc = 0;
    progress_begin("bench", "starting");
    for (size_t si = 0; si < nscenes && !rc; si++) {
        nrm_scene *s = loaded[si];
        const char *scene = scenes[si]; /* argv's or scene_list's, which outlive the results */
        for (size_t z = 0; z < nsz && !rc; z++) {
            size_t shaded = 0;
            static double ms[MAX_LIST][MAX_ROWS];
            static share sh[MAX_LIST][MAX_ROWS], nvh[MAX_LIST];
            progress_set("%s %dx%d (%zu of %zu scenes)", scene, w[z], h[z], si + 1, nscenes);
            if ((rc = time_rows(s, w[z], h[z], thr, nt, rounds, float_buffers, rows, nr, classical, ms, sh, nvh, &shaded)))
                break;
            for (size_t k = 0; k < nt && !rc; k++)
                for (size_t i = 0; i < nr && !rc; i++) {
                    frame_result r = {scene, rows[i].name, w[z], h[z], (int)thr[k], shaded, ms[k][i], sh[k][i],
                                      i <= NO_NORMALIZATION_ROW};
                    if (i == 0)
                        r.share = (share){0, 0, 0, 1}; /* the baseline itself */
                    if (text)
                        print_result(&r, r.baseline);
                    rc = keep(&all, &r);
                }
            for (size_t k = 0; text && k < nt && classical < nr; k++) {
                char buf[64];
                printf("%-14s %5dx%-5d %2d  classical: N, V and H take %s of the frame\n", scene, w[z], h[z],
                       (int)thr[k], share_text(&nvh[k], buf, sizeof buf));
            }
            for (size_t k = 1; text && k < nt && classical < nr; k++) /* the classical row against the first thread count's */
                printf("%-14s %5dx%-5d %2d  classical: %.2fx the frame at %d thread%s\n", scene, w[z], h[z], (int)thr[k],
                       ms[0][classical] / ms[k][classical], (int)thr[0], thr[0] == 1 ? "" : "s");
            fflush(stdout);
        }
    }
    for (size_t si = 0; si < nscenes; si++)
        nrm_scene_destroy(loaded[si]);
    progress_end();
    if (!rc)
        rc = report_write("bench", &d, d.json ? to_json(&all, rounds, float_buffers) : NULL, write_csv, &all);
    free(all.r);
    return rc;
}
