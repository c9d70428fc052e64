/* cmd_normalize.c - `shellrender normalize X,Y,Z`: one vector through one
 * normalizer, printed as x,y,z: 9 significant digits in f32 (enough to read
 * back the exact float), the exact decimal value of the raw result in a
 * fixed format. */
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "io/json_out.h"
#include "io/report.h"
#include "nrm/simd.h"
#include "opts/cli_opts.h"

enum { OPT_METHOD = 0x200, OPT_FORMAT, OPT_SIMD };

static const cli_opt opts[] = {
    {OPT_METHOD, 0, "method", CLI_ARG, "NAME", "a normalizer (an nlerp method of 'shellrender methods')", "classical", NULL},
    {OPT_FORMAT, 0, "format", CLI_ARG, "F", "f32, q2.13 or q16.16 (X,Y,Z rounded to its grid)", "f32", NULL},
    {OPT_SIMD, 0, "simd", CLI_ARG, "PATH", "f32's SIMD path: portable, sse2, avx2 or avx512", "the best here", NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_normalize = {
    "normalize", "X,Y,Z", "Normalize one vector with one normalizer and print x,y,z.",
    "A component may also be nan, inf, -inf, max or -max (FLT_MAX), to try the special inputs.\n"
    "f32 prints 9 significant digits; a fixed format, the exact decimal value of the raw result.\n",
    opts, CLI_EXITS_BASE, CLI_NUMBER_OPERANDS};

static void print_vec(FILE *f, nrm_format fmt, const double r[3])
{
    for (int i = 0; i < 3; i++) {
        cli_print_value(f, fmt, r[i]);
        fputc(i < 2 ? ',' : '\n', f);
    }
}

int cmd_normalize(int argc, char **argv)
{
    nrm_format fmt = NRM_FORMAT_F32;
    nrm_method m = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    nrm_simd path = nrm_simd_best();
    int simd_given = 0;
    report_dest d = {0};
    cli_parser p;
    const char *arg;
    int c, rc;
    cli_parse_begin(&p, &cli_cmd_normalize, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case OPT_METHOD:
            if ((rc = cli_parse_method("normalize", arg, &m)))
                return rc;
            if (m.span != NRM_SPAN_NLERP)
                return cli_fail(EXIT_USAGE, "normalize", "'%s' is a span method; normalize takes a normalizer", arg);
            break;
        case OPT_FORMAT:
            if ((rc = cli_parse_format("normalize", arg, &fmt)))
                return rc;
            break;
        case OPT_SIMD:
            if (nrm_simd_parse(arg, &path) != NRM_OK)
                return cli_fail(EXIT_USAGE, "normalize", "unknown SIMD path '%s'", arg);
            if (!nrm_simd_supported(path))
                return cli_fail(EXIT_USAGE, "normalize", "this CPU does not run the %s path", arg);
            simd_given = 1;
            break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 1, 1)))
        return rc;
    nrm_vec3 v;
    if ((rc = cli_parse_vec3_special("normalize", "vector", p.ops[0], &v)))
        return rc;
    if (simd_given && fmt != NRM_FORMAT_F32)
        return cli_fail(EXIT_USAGE, "normalize", "--simd chooses f32's path; %s has none", nrm_format_name(fmt));
    if (!nrm_format_supports(fmt, m))
        return cli_fail(EXIT_USAGE, "normalize", "%s does not run in %s (see 'shellrender methods')",
                        nrm_method_name(m), nrm_format_name(fmt));
    if ((rc = report_check("normalize", &d)))
        return rc;
    if (cli_args_only)
        return 0;
    double in[3] = {v.x, v.y, v.z}, r[3];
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
    if (report_text_wanted(&d))
        print_vec(stdout, fmt, r);
    if (!d.json && !d.csv)
        return 0;
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "method", nrm_method_name(m));
    cJSON_AddStringToObject(o, "format", nrm_format_name(fmt));
    json_string(o, "simd", fmt == NRM_FORMAT_F32 ? nrm_simd_name(path) : NULL);
    cJSON_AddItemToObject(o, "input", json_numbers(in, 3));
    cJSON_AddItemToObject(o, "output", json_numbers(r, 3));
    return report_write("normalize", &d, o, NULL, NULL);
}
