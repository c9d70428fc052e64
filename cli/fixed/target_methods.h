/* target_methods.h - `shellrender methods --target LIST`: the kernels'
 * measured costs on named targets (target_costs.h), as text, JSON or CSV. */
#ifndef SHELLRENDER_TARGET_METHODS_H
#define SHELLRENDER_TARGET_METHODS_H

#include "io/report.h"

/* LIST: one target (its every cost), "all" or NAME,NAME,... (cycles a pixel
 * on 16-pixel spans, a column a target).  The exit code. */
int target_methods_report(const char *cmd, const char *list, const report_dest *d);

#endif
