/* cmd_methods.c - `shellrender methods`: every method with its source, its
 * cost per pixel, how its error behaves, and the error model's bound at one
 * operating point (psi = 45 deg, a 64-pixel span); as text, CSV or JSON.
 * With --target, each method's measured cost on named targets instead
 * (fixed/target_methods.c). */
#include <stdio.h>
#include "cli.h"
#include "fixed/target_methods.h"
#include "io/json_out.h"
#include "io/report.h"
#include "nrm/error_model.h"
#include "opts/cli_opts.h"

enum { OPT_TARGET = 0x200 };

static const cli_opt opts[] = {
    {OPT_TARGET, 0, "target", CLI_ARG, "LIST", "measured costs on a target instead, or side by side: all or m0,rv32,...", NULL, NULL},
    CLI_OPT_JSON, CLI_OPT_CSV, CLI_OPT_FORCE, CLI_OPT_END};

const cli_command cli_cmd_methods = {
    "methods", "", "List every method: model, formats, source, cost, error, and its error bound.",
    "The bound is at psi = 45 deg on a 64-pixel span: the angle to exact nlerp (deg), the length error.\n"
    "--target NAME: each kernel's cost measured on NAME (m0, m0plus, rv32, m4f: docs/targets.md), cycles\n"
    "in NAME's model a normalize and a pixel on spans of 4, 16 and 64 px, and the instructions beside;\n"
    "from the table installed with the scenes.  --target all, or a list: cycles a pixel on 16-pixel\n"
    "spans, a column a target.\n",
    opts, CLI_EXITS_DATA | CLI_EXITS_INPUT, 0};

static void bound(const nrm_method_info *in, nrm_span_error *b)
{
    nrm_error_model(in->method, M_PI / 4, 64, b);
}

static void write_csv(FILE *f, const void *ctx)
{
    (void)ctx;
    fputs("name,model,formats,source,cost,error,bound_angle_nlerp_deg_45_64,bound_length_45_64\n", f);
    for (size_t i = 0; i < nrm_method_count(); i++) {
        const nrm_method_info *in = nrm_method_at(i);
        nrm_span_error b;
        bound(in, &b);
        fprintf(f, "%s,%s,", in->name, nrm_model_name(nrm_method_model(in->method)));
        cli_print_formats(f, in->method);
        fprintf(f, ",\"%s\",\"%s\",\"%s\",%.3g,%.3g\n", in->source, in->cost, in->error, b.angle_nlerp * 180 / M_PI,
                b.length);
    }
}

static cJSON *to_json(void)
{
    cJSON *o = cJSON_CreateObject(), *arr = cJSON_AddArrayToObject(o, "rows");
    for (size_t i = 0; arr && i < nrm_method_count(); i++) {
        const nrm_method_info *in = nrm_method_at(i);
        nrm_span_error b;
        bound(in, &b);
        cJSON *m = cJSON_CreateObject(), *fs = cJSON_CreateArray();
        cJSON_AddStringToObject(m, "name", in->name);
        cJSON_AddStringToObject(m, "model", nrm_model_name(nrm_method_model(in->method)));
        for (int f = 0; f < NRM_FORMAT_COUNT; f++)
            if (nrm_format_supports((nrm_format)f, in->method))
                cJSON_AddItemToArray(fs, cJSON_CreateString(nrm_format_name((nrm_format)f)));
        cJSON_AddItemToObject(m, "formats", fs);
        cJSON_AddStringToObject(m, "source", in->source);
        cJSON_AddStringToObject(m, "cost", in->cost);
        cJSON_AddStringToObject(m, "error", in->error);
        json_number(m, "bound_angle_nlerp_deg_45_64", b.angle_nlerp * 180 / M_PI);
        json_number(m, "bound_length_45_64", b.length);
        cJSON_AddItemToArray(arr, m);
    }
    return o;
}

static void print_text(void)
{
    for (size_t i = 0; i < nrm_method_count(); i++) {
        const nrm_method_info *in = nrm_method_at(i);
        nrm_span_error b;
        bound(in, &b);
        printf("%-19s %-12s ", in->name, nrm_model_name(nrm_method_model(in->method)));
        cli_print_formats(stdout, in->method);
        printf("\n%19s %s\n%19s cost: %s; error: %s\n%19s bound at 45 deg, 64 px: %.3g deg to nlerp, length %.3g\n", "",
               in->source, "", in->cost, in->error, "", b.angle_nlerp * 180 / M_PI, b.length);
    }
}

int cmd_methods(int argc, char **argv)
{
    cli_parser p;
    report_dest d = {0};
    const char *arg, *targets = NULL;
    int c, rc;
    cli_parse_begin(&p, &cli_cmd_methods, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        if (c == OPT_TARGET) targets = arg;
        else if (c == CLI_ID_JSON) d.json = arg;
        else if (c == CLI_ID_CSV) d.csv = arg;
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 0)) || (rc = report_check("methods", &d)))
        return rc;
    if (targets)
        return target_methods_report("methods", targets, &d);
    if (cli_args_only)
        return 0;
    if (report_text_wanted(&d))
        print_text();
    return report_write("methods", &d, d.json ? to_json() : NULL, write_csv, NULL);
}
