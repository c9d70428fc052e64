/* cmd_bench.c - `shellrender bench [--spans LIST] [--rounds N] [--csv]`: ns per
 * pixel of every method in every format it runs in, spans at psi = 30 deg,
 * per-span setup included.  Each round times every (method, format, span)
 * once, in the same order, so that the machine's drift hits all alike; the
 * figure is the median over rounds, also given as a ratio to f32 classical
 * and to the paper's classical-3div measured in the same run.  A benchmark,
 * not a test: nothing here passes or fails. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "cli.h"
#include "nrm/fixed_convert.h"
#include "nrm/reference.h"

#define MAX_SPANS 8
#define MAX_ROWS 64
#define MAX_ROUNDS 101

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct row { nrm_method m; nrm_format f; } row;

#define PAIRS 64

/* PAIRS endpoint pairs 30 deg apart, as float and as each fixed format holds them. */
typedef struct pairs { nrm_vec3 a[PAIRS], b[PAIRS]; nrm_fx3 qa[NRM_FORMAT_COUNT][PAIRS], qb[NRM_FORMAT_COUNT][PAIRS]; } pairs;

static void make_pairs(pairs *p)
{
    uint64_t rng = 30;
    for (int i = 0; i < PAIRS; i++) {
        nrm_ref_pair(M_PI / 6, &rng, &p->a[i], &p->b[i]);
        for (int f = 1; f < NRM_FORMAT_COUNT; f++) {
            p->qa[f][i] = nrm_fx_from_vec3((nrm_format)f, p->a[i]);
            p->qb[f][i] = nrm_fx_from_vec3((nrm_format)f, p->b[i]);
        }
    }
}

/* ns per pixel of one (method, format) on spans of M pixels, over enough
 * spans to fill about 0.2 ms.  The spans cycle through different endpoint
 * pairs: repeating one span would let the branch predictor learn it. */
static double time_once(row r, size_t M, const pairs *p, float *buf, int32_t *ibuf)
{
    size_t reps = 1 + 50000 / M;
    double t0 = now_ns();
    for (size_t k = 0; k < reps; k++) {
        size_t i = k % PAIRS;
        if (r.f == NRM_FORMAT_F32)
            nrm_span(r.m, p->a[i], p->b[i], M, buf, buf + M, buf + 2 * M);
        else
            nrm_fx_span(r.f, r.m, p->qa[r.f][i], p->qb[r.f][i], M, ibuf, ibuf + M, ibuf + 2 * M);
    }
    return (now_ns() - t0) / (double)(reps * M);
}

int cmd_bench(int argc, char **argv)
{
    static const struct option opts[] = {{"spans", required_argument, 0, 's'}, {"rounds", required_argument, 0, 'r'},
                                         {"csv", no_argument, 0, 'c'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    double spans[MAX_SPANS] = {8, 64, 512, 4096};
    size_t ns = 4, rounds = 11;
    int csv = 0, c, rc;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 's': if ((rc = cli_parse_list("bench", "--spans", optarg, 2, 65536, spans, MAX_SPANS, &ns))) return rc; break;
        case 'r': if ((rc = cli_parse_size("bench", "--rounds", optarg, 1, MAX_ROUNDS, &rounds))) return rc; break;
        case 'c': csv = 1; break;
        case 'h':
            puts("usage: shellrender bench [--spans M,...] [--rounds N] [--csv]\n"
                 "Median ns per pixel of every method and format, spans at psi = 30 deg.");
            return 0;
        default: return cli_bad_option("bench", argv, optind);
        }
    }
    if (optind != argc)
        return cli_fail(EXIT_USAGE, "bench", "takes no positional arguments (try --help)");
    if (cli_args_only)
        return 0;
    row rows[MAX_ROWS];
    size_t nr = 0;
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        for (size_t i = 0; i < nrm_method_count() && nr < MAX_ROWS; i++)
            if (nrm_format_supports((nrm_format)f, nrm_method_at(i)->method))
                rows[nr++] = (row){nrm_method_at(i)->method, (nrm_format)f};
    size_t maxm = 0;
    for (size_t s = 0; s < ns; s++)
        maxm = (size_t)spans[s] > maxm ? (size_t)spans[s] : maxm;
    float *buf = malloc(3 * maxm * sizeof *buf);
    int32_t *ibuf = malloc(3 * maxm * sizeof *ibuf);
    double(*t)[MAX_SPANS][MAX_ROUNDS] = malloc(sizeof(double[MAX_ROWS][MAX_SPANS][MAX_ROUNDS]));
    pairs *pp = malloc(sizeof *pp);
    if (!buf || !ibuf || !t || !pp) {
        free(buf); free(ibuf); free(t); free(pp);
        return cli_fail(EXIT_INTERNAL, "bench", "out of memory");
    }
    make_pairs(pp);
    for (size_t k = 0; k < rounds; k++)
        for (size_t r = 0; r < nr; r++)
            for (size_t s = 0; s < ns; s++)
                t[r][s][k] = time_once(rows[r], (size_t)spans[s], pp, buf, ibuf);
    double med[MAX_ROWS][MAX_SPANS];
    for (size_t r = 0; r < nr; r++)
        for (size_t s = 0; s < ns; s++) {
            qsort(t[r][s], rounds, sizeof(double), cmp_double);
            med[r][s] = t[r][s][rounds / 2];
        }
    /* the baselines are rows 0 (classical) and 1 (classical-3div) of f32 */
    if (csv)
        puts("method,format,pixels,ns_per_pixel,ratio_to_classical,ratio_to_classical_3div");
    else
        printf("median ns/pixel over %zu interleaved rounds, spans at 30 deg; (x) = time relative to f32 classical\n"
               "%-19s %-7s", rounds, "method", "format");
    if (!csv) {
        for (size_t s = 0; s < ns; s++)
            printf(" %11g px     ", spans[s]);
        putchar('\n');
    }
    for (size_t r = 0; r < nr; r++) {
        if (!csv)
            printf("%-19s %-7s", nrm_method_name(rows[r].m), nrm_format_name(rows[r].f));
        for (size_t s = 0; s < ns; s++) {
            if (csv)
                printf("%s,%s,%g,%.4g,%.4g,%.4g\n", nrm_method_name(rows[r].m), nrm_format_name(rows[r].f), spans[s],
                       med[r][s], med[r][s] / med[0][s], med[r][s] / med[1][s]);
            else
                printf(" %8.3g (%5.2fx)", med[r][s], med[r][s] / med[0][s]);
        }
        if (!csv)
            putchar('\n');
    }
    free(buf);
    free(ibuf);
    free(t);
    free(pp);
    return 0;
}
