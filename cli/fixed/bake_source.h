/* bake_source.h - a baked scene (and a plan) as C source for the firmware:
 * constant data that the linker puts in flash, named nrm_baked_scene and
 * nrm_baked_plan (NULL without a plan) and nrm_baked_name. */
#ifndef SHELLRENDER_BAKE_SOURCE_H
#define SHELLRENDER_BAKE_SOURCE_H

#include "nrm/bake.h"

typedef struct bake_source {
    const nrm_baked *baked;
    const nrm_fxr_plan *plan; /* or NULL */
    const char *name;         /* the scene's name, for the comment and nrm_baked_name */
    const char *command;      /* the command line that made it, for the comment */
} bake_source;

/* An output_commit() writer: ctx is a bake_source. */
int bake_source_write(const char *path, const void *ctx, char *err, size_t errlen);

#endif
