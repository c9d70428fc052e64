/* test_error_model.c - the error model against fresh measurement: on random
 * pairs the calibration never saw, at angles and lengths inside and between
 * its cells, every bound holds, and it is not loose. */
#include <float.h>
#include <stdint.h>
#include "nrm/error_model.h"
#include "nrm/fixed_error_model.h"
#include "nrm/methods.h"
#include "testing.h"

static const double psis_deg[] = {0, 1e-4, 0.3, 1, 3.7, 10, 22, 30, 45, 61, 90, 120, 133, 150, 163.3,
                                  169.6, 170, 176, 179, 179.7, 179.95, 179.995, 180};
static const size_t ms[] = {1, 2, 3, 5, 17, 64, 100, 257, 1000, 1775, 3462, 4096, 5000, 8192};
#define NP (sizeof psis_deg / sizeof psis_deg[0])
#define NM (sizeof ms / sizeof ms[0])

static void test_bounds_hold_on_fresh_measurement(void **state)
{
    (void)state;
    uint64_t rng = 0x5eed; /* not the calibration seed */
    for (size_t mi = 0; mi < nrm_method_count(); mi++) {
        const nrm_method_info *in = nrm_method_at(mi);
        for (size_t p = 0; p < NP; p++)
            for (size_t k = 0; k < NM; k++)
                for (int r = 0; r < 2; r++) {
                    nrm_vec3 a, b;
                    nrm_span_error got, bound;
                    nrm_ref_pair(psis_deg[p] * M_PI / 180.0, &rng, &a, &b);
                    double psi = nrm_pair_angle(a, b);
                    assert_int_equal(nrm_span_measure(in->method, a, b, ms[k], &got), NRM_OK);
                    assert_int_equal(nrm_error_model(in->method, fmin(psi, M_PI), ms[k], &bound), NRM_OK);
                    if (!(got.length <= bound.length && got.angle_model <= bound.angle_model &&
                          got.angle_nlerp <= bound.angle_nlerp))
                        fail_msg("%s psi=%.9g deg M=%zu: measured (%.3g, %.3g, %.3g) over bound (%.3g, %.3g, %.3g)",
                                 in->name, psi * 180 / M_PI, ms[k], got.length, got.angle_model, got.angle_nlerp,
                                 bound.length, bound.angle_model, bound.angle_nlerp);
                }
    }
}

/* A bound of pi for everything would pass the test above: check that at an
 * ordinary operating point each bound is within 8x of what is measured, and
 * within 32x for the three whose rounding accumulates along a recurrence
 * (quadratic's forward differences, angular-recurrence, angular-stable): their
 * bounds are worst cases that grow linearly where the rounding, a random walk
 * on random pairs, grows like its square root (lib/error/error_model.c). */
static void test_bounds_are_tight(void **state)
{
    (void)state;
    uint64_t rng = 77;
    for (size_t mi = 0; mi < nrm_method_count(); mi++) {
        const nrm_method_info *in = nrm_method_at(mi);
        nrm_span_kind k = in->method.span;
        double factor = k == NRM_SPAN_QUADRATIC || k == NRM_SPAN_ANGULAR_RECURRENCE || k == NRM_SPAN_ANGULAR_STABLE ? 32 : 8;
        nrm_span_error worst = {0, 0, 0}, bound;
        for (int r = 0; r < 16; r++) {
            nrm_vec3 a, b;
            nrm_span_error e;
            nrm_ref_pair(45.0 * M_PI / 180.0, &rng, &a, &b);
            assert_int_equal(nrm_span_measure(in->method, a, b, 64, &e), NRM_OK);
            worst.length = fmax(worst.length, e.length);
            worst.angle_model = fmax(worst.angle_model, e.angle_model);
            worst.angle_nlerp = fmax(worst.angle_nlerp, e.angle_nlerp);
        }
        assert_int_equal(nrm_error_model(in->method, 45.0 * M_PI / 180.0, 64, &bound), NRM_OK);
        const double floor_ = 3 * 0x1p-24;
        assert_le(bound.length, factor * worst.length + floor_, in->name);
        assert_le(bound.angle_model, factor * worst.angle_model + floor_, in->name);
        assert_le(bound.angle_nlerp, factor * worst.angle_nlerp + floor_, in->name);
    }
}

/* Inputs on which the search of `make verify` (tools/verify/span_bounds.c)
 * broke the bounds before they were derived, each with what it measured
 * against the bound of then: each must now hold. */
static void test_searched_counterexamples(void **state)
{
    (void)state;
    static const struct {
        const char *method;
        float a[3], b[3];
        size_t M;
        const char *was;
    } cases[] = {
        {"classical", {-0x1.f80d48p-23f, -0x1.fffffap-1f, 0x1.2027c4p-11f}, {-0x1.d0b75cp-24f, 0x1.f7a1e2p-1f, 0x1.70bf86p-3f},
         1774, "169.6 deg: 1.67e-6 rad from nlerp against 8.4e-7"},
        {"rsqrt", {-0x1.13a53ep-23f, -0x1.fffffap-1f, 0x1.1e9bf4p-11f}, {0x1.f33cf4p-24f, 0x1.f79992p-1f, 0x1.7174f2p-3f},
         1774, "169.6 deg: 1.51e-6 against 9.3e-7"},
        {"newton", {-0x1.e9b9e4p-23f, -0x1.fffffap-1f, 0x1.4a097p-11f}, {0x1.da347ep-24f, 0x1.f7a1e2p-1f, 0x1.70bf9ep-3f},
         1774, "169.6 deg: 1.66e-6 against 8.6e-7"},
        {"quadratic", {0, 1, -0x1p-23f}, {0, 0x1.ff4932p-1f, 0x1.b0805ep-5f}, 3462, "3.0 deg: length 6.25e-6 against 2.44e-6"},
        {"angular-recurrence", {0x1.65afe6p-1f, -0x1.ffa3c6p-2f, -0x1.0638b8p-1f},
         {0x1.5f52e2p-1f, -0x1.0efe22p-1f, -0x1.fefe52p-2f}, 2241, "2.0 deg: 2.92e-4 rad from slerp against 1.17e-4"},
        {"angular-stable", {0x1.c0f438p-2f, 0x1.a8fa38p-1f, 0x1.60fa42p-2f}, {0x1.888392p-2f, 0x1.bbf31p-1f, -0x1.45cc4p-2f},
         564, "38.9 deg: 1.0e-6 rad from slerp against 4.6e-7"},
        {"slerp", {0x1.4bc1ap-1f, -0x1.832556p-1f, 0x1.7737a6p-4f}, {-0x1.4bc1ap-1f, 0x1.832556p-1f, -0x1.7737a8p-4f}, 34,
         "1e-8 rad short of 180 deg: length 37 against 5.9e-3"},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        nrm_method m;
        nrm_span_error got, bound;
        nrm_vec3 a = nrm_v3(cases[c].a[0], cases[c].a[1], cases[c].a[2]), b = nrm_v3(cases[c].b[0], cases[c].b[1], cases[c].b[2]);
        assert_int_equal(nrm_method_parse(cases[c].method, &m), NRM_OK);
        assert_int_equal(nrm_span_measure(m, a, b, cases[c].M, &got), NRM_OK);
        assert_int_equal(nrm_error_model(m, fmin(nrm_pair_angle(a, b), M_PI), cases[c].M, &bound), NRM_OK);
        if (!(got.length <= bound.length && got.angle_model <= bound.angle_model && got.angle_nlerp <= bound.angle_nlerp))
            fail_msg("%s (was %s): measured (%.3g, %.3g, %.3g) over bound (%.3g, %.3g, %.3g)", cases[c].method,
                     cases[c].was, got.length, got.angle_model, got.angle_nlerp, bound.length, bound.angle_model,
                     bound.angle_nlerp);
    }
}

/* The parabola's own length error is psi^4/512 to leading order (at
 * t = 1/2 -+ 1/(2 sqrt 2)), not psi^4/1000: Horner's, whose rounding is a
 * few ulp, reaches 0.97 of it at 10 to 30 deg, and its bound covers it. */
static void test_parabola_length_constant(void **state)
{
    (void)state;
    nrm_method m;
    uint64_t rng = 512;
    assert_int_equal(nrm_method_parse("quadratic-horner", &m), NRM_OK);
    const double degs[] = {10, 20, 30};
    for (size_t k = 0; k < 3; k++) {
        double psi = degs[k] * M_PI / 180, lead = psi * psi * psi * psi / 512;
        nrm_vec3 a, b;
        nrm_span_error got, bound;
        nrm_ref_pair(psi, &rng, &a, &b);
        assert_int_equal(nrm_span_measure(m, a, b, 4097, &got), NRM_OK);
        assert_int_equal(nrm_error_model(m, nrm_pair_angle(a, b), 4097, &bound), NRM_OK);
        if (!(got.length >= 0.97 * lead && got.length <= lead + 4 * 0x1p-24))
            fail_msg("%g deg: length error %.4g, psi^4/512 = %.4g", degs[k], got.length, lead);
        assert_le(got.length, bound.length, "quadratic-horner length");
    }
}

/* The closed-form slerp-to-nlerp gap against brute force in double. */
static void test_model_gap_closed_form(void **state)
{
    (void)state;
    for (double deg = 1; deg < 180; deg += 7) {
        double psi = deg * M_PI / 180.0, brute = 0;
        for (int i = 0; i <= 100000; i++) {
            double t = i / 100000.0;
            brute = fmax(brute, t * psi - atan2(t * sin(psi), 1 - t + t * cos(psi)));
        }
        double gap = nrm_model_gap(NRM_MODEL_SLERP, psi, 100001);
        assert_true(gap >= brute - 1e-12 && gap <= brute + 1e-9);
    }
    /* 90 deg: the well-known 4.07 deg between slerp and nlerp */
    assert_true(fabs(nrm_model_gap(NRM_MODEL_SLERP, M_PI / 2, 1000) * 180 / M_PI - 4.0746) < 1e-3);
}

static void test_arguments(void **state)
{
    (void)state;
    nrm_span_error e;
    nrm_method m = {NRM_SPAN_ANGULAR, NRM_CLASSICAL};
    assert_int_equal(nrm_error_model(m, NAN, 10, &e), NRM_E_ARG);
    assert_int_equal(nrm_error_model(m, 4.0, 10, &e), NRM_E_ARG);
    assert_int_equal(nrm_error_model(m, 1.0, 0, &e), NRM_E_ARG);
    assert_int_equal(nrm_error_model(m, 1.0, NRM_ERROR_MODEL_MAX_M + 1, &e), NRM_E_RANGE);
    assert_int_equal(nrm_error_model((nrm_method){(nrm_span_kind)99, NRM_CLASSICAL}, 1.0, 10, &e), NRM_E_ARG);
    /* the gap outside its domain is NaN (a NaN psi once indexed the parabola's table out of range, and
     * the dyadic model walked every pixel of M = SIZE_MAX) */
    const double bad_psi[] = {NAN, -1.0, -INFINITY, 4.0, INFINITY};
    for (int md = 0; md < NRM_MODEL_COUNT; md++) {
        for (size_t i = 0; i < sizeof bad_psi / sizeof bad_psi[0]; i++)
            assert_true(isnan(nrm_model_gap((nrm_model)md, bad_psi[i], 100)));
        assert_true(nrm_model_gap((nrm_model)md, M_PI, 1) >= 0 && nrm_model_gap((nrm_model)md, 0.0, 0) == 0);
    }
    assert_true(isnan(nrm_model_gap(NRM_MODEL_DYADIC, 1.0, SIZE_MAX)));
    assert_true(nrm_model_gap(NRM_MODEL_DYADIC, 1.0, NRM_MODEL_GAP_MAX_DYADIC_M) > 0);
    assert_true(nrm_model_gap(NRM_MODEL_PARABOLA, 1.0, SIZE_MAX) > 0);
    /* the fixed bounds likewise: negative outside psi in [0, pi] and 1 <= M <= 2^20 */
    nrm_method cl = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    assert_true(nrm_fx_error_bound(NRM_FORMAT_Q2_13, cl, M_PI, (size_t)1 << 20) > 0);
    const double bad_fx_psi[] = {NAN, -INFINITY, -1e-9, 3.1416, DBL_MAX};
    for (size_t i = 0; i < sizeof bad_fx_psi / sizeof bad_fx_psi[0]; i++)
        assert_true(nrm_fx_error_bound(NRM_FORMAT_Q2_13, cl, bad_fx_psi[i], 64) < 0);
    assert_true(nrm_fx_error_bound(NRM_FORMAT_Q16_16, cl, 1.0, ((size_t)1 << 20) + 1) < 0);
    assert_true(nrm_fx_error_bound(NRM_FORMAT_Q16_16, cl, 1.0, SIZE_MAX) < 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bounds_hold_on_fresh_measurement),
        cmocka_unit_test(test_bounds_are_tight),
        cmocka_unit_test(test_searched_counterexamples),
        cmocka_unit_test(test_parabola_length_constant),
        cmocka_unit_test(test_model_gap_closed_form),
        cmocka_unit_test(test_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
