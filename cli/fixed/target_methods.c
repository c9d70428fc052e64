/* target_methods.c - the kernels' measured costs by target (see target_methods.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "fixed/target_costs.h"
#include "fixed/target_methods.h"
#include "io/json_out.h"
#include "opts/cli_opts.h"

#define MAX_TARGETS 8

typedef struct targets_read {
    size_t n;
    const target_info *t[MAX_TARGETS];
    target_costs c[MAX_TARGETS];
} targets_read;

/* The targets of list: "all", or names joined by commas. */
static int parse_list(const char *cmd, const char *list, targets_read *out)
{
    out->n = 0;
    if (strcmp(list, "all") == 0) {
        for (size_t i = 0; i < target_count() && i < MAX_TARGETS; i++)
            out->t[out->n++] = target_at(i);
        return 0;
    }
    char buf[256];
    if (!*list || strlen(list) >= sizeof buf || list[0] == ',' || list[strlen(list) - 1] == ',' || strstr(list, ",,"))
        return cli_fail(EXIT_USAGE, cmd, "bad --target '%s': a target, all, or targets joined by commas", list);
    strcpy(buf, list);
    for (char *save = NULL, *name = strtok_r(buf, ",", &save); name; name = strtok_r(NULL, ",", &save)) {
        if (out->n == MAX_TARGETS)
            return cli_fail(EXIT_USAGE, cmd, "bad --target '%s': at most %d targets", list, MAX_TARGETS);
        int rc = target_find(cmd, name, &out->t[out->n]);
        if (rc)
            return rc;
        for (size_t i = 0; i < out->n; i++)
            if (out->t[i] == out->t[out->n])
                return cli_fail(EXIT_USAGE, cmd, "bad --target '%s': each target once", list);
        out->n++;
    }
    return 0;
}

static const char *const kind_key[TARGET_COST_KINDS] = {"pixel_4", "pixel_16", "pixel_64", "normalize"};

static cJSON *costs_json(const double *v)
{
    cJSON *o = cJSON_CreateObject();
    for (int k = 0; k < TARGET_COST_KINDS; k++)
        json_number(o, kind_key[k], v[k]);
    return o;
}

static void print_value(double v, int width)
{
    if (isnan(v))
        printf(" %*s", width, "-");
    else
        printf(" %*.0f", width, v);
}

/* One target: every kernel of its table. */
static int report_one(const char *cmd, const targets_read *r, const report_dest *d)
{
    const target_info *t = r->t[0];
    const target_costs *c = &r->c[0];
    if (report_text_wanted(d)) {
        printf("%s: %s; cycles in the %s model (data/targets/%s.costs, docs/targets.md)\n", t->name, t->core, t->model,
               t->table);
        printf("%-28s %-30s | %-30s | %s\n", "", " cycles: normalize, a pixel", "instructions: normalize, pixel",
               "cycles a pixel shaded");
        printf("%-8s %-19s %9s %6s %6s %6s | %9s %6s %6s %6s | %6s %6s %6s\n", "format", "method", "normalize", "4 px",
               "16 px", "64 px", "normalize", "4 px", "16 px", "64 px", "4 px", "16 px", "64 px");
        for (size_t i = 0; i < c->n; i++) {
            const target_cost_row *row = &c->row[i];
            printf("%-8s %-19s", nrm_format_name(row->format), nrm_method_name(row->method));
            print_value(row->cycles[TARGET_NORMALIZE], 9);
            for (int k = TARGET_PX_4; k <= TARGET_PX_64; k++)
                print_value(row->cycles[k], 6);
            printf(" |");
            print_value(row->instructions[TARGET_NORMALIZE], 9);
            for (int k = TARGET_PX_4; k <= TARGET_PX_64; k++)
                print_value(row->instructions[k], 6);
            printf(" |");
            for (int k = TARGET_PX_4; k <= TARGET_PX_64; k++)
                print_value(row->shade_cycles[k], 6);
            putchar('\n');
        }
    }
    if (!d->json && !d->csv)
        return 0;
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "target", t->name);
    cJSON_AddStringToObject(o, "model", t->model);
    cJSON_AddStringToObject(o, "core", t->core);
    cJSON *rows = cJSON_AddArrayToObject(o, "rows");
    for (size_t i = 0; rows && i < c->n; i++) {
        cJSON *m = cJSON_CreateObject();
        cJSON_AddStringToObject(m, "format", nrm_format_name(c->row[i].format));
        cJSON_AddStringToObject(m, "method", nrm_method_name(c->row[i].method));
        cJSON_AddItemToObject(m, "cycles", costs_json(c->row[i].cycles));
        cJSON_AddItemToObject(m, "instructions", costs_json(c->row[i].instructions));
        cJSON *sh = cJSON_CreateObject(); /* the pipeline's normals and shading a pixel (shade records) */
        for (int k = TARGET_PX_4; k <= TARGET_PX_64; k++)
            json_number(sh, kind_key[k], c->row[i].shade_cycles[k]);
        cJSON_AddItemToObject(m, "shaded_cycles", sh);
        cJSON_AddItemToArray(rows, m);
    }
    return report_write(cmd, d, o, NULL, NULL);
}

/* Target j's cycles a pixel on 16-pixel spans of kernel (format f, method m); NAN where it has none. */
static double px16(const target_costs *c, nrm_format f, nrm_method m)
{
    const target_cost_row *row = target_cost_find(c, f, m);
    return row ? row->cycles[TARGET_PX_16] : NAN;
}

/* Several targets side by side: every kernel any of them has, in the order met. */
static int report_side_by_side(const char *cmd, const targets_read *r, const report_dest *d)
{
    static target_cost_row all[MAX_TARGETS * TARGET_MAX_ROWS];
    size_t n = 0;
    for (size_t j = 0; j < r->n; j++)
        for (size_t i = 0; i < r->c[j].n; i++) {
            const target_cost_row *row = &r->c[j].row[i];
            size_t k = 0;
            while (k < n && !(all[k].format == row->format && nrm_method_index(all[k].method) == nrm_method_index(row->method)))
                k++;
            if (k == n)
                all[n++] = *row;
        }
    if (report_text_wanted(d)) {
        printf("cycles a pixel on 16-pixel spans, each target in its model:");
        for (size_t j = 0; j < r->n; j++)
            printf("%s %s %s", j ? ";" : "", r->t[j]->name, r->t[j]->model);
        printf("\n%-8s %-19s", "format", "method");
        for (size_t j = 0; j < r->n; j++)
            printf(" %7s", r->t[j]->name);
        putchar('\n');
        for (size_t k = 0; k < n; k++) {
            printf("%-8s %-19s", nrm_format_name(all[k].format), nrm_method_name(all[k].method));
            for (size_t j = 0; j < r->n; j++)
                print_value(px16(&r->c[j], all[k].format, all[k].method), 7);
            putchar('\n');
        }
    }
    if (!d->json && !d->csv)
        return 0;
    cJSON *o = cJSON_CreateObject(), *ts = cJSON_AddArrayToObject(o, "targets"), *rows = cJSON_AddArrayToObject(o, "rows");
    for (size_t j = 0; ts && j < r->n; j++) {
        cJSON *t = cJSON_CreateObject();
        cJSON_AddStringToObject(t, "name", r->t[j]->name);
        cJSON_AddStringToObject(t, "model", r->t[j]->model);
        cJSON_AddStringToObject(t, "core", r->t[j]->core);
        cJSON_AddItemToArray(ts, t);
    }
    for (size_t k = 0; rows && k < n; k++) {
        cJSON *m = cJSON_CreateObject(), *v = cJSON_CreateObject();
        cJSON_AddStringToObject(m, "format", nrm_format_name(all[k].format));
        cJSON_AddStringToObject(m, "method", nrm_method_name(all[k].method));
        for (size_t j = 0; j < r->n; j++)
            json_number(v, r->t[j]->name, px16(&r->c[j], all[k].format, all[k].method));
        cJSON_AddItemToObject(m, "cycles_pixel_16", v);
        cJSON_AddItemToArray(rows, m);
    }
    return report_write(cmd, d, o, NULL, NULL);
}

int target_methods_report(const char *cmd, const char *list, const report_dest *d)
{
    static targets_read r;
    int rc = parse_list(cmd, list, &r);
    if (rc || cli_args_only)
        return rc;
    for (size_t j = 0; j < r.n; j++)
        if ((rc = target_costs_load(cmd, r.t[j], &r.c[j])))
            return rc;
    return r.n == 1 && strchr(list, ',') == NULL && strcmp(list, "all") ? report_one(cmd, &r, d) : report_side_by_side(cmd, &r, d);
}
