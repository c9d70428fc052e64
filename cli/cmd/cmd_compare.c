/* cmd_compare.c - `shellrender compare [SCENE] [--methods all|LIST] [--formats LIST]
 * [--size WxH] [--repeat N] [--threads N] [--noperspective] [--json]`: every
 * method rendered by the software rasterizer beside the OpenGL reference, in
 * one run: median frame times and their ratios to software classical and to
 * GL, and the error in 8-bit levels and in normal angle against GL's nlerp. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "glref.h"
#include "cli.h"
#include "compare/image_compare.h"
#include "nrm/color.h"
#include "nrm/auto.h"
#include "nrm/raster.h"
#include "input/scene_source.h"

#define MAX_ROWS 64
#define MAX_REPEAT 101

static const char *const help =
    "usage: shellrender compare [SCENE] [--methods all|NAME,...] [--formats f32,q2.13,q16.16] [--size WxH]\n"
    "                           [--repeat N] [--threads N] [--noperspective] [--json]\n"
    "                           [--method auto --tolerance 0.05deg|0.5lv]\n"
    "Render SCENE with every method (default all, in f32) and with OpenGL; print one\n"
    "row per method: median frame time of N frames (default 5; the rows' frames\n"
    "interleaved, after one untimed frame each), ratios to software classical and\n"
    "to GL, and errors against GL's nlerp.\n";

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int cmp_d(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return (x > y) - (x < y); }
static double median(double *v, size_t n) { qsort(v, n, sizeof *v, cmp_d); return v[n / 2]; }

typedef struct errs { double max_lv, mean_lv, psnr, pct_over1, max_deg; } errs;

typedef struct row {
    nrm_method m;
    nrm_format f;
    int is_auto;
    double ms;
    errs own, nlerp; /* against GL's exact evaluation of the method's own model, and of nlerp */
    double budget;   /* with --method auto: worst angle + length error against the exact software nlerp */
} row;

/* Worst angle to ref plus length error, over pixels ref covers (radians). */
static double budget_error(const float *n, const float *ref, size_t px)
{
    double worst = 0;
    for (size_t i = 0; i < px; i++) {
        nrm_dvec3 a = {n[3 * i], n[3 * i + 1], n[3 * i + 2]}, b = {ref[3 * i], ref[3 * i + 1], ref[3 * i + 2]};
        if (nrm_dlen(b) > 0)
            worst = fmax(worst, nrm_dangle(a, b) + fabs(nrm_dlen(a) - 1.0));
    }
    return worst;
}

static void cpu_model(char *out, size_t n)
{
    snprintf(out, n, "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[256];
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, "model name", 10) == 0) {
            char *p = strchr(line, ':');
            if (p) { snprintf(out, n, "%s", p + 2); out[strcspn(out, "\n")] = '\0'; }
            break;
        }
    if (f) fclose(f);
}

/* Errors of a software image against the reference, in 8-bit levels, and the
 * normals' largest angle, over the pixels either covers. */
static void errors(const float *c, const float *n, const float *rc, const float *rn, size_t px, errs *r)
{
    double sum = 0, sum2 = 0, mx = 0, deg = 0;
    size_t cov = 0, over = 0;
    for (size_t i = 0; i < px; i++) {
        int a = n[3 * i] != 0 || n[3 * i + 1] != 0 || n[3 * i + 2] != 0;
        int b = rn[3 * i] != 0 || rn[3 * i + 1] != 0 || rn[3 * i + 2] != 0;
        if (!a && !b)
            continue;
        cov++;
        double pm = 0;
        for (int k = 0; k < 3; k++) {
            double d = abs((int)nrm_srgb8(c[3 * i + k]) - (int)nrm_srgb8(rc[3 * i + k]));
            sum += d;
            sum2 += d * d;
            pm = pm > d ? pm : d;
        }
        mx = mx > pm ? mx : pm;
        over += pm > 1;
        if (a && b)
            deg = fmax(deg, nrm_dangle((nrm_dvec3){n[3 * i], n[3 * i + 1], n[3 * i + 2]},
                                       (nrm_dvec3){rn[3 * i], rn[3 * i + 1], rn[3 * i + 2]}) * 180 / M_PI);
    }
    double m = 3.0 * (double)(cov ? cov : 1);
    r->max_lv = mx;
    r->mean_lv = sum / m;
    r->psnr = sum2 > 0 ? 20 * log10(255.0 / sqrt(sum2 / m)) : INFINITY;
    r->pct_over1 = 100.0 * (double)over / (double)(cov ? cov : 1);
    r->max_deg = deg;
}

int cmd_compare(int argc, char **argv)
{
    static const struct option opts[] = {
        {"methods", required_argument, 0, 'm'}, {"formats", required_argument, 0, 'f'}, {"size", required_argument, 0, 's'},
        {"repeat", required_argument, 0, 'r'}, {"threads", required_argument, 0, 't'}, {"noperspective", no_argument, 0, 'p'},
        {"json", no_argument, 0, 'j'}, {"help", no_argument, 0, 'h'}, {"method", required_argument, 0, 'M'},
        {"tolerance", required_argument, 0, 'T'}, {0, 0, 0, 0}};
    const char *methods = "all", *formats = "f32", *tolerance = NULL;
    int is_auto = 0;
    int w = 640, h = 480, persp = 1, json = 0, c, rc, threads = (int)sysconf(_SC_NPROCESSORS_ONLN);
    size_t repeat = 5, t;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'm': methods = optarg; break;
        case 'f': formats = optarg; break;
        case 's': if ((rc = cli_parse_image_size("compare", optarg, &w, &h))) return rc; break;
        case 'r': if ((rc = cli_parse_size("compare", "--repeat", optarg, 1, MAX_REPEAT, &repeat))) return rc; break;
        case 't': if ((rc = cli_parse_size("compare", "--threads", optarg, 1, 256, &t))) return rc; threads = (int)t; break;
        case 'p': persp = 0; break;
        case 'j': json = 1; break;
        case 'M':
            if (strcmp(optarg, "auto") != 0)
                return cli_fail(EXIT_USAGE, "compare", "bad --method '%s': compare takes --method auto (and --methods LIST)", optarg);
            is_auto = 1;
            break;
        case 'T': tolerance = optarg; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("compare", argv, optind);
        }
    }
    if (argc - optind > 1)
        return cli_fail(EXIT_USAGE, "compare", "takes at most one scene (try --help)");
    /* the rows: methods x formats, classical f32 first (the ratio's baseline) */
    row rows[MAX_ROWS];
    size_t nr = 0;
    rows[nr++] = (row){{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32, 0, 0, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, 0};
    unsigned char wanted[MAX_ROWS];
    nrm_format fs[NRM_FORMAT_COUNT];
    size_t nf;
    if ((rc = cli_parse_method_set("compare", methods, wanted)) || (rc = cli_parse_format_list("compare", formats, fs, &nf)))
        return rc;
    for (size_t f = 0; f < nf; f++)
        for (size_t i = 0; i < nrm_method_count() && nr < MAX_ROWS; i++) {
            nrm_method m = nrm_method_at(i)->method;
            if (wanted[i] && nrm_format_supports(fs[f], m) && !(fs[f] == NRM_FORMAT_F32 && i == 0))
                rows[nr++] = (row){m, fs[f], 0, 0, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, 0};
        }
    if (is_auto != (tolerance != NULL))
        return cli_fail(EXIT_USAGE, "compare", "--method auto and --tolerance go together");
    if (cli_args_only)
        return 0;
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    nrm_scene *s;
    if ((rc = scene_open("compare", optind < argc ? argv[optind] : NULL, &no, &s)))
        return rc;
    nrm_auto_plan *plan = NULL;
    double tol = 0;
    if (is_auto) {
        if ((rc = cli_auto_tolerance("compare", tolerance, s, &tol)) || (rc = cli_auto_plan("compare", tol, &plan))) {
            nrm_scene_destroy(s);
            return rc;
        }
        if (nr < MAX_ROWS)
            rows[nr++] = (row){{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32, 1, 0, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, 0};
    }
    char err[300];
    glref *g = glref_create(w, h, err, sizeof err);
    if (!g) {
        nrm_scene_destroy(s);
        return cli_fail(EXIT_UNAVAILABLE, "compare", "%s", err);
    }
    size_t px = (size_t)w * (size_t)h;
    float *rcol[NRM_MODEL_COUNT] = {0}, *rnrm[NRM_MODEL_COUNT] = {0};
    nrm_framebuffer *fb = nrm_framebuffer_create(w, h);
    double gl_times[MAX_REPEAT], gl_ms = 0;
    nrm_status st = fb ? glref_load(g, s) : NRM_E_NOMEM;
    /* the references: every model a row needs, nlerp timed (frame 0 warms up) */
    for (size_t r = 0; r <= nr && st == NRM_OK; r++) {
        nrm_model md = r == nr ? NRM_MODEL_NLERP : nrm_method_model(rows[r].m);
        if (rcol[md])
            continue;
        rcol[md] = malloc(3 * px * sizeof(float));
        rnrm[md] = malloc(3 * px * sizeof(float));
        if (!rcol[md] || !rnrm[md]) { st = NRM_E_NOMEM; break; }
        size_t frames = md == NRM_MODEL_NLERP ? repeat + 1 : 1;
        for (size_t k = 0; k < frames && st == NRM_OK; k++)
            st = glref_draw(g, md, persp, k ? &gl_times[k - 1] : &gl_ms);
        if (st == NRM_OK && md == NRM_MODEL_NLERP)
            gl_ms = median(gl_times, repeat);
        if (st == NRM_OK)
            glref_read(g, rcol[md], rnrm[md]);
    }
    float *exact = NULL; /* the software rasterizer's exact nlerp normals, for the budget */
    nrm_render_stats auto_stats = {0};
    if (st == NRM_OK && plan) {
        nrm_raster_options o = {{NRM_SPAN_NLERP, NRM_ROBUST}, NRM_FORMAT_F32, persp, threads, NULL};
        st = nrm_render(s, &o, fb, NULL);
        exact = malloc(3 * px * sizeof *exact);
        if (!exact) st = NRM_E_NOMEM;
        else memcpy(exact, nrm_framebuffer_normals(fb), 3 * px * sizeof *exact);
    }
    /* one untimed frame a row, for its errors (frames are deterministic) */
    nrm_raster_options opt[MAX_ROWS];
    for (size_t r = 0; r < nr; r++)
        opt[r] = (nrm_raster_options){rows[r].m, rows[r].f, persp, threads, rows[r].is_auto ? plan : NULL};
    for (size_t r = 0; r < nr && st == NRM_OK; r++) {
        nrm_framebuffer_clear(fb);
        st = nrm_render(s, &opt[r], fb, rows[r].is_auto ? &auto_stats : NULL);
        if (st != NRM_OK)
            break;
        nrm_model md = nrm_method_model(rows[r].m);
        const float *c = nrm_framebuffer_color(fb), *n = nrm_framebuffer_normals(fb);
        errors(c, n, rcol[NRM_MODEL_NLERP], rnrm[NRM_MODEL_NLERP], px, &rows[r].nlerp);
        errors(c, n, rcol[md], rnrm[md], px, &rows[r].own);
        if (exact)
            rows[r].budget = budget_error(n, exact, px);
    }
    /* the timed frames in interleaved rounds, every row once a round, so that
     * the machine's drift falls on every row alike; medians */
    static double times[MAX_ROWS][MAX_REPEAT];
    for (size_t k = 0; k < repeat && st == NRM_OK; k++) {
        for (size_t r = 0; r < nr && st == NRM_OK; r++) {
            nrm_framebuffer_clear(fb); /* as GL's frame starts cleared; outside the timing */
            double t0 = now_ms();
            st = nrm_render(s, &opt[r], fb, NULL);
            times[r][k] = now_ms() - t0;
        }
        if (isatty(2))
            fprintf(stderr, "\rcompare: round %zu/%zu", k + 1, repeat);
    }
    for (size_t r = 0; r < nr && st == NRM_OK; r++)
        rows[r].ms = median(times[r], repeat);
    if (isatty(2))
        fputc('\n', stderr);
    if (st != NRM_OK) {
        rc = cli_fail(st == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, "compare", "%s", nrm_strerror(st));
    } else {
        char cpu[128];
        cpu_model(cpu, sizeof cpu);
        const char *lp = getenv("LP_NUM_THREADS");
        const glref_timing *gt = glref_timings(g);
        if (json) {
            printf("{\"scene\": \"%s\", \"width\": %d, \"height\": %d, \"perspective\": %d, \"cpu\": \"%s\", \"threads\": %d, "
                   "\"llvmpipe_threads\": \"%s\", \"gl\": \"%s\", \"gl_context_ms\": %.3f, \"gl_compile_ms\": %.3f, "
                   "\"gl_upload_ms\": %.3f, \"gl_frame_ms\": %.4f, \"repeat\": %zu, \"rows\": [",
                   optind < argc ? argv[optind] : "default", w, h, persp, cpu, threads, lp ? lp : "default", glref_describe(g),
                   gt->context_ms, gt->compile_ms, gt->upload_ms, gl_ms, repeat);
            for (size_t r = 0; r < nr; r++) {
                printf("%s{\"method\": \"%s\", \"format\": \"%s\", \"model\": \"%s\", \"ms\": %.4f, \"ratio_classical\": %.4f, "
                       "\"ratio_gl\": %.4f", r ? ", " : "", rows[r].is_auto ? "auto" : nrm_method_name(rows[r].m),
                       rows[r].is_auto ? tolerance : nrm_format_name(rows[r].f),
                       nrm_model_name(nrm_method_model(rows[r].m)), rows[r].ms, rows[r].ms / rows[0].ms, rows[r].ms / gl_ms);
                const errs *e[2] = {&rows[r].own, &rows[r].nlerp};
                const char *nm[2] = {"own", "nlerp"};
                for (int k = 0; k < 2; k++)
                    printf(", \"%s\": {\"max_levels\": %g, \"mean_levels\": %.5f, \"psnr\": %.3f, \"percent_over_1_level\": %.5f, "
                           "\"max_normal_deg\": %.6g}", nm[k], e[k]->max_lv, e[k]->mean_lv, isfinite(e[k]->psnr) ? e[k]->psnr : 999.0,
                           e[k]->pct_over1, e[k]->max_deg);
                if (plan)
                    printf(", \"budget_error_deg\": %.6g", rows[r].budget * 180 / M_PI);
                printf("}");
            }
            printf("]}\n");
        } else {
            printf("scene %s, %dx%d, %s; %s; software threads %d; llvmpipe threads %s\n",
                   optind < argc ? argv[optind] : "default (sphere-fine)", w, h, persp ? "perspective" : "noperspective", cpu,
                   threads, lp ? lp : "default (one per core)");
            printf("GL: %s; context %.1f ms, shaders %.1f ms, upload %.1f ms, frame %.3f ms (median of %zu after a warm-up)\n",
                   glref_describe(g), gt->context_ms, gt->compile_ms, gt->upload_ms, gl_ms, repeat);
            printf("errors in 8-bit levels over pixels either covers, normal angle where both do; against GL's exact\n"
                   "evaluation of the method's own model, and of nlerp\n");
            printf("%-19s %-7s %8s %6s %6s | %-13s %4s %6s %5s %6s %8s | %-4s %6s %5s %6s %8s\n", "", "", "", "", "",
                   "own model", "", "", "", "", "", "nlerp", "", "", "", "");
            printf("%-19s %-7s %8s %6s %6s | %-13s %4s %6s %5s %6s %8s | %4s %6s %5s %6s %8s\n", "method", "format", "ms",
                   "/clas", "/GL", "model", "max", "mean", "PSNR", ">1lv%", "angle", "max", "mean", "PSNR", ">1lv%", "angle");
            for (size_t r = 0; r < nr; r++)
                printf("%-19s %-7s %8.3f %6.2f %6.3f | %-13s %4g %6.4f %5.1f %6.3f %7.3g° | %4g %6.4f %5.1f %6.3f %7.3g°%s\n",
                       rows[r].is_auto ? "auto" : nrm_method_name(rows[r].m), rows[r].is_auto ? tolerance : nrm_format_name(rows[r].f),
                       rows[r].ms, rows[r].ms / rows[0].ms, rows[r].ms / gl_ms,
                       rows[r].is_auto ? "(per span)" : nrm_model_name(nrm_method_model(rows[r].m)), rows[r].own.max_lv,
                       rows[r].own.mean_lv, rows[r].own.psnr, rows[r].own.pct_over1, rows[r].own.max_deg, rows[r].nlerp.max_lv,
                       rows[r].nlerp.mean_lv, rows[r].nlerp.psnr, rows[r].nlerp.pct_over1, rows[r].nlerp.max_deg,
                       !plan ? "" : rows[r].budget <= tol ? "  within budget" : "  over budget");
            if (plan) {
                size_t fastest = nr;
                for (size_t r = 0; r + 1 < nr; r++)
                    if (rows[r].budget <= tol && (fastest == nr || rows[r].ms < rows[fastest].ms))
                        fastest = r;
                printf("budget %s = %.3g deg: auto's worst error %.3g deg\n", tolerance, tol * 180 / M_PI,
                       rows[nr - 1].budget * 180 / M_PI);
                cli_auto_report(stdout, plan, &auto_stats);
                if (fastest < nr)
                    printf("fastest single method within the budget everywhere: %s/%s, %.3f ms; auto takes %.2f times its time\n",
                           nrm_method_name(rows[fastest].m), nrm_format_name(rows[fastest].f), rows[fastest].ms,
                           rows[nr - 1].ms / rows[fastest].ms);
            }
        }
        rc = 0;
    }
    nrm_framebuffer_destroy(fb);
    free(exact);
    nrm_auto_plan_destroy(plan);
    for (int k = 0; k < NRM_MODEL_COUNT; k++) {
        free(rcol[k]);
        free(rnrm[k]);
    }
    glref_destroy(g);
    nrm_scene_destroy(s);
    return rc;
}
