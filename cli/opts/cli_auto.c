/* cli_auto.c - `--method auto --tolerance VALUE` for render and compare:
 * the budget's parsing, its conversion to an angle, and the plan. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "nrm/auto.h"
#include "nrm/raster.h"

/* The sRGB curve's slope at linear c (IEC 61966-2-1), which falls with c;
 * beyond 1, where the output clamps, the slope at 1. */
static double srgb_slope(double c)
{
    return c <= 0.0031308 ? 12.92 : 1.055 / 2.4 * pow(c < 1 ? c : 1, 1 / 2.4 - 1);
}

/* One light's term C (kd x + ks h^s) over ambient a, x = N.L in [0, 1] and
 * h = N.H in [0, h_max] (the shaders of nrm/raster.h and nrm/fixed_raster.h): the largest
 * rate at which 8-bit levels move, 255 srgb'(c) dc, per radian that N turns
 * (dc <= C (kd sqrt(1 - x^2) + ks s h^(s-1) sqrt(1 - h^2))) and per unit of
 * its length error (dc <= C (kd x + ks s h^s): at a highlight, s times
 * what a turn can do).  To first order, over cells of x and of h = cos t on
 * each of which every factor takes its bound at a corner (srgb' falls with c,
 * and s cos^(s-1) t sin t peaks once, at tan^2 t = 1/(s - 1)): an upper
 * bound that the cells' size does not loosen by more than their width.
 * A shininess below 1 counts as 1 (h^s's slope is unbounded at h = 0). */
static void light_slopes(double a, double C, double kd, double ks, double s, double h_max, double *ang, double *len)
{
    enum { NX = 64, NT = 256 };
    double e = s > 1 ? s : 1, peak = e > 1 ? atan(1 / sqrt(e - 1)) : M_PI / 2;
    double t_min = acos(h_max < 1 ? h_max : 1), span = M_PI / 2 - t_min;
    *ang = *len = 0;
    for (int j = 0; j < NT; j++) {
        double t0 = t_min + span * j / NT, t1 = t_min + span * (j + 1) / NT, tp = peak < t0 ? t0 : peak > t1 ? t1 : peak;
        double h_lo = cos(t1), h_hi = cos(t0), g = e * pow(cos(tp), e - 1) * sin(tp);
        double spec_lo = pow(h_lo, s), spec_len = s * pow(h_hi, s);
        for (int i = 0; i < NX; i++) {
            double x_lo = (double)i / NX, x_hi = (double)(i + 1) / NX;
            double k = 255 * srgb_slope(a + C * (kd * x_lo + ks * spec_lo)) * C;
            *ang = fmax(*ang, k * (kd * sqrt(1 - x_lo * x_lo) + ks * g));
            *len = fmax(*len, k * (kd * x_hi + ks * spec_len));
        }
    }
}

/* The scene's largest level slopes per radian of turn and per unit of length
 * error, for pixels with N.H <= h_max: the sum over lights of each light's
 * slopes (srgb' at the ambient plus one light's terms bounds srgb' at the
 * colour of them all, which is brighter). */
static void level_slopes(const nrm_scene *s, double h_max, double *ang, double *len)
{
    *ang = *len = 0;
    for (size_t m = 0; m < s->material_count; m++) {
        const nrm_material *mt = &s->materials[m];
        for (int c = 0; c < 3; c++) {
            double sa = 0, sl = 0;
            for (size_t l = 0; l < s->light_count; l++) {
                double la, ll;
                light_slopes(mt->ambient[c], s->lights[l].color[c], mt->diffuse[c], mt->specular[c], mt->shininess, h_max, &la, &ll);
                sa += la;
                sl += ll;
            }
            *ang = fmax(*ang, sa);
            *len = fmax(*len, sl);
        }
    }
}

int cli_auto_tolerance(const char *cmd, const char *text, const nrm_scene *s, double *tol_rad, double *length_weight)
{
    return cli_auto_tolerance_below(cmd, text, s, 1.0, tol_rad, length_weight);
}

/* 1 with the value into *v where text is a finite positive number followed
 * by unit, else 0. */
static int budget_in(const char *text, const char *unit, double *v)
{
    char *end;
    if (isspace((unsigned char)text[0])) /* strtod would skip a space */
        return 0;
    *v = strtod(text, &end);
    return end != text && *v > 0 && isfinite(*v) && strcmp(end, unit) == 0;
}

int cli_auto_tolerance_below(const char *cmd, const char *text, const nrm_scene *s, double h_max, double *tol_rad,
                             double *length_weight)
{
    double v;
    *length_weight = 1;
    if (budget_in(text, "deg", &v)) {
        *tol_rad = v * M_PI / 180;
        return 0;
    }
    if (budget_in(text, "lv", &v)) {
        double ang, len;
        level_slopes(s, h_max, &ang, &len);
        if (!(ang > 0) || !isfinite(ang) || !isfinite(len)) /* a black scene: no normal moves a level */
            ang = len = 255 * 12.92;
        *tol_rad = v / ang;
        *length_weight = fmax(len / ang, 1e-3); /* below 1 where diffuse light alone can move a level */
        return 0;
    }
    return cli_fail(EXIT_USAGE, cmd, "bad --tolerance '%s': expected an angle such as 0.05deg or 8-bit levels such as 0.5lv", text);
}

int cli_tolerance_levels(const char *text, double *levels)
{
    return budget_in(text, "lv", levels);
}

int cli_auto_plan(const char *cmd, double tol_rad, double length_weight, nrm_auto_plan **out)
{
    static nrm_auto_costs costs; /* measured once a run */
    static int measured;
    if (!measured && nrm_auto_measure_costs(&costs) != NRM_OK)
        return cli_fail(EXIT_INTERNAL, cmd, "out of memory measuring the methods' costs");
    measured = 1;
    *out = nrm_auto_plan_create(&costs, tol_rad, length_weight);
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
