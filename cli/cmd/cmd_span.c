/* cmd_span.c - `shellrender span --method NAME --from X,Y,Z --to X,Y,Z --pixels M
 * [--format F] [--csv]`: M rows "i,t,x,y,z" (t = i/(M-1); values as in
 * normalize), a header under --csv.  The endpoints are normalized (robust)
 * first, then rounded to a fixed format's grid. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"

static const char *const help =
    "usage: shellrender span --method NAME --from X,Y,Z --to X,Y,Z --pixels M\n"
    "                        [--format f32|q2.13|q16.16] [--csv]\n"
    "Interpolate M normals from one endpoint to the other (both normalized first).\n"
    "Prints M rows i,t,x,y,z; --csv adds the header line.  A normalizer name\n"
    "(classical, newton, ...) means nlerp normalized by it.\n";

int cmd_span(int argc, char **argv)
{
    static const struct option opts[] = {
        {"method", required_argument, 0, 'm'}, {"from", required_argument, 0, 'f'}, {"to", required_argument, 0, 't'},
        {"pixels", required_argument, 0, 'p'}, {"format", required_argument, 0, 'F'}, {"csv", no_argument, 0, 'c'},
        {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    nrm_format fmt = NRM_FORMAT_F32;
    nrm_method m;
    nrm_vec3 a, b;
    size_t M = 0;
    int have = 0, csv = 0, c, rc;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'm': if ((rc = cli_parse_method("span", optarg, &m))) return rc; have |= 1; break;
        case 'f': if ((rc = cli_parse_vec3("span", "--from", optarg, &a))) return rc; have |= 2; break;
        case 't': if ((rc = cli_parse_vec3("span", "--to", optarg, &b))) return rc; have |= 4; break;
        case 'p': if ((rc = cli_parse_size("span", "--pixels", optarg, 1, NRM_SPAN_MAX, &M))) return rc; have |= 8; break;
        case 'F': if ((rc = cli_parse_format("span", optarg, &fmt))) return rc; break;
        case 'c': csv = 1; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("span", argv, optind);
        }
    }
    if (have != 15 || optind != argc)
        return cli_fail(EXIT_USAGE, "span", "needs --method, --from, --to and --pixels, and nothing else (try --help)");
    a = nrm_normalize_robust(a);
    b = nrm_normalize_robust(b);
    if (a.x == 0 && a.y == 0 && a.z == 0)
        return cli_fail(EXIT_DATA, "span", "--from is the zero vector: it has no direction");
    if (b.x == 0 && b.y == 0 && b.z == 0)
        return cli_fail(EXIT_DATA, "span", "--to is the zero vector: it has no direction");
    if (!nrm_format_supports(fmt, m))
        return cli_fail(EXIT_USAGE, "span", "%s does not run in %s (see 'shellrender methods')", nrm_method_name(m),
                        nrm_format_name(fmt));
    if (cli_args_only)
        return 0;
    float *buf = malloc(3 * M * sizeof *buf);
    int32_t *scratch = malloc(3 * M * sizeof *scratch);
    if (!buf || !scratch) {
        free(buf);
        free(scratch);
        return cli_fail(EXIT_INTERNAL, "span", "out of memory for %zu pixels", M);
    }
    float *x = buf, *y = buf + M, *z = buf + 2 * M;
    nrm_status st = nrm_span_any((nrm_kernel){m, fmt}, a, b, M, x, y, z, scratch);
    free(scratch);
    if (st != NRM_OK) {
        free(buf);
        return cli_fail(EXIT_DATA, "span", "%s", nrm_strerror(st));
    }
    if (csv)
        puts("i,t,x,y,z");
    for (size_t i = 0; i < M; i++) {
        printf("%zu,%.9g", i, M > 1 ? (double)i / (double)(M - 1) : 0.0);
        const float v[3] = {x[i], y[i], z[i]};
        for (int k = 0; k < 3; k++) {
            putchar(',');
            cli_print_value(fmt, v[k]);
        }
        putchar('\n');
    }
    free(buf);
    return 0;
}
