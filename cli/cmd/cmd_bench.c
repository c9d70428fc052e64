/* cmd_bench.c - `shellrender bench`: time and error of every method in every
 * format, with today's baselines, side by side in one run.  Each round times
 * every (row, angle, span) once in the same order, so that the machine's
 * drift hits all alike; a figure is the median over rounds.  A benchmark, not
 * a test: nothing here passes or fails. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench/bench.h"
#include "cli.h"
#include "io/output_file.h"
#include "io/report.h"
#include "nrm/simd.h"
#include "opts/cli_opts.h"
#include "progress.h"
#include "timing.h"

#define MAX_SPANS 8
#define MAX_ANGLES 8
#define MAX_ROWS 64
#define MAX_ROUNDS 101
#define MAX_SPAN_PX 65536

enum { OPT_METHOD = 0x200, OPT_FORMAT, OPT_PIXELS, OPT_ANGLES, OPT_ROUNDS, OPT_PLOT, OPT_FRAMES };

static const cli_opt opts[] = {
    {OPT_METHOD, 0, "method", CLI_ARG, "LIST", "methods, comma-separated, or all", "all", NULL},
    {OPT_FORMAT, 0, "format", CLI_ARG, "LIST", "number formats: f32, q2.13, q16.16", "f32,q2.13,q16.16", NULL},
    {OPT_PIXELS, 0, "pixels", CLI_ARG, "LIST", "span lengths in pixels, 2 to 65536", "8,64,512,4096", NULL},
    {OPT_ANGLES, 0, "angles", CLI_ARG, "LIST", "endpoint angles, degrees, 0 to 180", "1,10,30,45,90,120", NULL},
    {OPT_ROUNDS, 0, "rounds", CLI_ARG, "N", "interleaved timing rounds; a figure is their median", "11", NULL},
    {OPT_PLOT, 0, "plot", CLI_ARG, "FILE", "time against error, .svg or .png, by gnuplot (Debian: gnuplot-nox)", NULL, NULL},
    {OPT_FRAMES, 0, "frames", CLI_NOARG, NULL, "time whole frames instead ('shellrender bench --frames --help')", NULL, NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    {OPT_METHOD, 0, "methods", CLI_ARG, "LIST", NULL, NULL, "--method LIST"},
    {OPT_FORMAT, 0, "formats", CLI_ARG, "LIST", NULL, NULL, "--format LIST"},
    {OPT_PIXELS, 0, "spans", CLI_ARG, "LIST", NULL, NULL, "--pixels LIST"},
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_bench = {
    "bench", "", "Time every method in every format, with the baselines, and measure each one's errors.",
    "The baselines run in the same rounds: the paper's classical-3div, scalar classical, SIMD exact and\n"
    "SIMD rsqrt+Newton.  Each row's errors: worst length error, angle to nlerp and to slerp, and diffuse\n"
    "and specular (shininess 8, 32, 128) error in 8-bit levels.  A named method runs in each listed\n"
    "format it has; an explicit --format it lacks is an error.  --method may be given more than once.\n"
    "A benchmark, not a test: nothing here passes or fails.\n",
    opts, CLI_EXITS_SERVICE, 0};

/* The rows: every selected method in every listed format it runs in, then the baselines. */
static void make_rows(const method_selection *sel, bench_row *rows, size_t *nr)
{
    *nr = 0;
    for (size_t f = 0; f < sel->nformats; f++)
        for (size_t i = 0; i < nrm_method_count() && *nr < MAX_ROWS - 4; i++) /* 4 left: classical-3div, 3 baselines */
            if (cli_selection_runs(sel, i, sel->formats[f]))
                rows[(*nr)++] = (bench_row){nrm_method_at(i)->name, BENCH_METHOD, {nrm_method_at(i)->method, sel->formats[f]}};
    if (bench_find(&(bench_run){.rows = rows, .nrows = *nr}, BENCH_METHOD, "classical-3div") < 0)
        rows[(*nr)++] = (bench_row){"classical-3div", BENCH_METHOD, {{NRM_SPAN_NLERP, NRM_CLASSICAL_3DIV}, NRM_FORMAT_F32}};
    const nrm_method classical = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    rows[(*nr)++] = (bench_row){"baseline:scalar-classical", BENCH_SCALAR, {classical, NRM_FORMAT_F32}};
    rows[(*nr)++] = (bench_row){"baseline:simd-exact", BENCH_SIMD_EXACT, {classical, NRM_FORMAT_F32}};
    rows[(*nr)++] = (bench_row){"baseline:simd-rsqrt", BENCH_SIMD_RSQRT, {{NRM_SPAN_NLERP, NRM_RSQRT}, NRM_FORMAT_F32}};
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
#define T_(i, a, s, twice, k) t[((((i) * na + (a)) * ns + (s)) * 2 + (twice)) * rounds + (k)]
        for (size_t k = 0; k < rounds; k++) {
            progress_set("timing round %zu/%zu", k + 1, rounds);
            for (size_t a = 0; a < na; a++)
                for (size_t s = 0; s < ns; s++)
                    for (size_t i = 0; i < nr; i++)
                        for (int twice = 0; twice < 2; twice++)
                            T_(i, a, s, twice, k) = bench_time(&rows[i], (size_t)spans[s] << twice, pp[a], sc);
        }
        for (size_t i = 0; i < nr; i++) {
            progress_set("measuring errors, row %zu/%zu", i + 1, nr);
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
    }
    for (size_t a = 0; a < na; a++)
        bench_pairs_free(pp[a]);
    bench_scratch_free(sc);
    free(t);
    return ok ? 0 : cli_fail(EXIT_INTERNAL, "bench", "out of memory");
}

int cmd_bench(int argc, char **argv)
{
    double spans[MAX_SPANS] = {8, 64, 512, 4096}, angles[MAX_ANGLES] = {1, 10, 30, 45, 90, 120};
    size_t ns = 4, na = 6, rounds = 11, nr = 0;
    static const nrm_format all_formats[] = {NRM_FORMAT_F32, NRM_FORMAT_Q2_13, NRM_FORMAT_Q16_16};
    const char *plot = NULL, *arg;
    method_selection sel;
    report_dest d = {0};
    cli_parser p;
    int c, rc;
    for (int i = 1; i < argc && strcmp(argv[i], "--") != 0; i++)
        if (strcmp(argv[i], "--frames") == 0)
            return bench_frames(argc, argv);
    cli_selection_init(&sel, all_formats, 3);
    cli_parse_begin(&p, &cli_cmd_bench, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case OPT_METHOD: if ((rc = cli_selection_add_methods("bench", &sel, arg, 0))) return rc; break;
        case OPT_FORMAT: if ((rc = cli_selection_set_formats("bench", &sel, arg))) return rc; break;
        case OPT_PIXELS: if ((rc = cli_parse_whole_list("bench", "--pixels", arg, 2, MAX_SPAN_PX, spans, MAX_SPANS, &ns))) return rc; break;
        case OPT_ANGLES: if ((rc = cli_parse_list("bench", "--angles", arg, 0, 180, angles, MAX_ANGLES, &na))) return rc; break;
        case OPT_ROUNDS: if ((rc = cli_parse_size("bench", "--rounds", arg, 1, MAX_ROUNDS, &rounds))) return rc; break;
        case OPT_PLOT: plot = arg; break;
        case OPT_FRAMES: return bench_frames(argc, argv); /* --frames abbreviated (--fr): that benchmark's own options */
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 0)))
        return rc;
    if (plot && !cli_ends_with(plot, ".svg") && !cli_ends_with(plot, ".png"))
        return cli_fail(EXIT_USAGE, "bench", "bad --plot '%s': the name must end in .svg or .png", plot);
    for (size_t s = 0; s < ns; s++)
        if (spans[s] != (double)(size_t)spans[s])
            return cli_fail(EXIT_USAGE, "bench", "bad --pixels: %g is not a whole number of pixels", spans[s]);
    if ((rc = cli_selection_finish("bench", &sel, 1)))
        return rc;
    bench_row rows[MAX_ROWS];
    make_rows(&sel, rows, &nr);
    if (cli_args_only)
        return 0;
    if ((rc = report_check("bench", &d)) || (plot && (rc = output_check("bench", plot))))
        return rc;
    if (plot && !bench_plot_available())
        return cli_fail(EXIT_UNAVAILABLE, "bench", "--plot '%s' needs gnuplot (Debian: gnuplot-nox), which is not on the PATH",
                        plot);
    bench_cell *cells = calloc(nr * na * ns, sizeof *cells);
    if (!cells)
        return cli_fail(EXIT_INTERNAL, "bench", "out of memory");
    progress_begin("bench", "starting");
    rc = measure(rows, nr, angles, na, spans, ns, rounds, cells);
    progress_end();
    if (rc) {
        free(cells);
        return rc;
    }
    bench_run run = {rows, nr, na, ns, rounds, angles, spans, cells, nrm_simd_name(nrm_simd_best()),
                     plot && cli_ends_with(plot, ".png")};
    if (report_text_wanted(&d)) {
        bench_print_table(stdout, &run);
        bench_print_headlines(stdout, &run);
    }
    rc = report_write("bench", &d, d.json ? bench_json(&run) : NULL, bench_csv, &run);
    if (!rc && plot)
        rc = bench_write_plot(plot, &run);
    free(cells);
    return rc;
}
