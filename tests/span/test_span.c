/* test_span.c - the span interpolators: arguments, degenerate and extreme
 * endpoint pairs, and the behaviours each method's comment promises. */
#include <stdlib.h>
#include "nrm/error_model.h"
#include "nrm/kernel.h"
#include "nrm/methods.h"
#include "nrm/simd.h"
#include "testing.h"

#define MAXM 8192
static float X[MAXM], Y[MAXM], Z[MAXM];

static nrm_method method(const char *name)
{
    nrm_method m;
    if (nrm_method_parse(name, &m) != NRM_OK)
        fail_msg("unknown method %s", name);
    return m;
}

static void test_arguments(void **state)
{
    (void)state;
    nrm_method nl = method("classical"), sl = method("angular");
    nrm_vec3 a = nrm_v3(1, 0, 0), b = nrm_v3(0, 1, 0), zero = nrm_v3(0, 0, 0);
    X[0] = 42.0f;
    assert_int_equal(nrm_span(nl, a, b, 0, X, Y, Z), NRM_E_ARG);
    assert_int_equal(nrm_span(nl, a, b, NRM_SPAN_MAX + 1, X, Y, Z), NRM_E_ARG);
    assert_int_equal(nrm_span(nl, a, b, 4, NULL, Y, Z), NRM_E_ARG);
    assert_int_equal(nrm_span(nl, nrm_v3(NAN, 0, 0), b, 4, X, Y, Z), NRM_E_ARG);
    assert_int_equal(nrm_span(sl, a, nrm_v3(0, INFINITY, 0), 4, X, Y, Z), NRM_E_ARG);
    assert_int_equal(nrm_span(sl, zero, b, 4, X, Y, Z), NRM_E_ARG);
    assert_true(X[0] == 42.0f); /* outputs untouched on error */
    /* nlerp takes a zero endpoint: the lerp starts at the origin */
    assert_int_equal(nrm_span(nl, zero, b, 3, X, Y, Z), NRM_OK);
    assert_true(X[0] == 0.0f && Y[1] == 1.0f && Y[2] == 1.0f);
}

/* nlerp of endpoints too small for their lerp to keep its bits (subnormal
 * components, or products that would be): within 1e-6 rad of the exact
 * nlerp on every normalizer and SIMD path; (2^-149, 0, 0) to (0, 2^-149, 0)
 * once gave zero vectors between them. */
static void test_tiny_nlerp_endpoints(void **state)
{
    (void)state;
    const float scales[] = {0x1p-149f, 1e-45f, 1e-40f, 1e-38f, 0x1p-102f, 0x1p-101f, 0x1p-100f, 1e-20f};
    const size_t Ms[] = {1, 2, 3, 4, 17, 40};
    for (int p = 0; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        for (int n = 0; n < NRM_NORMALIZER_COUNT; n++)
            for (size_t k = 0; k < sizeof scales / sizeof scales[0]; k++)
                for (size_t j = 0; j < sizeof Ms / sizeof Ms[0]; j++) {
                    nrm_method m = {NRM_SPAN_NLERP, (nrm_normalizer)n};
                    float s = scales[k];
                    size_t M = Ms[j];
                    assert_int_equal(nrm_span_on((nrm_simd)p, m, nrm_v3(s, 0, 0), nrm_v3(0, 2 * s, s), M, X, Y, Z), NRM_OK);
                    for (size_t i = 0; i < M; i++) {
                        double t = M > 1 ? (double)i / (double)(M - 1) : 0.0;
                        nrm_dvec3 want = {1 - t, 2 * t, t}, got = {X[i], Y[i], Z[i]};
                        if (!(nrm_dangle(got, want) < 1e-6))
                            fail_msg("%s on %s, %g: pixel %zu of %zu is %g deg off", nrm_method_name(m),
                                     nrm_simd_name((nrm_simd)p), (double)s, i, M, nrm_dangle(got, want) * 180 / M_PI);
                    }
                }
    }
    assert_int_equal(nrm_span(method("classical"), nrm_v3(0x1p-149f, 0, 0), nrm_v3(0x1p-149f, 0, 0), 3, X, Y, Z), NRM_OK);
    assert_true(X[1] == 1.0f && Y[1] == 0.0f && Z[1] == 0.0f);
    nrm_method odd = {NRM_SPAN_SLERP, (nrm_normalizer)99};
    assert_int_equal(nrm_span(odd, nrm_v3(1, 0, 0), nrm_v3(0, 1, 0), 3, X, Y, Z), NRM_E_ARG); /* nrm/method_id.h */
}

/* Every method: M = 1 gives Na, M = 2 the endpoints, and spans of every
 * length reproduce both endpoints to within the method's length error. */
static void test_endpoints_every_method(void **state)
{
    (void)state;
    nrm_vec3 a = nrm_normalize_robust(nrm_v3(0.3f, -0.4f, 0.8f)), b = nrm_normalize_robust(nrm_v3(-0.5f, 0.7f, 0.2f));
    for (size_t mi = 0; mi < nrm_method_count(); mi++) {
        const nrm_method_info *in = nrm_method_at(mi);
        assert_int_equal(nrm_span(in->method, a, b, 1, X, Y, Z), NRM_OK);
        assert_le(nrm_dangle((nrm_dvec3){X[0], Y[0], Z[0]}, (nrm_dvec3){a.x, a.y, a.z}), 1e-6, in->name);
        const size_t ms[] = {2, 3, 4, 17, 100};
        for (size_t k = 0; k < 5; k++) {
            assert_int_equal(nrm_span(in->method, a, b, ms[k], X, Y, Z), NRM_OK);
            size_t l = ms[k] - 1;
            assert_le(nrm_dangle((nrm_dvec3){X[0], Y[0], Z[0]}, (nrm_dvec3){a.x, a.y, a.z}), 2e-6, in->name);
            /* (13) as printed drifts even over 100 pixels; all others land on Nb */
            double tol = in->method.span == NRM_SPAN_ANGULAR_RECURRENCE ? 1e-2 : 2e-5;
            assert_le(nrm_dangle((nrm_dvec3){X[l], Y[l], Z[l]}, (nrm_dvec3){b.x, b.y, b.z}), tol, in->name);
        }
    }
}

static void check_all_finite(const char *name, size_t M)
{
    for (size_t i = 0; i < M; i++)
        if (!isfinite(X[i]) || !isfinite(Y[i]) || !isfinite(Z[i]))
            fail_msg("%s: pixel %zu of %zu is (%g,%g,%g)", name, i, M, X[i], Y[i], Z[i]);
}

/* Identical endpoints: Na at every pixel, exactly for every method that
 * normalizes its endpoints (in every format it runs in: no bisection's or
 * recurrence's rounding), within 1e-6 rad for nlerp (whose lerp rounds). */
static void test_identical_endpoints(void **state)
{
    (void)state;
    static int32_t raw[3 * MAXM];
    const nrm_vec3 ins[2] = {nrm_v3(0.2f, 0.9f, -0.1f), nrm_v3(0, 0, 1)};
    for (int v = 0; v < 2; v++) {
        nrm_vec3 a = nrm_normalize_robust(ins[v]);
        for (size_t mi = 0; mi < nrm_method_count(); mi++) {
            const nrm_method_info *in = nrm_method_at(mi);
            for (int f = 0; f < NRM_FORMAT_COUNT; f++) {
                nrm_kernel k = {in->method, (nrm_format)f};
                if (!nrm_format_supports(k.format, k.method))
                    continue;
                size_t M = f == NRM_FORMAT_F32 ? MAXM : 257;
                float e[3];
                assert_int_equal(nrm_span_any(k, a, a, 1, e, e + 1, e + 2, raw), NRM_OK); /* Na in this format */
                assert_int_equal(nrm_span_any(k, a, a, M, X, Y, Z, raw), NRM_OK);
                check_all_finite(in->name, M);
                for (size_t i = 0; i < M; i++) {
                    if (in->method.span != NRM_SPAN_NLERP && (X[i] != e[0] || Y[i] != e[1] || Z[i] != e[2]))
                        fail_msg("%s/%s: pixel %zu of %zu is (%.9g,%.9g,%.9g), not Na (%.9g,%.9g,%.9g)", in->name,
                                 nrm_format_name(k.format), i, M, X[i], Y[i], Z[i], e[0], e[1], e[2]);
                    assert_le(nrm_dangle((nrm_dvec3){X[i], Y[i], Z[i]}, (nrm_dvec3){a.x, a.y, a.z}),
                              f == NRM_FORMAT_F32 ? 1e-6 : 1e-3, in->name);
                }
            }
        }
    }
}

/* Antiparallel endpoints: the plane is undefined; every slerp-type method
 * rotates through nrm_perpendicular(Na) and stays unit; nlerp passes through
 * zero, returned as the zero vector at t = 1/2. */
static void test_antiparallel_endpoints(void **state)
{
    (void)state;
    nrm_vec3 a = nrm_normalize_robust(nrm_v3(0.6f, -0.3f, 0.7f)), b = nrm_v3(-a.x, -a.y, -a.z);
    nrm_vec3 p = nrm_perpendicular(a);
    assert_le(fabs(nrm_v3_dot(a, p)), 1e-7, "perpendicular");
    for (size_t mi = 0; mi < nrm_method_count(); mi++) {
        const nrm_method_info *in = nrm_method_at(mi);
        const size_t M = 65;
        assert_int_equal(nrm_span(in->method, a, b, M, X, Y, Z), NRM_OK);
        check_all_finite(in->name, M);
        if (in->method.span == NRM_SPAN_NLERP) {
            assert_true(X[32] == 0.0f && Y[32] == 0.0f && Z[32] == 0.0f);
            assert_le(nrm_dangle((nrm_dvec3){X[31], Y[31], Z[31]}, (nrm_dvec3){a.x, a.y, a.z}), 1e-6, in->name);
            continue;
        }
        if (in->method.span != NRM_SPAN_ANGULAR_RECURRENCE)
            assert_le(nrm_dangle((nrm_dvec3){X[32], Y[32], Z[32]}, (nrm_dvec3){p.x, p.y, p.z}), 1e-5, in->name);
    }
}

/* Nearly identical and nearly antiparallel pairs, where 1 - (Na.Nb)^2
 * cancels: every method stays finite and follows its model, within
 * nrm_error_model()'s bounds on the length, the angle to its model and the
 * angle to nlerp (measured worst: 0.997 of the length bound, quadratic at
 * 179.9 deg, its parabola's own error; 0.37 of the angle to the model). */
static void test_near_degenerate_pairs(void **state)
{
    (void)state;
    const double psis_deg[] = {1e-7, 1e-4, 0.01, 179.9, 179.999, 179.99999};
    uint64_t rng = 3;
    for (size_t pi = 0; pi < sizeof psis_deg / sizeof psis_deg[0]; pi++) {
        nrm_vec3 a, b;
        nrm_ref_pair(psis_deg[pi] * M_PI / 180.0, &rng, &a, &b);
        for (size_t mi = 0; mi < nrm_method_count(); mi++) {
            const nrm_method_info *in = nrm_method_at(mi);
            assert_int_equal(nrm_span(in->method, a, b, 4096, X, Y, Z), NRM_OK);
            check_all_finite(in->name, 4096);
            nrm_span_error got, bound;
            assert_int_equal(nrm_span_measure(in->method, a, b, 4096, &got), NRM_OK);
            assert_int_equal(nrm_error_model(in->method, fmin(nrm_pair_angle(a, b), M_PI), 4096, &bound), NRM_OK);
            if (!(got.length <= bound.length && got.angle_model <= bound.angle_model &&
                  got.angle_nlerp <= bound.angle_nlerp))
                fail_msg("%s at %g deg: length %.3g, angle to model %.3g, to nlerp %.3g; bounds %.3g %.3g %.3g", in->name,
                         psis_deg[pi], got.length, got.angle_model, got.angle_nlerp, bound.length, bound.angle_model,
                         bound.angle_nlerp);
        }
    }
}

/* Just short of antiparallel, 1e-3 to 1e-8 rad, where slerp's direct weights
 * (1/sin psi) once gave its own endpoints length 1.5 and dichotomy's shared
 * denominators lengths 0.7 off: every slerp-type method that is unit by
 * design (not the parabolas, the polynomial denominators or (13) as printed)
 * stays unit, in every format, and slerp is angular's rotation bit for bit
 * (the one form from 120 deg to antiparallel, nrm/span.h's rule at pi). */
static void test_near_antiparallel_stays_unit(void **state)
{
    (void)state;
    static int32_t raw[3 * 4097];
    const double short_of_pi[] = {1e-3, 1e-5, 1.3e-6, 1e-7, 1e-8, 0};
    nrm_method ang = method("angular");
    uint64_t rng = 180;
    for (size_t d = 0; d < sizeof short_of_pi / sizeof short_of_pi[0]; d++)
        for (int axis = 0; axis < 2; axis++) {
            nrm_vec3 a, b;
            nrm_ref_pair(M_PI - short_of_pi[d], &rng, &a, &b);
            if (axis) { /* near an axis, where the float sum keeps psi's last bits */
                double e = short_of_pi[d];
                a = nrm_v3(1, 0, 0);
                b = nrm_v3((float)-cos(e), (float)sin(e), 0);
            }
            for (size_t mi = 0; mi < nrm_method_count(); mi++) {
                const nrm_method_info *in = nrm_method_at(mi);
                nrm_span_kind k = in->method.span;
                if (k == NRM_SPAN_NLERP || k == NRM_SPAN_ANGULAR_RECURRENCE || in->model == NRM_MODEL_PARABOLA ||
                    k == NRM_SPAN_DICHOTOMY_CHEB1 || k == NRM_SPAN_DICHOTOMY_CHEB2 || k == NRM_SPAN_DICHOTOMY_PAPER)
                    continue; /* not unit by design: their own length errors */
                for (int f = 0; f < NRM_FORMAT_COUNT; f++) {
                    nrm_kernel kr = {in->method, (nrm_format)f};
                    if (!nrm_format_supports(kr.format, kr.method))
                        continue;
                    const size_t M = 4097;
                    assert_int_equal(nrm_span_any(kr, a, b, M, X, Y, Z, raw), NRM_OK);
                    check_all_finite(in->name, M);
                    double tol = f == NRM_FORMAT_F32 ? 2e-6 : ldexp(8.0, -nrm_format_frac_bits(kr.format));
                    for (size_t i = 0; i < M; i++) {
                        double l = sqrt((double)X[i] * X[i] + (double)Y[i] * Y[i] + (double)Z[i] * Z[i]);
                        if (!(fabs(l - 1) <= tol))
                            fail_msg("%s/%s, %g rad short of pi: pixel %zu of %zu at length %.9g", in->name,
                                     nrm_format_name(kr.format), short_of_pi[d], i, M, l);
                    }
                    if (f == NRM_FORMAT_F32) /* the ends: Na, and Nb to within its rounding */
                        assert_le(nrm_dangle((nrm_dvec3){X[0], Y[0], Z[0]}, (nrm_dvec3){a.x, a.y, a.z}), 1e-6, in->name);
                }
            }
            static float sx[4097], sy[4097], sz[4097];
            assert_int_equal(nrm_span(method("slerp"), a, b, 4097, sx, sy, sz), NRM_OK);
            assert_int_equal(nrm_span(ang, a, b, 4097, X, Y, Z), NRM_OK);
            for (size_t i = 0; i < 4097; i++)
                if (sx[i] != X[i] || sy[i] != Y[i] || sz[i] != Z[i])
                    fail_msg("slerp and angular differ at pixel %zu, %g rad short of pi", i, short_of_pi[d]);
        }
}

/* Endpoints at the ends of the float range: every method's output is finite,
 * starts from the normalized Na, and keeps its length: the slerp-type methods
 * (which normalize the endpoints first) within nrm_error_model()'s length
 * bound at their angle (90 deg here) plus 2^-22; nlerp, whose N.N here
 * overflows or underflows, takes every normalizer's robust rule
 * (nrm/normalize.h), within 1.5 2^-23 (measured: 3.7e-8 for every normalizer,
 * 1.8e-7 slerp, 0.0107 quadratic against its bound 0.0108, 0.0038
 * dichotomy-paper against 0.0095). */
static void test_extreme_endpoint_magnitudes(void **state)
{
    (void)state;
    const nrm_vec3 pairs[][2] = {{{FLT_MAX, 0, 0}, {0, FLT_MAX, -FLT_MAX}},
                                 {{1e-38f, 1e-38f, 0}, {0, 0, 0x1p-149f}},
                                 {{FLT_MAX, 1e-45f, 0}, {-1e-40f, 3e38f, 0}}};
    for (size_t k = 0; k < sizeof pairs / sizeof pairs[0]; k++)
        for (size_t mi = 0; mi < nrm_method_count(); mi++) {
            const nrm_method_info *in = nrm_method_at(mi);
            assert_int_equal(nrm_span(in->method, pairs[k][0], pairs[k][1], 33, X, Y, Z), NRM_OK);
            check_all_finite(in->name, 33);
            nrm_vec3 a = nrm_normalize_robust(pairs[k][0]);
            assert_le(nrm_dangle((nrm_dvec3){X[0], Y[0], Z[0]}, (nrm_dvec3){a.x, a.y, a.z}), 1e-6, in->name);
            double tol = 1.5 * 0x1p-23;
            if (in->method.span != NRM_SPAN_NLERP) {
                nrm_span_error bound;
                double psi = nrm_pair_angle(a, nrm_normalize_robust(pairs[k][1]));
                assert_int_equal(nrm_error_model(in->method, fmin(psi, M_PI), 33, &bound), NRM_OK);
                tol = bound.length + 0x1p-22;
            }
            for (size_t i = 0; i < 33; i++)
                if (!(fabs(len3(nrm_v3(X[i], Y[i], Z[i])) - 1.0) <= tol))
                    fail_msg("%s, pair %zu: pixel %zu at length %.9g (allowed 1 +- %.3g)", in->name, k, i,
                             len3(nrm_v3(X[i], Y[i], Z[i])), tol);
        }
}

static double worst_angle(const char *name, double psi_deg, size_t M)
{
    uint64_t rng = 11;
    double worst = 0;
    for (int r = 0; r < 4; r++) {
        nrm_vec3 a, b;
        nrm_span_error e;
        nrm_ref_pair(psi_deg * M_PI / 180.0, &rng, &a, &b);
        assert_int_equal(nrm_span_measure(method(name), a, b, M, &e), NRM_OK);
        worst = fmax(worst, e.angle_model);
    }
    return worst * 180.0 / M_PI;
}

/* (13) drifts over a long span (about 7 deg at 45 deg, 8192 px, run
 * sequentially; 0.13 deg in the 16 interleaved lanes of span_lanes_body.h);
 * the stable form and the direct form (12) stay within a few ulp-sized angles. */
static void test_recurrence_drift_and_stable_form(void **state)
{
    (void)state;
    double printed = worst_angle("angular-recurrence", 45, 8192);
    double stable = worst_angle("angular-stable", 45, 8192), direct = worst_angle("angular", 45, 8192);
    print_message("45 deg, 8192 px: (13) %.3g deg, stable %.3g deg, direct %.3g deg\n", printed, stable, direct);
    assert_true(printed > 0.05);
    assert_le(stable, 1e-4, "angular-stable at 8192 px");
    assert_le(stable, 4 * direct, "angular-stable against direct");
    /* also at the small angles where 2cos(phi) loses its low bits, and up to pi */
    assert_le(worst_angle("angular-stable", 0.5, 8192), 1e-4, "angular-stable at 0.5 deg");
    assert_le(worst_angle("angular-stable", 170, 8192), 1e-4, "angular-stable at 170 deg");
}

/* Forward differences accumulate rounding along the span (over M/16 steps
 * in the lane-parallel form); Horner does not. */
static void test_quadratic_forward_differences_drift(void **state)
{
    (void)state;
    double fd = worst_angle("quadratic", 10, 8192), horner = worst_angle("quadratic-horner", 10, 8192);
    print_message("10 deg, 8192 px: forward differences %.3g deg, Horner %.3g deg\n", fd, horner);
    assert_true(fd > 4 * horner);
    assert_le(horner, 1e-4, "quadratic-horner");
}

/* Dichotomy: with M-1 a power of two its model is slerp itself. */
static void test_dichotomy_power_of_two_is_slerp(void **state)
{
    (void)state;
    for (size_t M = 2; M <= 4097; M = 2 * M - 1)
        for (size_t i = 0; i < M; i++)
            assert_true(nrm_dyadic_fraction(i, M) == (double)i / (double)(M - 1));
    /* 3 intervals: the split is uneven, pixels 1 and 2 (t = 1/3, 2/3) get 1/2 and 3/4 */
    assert_true(nrm_dyadic_fraction(1, 4) == 0.5 && nrm_dyadic_fraction(2, 4) == 0.75);
    assert_le(worst_angle("dichotomy", 90, 1025), 1e-4, "dichotomy exact denominators");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_arguments),
        cmocka_unit_test(test_endpoints_every_method),
        cmocka_unit_test(test_tiny_nlerp_endpoints),
        cmocka_unit_test(test_identical_endpoints),
        cmocka_unit_test(test_antiparallel_endpoints),
        cmocka_unit_test(test_near_antiparallel_stays_unit),
        cmocka_unit_test(test_near_degenerate_pairs),
        cmocka_unit_test(test_extreme_endpoint_magnitudes),
        cmocka_unit_test(test_recurrence_drift_and_stable_form),
        cmocka_unit_test(test_quadratic_forward_differences_drift),
        cmocka_unit_test(test_dichotomy_power_of_two_is_slerp),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
