/* test_auto.c - `--method auto`: on every scene in data/, at budgets from
 * 0.001 to 1 deg, every pixel's normal stays within the budget of Phong's
 * (angle to the exact nlerp normal plus w times the length error, w = 1 and
 * 16), and looser budgets pick cheaper methods. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include "nrm/auto.h"
#include "nrm/raster.h"
#include "nrm/error_model.h"
#include "nrm/fixed_error_model.h"
#include "error/error_bins.h"
#include "nrm/methods.h"
#include "scene_fixture.h"

static nrm_auto_costs costs;

static int setup(void **state)
{
    (void)state;
    return nrm_auto_measure_costs(&costs) == NRM_OK ? 0 : -1;
}

static double worst_error(const float *n, const float *ref, size_t px, double w)
{
    double worst = 0;
    for (size_t i = 0; i < px; i++) {
        nrm_dvec3 a = {n[3 * i], n[3 * i + 1], n[3 * i + 2]}, b = {ref[3 * i], ref[3 * i + 1], ref[3 * i + 2]};
        if (nrm_dlen(b) == 0)
            continue;
        worst = fmax(worst, nrm_dangle(a, b) + w * fabs(nrm_dlen(a) - 1.0));
    }
    return worst;
}

static void test_budget_holds_on_every_scene(void **state)
{
    (void)state;
    const double tols_deg[] = {0.001, 0.01, 0.1, 1.0};
    const int W = 200, H = 150;
    DIR *d = opendir("data");
    assert_non_null(d);
    char path[300];
    while (next_data_scene(d, path)) {
        nrm_scene *s = load_scene(path);
        for (int persp = 0; persp < 2; persp++) {
            nrm_framebuffer *ref = nrm_framebuffer_create(W, H);
            nrm_raster_options ro = {.kernel = {{NRM_SPAN_NLERP, NRM_ROBUST}, NRM_FORMAT_F32}, .perspective = persp, .threads = 2, .plan = NULL};
            assert_int_equal(nrm_render(s, &ro, ref, NULL), NRM_OK);
            for (size_t k = 0; k < 2 * sizeof tols_deg / sizeof tols_deg[0]; k++) {
                double tol = tols_deg[k / 2] * M_PI / 180, w = k % 2 ? 16 : 1;
                nrm_auto_plan *p = nrm_auto_plan_create(&costs, tol, w);
                nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
                nrm_raster_options o = {.kernel = {{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}, .perspective = persp, .threads = 2, .plan = p};
                assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
                double got = worst_error(nrm_framebuffer_normals(fb), nrm_framebuffer_normals(ref), (size_t)W * H, w);
                if (!(got <= tol))
                    fail_msg("%s (%s) at %g deg, length weight %g: worst error %.3g deg", path,
                             persp ? "smooth" : "noperspective", tols_deg[k / 2], w, got * 180 / M_PI);
                nrm_framebuffer_destroy(fb);
                nrm_auto_plan_destroy(p);
            }
            nrm_framebuffer_destroy(ref);
        }
        nrm_scene_destroy(s);
    }
    closedir(d);
}

/* A kernel's bound at (psi, M) as the plan states it, angle to nlerp plus w
 * times the length error: for f32 by nrm_error_model() at the point; for the
 * fixed formats by nrm_fx_error_bound() at the cell's upper psi edge and M
 * (as lib/plan/auto_plan.c's cell_bound() takes it over the cell), turned
 * into angle + w length <= c sqrt(1 / (1 - c)^2 + w^2) + w c^2 / (2 (1 - c)),
 * c = |N - model| a pixel (plus half an LSB a component for the endpoints'
 * rounding), plus the exact gap from the method's model to nlerp. */
static double kernel_bound(const nrm_kernel *c, double psi, size_t M, double w)
{
    if (c->format == NRM_FORMAT_F32) {
        nrm_span_error b;
        assert_int_equal(nrm_error_model(c->method, psi, M, &b), NRM_OK);
        return b.angle_nlerp + w * b.length;
    }
    size_t pb = nrm_psi_bin_(psi * (180.0 / M_PI)), Mh = (size_t)2 << nrm_m_bin_(M);
    double psi_hi = nrm_psi_edges_deg_[pb + 1] * (M_PI / 180.0);
    double lsb = nrm_fx_error_bound(c->format, c->method, psi_hi, Mh);
    assert_true(lsb >= 0);
    double comp = sqrt(3.0) * (lsb + 0.5) / ldexp(1.0, nrm_format_frac_bits(c->format));
    assert_true(comp < 0.5);
    return comp * sqrt(1 / ((1 - comp) * (1 - comp)) + w * w) + w * comp * comp / (2 * (1 - comp)) +
           nrm_model_gap(nrm_method_model(c->method), psi_hi, Mh);
}

/* Costs: 0, falling by index (every candidate cheaper than the one before);
 * 1, the fixed formats 100 times dearer than f32 and the f32 ones in a fixed
 * random order, so that a loose budget picks approximate f32 methods. */
static void make_costs(nrm_auto_costs *c, int set)
{
    nrm_kernel cand[NRM_AUTO_MAX_CANDIDATES];
    memset(c, 0, sizeof *c);
    c->n = nrm_auto_candidates(cand, NRM_AUTO_MAX_CANDIDATES);
    uint64_t rng = 5;
    for (size_t i = 0; i < c->n; i++) {
        double v = set == 0 ? (double)(c->n - i) : (1 + nrm_rand01(&rng)) * (cand[i].format == NRM_FORMAT_F32 ? 1 : 100);
        for (int k = 0; k < NRM_AUTO_COST_SPANS; k++)
            c->ns[i][k] = v;
    }
}

/* Whether candidate j alone meets the budget in the cell of (psi, M): a plan
 * on costs where j is the one cheap candidate picks it if and only if its
 * bound meets the budget (or, where none does, j is the tightest). */
static int meets_alone(size_t j, size_t n, double tol, double w, double psi, size_t M, nrm_auto_plan **cache)
{
    if (!cache[j]) {
        nrm_auto_costs one = {0};
        one.n = n;
        for (size_t i = 0; i < n; i++)
            for (int k = 0; k < NRM_AUTO_COST_SPANS; k++)
                one.ns[i][k] = i == j ? 1 : 2;
        cache[j] = nrm_auto_plan_create(&one, tol, w);
        assert_non_null(cache[j]);
    }
    return nrm_auto_pick(cache[j], psi, M, 1, 1.0) == j;
}

/* The choice itself, on costs made up so that the answer is known.  In every
 * cell each plan's pick meets its budget by the error models (f32 and fixed
 * alike), and no candidate cheaper than the pick does (each tried alone): the
 * pick is the cheapest that meets it.  A looser budget, or a smaller length
 * weight, never costs more; a loose budget picks approximations a tight one
 * must refuse. */
static void test_choices_follow_the_budget(void **state)
{
    (void)state;
    const double tight_tol = 1e-5, loose_tol = 1.0 * M_PI / 180;
    const double tol[3] = {tight_tol, loose_tol, loose_tol}, w[3] = {1, 1, 16};
    const double psis[] = {0.001, 0.01, 0.1, 0.5};
    const size_t ms[] = {3, 8, 64, 1000};
    static nrm_auto_plan *alone[3][NRM_AUTO_MAX_CANDIDATES];
    nrm_auto_costs fake;
    int fixed_picks = 0, f32_loose_picks = 0, cheaper_tried = 0;
    for (int set = 0; set < 2; set++) {
        make_costs(&fake, set);
        nrm_auto_plan *plan[3];
        for (int p = 0; p < 3; p++)
            assert_non_null(plan[p] = nrm_auto_plan_create(&fake, tol[p], w[p]));
        int differ = 0;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                size_t pick[3];
                double cost[3];
                for (int p = 0; p < 3; p++) {
                    pick[p] = nrm_auto_pick(plan[p], psis[i], ms[j], 1, 1.0);
                    assert_true(pick[p] < fake.n);
                    cost[p] = fake.ns[pick[p]][0];
                    const nrm_kernel *c = nrm_auto_plan_candidate(plan[p], pick[p]);
                    double b = kernel_bound(c, psis[i], ms[j], w[p]);
                    if (!(b <= tol[p]))
                        fail_msg("costs %d, budget %g w %g, psi %g M %zu: %s/%s bounded by %.3g", set, tol[p], w[p],
                                 psis[i], ms[j], nrm_method_name(c->method), nrm_format_name(c->format), b);
                    fixed_picks += c->format != NRM_FORMAT_F32;
                    f32_loose_picks += set == 1 && p == 1 && c->format == NRM_FORMAT_F32;
                    /* the cheapest: every cheaper candidate misses the budget on its own */
                    for (size_t k = 0; k < fake.n; k++)
                        if (fake.ns[k][0] < cost[p]) {
                            cheaper_tried++;
                            if (meets_alone(k, fake.n, tol[p], w[p], psis[i], ms[j], alone[p]))
                                fail_msg("costs %d, budget %g w %g, psi %g M %zu: picked %zu, but the cheaper %zu meets it",
                                         set, tol[p], w[p], psis[i], ms[j], pick[p], k);
                        }
                }
                assert_true(cost[1] <= cost[0]); /* the looser budget costs less, or the same */
                assert_true(cost[1] <= cost[2]); /* weighing the length error more never allows more */
                differ |= pick[1] != pick[0];
            }
        assert_true(differ); /* a pick only the loose budget allows */
        for (int p = 0; p < 3; p++)
            nrm_auto_plan_destroy(plan[p]);
    }
    assert_true(fixed_picks > 0 && f32_loose_picks == 16 && cheaper_tried > 100);
    /* budgets 1.4 times apart, 2e-6 rad to 2 deg: each pick meets its budget, where a
     * fixed bound taken anywhere short of the cell's upper psi edge fails somewhere,
     * and each looser budget costs less or the same */
    for (int set = 0; set < 2; set++) {
        make_costs(&fake, set);
        double prev[4][4];
        for (int k = 0; k < 32; k++) {
            double t = 2e-6 * pow(1.4, k);
            nrm_auto_plan *p = nrm_auto_plan_create(&fake, t, 1);
            assert_non_null(p);
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) {
                    size_t c = nrm_auto_pick(p, psis[i], ms[j], 1, 1.0);
                    const nrm_kernel *kc = nrm_auto_plan_candidate(p, c);
                    double b = kernel_bound(kc, psis[i], ms[j], 1);
                    if (!(b <= t))
                        fail_msg("costs %d, budget %.3g, psi %g M %zu: %s/%s bounded by %.3g", set, t, psis[i], ms[j],
                                 nrm_method_name(kc->method), nrm_format_name(kc->format), b);
                    assert_true(k == 0 || fake.ns[c][0] <= prev[i][j]);
                    prev[i][j] = fake.ns[c][0];
                }
            nrm_auto_plan_destroy(p);
        }
    }
    for (int p = 0; p < 3; p++)
        for (size_t k = 0; k < NRM_AUTO_MAX_CANDIDATES; k++)
            nrm_auto_plan_destroy(alone[p][k]);
    make_costs(&fake, 0);
    nrm_auto_plan *loose = nrm_auto_plan_create(&fake, loose_tol, 1), *tight = nrm_auto_plan_create(&fake, tight_tol, 1);
    /* a budget below every bound: every cell unmet, fewer at 1e-5, fewer still at 1 deg */
    nrm_auto_plan *none = nrm_auto_plan_create(&fake, 1e-12, 1);
    assert_int_equal(nrm_auto_plan_unmet(none), NRM_PSI_BINS * NRM_M_BINS);
    assert_true(nrm_auto_plan_unmet(tight) < nrm_auto_plan_unmet(none));
    assert_true(nrm_auto_plan_unmet(loose) <= nrm_auto_plan_unmet(tight));
    nrm_auto_plan_destroy(none);
    /* unit endpoints or not: newton and taylor only with them */
    for (int i = 0; i < 4; i++) {
        const nrm_kernel *c = nrm_auto_plan_candidate(loose, nrm_auto_pick(loose, psis[i], 64, 0, 1.0));
        assert_false(c->method.span == NRM_SPAN_NLERP && (c->method.norm == NRM_NEWTON || c->method.norm == NRM_TAYLOR));
    }
    assert_null(nrm_auto_plan_create(&fake, 0, 1));
    assert_null(nrm_auto_plan_create(&fake, loose_tol, 0));
    assert_null(nrm_auto_plan_create(&fake, loose_tol, INFINITY));
    nrm_auto_plan_destroy(loose);
    nrm_auto_plan_destroy(tight);
}

/* Where a fixed-format nlerp is the cheap candidate (on this machine it is
 * not), the plan must still hold: the span stage rounds N/w endpoints of
 * unequal lengths, whose shorter end keeps fewer bits than the unit ends
 * the fixed bounds assume (nrm_auto_pick_quantized()).  near-antiparallel's
 * edges lerp nearly opposite normals into ends at up to 4.4 times each
 * other's length; q16.16 classical at 0.01 deg drew 0.0146 deg there
 * before. */
static void test_fixed_nlerp_picks_hold_on_unequal_ends(void **state)
{
    (void)state;
    const int W = 200, H = 150;
    const double tol = 0.01 * M_PI / 180;
    nrm_scene *s = load_scene("data/near-antiparallel.gltf");
    nrm_kernel cand[NRM_AUTO_MAX_CANDIDATES];
    nrm_auto_costs cheap = {0};
    cheap.n = nrm_auto_candidates(cand, NRM_AUTO_MAX_CANDIDATES);
    int tried = 0;
    for (int persp = 0; persp < 2; persp++) {
        nrm_framebuffer *ref = nrm_framebuffer_create(W, H);
        nrm_raster_options ro = {.kernel = {{NRM_SPAN_NLERP, NRM_ROBUST}, NRM_FORMAT_F32}, .perspective = persp, .threads = 2};
        assert_int_equal(nrm_render(s, &ro, ref, NULL), NRM_OK);
        for (size_t j = 0; j < cheap.n; j++) {
            if (cand[j].format == NRM_FORMAT_F32 || cand[j].method.span != NRM_SPAN_NLERP)
                continue;
            for (size_t i = 0; i < cheap.n; i++)
                for (int k = 0; k < NRM_AUTO_COST_SPANS; k++)
                    cheap.ns[i][k] = i == j ? 1.0 : 2.0;
            for (int wi = 0; wi < 2; wi++) {
                double w = wi ? 16 : 1;
                nrm_auto_plan *p = nrm_auto_plan_create(&cheap, tol, w);
                nrm_framebuffer *fb = nrm_framebuffer_create(W, H);
                nrm_raster_options o = {.kernel = {{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}, .perspective = persp, .threads = 2, .plan = p};
                assert_int_equal(nrm_render(s, &o, fb, NULL), NRM_OK);
                double got = worst_error(nrm_framebuffer_normals(fb), nrm_framebuffer_normals(ref), (size_t)W * H, w);
                if (!(got <= tol))
                    fail_msg("%s/%s cheapest, w %g, %s: worst %.4g deg over 0.01", nrm_method_name(cand[j].method),
                             nrm_format_name(cand[j].format), w, persp ? "smooth" : "noperspective", got * 180 / M_PI);
                nrm_framebuffer_destroy(fb);
                nrm_auto_plan_destroy(p);
                tried++;
            }
        }
        nrm_framebuffer_destroy(ref);
    }
    assert_true(tried >= 8);
    nrm_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_budget_holds_on_every_scene),
        cmocka_unit_test(test_choices_follow_the_budget),
        cmocka_unit_test(test_fixed_nlerp_picks_hold_on_unequal_ends),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
