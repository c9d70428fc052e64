/* cli_format.c - the number formats on the command line: parsing, the
 * conversion of decimal input to raw fixed-point values, exact decimal
 * output, and one entry point that runs a span in any format. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "nrm/fixed_convert.h"

int cli_parse_format(const char *cmd, const char *s, nrm_format *out)
{
    if (nrm_format_parse(s, out) == NRM_OK)
        return 0;
    return cli_fail(EXIT_USAGE, cmd, "unknown format '%s' (f32, q2.13 or q16.16)", s);
}

int cli_quantize(const char *cmd, const char *what, nrm_format f, nrm_vec3 v, nrm_fx3 *out)
{
    double one = ldexp(1.0, nrm_format_frac_bits(f)), c[3] = {v.x, v.y, v.z};
    /* the format's range is [raw_min, raw_max + 1) / 2^F: its top, 32768 for
     * q16.16, is not a value (%g would round raw_max / 2^F up to it) */
    double lo = nrm_format_raw_min(f) / one, top = ((double)nrm_format_raw_max(f) + 1.0) / one;
    int32_t r[3];
    for (int i = 0; i < 3; i++) {
        double q = nearbyint(c[i] * one);
        if (!(q >= nrm_format_raw_min(f) && q <= nrm_format_raw_max(f))) {
            if (c[i] >= lo && c[i] < top) /* inside, but nearer the top than the last value */
                return cli_fail(EXIT_USAGE, cmd, "%s component %.9g rounds to %.9g, outside %s's range [%g, %g)", what,
                                c[i], q / one, nrm_format_name(f), lo, top);
            return cli_fail(EXIT_USAGE, cmd, "%s component %.9g is outside %s's range [%g, %g)", what, c[i],
                            nrm_format_name(f), lo, top);
        }
        r[i] = (int32_t)q;
    }
    *out = (nrm_fx3){r[0], r[1], r[2]};
    return 0;
}

void cli_print_value(FILE *out, nrm_format f, double v)
{
    if (f == NRM_FORMAT_F32) {
        fprintf(out, "%.9g", v);
        return;
    }
    /* raw / 2^F has at most F decimals: print them all, exactly, then trim */
    char buf[64];
    snprintf(buf, sizeof buf, "%.*f", nrm_format_frac_bits(f), v);
    char *e = buf + strlen(buf) - 1;
    while (*e == '0') *e-- = '\0';
    if (*e == '.') *e = '\0';
    fputs(strcmp(buf, "-0") == 0 ? "0" : buf, out);
}

void cli_print_formats(FILE *out, nrm_method m)
{
    const char *sep = "";
    for (int f = 0; f < NRM_FORMAT_COUNT; f++)
        if (nrm_format_supports((nrm_format)f, m)) {
            fprintf(out, "%s%s", sep, nrm_format_name((nrm_format)f));
            sep = "|";
        }
}
