/* cli_auto.c - `--method auto --tolerance VALUE` for render and compare:
 * the budget's parsing, its conversion to an angle, and the plan. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "nrm/auto.h"
#include "nrm/raster.h"

/* The largest rate at which a colour channel moves per radian of normal (or
 * per unit of length error): sum over lights of colour (diffuse + specular
 * times the largest slope of cos^s, s sin(t) cos^(s-1)(t) at tan^2 t = 1/(s-1)). */
static double shading_slope(const nrm_scene *s)
{
    double worst = 0;
    for (size_t m = 0; m < s->material_count; m++) {
        const nrm_material *mt = &s->materials[m];
        double sh = mt->shininess, spec = sh > 1 ? sh * sin(atan(1 / sqrt(sh - 1))) * pow(cos(atan(1 / sqrt(sh - 1))), sh - 1) : sh;
        for (int c = 0; c < 3; c++) {
            double sum = 0;
            for (size_t l = 0; l < s->light_count; l++)
                sum += s->lights[l].color[c] * (mt->diffuse[c] + mt->specular[c] * spec);
            worst = fmax(worst, sum);
        }
    }
    return worst > 0 ? worst : 1;
}

int cli_auto_tolerance_slope(const char *cmd, const char *text, const nrm_scene *s, double srgb_slope, double *tol_rad)
{
    char *end;
    double v = strtod(text, &end);
    if (end != text && v > 0 && isfinite(v) && strcmp(end, "deg") == 0) {
        *tol_rad = v * M_PI / 180;
        return 0;
    }
    if (end != text && v > 0 && isfinite(v) && strcmp(end, "lv") == 0) {
        /* levels = 255 * sRGB slope * colour change */
        *tol_rad = v / (255.0 * srgb_slope * shading_slope(s));
        return 0;
    }
    return cli_fail(EXIT_USAGE, cmd, "bad --tolerance '%s': expected an angle such as 0.05deg or 8-bit levels such as 0.5lv", text);
}

int cli_auto_tolerance(const char *cmd, const char *text, const nrm_scene *s, double *tol_rad)
{
    return cli_auto_tolerance_slope(cmd, text, s, 12.92, tol_rad); /* the sRGB curve's steepest, near black */
}

int cli_auto_plan(const char *cmd, double tol_rad, nrm_auto_plan **out)
{
    static nrm_auto_costs costs; /* measured once a run */
    static int measured;
    if (!measured && nrm_auto_measure_costs(&costs) != NRM_OK)
        return cli_fail(EXIT_INTERNAL, cmd, "out of memory measuring the methods' costs");
    measured = 1;
    *out = nrm_auto_plan_create(&costs, tol_rad);
    if (!*out)
        return cli_fail(EXIT_INTERNAL, cmd, "out of memory for the method plan");
    return 0;
}

void cli_auto_report(FILE *f, const nrm_auto_plan *p, const nrm_render_stats *st)
{
    size_t spans = 0, px = 0;
    for (size_t i = 0; i < NRM_AUTO_MAX_CANDIDATES; i++) { spans += st->auto_spans[i]; px += st->auto_pixels[i]; }
    fprintf(f, "auto: %zu spans, %zu span pixels;", spans, px);
    for (size_t i = 0; i < NRM_AUTO_MAX_CANDIDATES; i++)
        if (st->auto_spans[i]) {
            const nrm_kernel *c = nrm_auto_plan_candidate(p, i);
            fprintf(f, " %s/%s %.1f%% of spans, %.1f%% of pixels;", nrm_method_name(c->method), nrm_format_name(c->format),
                    100.0 * st->auto_spans[i] / (double)spans, 100.0 * st->auto_pixels[i] / (double)px);
        }
    if (nrm_auto_plan_unmet(p))
        fprintf(f, " the budget is below every bound in %zu table cells (the tightest method serves them)", nrm_auto_plan_unmet(p));
    fputc('\n', f);
}
