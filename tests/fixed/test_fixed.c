/* test_fixed.c - the fixed-point core: exhaustive over the 16-bit inputs of
 * its 1-D functions, dense over endpoint pairs for spans, against double
 * oracles, against the float methods, and at the extremes of each format. */
#include <fenv.h>
#include <stdlib.h>
#include <string.h>
#include "fixed/fixed_internal.h"
#include "nrm/error_model.h"
#include "nrm/fixed_convert.h"
#include "nrm/fixed_error_model.h"
#include "nrm/methods.h"
#include "testing.h"

static const nrm_format fixed_formats[] = {NRM_FORMAT_Q2_13, NRM_FORMAT_Q16_16};
__extension__ typedef unsigned __int128 u128; /* the oracle for 64-bit square roots */

static void test_isqrt(void **state)
{
    (void)state;
    for (uint64_t n = 0; n < (1u << 22); n++) {
        uint64_t r = nrm_fx_isqrt64_(n);
        assert_true(r * r <= n && (r + 1) * (r + 1) > n);
    }
    uint64_t rng = 9;
    for (int k = 0; k < (1 << 18); k++) {
        uint64_t n = (uint64_t)(nrm_rand01(&rng) * 18446744073709551615.0);
        u128 r = nrm_fx_isqrt64_(n);
        assert_true(r * r <= n && (r + 1) * (r + 1) > n);
    }
    assert_int_equal(nrm_fx_isqrt64_(UINT64_MAX), 4294967295u);
}

static void test_cordic(void **state)
{
    (void)state;
    for (int i = -32768; i <= 32768; i++) {
        double a = M_PI * i / 32768.0;
        int64_t c, s;
        nrm_fx_sincos_((int32_t)llround(ldexp(a, 29)), &c, &s);
        assert_le(fabs(ldexp((double)c, -30) - cos(a)), 2e-8, "CORDIC cos"); /* 30 iterations: ~2^-26 */
        assert_le(fabs(ldexp((double)s, -30) - sin(a)), 2e-8, "CORDIC sin");
        if (i >= 0 && i <= 16384) {
            double y = sin(a / 2) * 1.9, x = cos(a / 2) * 1.9;
            int32_t t = nrm_fx_atan2_(llround(ldexp(y, 30)), llround(ldexp(x, 30)));
            assert_le(fabs(ldexp((double)t, -29) - a / 2), 2e-8, "CORDIC atan2");
        }
    }
}

/* Every z of each format in [sqrt 2, 2]: the quantized polynomials' error. */
static void test_dichotomy_polynomials_exhaustive(void **state)
{
    (void)state;
    for (size_t k = 0; k < 2; k++) {
        double e1 = nrm_fx_dichotomy_level_error(fixed_formats[k], NRM_SPAN_DICHOTOMY_CHEB1);
        double e2 = nrm_fx_dichotomy_level_error(fixed_formats[k], NRM_SPAN_DICHOTOMY_CHEB2);
        double ep = nrm_fx_dichotomy_level_error(fixed_formats[k], NRM_SPAN_DICHOTOMY_PAPER);
        /* coefficients rounded to 0.5 LSB move p by (1 + z + z^2)/2 <= 3.5 LSB, relative to r >= 0.5 */
        double q = ldexp(7.0, -nrm_format_frac_bits(fixed_formats[k]));
        print_message("%s: cheb1 %.3g, cheb2 %.3g, paper %.3g relative\n", nrm_format_name(fixed_formats[k]), e1, e2, ep);
        assert_true(e1 > 1e-3 && e1 <= 1.1754e-3 + q);
        assert_true(e2 <= 3.88e-5 + q && ep > e2);
    }
}

/* Exact normalization: every x of Q2.13 against a set of y, z, and random
 * vectors in both formats, within 0.51 LSB of the double result. */
static void check_classical(nrm_format f, nrm_fx3 v)
{
    nrm_fx3 r;
    assert_int_equal(nrm_fx_normalize(f, NRM_CLASSICAL, v, &r), NRM_OK);
    double F = ldexp(1.0, nrm_format_frac_bits(f));
    double l = sqrt((double)v.x * v.x + (double)v.y * v.y + (double)v.z * v.z);
    if (l == 0) {
        assert_true(r.x == 0 && r.y == 0 && r.z == 0);
        return;
    }
    double e = fmax(fabs(r.x - v.x / l * F), fmax(fabs(r.y - v.y / l * F), fabs(r.z - v.z / l * F)));
    if (!(e <= 0.51))
        fail_msg("%s classical(%d,%d,%d) = (%d,%d,%d): %.3g LSB", nrm_format_name(f), v.x, v.y, v.z, r.x, r.y, r.z, e);
}

static void test_classical_exhaustive(void **state)
{
    (void)state;
    const int32_t others[] = {0, 1, -1, 8192, -8192, 32767, -32768, 77};
    for (int32_t x = INT16_MIN; x <= INT16_MAX; x++)
        for (size_t j = 0; j < sizeof others / sizeof others[0]; j++) {
            check_classical(NRM_FORMAT_Q2_13, (nrm_fx3){x, others[j], 0});
            check_classical(NRM_FORMAT_Q2_13, (nrm_fx3){others[j], x, x});
        }
    uint64_t rng = 21;
    for (int k = 0; k < (1 << 18); k++) {
        int32_t a = (int32_t)(nrm_rand01(&rng) * 65536) - 32768, b = (int32_t)(nrm_rand01(&rng) * 65536) - 32768;
        int32_t c = (int32_t)(nrm_rand01(&rng) * 65536) - 32768;
        check_classical(NRM_FORMAT_Q2_13, (nrm_fx3){a, b, c});
        double s = exp2(-31 * nrm_rand01(&rng)) * 2147483647.0;
        check_classical(NRM_FORMAT_Q16_16, (nrm_fx3){(int32_t)(s * (2 * nrm_rand01(&rng) - 1)),
                                                     (int32_t)(s * (2 * nrm_rand01(&rng) - 1)),
                                                     (int32_t)(s * (2 * nrm_rand01(&rng) - 1))});
    }
    check_classical(NRM_FORMAT_Q16_16, (nrm_fx3){INT32_MIN, INT32_MIN, INT32_MIN});
    check_classical(NRM_FORMAT_Q16_16, (nrm_fx3){INT32_MAX, 1, INT32_MIN});
    check_classical(NRM_FORMAT_Q2_13, (nrm_fx3){0, 0, 0});
}

static void test_arguments_and_support(void **state)
{
    (void)state;
    nrm_fx3 r;
    int32_t x[4], y[4], z[4];
    assert_int_equal(nrm_fx_normalize(NRM_FORMAT_Q2_13, NRM_FASTINV, (nrm_fx3){1, 0, 0}, &r), NRM_E_UNSUPPORTED);
    assert_int_equal(nrm_fx_normalize(NRM_FORMAT_Q2_13, NRM_CLASSICAL, (nrm_fx3){40000, 0, 0}, &r), NRM_E_RANGE);
    assert_int_equal(nrm_fx_normalize(NRM_FORMAT_F32, NRM_CLASSICAL, (nrm_fx3){1, 0, 0}, &r), NRM_E_ARG);
    nrm_method sl = {NRM_SPAN_SLERP, NRM_CLASSICAL}, an = {NRM_SPAN_ANGULAR, NRM_CLASSICAL};
    assert_int_equal(nrm_fx_span(NRM_FORMAT_Q2_13, sl, (nrm_fx3){8192, 0, 0}, (nrm_fx3){0, 8192, 0}, 4, x, y, z),
                     NRM_E_UNSUPPORTED);
    assert_int_equal(nrm_fx_span(NRM_FORMAT_Q2_13, an, (nrm_fx3){0, 0, 0}, (nrm_fx3){0, 8192, 0}, 4, x, y, z), NRM_E_ARG);
    assert_int_equal(nrm_fx_span(NRM_FORMAT_Q2_13, an, (nrm_fx3){8192, 0, 0}, (nrm_fx3){0, 8192, 0}, 0, x, y, z), NRM_E_ARG);
    nrm_format f;
    assert_int_equal(nrm_format_parse("q2.13", &f), NRM_OK);
    assert_int_equal(f, NRM_FORMAT_Q2_13);
    assert_int_equal(nrm_format_parse("q1.14", &f), NRM_E_UNKNOWN);
}

static double fx_error_vs_model(nrm_format f, nrm_method m, nrm_fx3 fa, nrm_fx3 fb, size_t M, const int32_t *X,
                                const int32_t *Y, const int32_t *Z)
{
    double one = ldexp(1.0, nrm_format_frac_bits(f)), worst = 0;
    nrm_vec3 ra = nrm_v3((float)(fa.x / one), (float)(fa.y / one), (float)(fa.z / one));
    nrm_vec3 rb = nrm_v3((float)(fb.x / one), (float)(fb.y / one), (float)(fb.z / one));
    nrm_model md = nrm_method_model(m);
    for (size_t i = 0; i < M; i++) {
        nrm_dvec3 e = nrm_ref_pixel(md, ra, rb, i, M);
        worst = fmax(worst, fmax(fabs(X[i] - e.x * one), fmax(fabs(Y[i] - e.y * one), fabs(Z[i] - e.z * one))));
    }
    return worst;
}

static nrm_fx3 quantize(nrm_format f, nrm_vec3 v)
{
    double one = ldexp(1.0, nrm_format_frac_bits(f));
    return (nrm_fx3){(int32_t)lround(v.x * one), (int32_t)lround(v.y * one), (int32_t)lround(v.z * one)};
}

/* A dense grid of endpoint pairs: every method in every format within its
 * stated bound of its exact model, and within that bound plus the float
 * method's own bound of the float result. */
static void test_spans_dense_grid(void **state)
{
    (void)state;
    enum { MAXM = 4096 };
    static int32_t X[MAXM], Y[MAXM], Z[MAXM];
    static float fx[MAXM], fy[MAXM], fz[MAXM];
    const double psis[] = {0, 1e-3, 1, 5, 10, 20, 30, 45, 60, 90, 114.4, 120, 150, 170, 176, 179.9, 179.999, 180};
    const size_t ms[] = {1, 2, 3, 4, 17, 64, 257, 1000, 4096};
    uint64_t rng = 1234;
    for (size_t k = 0; k < 2; k++) {
        nrm_format f = fixed_formats[k];
        double one = ldexp(1.0, nrm_format_frac_bits(f));
        for (size_t mi = 0; mi < nrm_method_count(); mi++) {
            nrm_method m = nrm_method_at(mi)->method;
            if (!nrm_format_supports(f, m))
                continue;
            for (size_t p = 0; p < sizeof psis / sizeof psis[0]; p++)
                for (size_t j = 0; j < sizeof ms / sizeof ms[0]; j++)
                    for (int r = 0; r < 3; r++) {
                        nrm_vec3 a, b;
                        nrm_ref_pair(psis[p] * M_PI / 180, &rng, &a, &b);
                        nrm_fx3 qa = quantize(f, a), qb = quantize(f, b);
                        size_t M = ms[j];
                        assert_int_equal(nrm_fx_span(f, m, qa, qb, M, X, Y, Z), NRM_OK);
                        nrm_vec3 qra = nrm_v3((float)(qa.x / one), (float)(qa.y / one), (float)(qa.z / one));
                        nrm_vec3 qrb = nrm_v3((float)(qb.x / one), (float)(qb.y / one), (float)(qb.z / one));
                        /* the bound at the quantized endpoints' own angle */
                        double bound = nrm_fx_error_bound(f, m, fmin(nrm_pair_angle(qra, qrb), M_PI), M);
                        double got = fx_error_vs_model(f, m, qa, qb, M, X, Y, Z);
                        if (!(got <= bound))
                            fail_msg("%s %s psi=%g M=%zu: %.3g LSB over the bound %.3g", nrm_format_name(f),
                                     nrm_method_name(m), psis[p], M, got, bound);
                        /* against the float method on the same quantized endpoints */
                        nrm_vec3 ra = nrm_v3((float)(qa.x / one), (float)(qa.y / one), (float)(qa.z / one));
                        nrm_vec3 rb = nrm_v3((float)(qb.x / one), (float)(qb.y / one), (float)(qb.z / one));
                        nrm_span_error fb;
                        assert_int_equal(nrm_span(m, ra, rb, M, fx, fy, fz), NRM_OK);
                        assert_int_equal(nrm_error_model(m, nrm_pair_angle(ra, rb), M, &fb), NRM_OK);
                        double tol = bound + (fb.angle_model + fb.length) * one;
                        for (size_t i = 0; i < M; i++) {
                            double d = fmax(fabs(X[i] - fx[i] * one), fmax(fabs(Y[i] - fy[i] * one), fabs(Z[i] - fz[i] * one)));
                            if (!(d <= tol))
                                fail_msg("%s %s psi=%g M=%zu pixel %zu: %.3g LSB from float (allowed %.3g)",
                                         nrm_format_name(f), nrm_method_name(m), psis[p], M, i, d, tol);
                        }
                    }
        }
    }
}

/* Inputs on which the search of `make verify` broke the fixed bounds of
 * then (tools/verify/span_bounds.c): dichotomy's 0.5 + 0.5 LSB a level was
 * 1.5 at M = 4, where a bisection of two rounded ends by a rounded
 * denominator reached 1.54 (q2.13) and 1.76 (q16.16). */
static void test_searched_counterexamples(void **state)
{
    (void)state;
    static const struct { nrm_format f; nrm_fx3 a, b; size_t M; } cases[] = {
        {NRM_FORMAT_Q2_13, {-3064, 3575, -6704}, {2488, -7724, -1117}, 4},
        {NRM_FORMAT_Q16_16, {-29957, -284844, 43200}, {-477569493, 597966520, -1379395901}, 4},
    };
    int32_t X[8], Y[8], Z[8];
    nrm_method m = {NRM_SPAN_DICHOTOMY, NRM_CLASSICAL};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        nrm_format f = cases[c].f;
        double one = ldexp(1.0, nrm_format_frac_bits(f));
        nrm_fx3 qa = cases[c].a, qb = cases[c].b;
        assert_int_equal(nrm_fx_span(f, m, qa, qb, cases[c].M, X, Y, Z), NRM_OK);
        nrm_vec3 ra = nrm_v3((float)(qa.x / one), (float)(qa.y / one), (float)(qa.z / one));
        nrm_vec3 rb = nrm_v3((float)(qb.x / one), (float)(qb.y / one), (float)(qb.z / one));
        double got = fx_error_vs_model(f, m, qa, qb, cases[c].M, X, Y, Z);
        double bound = nrm_fx_error_bound(f, m, nrm_pair_angle(ra, rb), cases[c].M);
        assert_true(got > 1.5); /* over the old bound */
        if (!(got <= bound))
            fail_msg("%s dichotomy M=%zu: %.4g LSB over the bound %.4g", nrm_format_name(f), cases[c].M, got, bound);
    }
}

/* The extremes: the most negative value, full-scale and antiparallel
 * endpoints, and the longest span the API addresses. */
static void test_extremes(void **state)
{
    (void)state;
    size_t M = (size_t)1 << 20;
    int32_t *X = malloc(3 * M * sizeof *X), *Y = X + M, *Z = Y + M;
    assert_non_null(X);
    nrm_fx3 neg = {INT16_MIN, INT16_MIN, INT16_MIN}, full = {INT16_MAX, 0, INT16_MIN}, anti = {-INT16_MIN - 1, 0, 0};
    for (size_t mi = 0; mi < nrm_method_count(); mi++) {
        nrm_method m = nrm_method_at(mi)->method;
        if (!nrm_format_supports(NRM_FORMAT_Q2_13, m))
            continue;
        assert_int_equal(nrm_fx_span(NRM_FORMAT_Q2_13, m, neg, full, 65, X, Y, Z), NRM_OK);
        /* within the stated bound of the model (the slerp-type methods' holds for any
         * non-zero endpoints); nlerp's is stated for unit ones, these are length 6.9 and
         * 5.7: within 1 LSB (measured 0.50 classical and robust, 0.57 newton and taylor) */
        double got = fx_error_vs_model(NRM_FORMAT_Q2_13, m, neg, full, 65, X, Y, Z);
        double bound = m.span == NRM_SPAN_NLERP ? 1.0
                     : nrm_fx_error_bound(NRM_FORMAT_Q2_13, m, nrm_pair_angle(nrm_v3(-4, -4, -4),
                                                                              nrm_v3(INT16_MAX / 8192.0f, 0, -4)), 65);
        if (!(got <= bound))
            fail_msg("%s from the most negative to full scale: %.4g LSB from its model, bound %.4g",
                     nrm_method_name(m), got, bound);
        assert_int_equal(nrm_fx_span(NRM_FORMAT_Q2_13, m, anti, (nrm_fx3){INT16_MIN, 0, 0}, 65, X, Y, Z), NRM_OK);
        if (m.span != NRM_SPAN_NLERP && m.span != NRM_SPAN_ANGULAR_RECURRENCE) /* through the perpendicular */
            assert_true(abs(X[32]) <= 2 && abs(Y[32]) + abs(Z[32]) >= 8180);
    }
    nrm_method st = {NRM_SPAN_ANGULAR_STABLE, NRM_CLASSICAL}, cl = {NRM_SPAN_NLERP, NRM_CLASSICAL};
    nrm_fx3 a = {8192, 0, 0}, b = {0, 5793, 5793};
    assert_int_equal(nrm_fx_span(NRM_FORMAT_Q2_13, st, a, b, M, X, Y, Z), NRM_OK);
    assert_le(fx_error_vs_model(NRM_FORMAT_Q2_13, st, a, b, M, X, Y, Z), 1.0, "angular-stable at 2^20 pixels");
    assert_int_equal(nrm_fx_span(NRM_FORMAT_Q16_16, cl, (nrm_fx3){65536, 0, 0}, (nrm_fx3){0, 65536, 0}, M, X, Y, Z), NRM_OK);
    assert_true(X[M - 1] == 0 && Y[M - 1] == 65536 && X[0] == 65536);
    free(X);
}

/* Float to raw: half away from zero, as the fixed core rounds, in every
 * rounding mode the FPU is left in; Inf saturates, NaN is 0. */
static void test_conversion_rounding(void **state)
{
    (void)state;
    const int modes[] = {FE_TONEAREST, FE_TOWARDZERO, FE_UPWARD, FE_DOWNWARD};
    for (size_t k = 0; k < sizeof modes / sizeof modes[0]; k++) {
        assert_int_equal(fesetround(modes[k]), 0);
        nrm_fx3 a = nrm_fx_from_vec3(NRM_FORMAT_Q2_13, nrm_v3(0.5f / 8192, -0.5f / 8192, 2.5f / 8192));
        nrm_fx3 b = nrm_fx_from_vec3(NRM_FORMAT_Q2_13, nrm_v3(0.99999f, INFINITY, -INFINITY));
        nrm_fx3 c = nrm_fx_from_vec3(NRM_FORMAT_Q16_16, nrm_v3(NAN, 1.49999f / 65536, -1e30f));
        fesetround(FE_TONEAREST);
        assert_true(a.x == 1 && a.y == -1 && a.z == 3);
        assert_true(b.x == 8192 && b.y == INT16_MAX && b.z == INT16_MIN);
        assert_true(c.x == 0 && c.y == 1 && c.z == INT32_MIN);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_isqrt),
        cmocka_unit_test(test_cordic),
        cmocka_unit_test(test_dichotomy_polynomials_exhaustive),
        cmocka_unit_test(test_classical_exhaustive),
        cmocka_unit_test(test_arguments_and_support),
        cmocka_unit_test(test_spans_dense_grid),
        cmocka_unit_test(test_searched_counterexamples),
        cmocka_unit_test(test_extremes),
        cmocka_unit_test(test_conversion_rounding),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
