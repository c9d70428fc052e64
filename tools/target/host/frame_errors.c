/* frame_errors.c - the image error of every fixed method and format in the
 * integer pipeline (and of --method auto with a plan), against the exact
 * model (fixed_compare.h), on the host: the firmware draws the same bytes
 * (run_render.sh checks it); then the float pipeline (nrm/float_raster.h)
 * with every float normalizer, format f32, against the same model.  One line a kernel:
 *   error FORMAT METHOD MAX_LEVELS MEAN_LEVELS MAX_DEG PIXELS OVER_BUDGET
 * Usage: frame_errors SCENE WxH BUDGET_LEVELS [COSTS TOLERANCE [TARGET]]:
 * the plan from the costs file COSTS, in TARGET's cycles where named
 * (target_costs.h), as bake --costs COSTS [--target TARGET] makes it:
 * "plan" as it picks a span's kernel, "auto" as bake settles it
 * (target_plan_settle()). */
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"
#include "fixed/fixed_compare.h"
#include "fixed/target_costs.h"
#include "fixed/target_plan.h"
#include "input/scene_source.h"
#include "nrm/methods.h"

static int report(const nrm_baked *b, const char *fmt, const char *name, nrm_fxr_kernel k, const nrm_fxr_plan *plan,
                  const fixed_frame *exact, double budget)
{
    fixed_frame f;
    if (fixed_frame_draw(b, k, plan, 1, &f) != NRM_OK)
        return cli_fail(EXIT_INTERNAL, "frame_errors", "the pipeline failed on %s %s", fmt, name);
    fixed_error e;
    fixed_frame_error(&f, exact, budget, &e);
    printf("error %s %s %.4f %.4f %.5f %zu %zu\n", fmt, name, e.max_levels, e.mean_levels, e.max_deg, e.pixels, e.over);
    fixed_frame_free(&f);
    return 0;
}

int main(int argc, char **argv)
{
    int w, h, rc;
    if (argc != 4 && argc != 6 && argc != 7)
        return cli_fail(EXIT_USAGE, "frame_errors", "usage: frame_errors SCENE WxH BUDGET_LEVELS [COSTS TOLERANCE [TARGET]]");
    if ((rc = cli_parse_image_size("frame_errors", argv[2], &w, &h)))
        return rc;
    double budget = atof(argv[3]);
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    nrm_scene *s;
    if ((rc = scene_open("frame_errors", argv[1], &no, &s)))
        return rc;
    static target_costs tc;
    static target_plan tp;
    nrm_baked *b = NULL;
    target_costs_opt co = {argc > 4 ? argv[4] : NULL, argc > 6 ? argv[6] : NULL};
    if (argc > 4 && ((rc = target_costs_open("frame_errors", &co, &tc)) || (rc = target_plan_build("frame_errors", &tc, argv[5], s, &tp)))) {
        nrm_scene_destroy(s);
        return rc;
    }
    nrm_status st = nrm_bake(s, w, h, &b);
    nrm_scene_destroy(s);
    if (st != NRM_OK)
        return cli_fail(EXIT_DATA, "frame_errors", "%s: %s", argv[1], nrm_strerror(st));

    fixed_frame exact;
    if (fixed_frame_draw(b, FIXED_EXACT_KERNEL, NULL, 1, &exact) != NRM_OK) {
        nrm_baked_destroy(b);
        return cli_fail(EXIT_INTERNAL, "frame_errors", "the exact model failed");
    }
    for (int f = NRM_FORMAT_Q2_13; f <= NRM_FORMAT_Q16_16 && !rc; f++)
        for (size_t i = 0; i < nrm_method_count() && !rc; i++) {
            nrm_method m = nrm_method_at(i)->method;
            if (!nrm_format_supports((nrm_format)f, m) || (m.span == NRM_SPAN_NLERP && m.norm == NRM_ROBUST))
                continue;
            nrm_fxr_kernel k = {(uint8_t)f, (uint8_t)m.span, (uint8_t)m.norm};
            rc = report(b, nrm_format_name((nrm_format)f), nrm_method_name(m), k, NULL, &exact, budget);
        }
    for (int n = 0; n < NRM_NORMALIZER_COUNT && !rc; n++) /* the float pipeline, against the same exact model */
        rc = report(b, "f32", nrm_method_name((nrm_method){NRM_SPAN_NLERP, (nrm_normalizer)n}),
                    (nrm_fxr_kernel){NRM_FORMAT_F32, NRM_SPAN_NLERP, (uint8_t)n}, NULL, &exact, budget);
    target_choice ch;
    if (!rc && argc > 4) /* the plan as it picks (its bounds), then as bake settles it (target_plan_settle()) */
        rc = report(b, "plan", "plan", FIXED_EXACT_KERNEL, &tp.plan, &exact, budget);
    if (!rc && argc > 4 && !(rc = target_plan_settle("frame_errors", &tc, argv[5], b, &tp, &ch)))
        rc = report(b, "auto", "auto", FIXED_EXACT_KERNEL, &tp.plan, &exact, budget);
    fixed_frame_free(&exact);
    nrm_baked_destroy(b);
    return rc;
}
