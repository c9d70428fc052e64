/* cmd_table.c - `shellrender table`: every method's worst measured error
 * over random endpoint pairs (fixed seed, so the table is reproducible)
 * against the double-precision exact models: angle to nlerp, angle to the
 * method's own model, and length error.  In a fixed format the endpoints are
 * rounded to its grid and the models evaluated on the rounded endpoints. */
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "io/json_out.h"
#include "io/report.h"
#include "nrm/fixed_convert.h"
#include "nrm/reference.h"
#include "opts/cli_opts.h"
#include "progress.h"

#define MAX_LIST 16
#define MAX_METHODS 64

enum { OPT_ANGLES = 0x200, OPT_PIXELS, OPT_PAIRS, OPT_FORMAT };

static const cli_opt opts[] = {
    {OPT_ANGLES, 0, "angles", CLI_ARG, "LIST", "endpoint angles, degrees, 0 to 180", "10,30,45,90,120", NULL},
    {OPT_PIXELS, 0, "pixels", CLI_ARG, "LIST", "span lengths in pixels, 1 to 65536", "64,4096", NULL},
    {OPT_PAIRS, 0, "pairs", CLI_ARG, "N", "random endpoint pairs per cell (seed 1), 1 to 10000", "16", NULL},
    {OPT_FORMAT, 0, "format", CLI_ARG, "LIST", "number formats: f32, q2.13, q16.16", "f32", NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_table = {
    "table", "", "Measure every method's worst error over random endpoint pairs.",
    "The errors are against the exact double-precision models: the angle to nlerp, the angle to the\n"
    "method's own model (degrees) and the length error |len-1|; in a fixed format the endpoints are\n"
    "rounded to its grid first.  Each format lists the methods that run in it.\n",
    opts, CLI_EXITS_BASE, 0};

static const char *const metric_titles[3] = {"worst angle to nlerp (deg)", "worst angle to own model (deg)",
                                             "worst length error |len-1|"};

static double metric(const nrm_span_error *e, int k)
{
    return k == 0 ? e->angle_nlerp * 180 / M_PI : k == 1 ? e->angle_model * 180 / M_PI : e->length;
}

/* What one table holds: the grid and the worst errors on it. */
typedef struct table_grid {
    double angles[MAX_LIST], pix[MAX_LIST];
    size_t na, np, pairs;
    nrm_format fmt;
    nrm_span_error worst[MAX_METHODS][MAX_LIST][MAX_LIST]; /* [method][pixels][angle] */
} table_grid;

/* The worst errors of every method the format runs, over the same pairs for
 * each.  0, or the exit code after the error. */
static int measure(table_grid *g, size_t fi, size_t nf)
{
    size_t maxm = 1;
    for (size_t p = 0; p < g->np; p++)
        maxm = (size_t)g->pix[p] > maxm ? (size_t)g->pix[p] : maxm;
    float *buf = malloc(3 * maxm * sizeof *buf);
    int32_t *scratch = malloc(3 * maxm * sizeof *scratch);
    int rc = buf && scratch ? 0 : cli_fail(EXIT_INTERNAL, "table", "out of memory");
    for (size_t mi = 0; mi < nrm_method_count() && mi < MAX_METHODS && !rc; mi++) {
        nrm_kernel k = {nrm_method_at(mi)->method, g->fmt};
        if (!nrm_format_supports(k.format, k.method))
            continue;
        progress_set("%s, %s (%zu of %zu formats)", nrm_method_at(mi)->name, nrm_format_name(g->fmt), fi + 1, nf);
        for (size_t p = 0; p < g->np && !rc; p++)
            for (size_t a = 0; a < g->na && !rc; a++) {
                uint64_t rng = 1; /* the same pairs for every method */
                nrm_span_error w = {0, 0, 0};
                size_t M = (size_t)g->pix[p];
                for (size_t r = 0; r < g->pairs && !rc; r++) {
                    nrm_vec3 va, vb;
                    nrm_span_error e;
                    nrm_ref_pair(g->angles[a] * M_PI / 180, &rng, &va, &vb);
                    if (nrm_span_any(k, va, vb, M, buf, buf + M, buf + 2 * M, scratch) != NRM_OK) {
                        rc = cli_fail(EXIT_INTERNAL, "table", "%s failed", nrm_method_name(k.method));
                        break;
                    }
                    nrm_span_measure_output(k.method, nrm_fx_round_vec3(k.format, va), nrm_fx_round_vec3(k.format, vb), M,
                                            buf, buf + M, buf + 2 * M, &e);
                    w.length = fmax(w.length, e.length);
                    w.angle_model = fmax(w.angle_model, e.angle_model);
                    w.angle_nlerp = fmax(w.angle_nlerp, e.angle_nlerp);
                }
                g->worst[mi][p][a] = w;
            }
    }
    free(buf);
    free(scratch);
    return rc;
}

static void print_csv_rows(FILE *f, const table_grid *g)
{
    for (size_t mi = 0; mi < nrm_method_count(); mi++)
        for (size_t p = 0; p < g->np; p++)
            for (size_t a = 0; a < g->na && nrm_format_supports(g->fmt, nrm_method_at(mi)->method); a++)
                fprintf(f, "%s,%s,%g,%g,%.3g,%.3g,%.3g\n", nrm_method_at(mi)->name, nrm_format_name(g->fmt), g->pix[p],
                        g->angles[a], metric(&g->worst[mi][p][a], 0), metric(&g->worst[mi][p][a], 1),
                        metric(&g->worst[mi][p][a], 2));
}

static void add_json_rows(cJSON *rows, const table_grid *g)
{
    for (size_t mi = 0; rows && mi < nrm_method_count(); mi++)
        for (size_t p = 0; p < g->np; p++)
            for (size_t a = 0; a < g->na && nrm_format_supports(g->fmt, nrm_method_at(mi)->method); a++) {
                cJSON *r = cJSON_CreateObject();
                cJSON_AddStringToObject(r, "method", nrm_method_at(mi)->name);
                cJSON_AddStringToObject(r, "format", nrm_format_name(g->fmt));
                json_number(r, "pixels", g->pix[p]);
                json_number(r, "psi_deg", g->angles[a]);
                json_number(r, "angle_nlerp_deg", metric(&g->worst[mi][p][a], 0));
                json_number(r, "angle_model_deg", metric(&g->worst[mi][p][a], 1));
                json_number(r, "length", metric(&g->worst[mi][p][a], 2));
                cJSON_AddItemToArray(rows, r);
            }
}

static void print_text(const table_grid *g)
{
    printf("%s: worst over %zu random endpoint pairs per cell (shellrender table, seed 1)\n", nrm_format_name(g->fmt),
           g->pairs);
    for (size_t p = 0; p < g->np; p++)
        for (int k = 0; k < 3; k++) {
            printf("\n%g-pixel span: %s\n%-19s", g->pix[p], metric_titles[k], "method");
            for (size_t a = 0; a < g->na; a++)
                printf(" %9g deg", g->angles[a]);
            putchar('\n');
            for (size_t mi = 0; mi < nrm_method_count(); mi++) {
                if (!nrm_format_supports(g->fmt, nrm_method_at(mi)->method))
                    continue;
                printf("%-19s", nrm_method_at(mi)->name);
                for (size_t a = 0; a < g->na; a++)
                    printf(" %13.2g", metric(&g->worst[mi][p][a], k));
                putchar('\n');
            }
        }
}

/* Every format's grid, measured; the CSV text, built as each is measured. */
typedef struct table_run { char *csv; size_t csv_len; FILE *csv_f; cJSON *json, *rows; } table_run;

static void write_csv(FILE *f, const void *ctx)
{
    const table_run *t = ctx;
    fputs("method,format,pixels,psi_deg,angle_nlerp_deg,angle_model_deg,length\n", f);
    fwrite(t->csv, 1, t->csv_len, f);
}

int cmd_table(int argc, char **argv)
{
    static table_grid g;
    g = (table_grid){.angles = {10, 30, 45, 90, 120}, .pix = {64, 4096}, .na = 5, .np = 2, .pairs = 16,
                     .fmt = NRM_FORMAT_F32};
    nrm_format fs[NRM_FORMAT_COUNT] = {NRM_FORMAT_F32};
    size_t nf = 1;
    report_dest d = {0};
    cli_parser p;
    const char *arg;
    int c, rc;
    cli_parse_begin(&p, &cli_cmd_table, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case OPT_ANGLES: if ((rc = cli_parse_list("table", "--angles", arg, 0, 180, g.angles, MAX_LIST, &g.na))) return rc; break;
        case OPT_PIXELS: if ((rc = cli_parse_whole_list("table", "--pixels", arg, 1, 65536, g.pix, MAX_LIST, &g.np))) return rc; break;
        case OPT_PAIRS: if ((rc = cli_parse_size("table", "--pairs", arg, 1, 10000, &g.pairs))) return rc; break;
        case OPT_FORMAT: if ((rc = cli_parse_format_list("table", arg, fs, &nf))) return rc; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 0)) || (rc = report_check("table", &d)))
        return rc;
    if (cli_args_only)
        return 0;
    table_run t = {0};
    t.csv_f = open_memstream(&t.csv, &t.csv_len);
    t.json = d.json ? cJSON_CreateObject() : NULL;
    if (t.json) {
        json_count(t.json, "pairs", g.pairs);
        cJSON_AddNumberToObject(t.json, "seed", 1);
        t.rows = cJSON_AddArrayToObject(t.json, "rows");
    }
    rc = t.csv_f && (!d.json || t.rows) ? 0 : cli_fail(EXIT_INTERNAL, "table", "out of memory");
    progress_begin("table", "measuring");
    for (size_t f = 0; f < nf && !rc; f++) {
        g.fmt = fs[f];
        if ((rc = measure(&g, f, nf)))
            break;
        if (report_text_wanted(&d)) {
            if (f)
                putchar('\n');
            print_text(&g);
            fflush(stdout);
        }
        print_csv_rows(t.csv_f, &g);
        add_json_rows(t.rows, &g);
    }
    progress_end();
    if (t.csv_f)
        fclose(t.csv_f);
    if (!rc)
        rc = report_write("table", &d, t.json, write_csv, &t);
    else
        cJSON_Delete(t.json);
    free(t.csv);
    return rc;
}
