/* cmd_bench.c - `shellrender bench`: time and error of every method in every
 * format, with today's baselines, side by side in one run.  Each round times
 * every (row, angle, span) once in the same order, so that the machine's
 * drift hits all alike; a figure is the median over rounds.  A benchmark, not
 * a test: nothing here passes or fails. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "bench/bench.h"
#include "cli.h"
#include "io/output_file.h"
#include "nrm/simd.h"
#include "timing.h"

#define MAX_SPANS 8
#define MAX_ANGLES 8
#define MAX_ROWS 64
#define MAX_ROUNDS 101
#define MAX_SPAN_PX 65536

static const char *const help =
    "usage: shellrender bench [--methods LIST|all] [--formats LIST] [--spans LIST] [--angles LIST]\n"
    "                         [--rounds N] [--csv FILE] [--json FILE] [--plot FILE.svg|FILE.png]\n"
    "Time every method in every format (defaults: all methods; f32,q2.13,q16.16; spans\n"
    "8,64,512,4096 px; angles 1,10,30,45,90,120 deg; 11 rounds), with the baselines\n"
    "(the paper's classical-3div, scalar classical, SIMD exact, SIMD rsqrt+Newton) in\n"
    "the same run, and measure each row's worst length error, angle to nlerp and to\n"
    "slerp, and diffuse and specular (shininess 8, 32, 128) error in 8-bit levels.\n"
    "--plot draws time against error with gnuplot (Debian: gnuplot-nox).\n"
    "'shellrender bench --frames --help' describes the whole-frame benchmark.\n";

/* The rows: every listed method in every listed format it runs in, then the baselines. */
static int make_rows(const char *methods, const char *formats, bench_row *rows, size_t *nr)
{
    unsigned char wanted[MAX_ROWS];
    nrm_format fs[NRM_FORMAT_COUNT];
    size_t nf;
    int rc;
    if ((rc = cli_parse_method_set("bench", methods, wanted)) || (rc = cli_parse_format_list("bench", formats, fs, &nf)) ||
        (rc = cli_check_method_formats("bench", methods, wanted, fs, nf)))
        return rc;
    *nr = 0;
    for (size_t f = 0; f < nf; f++)
        for (size_t i = 0; i < nrm_method_count() && *nr < MAX_ROWS - 4; i++) { /* 4 left: classical-3div, 3 baselines */
            nrm_method m = nrm_method_at(i)->method;
            if (wanted[i] && nrm_format_supports(fs[f], m))
                rows[(*nr)++] = (bench_row){nrm_method_at(i)->name, BENCH_METHOD, {m, fs[f]}};
        }
    if (bench_find(&(bench_run){.rows = rows, .nrows = *nr}, BENCH_METHOD, "classical-3div") < 0)
        rows[(*nr)++] = (bench_row){"classical-3div", BENCH_METHOD, {{NRM_SPAN_NLERP, NRM_CLASSICAL_3DIV}, NRM_FORMAT_F32}};
    const nrm_method classical = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    rows[(*nr)++] = (bench_row){"baseline:scalar-classical", BENCH_SCALAR, {classical, NRM_FORMAT_F32}};
    rows[(*nr)++] = (bench_row){"baseline:simd-exact", BENCH_SIMD_EXACT, {classical, NRM_FORMAT_F32}};
    rows[(*nr)++] = (bench_row){"baseline:simd-rsqrt", BENCH_SIMD_RSQRT, {{NRM_SPAN_NLERP, NRM_RSQRT}, NRM_FORMAT_F32}};
    return 0;
}

static void progress(int tty, const char *what, size_t k, size_t n)
{
    if (tty)
        fprintf(stderr, "\rbench: %s %zu/%zu ", what, k, n);
}

/* Time and measure every cell; 0 or an exit code. */
static int measure(bench_row *rows, size_t nr, const double *angles, size_t na, const double *spans, size_t ns,
                   size_t rounds, bench_cell *cells)
{
    size_t maxm = 0;
    for (size_t s = 0; s < ns; s++)
        maxm = (size_t)spans[s] > maxm ? (size_t)spans[s] : maxm;
    bench_scratch *sc = bench_scratch_make(2 * maxm);
    bench_pairs *pp[MAX_ANGLES] = {0};
    double *t = malloc(nr * na * ns * 2 * rounds * sizeof *t);
    int ok = sc && t;
    for (size_t a = 0; a < na && ok; a++)
        ok = (pp[a] = bench_pairs_make(angles[a])) != NULL;
    if (ok) {
        int tty = isatty(2);
#define T_(i, a, s, twice, k) t[((((i) * na + (a)) * ns + (s)) * 2 + (twice)) * rounds + (k)]
        for (size_t k = 0; k < rounds; k++) {
            progress(tty, "timing round", k + 1, rounds);
            for (size_t a = 0; a < na; a++)
                for (size_t s = 0; s < ns; s++)
                    for (size_t i = 0; i < nr; i++)
                        for (int twice = 0; twice < 2; twice++)
                            T_(i, a, s, twice, k) = bench_time(&rows[i], (size_t)spans[s] << twice, pp[a], sc);
        }
        for (size_t i = 0; i < nr; i++) {
            progress(tty, "measuring errors, row", i + 1, nr);
            for (size_t a = 0; a < na; a++)
                for (size_t s = 0; s < ns; s++) {
                    bench_cell *c = &cells[(i * na + a) * ns + s];
                    double M = spans[s];
                    /* (T(2M) - T(M)) / M from the medians of each, per pixel: 2 t(2M) - t(M); where the
                     * noise leaves it at or below zero the per-pixel cost is below what the run resolves,
                     * and it is reported as not measured (NaN: an empty CSV field, null in JSON) */
                    double t1 = cli_median(&T_(i, a, s, 0, 0), rounds), t2 = cli_median(&T_(i, a, s, 1, 0), rounds);
                    c->ns_px_steady = 2 * t2 - t1 > 0 ? 2 * t2 - t1 : NAN;
                    c->ns_px = t1;
                    bench_errors(&rows[i], (size_t)M, pp[a], sc, c);
                }
        }
#undef T_
        if (tty)
            fputs("\r\033[K", stderr);
    }
    for (size_t a = 0; a < na; a++)
        bench_pairs_free(pp[a]);
    bench_scratch_free(sc);
    free(t);
    return ok ? 0 : cli_fail(EXIT_INTERNAL, "bench", "out of memory");
}

int cmd_bench(int argc, char **argv)
{
    static const struct option opts[] = {
        {"methods", required_argument, 0, 'm'}, {"formats", required_argument, 0, 'f'},
        {"spans", required_argument, 0, 's'},   {"angles", required_argument, 0, 'a'},
        {"rounds", required_argument, 0, 'r'},  {"csv", required_argument, 0, 'c'},
        {"json", required_argument, 0, 'j'},    {"plot", required_argument, 0, 'p'},
        {"help", no_argument, 0, 'h'},          {0, 0, 0, 0}};
    double spans[MAX_SPANS] = {8, 64, 512, 4096}, angles[MAX_ANGLES] = {1, 10, 30, 45, 90, 120};
    size_t ns = 4, na = 6, rounds = 11, nr = 0;
    const char *methods = "all", *formats = "f32,q2.13,q16.16", *csv = NULL, *json = NULL, *plot = NULL;
    int c, rc;
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--frames") == 0)
            return bench_frames(argc, argv);
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'm': methods = optarg; break;
        case 'f': formats = optarg; break;
        case 's': if ((rc = cli_parse_list("bench", "--spans", optarg, 2, MAX_SPAN_PX, spans, MAX_SPANS, &ns))) return rc; break;
        case 'a': if ((rc = cli_parse_list("bench", "--angles", optarg, 0, 180, angles, MAX_ANGLES, &na))) return rc; break;
        case 'r': if ((rc = cli_parse_size("bench", "--rounds", optarg, 1, MAX_ROUNDS, &rounds))) return rc; break;
        case 'c': csv = optarg; break;
        case 'j': json = optarg; break;
        case 'p': plot = optarg; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("bench", argv, optind);
        }
    }
    if (optind != argc)
        return cli_fail(EXIT_USAGE, "bench", "takes no positional arguments (try --help)");
    if (plot && !cli_ends_with(plot, ".svg") && !cli_ends_with(plot, ".png"))
        return cli_fail(EXIT_USAGE, "bench", "bad --plot '%s': the name must end in .svg or .png", plot);
    for (size_t s = 0; s < ns; s++)
        if (spans[s] != (double)(size_t)spans[s])
            return cli_fail(EXIT_USAGE, "bench", "bad --spans: %g is not a whole number of pixels", spans[s]);
    bench_row rows[MAX_ROWS];
    if ((rc = make_rows(methods, formats, rows, &nr)))
        return rc;
    if (cli_args_only)
        return 0;
    const char *outputs[3] = {csv, json, plot};
    for (int i = 0; i < 3; i++)
        if (outputs[i] && (rc = output_check("bench", outputs[i])))
            return rc;
    if (plot && !bench_plot_available())
        return cli_fail(EXIT_UNAVAILABLE, "bench", "--plot '%s' needs gnuplot (Debian: gnuplot-nox), which is not on the PATH",
                        plot);
    bench_cell *cells = calloc(nr * na * ns, sizeof *cells);
    if (!cells)
        return cli_fail(EXIT_INTERNAL, "bench", "out of memory");
    if ((rc = measure(rows, nr, angles, na, spans, ns, rounds, cells))) {
        free(cells);
        return rc;
    }
    bench_run run = {rows, nr, na, ns, rounds, angles, spans, cells, nrm_simd_name(nrm_simd_best()),
                     plot && cli_ends_with(plot, ".png")};
    bench_print_table(stdout, &run);
    bench_print_headlines(stdout, &run);
    rc = 0;
    if (!rc && csv) rc = bench_write_csv(csv, &run);
    if (!rc && json) rc = bench_write_json(json, &run);
    if (!rc && plot) rc = bench_write_plot(plot, &run);
    free(cells);
    return rc;
}
