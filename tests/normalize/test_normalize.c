/* test_normalize.c - the single-vector normalizers against a double oracle,
 * at the extremes of the float range. */
#include <string.h>
#include "nrm/normalize.h"
#include "testing.h"

/* Every normalizer of the list, and whether its domain is near unit length. */
#define ID_(ID, ...) NRM_##ID,
static const nrm_normalizer all[] = {NRM_NORMALIZER_LIST(ID_)};
#undef ID_
#define NALL (sizeof all / sizeof all[0])
#define DOMAIN_any 0
#define DOMAIN_near_unit 1
#define NEAR_UNIT_(ID, token, name, formats, domain, ...) DOMAIN_##domain,
static const int near_unit[] = {NRM_NORMALIZER_LIST(NEAR_UNIT_)};
#undef NEAR_UNIT_

/* Exact unit vector of v, in double (v non-zero, no NaN).  With an infinite
 * component, OpenCL's rule: each Inf becomes +-1, each finite one +-0. */
static void exact_unit(nrm_vec3 v, double out[3])
{
    double x = v.x, y = v.y, z = v.z;
    if (isinf(x) || isinf(y) || isinf(z)) {
        x = isinf(x) ? copysign(1, x) : copysign(0, x);
        y = isinf(y) ? copysign(1, y) : copysign(0, y);
        z = isinf(z) ? copysign(1, z) : copysign(0, z);
    }
    double l = sqrt(x * x + y * y + z * z);
    out[0] = x / l; out[1] = y / l; out[2] = z / l;
}

static void assert_robust_1ulp(nrm_vec3 v)
{
    double e[3];
    exact_unit(v, e);
    nrm_vec3 r = nrm_normalize_robust(v);
    float g[3] = {r.x, r.y, r.z};
    for (int i = 0; i < 3; i++)
        if (!(ulps_off(g[i], e[i]) <= 1.0))
            fail_msg("robust(%a,%a,%a)[%d] = %a, exact %.17g: %.3g ulp", v.x, v.y, v.z, i, g[i], e[i],
                     ulps_off(g[i], e[i]));
}

/* The OpenCL conformance tricky values for normalize(), in all combinations. */
static void test_robust_tricky_values(void **state)
{
    (void)state;
    const float tv[] = {0x1p63f, -0x1p63f, 0x1p-63f, -0x1p-63f, 0x1p64f, FLT_MAX / 2, FLT_MAX, -FLT_MAX,
                        FLT_MIN, -FLT_MIN, 0x1p-149f, -0x1p-149f, 0x1p-140f, 1.0f, -3.0f, 0.0f, -0.0f,
                        INFINITY, -INFINITY};
    size_t n = sizeof tv / sizeof tv[0];
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            for (size_t k = 0; k < n; k++) {
                nrm_vec3 v = nrm_v3(tv[i], tv[j], tv[k]);
                if (v.x == 0 && v.y == 0 && v.z == 0)
                    continue;
                assert_robust_1ulp(v);
            }
}

static void test_robust_random_bit_patterns(void **state)
{
    (void)state;
    uint64_t rng = 42;
    for (int n = 0; n < (1 << 20); n++) {
        uint32_t b[3];
        for (int i = 0; i < 3; i++)
            b[i] = (uint32_t)(nrm_rand01(&rng) * 4294967296.0);
        nrm_vec3 v;
        memcpy(&v.x, &b[0], 4); memcpy(&v.y, &b[1], 4); memcpy(&v.z, &b[2], 4);
        if (!isfinite(v.x) || !isfinite(v.y) || !isfinite(v.z) || (v.x == 0 && v.y == 0 && v.z == 0))
            continue;
        assert_robust_1ulp(v);
    }
}

static void test_special_inputs_every_method(void **state)
{
    (void)state;
    for (size_t m = 0; m < NALL; m++) {
        nrm_vec3 z = nrm_normalize(all[m], nrm_v3(-0.0f, 0.0f, -0.0f));
        assert_true(z.x == 0 && signbit(z.x) && z.y == 0 && !signbit(z.y) && z.z == 0 && signbit(z.z));
        nrm_vec3 n = nrm_normalize(all[m], nrm_v3(1.0f, NAN, 0.0f));
        assert_true(isnan(n.x) && isnan(n.y) && isnan(n.z));
        n = nrm_normalize(all[m], nrm_v3(INFINITY, NAN, 0.0f));
        assert_true(isnan(n.x) && isnan(n.y) && isnan(n.z));
        nrm_vec3 i1 = nrm_normalize(all[m], nrm_v3(-INFINITY, 5.0f, -7.0f));
        assert_true(i1.x == -1.0f && i1.y == 0.0f && !signbit(i1.y) && i1.z == 0.0f && signbit(i1.z));
        nrm_vec3 i3 = nrm_normalize(all[m], nrm_v3(INFINITY, -INFINITY, INFINITY));
        assert_true(fabsf(i3.x - 0.577350269f) <= 1e-7f && fabsf(i3.y + 0.577350269f) <= 1e-7f &&
                    fabsf(i3.z - 0.577350269f) <= 1e-7f);
    }
}

/* Finite non-zero vectors whose N.N overflows or underflows in float: every
 * method must give a finite vector in the exact direction, and every method
 * but the near-unit ones (newton, taylor: finite, but only unit near d = 1) a
 * unit one, within its own bound: classical and classical-3div 1.5 2^-23 and
 * robust 2^-23 (as over the whole range below; measured 1.8e-8), rsqrt
 * NRM_RSQRT_REL_ERR (measured 8.5e-8), the bit tricks their published
 * figures (measured 1.75e-3 and 6.2e-4). */
static double length_bound(nrm_normalizer m)
{
    switch (m) {
    case NRM_CLASSICAL: case NRM_CLASSICAL_3DIV: return 1.5 * 0x1p-23;
    case NRM_ROBUST: return 0x1p-23;
    case NRM_RSQRT: return NRM_RSQRT_REL_ERR;
    case NRM_FASTINV: return NRM_FASTINV_REL_ERR;
    case NRM_FASTINV_WM: return NRM_FASTINV_WM_REL_ERR;
    default: return -1; /* a normalizer not listed here: the test must say what it allows */
    }
}

static void test_no_nan_at_range_extremes(void **state)
{
    (void)state;
    const float big[] = {FLT_MAX, 3e38f, 1e20f, 2e19f, 1.9e19f};
    const float tiny[] = {0x1p-149f, 1e-40f, 1e-38f, FLT_MIN, 1e-23f, 1e-19f};
    for (size_t m = 0; m < NALL; m++) {
        for (size_t i = 0; i < sizeof big / sizeof big[0]; i++)
            for (size_t j = 0; j < sizeof tiny / sizeof tiny[0]; j++) {
                nrm_vec3 cases[] = {nrm_v3(big[i], 0, 0), nrm_v3(-big[i], big[i], tiny[j]),
                                    nrm_v3(tiny[j], 0, 0), nrm_v3(tiny[j], -tiny[j], tiny[j]),
                                    nrm_v3(0, tiny[j], big[i])};
                for (size_t c = 0; c < 5; c++) {
                    nrm_vec3 r = nrm_normalize(all[m], cases[c]);
                    if (has_nan3(r) || !isfinite(len3(r)) || len3(r) == 0.0)
                        fail_msg("method %zu on (%g,%g,%g) gave (%g,%g,%g)", m, cases[c].x, cases[c].y, cases[c].z,
                                 r.x, r.y, r.z);
                    nrm_dvec3 u = {r.x, r.y, r.z}, e = {cases[c].x, cases[c].y, cases[c].z};
                    assert_le(nrm_dangle(u, e), 1e-6, "direction at range extremes");
                    if (!near_unit[m] && !(fabs(len3(r) - 1.0) <= length_bound(all[m])))
                        fail_msg("%s on (%g,%g,%g): length %.9g, allowed 1 +- %.3g", nrm_normalizer_name(all[m]),
                                 cases[c].x, cases[c].y, cases[c].z, len3(r), length_bound(all[m]));
                }
            }
    }
}

/* Relative length error of each method over random vectors spread across the
 * exponent range, against each method's documented bound. */
static double worst_length_error(nrm_normalizer m, double lo_exp, double hi_exp)
{
    uint64_t rng = 7;
    double worst = 0.0;
    for (int n = 0; n < (1 << 17); n++) {
        double s = exp2(lo_exp + (hi_exp - lo_exp) * nrm_rand01(&rng));
        nrm_vec3 v = nrm_v3((float)(s * (2 * nrm_rand01(&rng) - 1)), (float)(s * (2 * nrm_rand01(&rng) - 1)),
                            (float)(s * (2 * nrm_rand01(&rng) - 1)));
        worst = fmax(worst, fabs(len3(nrm_normalize(m, v)) - 1.0));
    }
    return worst;
}

static void test_length_bounds_scale_invariant_methods(void **state)
{
    (void)state;
    /* exponents across the whole range where N.N is a normal float */
    assert_le(worst_length_error(NRM_CLASSICAL, -60, 60), 1.5 * 0x1p-23, "classical");
    assert_le(worst_length_error(NRM_CLASSICAL_3DIV, -60, 60), 1.5 * 0x1p-23, "classical-3div");
    assert_le(worst_length_error(NRM_ROBUST, -140, 126), 0x1p-23, "robust");
    double f = worst_length_error(NRM_FASTINV, -60, 60), w = worst_length_error(NRM_FASTINV_WM, -60, 60);
    double r = worst_length_error(NRM_RSQRT, -60, 60);
    assert_le(f, NRM_FASTINV_REL_ERR, "fastinv");
    assert_le(w, NRM_FASTINV_WM_REL_ERR, "fastinv-wm");
    assert_le(r, NRM_RSQRT_REL_ERR, "rsqrt (portable)");
    /* and the published figures are reached, not just respected */
    assert_true(f > 1.70e-3 && w > 6.3e-4);
}

/* The length after k Newton steps from y0 = 1 for 1/sqrt(d), in double. */
static double newton_length(int k, double d)
{
    double y = 1.0;
    for (int j = 0; j < k; j++)
        y = y * (3.0 - d * y * y) / 2.0;
    return y * sqrt(d);
}

/* newton (1, 2 and 3 steps) and taylor: the length follows their closed
 * forms in d = N.N; near d = 1 newton-k's error is (3/2)^(2^k - 1)
 * ((1 - d)/2)^(2^k) to first order, as nrm/normalize.h states. */
static void test_near_unit_methods_follow_closed_form(void **state)
{
    (void)state;
    for (double d = 0.05; d < 2.95; d += 0.01) {
        nrm_vec3 v = nrm_v3((float)sqrt(d), 0.0f, 0.0f);
        double dd = (double)v.x * v.x;
        double newton = newton_length(1, dd), newton2 = newton_length(2, dd), newton3 = newton_length(3, dd);
        double e = dd - 1.0, taylor = sqrt(dd) * (1.0 - e / 2.0 + 3.0 * e * e / 8.0);
        /* float rounding, with the rounding of d = x*x amplified by the slope in d */
        double u4 = 4 * 0x1p-24, x = v.x;
        assert_le(fabs(nrm_normalize_newton(v).x - newton), u4 * (newton + 0.5 * x * dd), "newton closed form");
        assert_le(fabs(nrm_normalize_newton2(v).x - newton2), 3 * u4 * (newton2 + 2 * x * dd), "newton-2 closed form");
        assert_le(fabs(nrm_normalize_newton3(v).x - newton3), 5 * u4 * (newton3 + 4 * x * dd), "newton-3 closed form");
        assert_le(fabs(nrm_normalize_taylor(v).x - taylor), u4 * (taylor + x * dd * (0.5 + 0.75 * fabs(e))),
                  "taylor closed form");
    }
    /* the first-order terms: their next order is within 4 |delta| (where the
     * errors are far above double rounding: |1 - d| >= 0.01 and 0.04) */
    for (double d = 0.8; d <= 1.2; d += 0.001) {
        double delta = (1 - d) / 2, tol = 0.02 + 4 * fabs(delta);
        if (fabs(delta) >= 0.005)
            assert_le(fabs(fabs(1 - newton_length(2, d)) / (27.0 / 8 * pow(delta, 4)) - 1), tol, "newton-2 first order");
        if (fabs(delta) >= 0.02)
            assert_le(fabs(fabs(1 - newton_length(3, d)) / (pow(1.5, 7) * pow(delta, 8)) - 1), tol, "newton-3 first order");
    }
    /* and the library's newton-2 and -3 follow them on float inputs, d from 0.7 to
     * 1.3, where their errors are far above float rounding (|1 - d| >= 0.1 and 0.3;
     * 8 u of the length more for that rounding; measured at most 0.37 and 0.48 of
     * the tolerance) */
    for (double d0 = 0.7; d0 <= 1.3; d0 += 0.0037) {
        nrm_vec3 v = nrm_v3((float)sqrt(d0), 0.3f * (float)sqrt(d0), 0.0f);
        double d = (double)v.x * v.x + (double)v.y * v.y, delta = (1 - d) / 2, tol = 0.02 + 4 * fabs(delta);
        if (fabs(1 - d) >= 0.1) {
            double fo = 27.0 / 8 * pow(delta, 4), r = fabs(fabs(1 - len3(nrm_normalize_newton2(v))) / fo - 1);
            assert_le(r, tol + 8 * 0x1p-24 / fo, "newton-2 (library) first order");
        }
        if (fabs(1 - d) >= 0.3) {
            double fo = pow(1.5, 7) * pow(delta, 8), r = fabs(fabs(1 - len3(nrm_normalize_newton3(v))) / fo - 1);
            assert_le(r, tol + 8 * 0x1p-24 / fo, "newton-3 (library) first order");
        }
    }
    /* Beyond d = 3 one Newton step would flip the vector: the robust rule applies. */
    nrm_vec3 far = nrm_v3(10.0f, 0.0f, 0.0f);
    assert_true(nrm_normalize_newton(far).x == 1.0f && nrm_normalize_taylor(far).x == 1.0f);
    assert_true(nrm_normalize_newton2(far).x == 1.0f && nrm_normalize_newton3(far).x == 1.0f);
    /* Below FLT_MIN the formula would return 1.5 N, not a unit vector. */
    assert_true(nrm_normalize_newton(nrm_v3(1e-30f, 0, 0)).x == 1.0f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_robust_tricky_values),
        cmocka_unit_test(test_robust_random_bit_patterns),
        cmocka_unit_test(test_special_inputs_every_method),
        cmocka_unit_test(test_no_nan_at_range_extremes),
        cmocka_unit_test(test_length_bounds_scale_invariant_methods),
        cmocka_unit_test(test_near_unit_methods_follow_closed_form),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
