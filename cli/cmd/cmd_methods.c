/* cmd_methods.c - `shellrender methods [--csv]`: every method with its source,
 * its cost per pixel, how its error behaves, and the error model's bound at
 * one operating point (psi = 45 deg, a 64-pixel span). */
#include <getopt.h>
#include <stdio.h>
#include "cli.h"
#include "nrm/error_model.h"

static const char *const help =
    "usage: shellrender methods [--csv]\n"
    "List every method: name, model, formats, source, cost per pixel, error, and the\n"
    "error model's bound at psi = 45 deg on a 64-pixel span (angle to nlerp, length).\n";

int cmd_methods(int argc, char **argv)
{
    static const struct option opts[] = {{"csv", no_argument, 0, 'c'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    int csv = 0, c;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (c == 'c') csv = 1;
        else if (c == 'h') { fputs(help, stdout); return 0; }
        else return cli_bad_option("methods", argv, optind);
    }
    if (optind != argc)
        return cli_fail(EXIT_USAGE, "methods", "takes no arguments (try --help)");
    if (cli_args_only)
        return 0;
    if (csv)
        puts("name,model,formats,source,cost,error,bound_angle_nlerp_deg_45_64,bound_length_45_64");
    for (size_t i = 0; i < nrm_method_count(); i++) {
        const nrm_method_info *in = nrm_method_at(i);
        nrm_span_error b;
        nrm_error_model(in->method, M_PI / 4, 64, &b);
        const char *model = nrm_model_name(nrm_method_model(in->method));
        if (csv) {
            printf("%s,%s,", in->name, model);
            cli_print_formats(in->method);
            printf(",\"%s\",\"%s\",\"%s\",%.3g,%.3g\n", in->source, in->cost, in->error, b.angle_nlerp * 180 / M_PI,
                   b.length);
        } else {
            printf("%-19s %-12s ", in->name, model);
            cli_print_formats(in->method);
            printf("\n%19s %s\n%19s cost: %s; error: %s\n%19s bound at 45 deg, 64 px: %.3g deg to nlerp, length %.3g\n",
                   "", in->source, "", in->cost, in->error, "", b.angle_nlerp * 180 / M_PI, b.length);
        }
    }
    return 0;
}
