/* fixed_render.h - `shellrender render --pipeline integer` (or fpu): bake
 * the scene, draw it with the integer pipeline (or the float pipeline of the
 * FPU targets, nrm/float_raster.h) on the host, write the PNG. */
#ifndef SHELLRENDER_FIXED_RENDER_H
#define SHELLRENDER_FIXED_RENDER_H

#include "fixed/target_costs.h"
#include "input/scene_source.h"
#include "io/report.h"
#include "opts/render_request.h"

/* After render's options (fpu: --pipeline fpu): the exit code. */
int fixed_render_main(const char *cmd, const render_request *req, int fpu, const char *scene, const normals_opt *no,
                      const char *out, const char *normals_out, const target_costs_opt *costs, const report_dest *d);

#endif
