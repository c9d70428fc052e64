/* cmd_span.c - `shellrender span --method NAME --from X,Y,Z --to X,Y,Z
 * --pixels M`: M rows "i,t,x,y,z" (t = i/(M-1); values as in normalize),
 * with a header as CSV.  The endpoints are normalized (robust) first, then
 * rounded to a fixed format's grid. */
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "io/json_out.h"
#include "io/report.h"
#include "opts/cli_opts.h"

enum { OPT_METHOD = 0x200, OPT_FROM, OPT_TO, OPT_PIXELS, OPT_FORMAT };

static const cli_opt opts[] = {
    {OPT_METHOD, 0, "method", CLI_ARG, "NAME", "the method (a normalizer name means nlerp normalized by it); required", NULL, NULL},
    {OPT_FROM, 0, "from", CLI_ARG, "X,Y,Z", "the first endpoint; required", NULL, NULL},
    {OPT_TO, 0, "to", CLI_ARG, "X,Y,Z", "the last endpoint; required", NULL, NULL},
    {OPT_PIXELS, 0, "pixels", CLI_ARG, "M", "the span's length in pixels; required", NULL, NULL},
    {OPT_FORMAT, 0, "format", CLI_ARG, "F", "the number format: f32, q2.13 or q16.16", "f32", NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_span = {
    "span", "", "Interpolate M normals between two endpoints (normalized first); print i,t,x,y,z.",
    "The text is the CSV's rows without its header line \"i,t,x,y,z\".\n",
    opts, CLI_EXITS_DATA, 0};

typedef struct span_out { nrm_format fmt; size_t M; const float *x, *y, *z; } span_out;

static void write_rows(FILE *f, const span_out *s)
{
    for (size_t i = 0; i < s->M; i++) {
        fprintf(f, "%zu,%.9g", i, s->M > 1 ? (double)i / (double)(s->M - 1) : 0.0);
        const float v[3] = {s->x[i], s->y[i], s->z[i]};
        for (int k = 0; k < 3; k++) {
            fputc(',', f);
            cli_print_value(f, s->fmt, v[k]);
        }
        fputc('\n', f);
    }
}

static void write_csv(FILE *f, const void *ctx)
{
    fputs("i,t,x,y,z\n", f);
    write_rows(f, ctx);
}

static cJSON *to_json(nrm_method m, nrm_vec3 a, nrm_vec3 b, const span_out *s)
{
    cJSON *o = cJSON_CreateObject();
    double from[3] = {a.x, a.y, a.z}, to[3] = {b.x, b.y, b.z};
    cJSON_AddStringToObject(o, "method", nrm_method_name(m));
    cJSON_AddStringToObject(o, "format", nrm_format_name(s->fmt));
    json_count(o, "pixels", s->M);
    cJSON_AddItemToObject(o, "from", json_numbers(from, 3));
    cJSON_AddItemToObject(o, "to", json_numbers(to, 3));
    cJSON *rows = cJSON_AddArrayToObject(o, "rows");
    for (size_t i = 0; rows && i < s->M; i++) {
        cJSON *r = cJSON_CreateObject();
        json_count(r, "i", i);
        json_number(r, "t", s->M > 1 ? (double)i / (double)(s->M - 1) : 0.0);
        json_number(r, "x", s->x[i]);
        json_number(r, "y", s->y[i]);
        json_number(r, "z", s->z[i]);
        cJSON_AddItemToArray(rows, r);
    }
    return o;
}

int cmd_span(int argc, char **argv)
{
    nrm_format fmt = NRM_FORMAT_F32;
    nrm_method m = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    nrm_vec3 a = {0, 0, 0}, b = {0, 0, 0};
    size_t M = 0;
    report_dest d = {0};
    cli_parser p;
    const char *arg;
    int have = 0, c, rc;
    cli_parse_begin(&p, &cli_cmd_span, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case OPT_METHOD: if ((rc = cli_parse_method("span", arg, &m))) return rc; have |= 1; break;
        case OPT_FROM: if ((rc = cli_parse_vec3("span", "--from", arg, &a))) return rc; have |= 2; break;
        case OPT_TO: if ((rc = cli_parse_vec3("span", "--to", arg, &b))) return rc; have |= 4; break;
        case OPT_PIXELS: if ((rc = cli_parse_size("span", "--pixels", arg, 1, NRM_SPAN_MAX, &M))) return rc; have |= 8; break;
        case OPT_FORMAT: if ((rc = cli_parse_format("span", arg, &fmt))) return rc; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 0)))
        return rc;
    if (have != 15)
        return cli_fail(EXIT_USAGE, "span", "needs --method, --from, --to and --pixels (try 'shellrender span --help')");
    a = nrm_normalize_robust(a);
    b = nrm_normalize_robust(b);
    if (a.x == 0 && a.y == 0 && a.z == 0)
        return cli_fail(EXIT_DATA, "span", "--from is the zero vector: it has no direction");
    if (b.x == 0 && b.y == 0 && b.z == 0)
        return cli_fail(EXIT_DATA, "span", "--to is the zero vector: it has no direction");
    if (!nrm_format_supports(fmt, m))
        return cli_fail(EXIT_USAGE, "span", "%s does not run in %s (see 'shellrender methods')", nrm_method_name(m),
                        nrm_format_name(fmt));
    if ((rc = report_check("span", &d)))
        return rc;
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
    span_out s = {fmt, M, x, y, z};
    if (report_text_wanted(&d))
        write_rows(stdout, &s);
    rc = d.json || d.csv ? report_write("span", &d, d.json ? to_json(m, a, b, &s) : NULL, write_csv, &s) : 0;
    free(buf);
    return rc;
}
