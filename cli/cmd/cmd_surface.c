/* cmd_surface.c - `shellrender surface --x EXPR --y EXPR --z EXPR --at S,T`:
 * the point of an analytic surface V(s,t) = (X, Y, Z), its exact partial
 * derivatives, their cross product (the seed's eq. 1) and its length, and
 * the unit normal.  Each line is "name x,y,z" with 9 significant digits. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "input/surface_expr.h"

static const char *const help =
    "usage: shellrender surface --x EXPR --y EXPR --z EXPR --at S,T\n"
    "Evaluate V(s,t) = (X, Y, Z) and its true normal dV/ds x dV/dt at (S, T).\n"
    "Expressions use s, t, pi, + - * / ^ ( ) and sin cos tan exp log sqrt.\n"
    "The seed paper's example: --x 2*s --y t^2 --z 4+2*s*t --at 2,1\n";

static void line(const char *name, double x, double y, double z) { printf("%s %.9g,%.9g,%.9g\n", name, x, y, z); }

int cmd_surface(int argc, char **argv)
{
    static const struct option opts[] = {{"x", required_argument, 0, 'x'}, {"y", required_argument, 0, 'y'},
                                         {"z", required_argument, 0, 'z'}, {"at", required_argument, 0, 'a'},
                                         {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    const char *text[3] = {NULL, NULL, NULL}, *at = NULL;
    int c;
    cli_getopt_reset();
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'x': case 'y': case 'z': text[c - 'x'] = optarg; break;
        case 'a': at = optarg; break;
        case 'h': fputs(help, stdout); return 0;
        default: return cli_bad_option("surface", argv, optind);
        }
    }
    if (!text[0] || !text[1] || !text[2] || !at || optind != argc)
        return cli_fail(EXIT_USAGE, "surface", "needs --x, --y, --z and --at, and nothing else (try --help)");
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
    line("point", v[0].v, v[1].v, v[2].v);
    line("dV/ds", v[0].ds, v[1].ds, v[2].ds);
    line("dV/dt", v[0].dt, v[1].dt, v[2].dt);
    line("cross", cx, cy, cz);
    printf("length %.9g\n", len);
    line("normal", cx / len, cy / len, cz / len);
    return 0;
}
