/* cmd_normalize.c - `shellrender normalize [--method NAME] [--format F] [--simd PATH] X,Y,Z`:
 * one vector through one normalizer, printed as x,y,z: 9 significant digits
 * in f32 (enough to read back the exact float), the exact decimal value of
 * the raw result in a fixed format. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "nrm/simd.h"

static const char *const help =
    "usage: shellrender normalize [--method NAME] [--format f32|q2.13|q16.16]\n"
    "                             [--simd portable|sse2|avx2|avx512] X,Y,Z\n"
    "Normalize one vector with a normalizer (default classical), in a format\n"
    "(default f32; X,Y,Z are rounded to a fixed format's grid first), on a SIMD\n"
    "path (f32; default: the best this CPU runs).  Prints x,y,z.  A component may\n"
    "also be nan, inf, -inf, max or -max (FLT_MAX), to try the special inputs.\n";

static int run(int argc, char **argv)
{
    static const struct option opts[] = {
        {"method", required_argument, 0, 'm'}, {"format", required_argument, 0, 'f'},
        {"simd", required_argument, 0, 's'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    nrm_format fmt = NRM_FORMAT_F32;
    nrm_method m = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    nrm_simd path = nrm_simd_best();
    int c, rc;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'm':
            if ((rc = cli_parse_method("normalize", optarg, &m)))
                return rc;
            if (m.span != NRM_SPAN_NLERP)
                return cli_fail(EXIT_USAGE, "normalize", "'%s' is a span method; normalize takes a normalizer", optarg);
            break;
        case 'f':
            if ((rc = cli_parse_format("normalize", optarg, &fmt)))
                return rc;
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
    if ((rc = cli_parse_vec3_special("normalize", "vector", argv[optind], &v)))
        return rc;
    if (!nrm_format_supports(fmt, m))
        return cli_fail(EXIT_USAGE, "normalize", "%s does not run in %s (see 'shellrender methods')",
                        nrm_method_name(m), nrm_format_name(fmt));
    if (cli_args_only)
        return 0;
    double r[3];
    if (fmt == NRM_FORMAT_F32) {
        nrm_normalize_soa_on(path, m.norm, &v.x, &v.y, &v.z, 1);
        r[0] = v.x; r[1] = v.y; r[2] = v.z;
    } else {
        nrm_fx3 q, out;
        if ((rc = cli_quantize("normalize", "vector", fmt, v, &q)))
            return rc;
        nrm_fx_normalize(fmt, m.norm, q, &out);
        double one = 1 << nrm_format_frac_bits(fmt);
        r[0] = out.x / one; r[1] = out.y / one; r[2] = out.z / one;
    }
    for (int i = 0; i < 3; i++) {
        cli_print_value(fmt, r[i]);
        putchar(i < 2 ? ',' : '\n');
    }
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
