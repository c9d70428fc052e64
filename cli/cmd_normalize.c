/* cmd_normalize.c - `shellrender normalize [--method NAME] [--simd PATH] X,Y,Z`:
 * one vector through one normalizer, printed as x,y,z with 9 significant
 * digits (enough to read back the exact float). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "nrm/simd.h"

static const char *const help =
    "usage: shellrender normalize [--method NAME] [--simd portable|sse2|avx2|avx512] X,Y,Z\n"
    "Normalize one vector with a normalizer (default classical) on a SIMD path\n"
    "(default: the best this CPU runs).  Prints x,y,z with 9 significant digits.\n";

static int run(int argc, char **argv)
{
    static const struct option opts[] = {
        {"method", required_argument, 0, 'm'}, {"simd", required_argument, 0, 's'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    nrm_method m = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    nrm_simd path = nrm_simd_best();
    int c, rc;
    opterr = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'm':
            if ((rc = cli_parse_method("normalize", optarg, &m)))
                return rc;
            if (m.span != NRM_SPAN_NLERP)
                return cli_fail(EXIT_USAGE, "normalize", "'%s' is a span method; normalize takes a normalizer", optarg);
            break;
        case 's':
            if (nrm_simd_parse(optarg, &path) != NRM_OK)
                return cli_fail(EXIT_USAGE, "normalize", "unknown SIMD path '%s'", optarg);
            if (!nrm_simd_supported(path))
                return cli_fail(EXIT_USAGE, "normalize", "this CPU does not run the %s path", optarg);
            break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("normalize", argv, optind);
        }
    }
    if (argc - optind != 1)
        return cli_fail(EXIT_USAGE, "normalize", "expected one vector X,Y,Z (try --help)");
    nrm_vec3 v;
    if ((rc = cli_parse_vec3("normalize", "vector", argv[optind], &v)))
        return rc;
    nrm_normalize_soa_on(path, m.norm, &v.x, &v.y, &v.z, 1);
    printf("%.9g,%.9g,%.9g\n", v.x, v.y, v.z);
    return 0;
}

int cmd_normalize(int argc, char **argv)
{
    char **args = cli_protect_negative_numbers(argc, argv);
    if (!args)
        return cli_fail(EXIT_INTERNAL, "normalize", "out of memory");
    int n = 0;
    while (args[n])
        n++;
    int rc = run(n, args);
    free(args);
    return rc;
}
