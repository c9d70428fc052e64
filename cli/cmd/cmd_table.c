/* cmd_table.c - `shellrender table [--angles LIST] [--pixels LIST] [--pairs N]
 * [--format F] [--csv]`: every method's worst measured error over random
 * endpoint pairs (fixed seed, so the table is reproducible) against the
 * double-precision exact models: angle to nlerp, angle to the method's own
 * model, and length error.  In a fixed format the endpoints are rounded to
 * its grid and the models evaluated on the rounded endpoints. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "nrm/fixed_convert.h"
#include "nrm/reference.h"

#define MAX_LIST 16
#define MAX_METHODS 64

static const char *const help =
    "usage: shellrender table [--angles DEG,...] [--pixels M,...] [--pairs N]\n"
    "                         [--format f32|q2.13|q16.16] [--csv]\n"
    "Measure every method's worst error over N random endpoint pairs (default 16)\n"
    "per angle (default 10,30,45,90,120 deg) and span length (default 64,4096).\n";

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
static int measure(table_grid *g)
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

static void print_csv(const table_grid *g)
{
    puts("method,format,pixels,psi_deg,angle_nlerp_deg,angle_model_deg,length");
    for (size_t mi = 0; mi < nrm_method_count(); mi++)
        for (size_t p = 0; p < g->np; p++)
            for (size_t a = 0; a < g->na && nrm_format_supports(g->fmt, nrm_method_at(mi)->method); a++)
                printf("%s,%s,%g,%g,%.3g,%.3g,%.3g\n", nrm_method_at(mi)->name, nrm_format_name(g->fmt), g->pix[p],
                       g->angles[a], metric(&g->worst[mi][p][a], 0), metric(&g->worst[mi][p][a], 1),
                       metric(&g->worst[mi][p][a], 2));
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

int cmd_table(int argc, char **argv)
{
    static const struct option opts[] = {{"angles", required_argument, 0, 'a'}, {"pixels", required_argument, 0, 'p'},
                                         {"pairs", required_argument, 0, 'n'}, {"csv", no_argument, 0, 'c'},
                                         {"format", required_argument, 0, 'F'},
                                         {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    static table_grid g;
    g = (table_grid){.angles = {10, 30, 45, 90, 120}, .pix = {64, 4096}, .na = 5, .np = 2, .pairs = 16,
                     .fmt = NRM_FORMAT_F32};
    int csv = 0, c, rc;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'a': if ((rc = cli_parse_list("table", "--angles", optarg, 0, 180, g.angles, MAX_LIST, &g.na))) return rc; break;
        case 'p': if ((rc = cli_parse_list("table", "--pixels", optarg, 1, 65536, g.pix, MAX_LIST, &g.np))) return rc; break;
        case 'n': if ((rc = cli_parse_size("table", "--pairs", optarg, 1, 10000, &g.pairs))) return rc; break;
        case 'F': if ((rc = cli_parse_format("table", optarg, &g.fmt))) return rc; break;
        case 'c': csv = 1; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("table", argv, optind);
        }
    }
    if (optind != argc)
        return cli_fail(EXIT_USAGE, "table", "takes no positional arguments (try --help)");
    if (cli_args_only)
        return 0;
    if ((rc = measure(&g)))
        return rc;
    if (csv)
        print_csv(&g);
    else
        print_text(&g);
    return 0;
}
