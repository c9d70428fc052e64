/* target_costs.h - the named targets and their measured cost tables:
 * data/targets/TABLE.costs, the records of tools/target/run_costs.sh TABLE
 * --raw --cycles (docs/targets.md: the costs file), instructions counted
 * under qemu and each record again in cycles, a line a cycle model. */
#ifndef SHELLRENDER_TARGET_COSTS_H
#define SHELLRENDER_TARGET_COSTS_H

#include <stddef.h>
#include "nrm/methods.h"

typedef struct target_info {
    const char *name;  /* what --target takes */
    const char *table; /* the firmware's target, data/targets/TABLE.costs (tools/target/targets.sh) */
    const char *model; /* the cycle model its "cycles MODEL" lines name (targets.sh: tgt_models) */
    const char *core;  /* the core and the chips it stands for, in words */
} target_info;

/* The costs of a kernel: a pixel on spans of 4, 16 and 64 pixels, one normalize (a call included). */
enum { TARGET_PX_4, TARGET_PX_16, TARGET_PX_64, TARGET_NORMALIZE, TARGET_COST_KINDS };
extern const int target_span_pixels[TARGET_PX_64 + 1]; /* 4, 16, 64 */

typedef struct target_cost_row {
    nrm_format format;
    nrm_method method;
    double instructions[TARGET_COST_KINDS]; /* NAN where the file has no such record */
    double cycles[TARGET_COST_KINDS];       /* in the model read; NAN where none */
    /* the integer pipeline's normals and shading, a pixel on spans of 4, 16, 64 (shade records): NAN where none */
    double shade_instructions[TARGET_PX_64 + 1], shade_cycles[TARGET_PX_64 + 1];
} target_cost_row;

#define TARGET_MAX_ROWS 128
typedef struct target_costs {
    const char *model; /* the cycles read (NULL: none): a plan is in these, else in instructions */
    size_t n, spans, cycle_spans; /* rows; span records read, in instructions and in the model's cycles */
    double pick_instructions, pick_cycles; /* a span's pick from a plan (the pick record); NAN where none */
    target_cost_row row[TARGET_MAX_ROWS]; /* in the file's order */
} target_costs;

/* The row of format f and method m in c; NULL where c has none. */
const target_cost_row *target_cost_find(const target_costs *c, nrm_format f, nrm_method m);

size_t target_count(void);
const target_info *target_at(size_t i);
/* The target called name; else a usage error (one line) naming it and the valid ones. */
int target_find(const char *cmd, const char *name, const target_info **out);

/* Read a costs file: its calibrated instruction records and, where model is
 * not NULL, the cycles lines of that model (a data error where it holds
 * none).  0, or the exit code after the error. */
int target_costs_read(const char *cmd, const char *path, const char *model, target_costs *out);
/* A target's own table, found where the scenes are (scene_data_dir()), in its model. */
int target_costs_load(const char *cmd, const target_info *t, target_costs *out);

/* --costs FILE and --target NAME as bake and render take them: the target's
 * table in its cycles; FILE in instructions; both, FILE in NAME's cycles. */
typedef struct target_costs_opt {
    const char *file, *target;
} target_costs_opt;
int target_costs_open(const char *cmd, const target_costs_opt *o, target_costs *out);

#endif
