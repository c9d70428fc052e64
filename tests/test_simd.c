/* test_simd.c - every SIMD path this CPU runs against its portable twin:
 * classical bit for bit (sqrt and divide are correctly rounded), rsqrt to
 * the same bound, and the scalar rules for special lanes at every position. */
#include <stdlib.h>
#include <string.h>
#include "nrm/simd.h"
#include "testing.h"

#define N 77 /* not a multiple of any vector width: the tail runs too */

static void fill(float *x, float *y, float *z, uint64_t seed)
{
    uint64_t rng = seed;
    for (int i = 0; i < N; i++) {
        double s = exp2(-50 + 100 * nrm_rand01(&rng));
        x[i] = (float)(s * (2 * nrm_rand01(&rng) - 1));
        y[i] = (float)(s * (2 * nrm_rand01(&rng) - 1));
        z[i] = (float)(s * (2 * nrm_rand01(&rng) - 1));
    }
    /* special lanes at several positions */
    x[0] = y[0] = z[0] = 0.0f;
    x[5] = NAN;
    x[9] = INFINITY; y[9] = -2.0f;
    x[17] = 1e30f; y[17] = 1e30f; z[17] = 1e30f;   /* N.N overflows */
    x[31] = 1e-30f; y[31] = -1e-30f; z[31] = 0.0f; /* N.N underflows */
    x[N - 1] = 0x1p-149f; y[N - 1] = 0.0f; z[N - 1] = 0.0f;
}

static int same_float(float a, float b) { return memcmp(&a, &b, sizeof a) == 0 || (isnan(a) && isnan(b)); }

static void check_path(nrm_simd p, nrm_normalizer m)
{
    float x[N], y[N], z[N], px[N], py[N], pz[N], ox[N], oy[N], oz[N];
    fill(x, y, z, 99);
    memcpy(ox, x, sizeof x); memcpy(oy, y, sizeof y); memcpy(oz, z, sizeof z);
    memcpy(px, x, sizeof x); memcpy(py, y, sizeof y); memcpy(pz, z, sizeof z);
    assert_int_equal(nrm_normalize_soa_on(p, m, x, y, z, N), NRM_OK);
    assert_int_equal(nrm_normalize_soa_on(NRM_SIMD_PORTABLE, m, px, py, pz, N), NRM_OK);
    for (int i = 0; i < N; i++) {
        nrm_vec3 in = nrm_v3(ox[i], oy[i], oz[i]);
        float d = nrm_v3_dot(in, in);
        int special = !(d >= FLT_MIN && d <= FLT_MAX);
        if (special || m == NRM_CLASSICAL) {
            /* bit-identical to the portable twin */
            if (!same_float(x[i], px[i]) || !same_float(y[i], py[i]) || !same_float(z[i], pz[i]))
                fail_msg("%s lane %d: (%a,%a,%a) vs portable (%a,%a,%a)", nrm_simd_name(p), i, x[i], y[i], z[i],
                         px[i], py[i], pz[i]);
        } else {
            nrm_vec3 r = nrm_v3(x[i], y[i], z[i]);
            assert_le(fabs(len3(r) - 1.0), NRM_RSQRT_REL_ERR, nrm_simd_name(p));
        }
    }
}

static void test_every_path_matches_portable(void **state)
{
    (void)state;
    int ran = 0;
    for (int p = 0; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        check_path((nrm_simd)p, NRM_CLASSICAL);
        check_path((nrm_simd)p, NRM_RSQRT);
        ran++;
    }
    assert_true(ran >= 1);
    print_message("SIMD paths tested: %d (best: %s)\n", ran, nrm_simd_name(nrm_simd_best()));
}

/* rsqrt's bound, over many lengths, on every path. */
static void test_rsqrt_bound_every_path(void **state)
{
    (void)state;
    enum { M = 1 << 16 };
    float *x = malloc(3 * M * sizeof *x), *y = x + M, *z = y + M;
    assert_non_null(x);
    for (int p = 0; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        uint64_t rng = 5;
        for (int i = 0; i < M; i++) {
            double s = exp2(-60 + 120 * nrm_rand01(&rng));
            x[i] = (float)(s * nrm_rand01(&rng)); y[i] = (float)(s * nrm_rand01(&rng)); z[i] = (float)s;
        }
        nrm_normalize_soa_on((nrm_simd)p, NRM_RSQRT, x, y, z, M);
        double worst = 0;
        for (int i = 0; i < M; i++)
            worst = fmax(worst, fabs(len3(nrm_v3(x[i], y[i], z[i])) - 1.0));
        assert_le(worst, NRM_RSQRT_REL_ERR, nrm_simd_name((nrm_simd)p));
    }
    free(x);
}

static void test_arguments(void **state)
{
    (void)state;
    float v = 1.0f;
    assert_int_equal(nrm_normalize_soa(NRM_CLASSICAL, NULL, NULL, NULL, 0), NRM_OK);
    assert_int_equal(nrm_normalize_soa(NRM_CLASSICAL, NULL, &v, &v, 1), NRM_E_ARG);
    assert_int_equal(nrm_normalize_soa((nrm_normalizer)99, &v, &v, &v, 1), NRM_E_ARG);
    assert_int_equal(nrm_normalize_soa_on((nrm_simd)99, NRM_CLASSICAL, &v, &v, &v, 1), NRM_E_ARG);
    nrm_simd p;
    assert_int_equal(nrm_simd_parse("avx2", &p), NRM_OK);
    assert_int_equal(p, NRM_SIMD_AVX2);
    assert_int_equal(nrm_simd_parse("neon", &p), NRM_E_UNKNOWN);
    assert_null(nrm_simd_name((nrm_simd)99));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_path_matches_portable),
        cmocka_unit_test(test_rsqrt_bound_every_path),
        cmocka_unit_test(test_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
