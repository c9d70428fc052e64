/* cmd_surface.c - `shellrender surface --x EXPR --y EXPR --z EXPR --at S,T`:
 * the point of an analytic surface V(s,t) = (X, Y, Z), its exact partial
 * derivatives, their cross product (the seed's eq. 1) and its length, and
 * the unit normal.  Each line is "name x,y,z" with 9 significant digits. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "input/surface_expr.h"
#include "io/json_out.h"
#include "io/report.h"
#include "opts/cli_opts.h"

static const cli_opt opts[] = {
    {'x', 0, "x", CLI_ARG, "EXPR", "X(s,t); required", NULL, NULL},
    {'y', 0, "y", CLI_ARG, "EXPR", "Y(s,t); required", NULL, NULL},
    {'z', 0, "z", CLI_ARG, "EXPR", "Z(s,t); required", NULL, NULL},
    {0x200, 0, "at", CLI_ARG, "S,T", "the point; required", NULL, NULL},
    CLI_OPT_JSON,
    CLI_OPT_CSV,
    CLI_OPT_FORCE,
    CLI_OPT_END};

const cli_command cli_cmd_surface = {
    "surface", "", "Evaluate V(s,t) = (X, Y, Z) and its true normal dV/ds x dV/dt at (S, T).",
    "Expressions use s, t, pi, + - * / ^ ( ) and sin cos tan exp log sqrt.\n"
    "The seed paper's example: --x 2*s --y t^2 --z 4+2*s*t --at 2,1\n",
    opts, CLI_EXITS_DATA, 0};

static void line(const char *name, double x, double y, double z) { printf("%s %.9g,%.9g,%.9g\n", name, x, y, z); }

static void add_vec(cJSON *o, const char *key, double x, double y, double z)
{
    double v[3] = {x, y, z};
    cJSON_AddItemToObject(o, key, json_numbers(v, 3));
}

int cmd_surface(int argc, char **argv)
{
    const char *text[3] = {NULL, NULL, NULL}, *at = NULL, *arg;
    report_dest d = {0};
    cli_parser p;
    int c;
    cli_parse_begin(&p, &cli_cmd_surface, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        switch (c) {
        case 'x': case 'y': case 'z': text[c - 'x'] = arg; break;
        case 0x200: at = arg; break;
        case CLI_ID_JSON: d.json = arg; break;
        case CLI_ID_CSV: d.csv = arg; break;
        }
    }
    if (c < 0)
        return p.rc;
    int rc0 = cli_operands(&p, 0, 0);
    if (rc0)
        return rc0;
    if (!text[0] || !text[1] || !text[2] || !at)
        return cli_fail(EXIT_USAGE, "surface", "needs --x, --y, --z and --at (try 'shellrender surface --help')");
    if ((rc0 = report_check("surface", &d)))
        return rc0;
    double st[2];
    size_t n;
    int rc = cli_parse_list("surface", "--at", at, -1e300, 1e300, st, 2, &n);
    if (rc || n != 2)
        return rc ? rc : cli_fail(EXIT_USAGE, "surface", "bad --at '%s': expected S,T", at);
    dual2 v[3];
    for (int i = 0; i < 3; i++) {
        char err[160];
        surface_expr *e = surface_expr_parse(text[i], err, sizeof err);
        if (!e)
            return cli_fail(EXIT_USAGE, "surface", "bad --%c '%s': %s", 'x' + i, text[i], err);
        v[i] = surface_expr_eval(e, st[0], st[1]);
        surface_expr_free(e);
    }
    /* seed eq. (1): dV/ds x dV/dt */
    double cx = v[1].ds * v[2].dt - v[1].dt * v[2].ds;
    double cy = v[2].ds * v[0].dt - v[2].dt * v[0].ds;
    double cz = v[0].ds * v[1].dt - v[0].dt * v[1].ds;
    double len = sqrt(cx * cx + cy * cy + cz * cz);
    if (!isfinite(v[0].v) || !isfinite(v[1].v) || !isfinite(v[2].v) || !isfinite(len))
        return cli_fail(EXIT_DATA, "surface", "V or its derivatives are not finite at (%g, %g)", st[0], st[1]);
    if (len == 0)
        return cli_fail(EXIT_DATA, "surface", "the surface is singular at (%g, %g): dV/ds x dV/dt = 0", st[0], st[1]);
    if (report_text_wanted(&d)) {
        line("point", v[0].v, v[1].v, v[2].v);
        line("dV/ds", v[0].ds, v[1].ds, v[2].ds);
        line("dV/dt", v[0].dt, v[1].dt, v[2].dt);
        line("cross", cx, cy, cz);
        printf("length %.9g\n", len);
        line("normal", cx / len, cy / len, cz / len);
    }
    if ((!d.json && !d.csv) || cli_args_only) /* the argument fuzzer writes no file */
        return 0;
    cJSON *o = cJSON_CreateObject();
    json_number(o, "s", st[0]);
    json_number(o, "t", st[1]);
    add_vec(o, "point", v[0].v, v[1].v, v[2].v);
    add_vec(o, "dV_ds", v[0].ds, v[1].ds, v[2].ds);
    add_vec(o, "dV_dt", v[0].dt, v[1].dt, v[2].dt);
    add_vec(o, "cross", cx, cy, cz);
    json_number(o, "length", len);
    add_vec(o, "normal", cx / len, cy / len, cz / len);
    return report_write("surface", &d, o, NULL, NULL);
}
