/* target_costs.c - the named targets and their cost tables (see target_costs.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include "cli.h"
#include "fixed/target_costs.h"
#include "input/scene_source.h"

/* The models are tools/target/targets.sh's tgt_models, as trace_cycles names them (docs/cycle-models.md). */
static const target_info targets[] = {
    {"m0", "m0", "cortex-m0,muls=1", "Cortex-M0, 1-cycle MULS (the micro:bit's nRF51822)"},
    {"m0plus", "m0", "cortex-m0plus,muls=1", "Cortex-M0+, 1-cycle MULS (the RP2040's), the m0 firmware"},
    {"rv32", "rv32", "sifive-e31", "SiFive E31, RV32IMAC (the sifive_e's FE310)"},
    {"m4f", "m4f", "cortex-m4f", "Cortex-M4F, FPv4-SP (the mps2-an386)"},
};

const int target_span_pixels[TARGET_PX_64 + 1] = {4, 16, 64};

size_t target_count(void)
{
    return sizeof targets / sizeof targets[0];
}

const target_info *target_at(size_t i)
{
    return i < target_count() ? &targets[i] : NULL;
}

int target_find(const char *cmd, const char *name, const target_info **out)
{
    char valid[128] = "";
    for (size_t i = 0; i < target_count(); i++) {
        if (strcmp(name, targets[i].name) == 0) {
            *out = &targets[i];
            return 0;
        }
        strcat(strcat(valid, i ? ", " : ""), targets[i].name);
    }
    return cli_fail(EXIT_USAGE, cmd, "unknown target '%s' (one of: %s)", name, valid);
}

const target_cost_row *target_cost_find(const target_costs *c, nrm_format f, nrm_method m)
{
    for (size_t i = 0; i < c->n; i++)
        if (c->row[i].format == f && nrm_method_index(c->row[i].method) == nrm_method_index(m))
            return &c->row[i];
    return NULL;
}

/* The row of format fmt and method name, added where new; NULL for names
 * this build does not know (or a full table). */
static target_cost_row *row_of(target_costs *c, const char *fmt, const char *name)
{
    nrm_method m;
    nrm_format f;
    if (nrm_method_parse(name, &m) != NRM_OK || nrm_format_parse(fmt, &f) != NRM_OK)
        return NULL;
    const target_cost_row *found = target_cost_find(c, f, m);
    if (found)
        return &c->row[found - c->row];
    if (c->n == TARGET_MAX_ROWS)
        return NULL;
    target_cost_row *r = &c->row[c->n++];
    r->format = f;
    r->method = m;
    for (int k = 0; k < TARGET_COST_KINDS; k++)
        r->instructions[k] = r->cycles[k] = NAN;
    for (int k = 0; k <= TARGET_PX_64; k++)
        r->shade_instructions[k] = r->shade_cycles[k] = NAN;
    return r;
}

static int span_kind(unsigned long M)
{
    for (int k = 0; k <= TARGET_PX_64; k++)
        if (M == (unsigned long)target_span_pixels[k])
            return k;
    return -1;
}

/* One record (without its "cycles MODEL" prefix) into c: span, shade and
 * normalize carry a take, pick one; calibrate sets *per, the instructions a
 * meter unit. */
static void read_record(target_costs *c, const char *rec, int is_cycles, double *per)
{
    char kind[32], fmt[32], name[64];
    unsigned long a, b;
    int n = sscanf(rec, "%31s %31s %63s %lu %lu", kind, fmt, name, &a, &b);
    if (n == 5 && strcmp(kind, "calibrate") == 0 && b > 0)
        *per = 2000.0 / (double)b;
    if (!is_cycles && *per <= 0)
        return;
    double scale = is_cycles ? 1 : *per;
    if (n == 5 && strcmp(kind, "pick") == 0 && a == 1) {
        *(is_cycles ? &c->pick_cycles : &c->pick_instructions) = (double)b * scale;
        return;
    }
    int shade = n == 5 && strcmp(kind, "shade") == 0;
    int k = n == 5 && (shade || strcmp(kind, "span") == 0) ? span_kind(a) : n == 4 && strcmp(kind, "normalize") == 0 ? TARGET_NORMALIZE : -1;
    if (k < 0)
        return;
    target_cost_row *r = row_of(c, fmt, name);
    if (!r)
        return;
    double v = (k == TARGET_NORMALIZE ? (double)a : (double)b / (double)a) * scale;
    if (shade)
        *(is_cycles ? &r->shade_cycles[k] : &r->shade_instructions[k]) = v;
    else
        *(is_cycles ? &r->cycles[k] : &r->instructions[k]) = v;
    if (k != TARGET_NORMALIZE && !shade)
        ++*(is_cycles ? &c->cycle_spans : &c->spans);
}

int target_costs_read(const char *cmd, const char *path, const char *model, target_costs *out)
{
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
        return cli_fail(EXIT_NOINPUT, cmd, "cannot read the costs '%s': not a regular file", path);
    FILE *f = fopen(path, "r");
    if (!f)
        return cli_fail(EXIT_NOINPUT, cmd, "cannot read the costs '%s'", path);
    out->model = model;
    out->n = out->spans = out->cycle_spans = 0;
    out->pick_instructions = out->pick_cycles = NAN;
    char line[256], prefix[96];
    double per = 0;
    size_t plen = model ? (size_t)snprintf(prefix, sizeof prefix, "cycles %s ", model) : 0;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "cycles ", 7) != 0)
            read_record(out, line, 0, &per);
        else if (model && strncmp(line, prefix, plen) == 0)
            read_record(out, line + plen, 1, &per);
    }
    fclose(f);
    if (out->spans == 0)
        return cli_fail(EXIT_DATA, cmd, "'%s' holds no calibrated span counts (tools/target/run_costs.sh --raw makes them)", path);
    if (model && out->cycle_spans == 0)
        return cli_fail(EXIT_DATA, cmd, "'%s' holds no span counts in %s cycles (tools/target/run_costs.sh --raw --cycles makes them)",
                        path, model);
    return 0;
}

int target_costs_load(const char *cmd, const target_info *t, target_costs *out)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/targets/%s.costs", scene_data_dir(), t->table);
    return target_costs_read(cmd, path, t->model, out);
}

int target_costs_open(const char *cmd, const target_costs_opt *o, target_costs *out)
{
    const target_info *t = NULL;
    int rc = o->target ? target_find(cmd, o->target, &t) : 0;
    if (rc)
        return rc;
    if (!o->file)
        return target_costs_load(cmd, t, out);
    return target_costs_read(cmd, o->file, t ? t->model : NULL, out);
}
