/* test_simd.c - every SIMD path this CPU runs against its portable twin:
 * every normalizer but rsqrt bit for bit (the vector forms are the scalar
 * operations in their order; sqrt and divide are correctly rounded), rsqrt
 * to the same bound, and the scalar rules for special lanes at every
 * position. */
#include <stdlib.h>
#include <string.h>
#include "nrm/error_model.h"
#include "nrm/methods.h"
#include "nrm/simd.h"
#include "nrm/span.h"
#include "normalize/normalize_kernels.h"
#include "span/span_internal.h"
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
        if (special || m != NRM_RSQRT) {
            /* bit-identical to the portable twin */
            if (!same_float(x[i], px[i]) || !same_float(y[i], py[i]) || !same_float(z[i], pz[i]))
                fail_msg("%s %s lane %d: (%a,%a,%a) vs portable (%a,%a,%a)", nrm_simd_name(p), nrm_normalizer_name(m), i,
                         x[i], y[i], z[i],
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
        for (int m = 0; m < NRM_NORMALIZER_COUNT; m++)
            check_path((nrm_simd)p, (nrm_normalizer)m);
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

/* The span in buf (x, y, z planes) of method `in` on na -> nb is within the
 * error model's bound at the pair's angle. */
static void assert_within_model(const nrm_method_info *in, nrm_vec3 na, nrm_vec3 nb, size_t M, const float *buf,
                                const char *where)
{
    nrm_span_error got, bound;
    double psi = fmin(nrm_pair_angle(na, nb), M_PI);
    nrm_span_measure_output(in->method, na, nb, M, buf, buf + M, buf + 2 * M, &got);
    assert_int_equal(nrm_error_model(in->method, psi, M, &bound), NRM_OK);
    if (!(got.length <= bound.length && got.angle_model <= bound.angle_model && got.angle_nlerp <= bound.angle_nlerp))
        fail_msg("%s on %s, psi %g deg, M %zu: (%.3g, %.3g, %.3g) over the bound (%.3g, %.3g, %.3g)", in->name, where,
                 psi * 180 / M_PI, M, got.length, got.angle_model, got.angle_nlerp, bound.length, bound.angle_model,
                 bound.angle_nlerp);
}

/* Spans on every path (fused nlerp, lane-parallel quadratic and recurrence,
 * and the methods that fall back to portable code) within the error model's
 * bound, and the same pixels as the portable twin except where a hardware
 * rsqrt estimate differs. */
static void test_spans_every_path(void **state)
{
    (void)state;
    static const double psis[] = {0, 0.01, 1, 30, 45, 90, 150, 179.9};
    static const size_t Ms[] = {2, 3, 15, 16, 17, 33, 64, 100, 1000, 4096};
    enum { MAXM = 4096 };
    float *buf = malloc(6 * MAXM * sizeof *buf), *ref = buf + 3 * MAXM;
    assert_non_null(buf);
    for (int p = 0; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        uint64_t rng = 77;
        for (size_t mi = 0; mi < nrm_method_count(); mi++) {
            const nrm_method_info *in = nrm_method_at(mi);
            for (size_t a = 0; a < sizeof psis / sizeof psis[0]; a++)
                for (size_t k = 0; k < sizeof Ms / sizeof Ms[0]; k++) {
                    size_t M = Ms[k];
                    nrm_vec3 na, nb;
                    nrm_ref_pair(psis[a] * M_PI / 180, &rng, &na, &nb);
                    assert_int_equal(nrm_span_on((nrm_simd)p, in->method, na, nb, M, buf, buf + M, buf + 2 * M), NRM_OK);
                    assert_int_equal(nrm_span_on(NRM_SIMD_PORTABLE, in->method, na, nb, M, ref, ref + M, ref + 2 * M),
                                     NRM_OK);
                    assert_within_model(in, na, nb, M, buf, nrm_simd_name((nrm_simd)p));
                    if (in->method.norm != NRM_RSQRT && memcmp(buf, ref, 3 * M * sizeof *buf) != 0)
                        fail_msg("%s on %s differs from portable at psi %g deg, M %zu", in->name,
                                 nrm_simd_name((nrm_simd)p), psis[a], M);
                }
        }
    }
    /* nrm_span() itself: nlerp spans under 8 pixels (NRM_SPAN_SIMD_MIN_) run
     * the portable loop, so there even rsqrt gives the portable twin's pixels;
     * from 8 on the best path, the same pixels but for rsqrt; all within the bound */
    static const size_t shortMs[] = {2, 3, 5, 7, 8, 9, 16};
    uint64_t rng = 78;
    for (size_t mi = 0; mi < nrm_method_count(); mi++)
        for (size_t k = 0; k < sizeof shortMs / sizeof shortMs[0]; k++) {
            const nrm_method_info *in = nrm_method_at(mi);
            size_t M = shortMs[k];
            nrm_vec3 na, nb;
            nrm_ref_pair(20 * M_PI / 180, &rng, &na, &nb);
            assert_int_equal(nrm_span(in->method, na, nb, M, buf, buf + M, buf + 2 * M), NRM_OK);
            assert_int_equal(nrm_span_on(NRM_SIMD_PORTABLE, in->method, na, nb, M, ref, ref + M, ref + 2 * M), NRM_OK);
            assert_within_model(in, na, nb, M, buf, "nrm_span");
            int exact = in->method.norm != NRM_RSQRT || (in->method.span == NRM_SPAN_NLERP && M < 8);
            if (exact && memcmp(buf, ref, 3 * M * sizeof *buf) != 0)
                fail_msg("nrm_span %s differs from portable at M %zu", in->name, M);
        }
    float v = 1;
    assert_int_equal(nrm_span_on((nrm_simd)99, (nrm_method){NRM_SPAN_NLERP, NRM_CLASSICAL}, nrm_v3(1, 0, 0),
                                 nrm_v3(0, 1, 0), 1, &v, &v, &v), NRM_E_ARG);
    free(buf);
}

/* The bare 1/sqrt kernels (`make verify` runs them on every float): within
 * their classes on a sample, on every path. */
static void test_rsqrt_kernels_sample(void **state)
{
    (void)state;
    enum { N_ = 4099 };
    float d[N_], r[N_];
    uint64_t rng = 9;
    for (int i = 0; i < N_; i++)
        d[i] = (float)exp2(-125 + 252 * nrm_rand01(&rng));
    for (int p = 0; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        const nrm_normalizer ms[] = {NRM_CLASSICAL, NRM_RSQRT, NRM_FASTINV, NRM_FASTINV_WM};
        const double rel[] = {0x1.8p-24, NRM_RSQRT_REL_ERR, NRM_FASTINV_REL_ERR, NRM_FASTINV_WM_REL_ERR};
        for (int k = 0; k < 4; k++) {
            assert_int_equal(nrm_rsqrt_soa_on((nrm_simd)p, ms[k], d, r, N_), NRM_OK);
            for (int i = 0; i < N_; i++) {
                double exact = 1 / sqrt((double)d[i]);
                if (!(fabs(r[i] / exact - 1) <= 2 * rel[k]))
                    fail_msg("kernel %d on %s: 1/sqrt(%a) = %a", k, nrm_simd_name((nrm_simd)p), d[i], r[i]);
            }
        }
    }
    assert_int_equal(nrm_rsqrt_soa_on(NRM_SIMD_PORTABLE, NRM_NEWTON, d, r, 1), NRM_E_ARG);
}

/* The comparisons above go through the dispatchers, which run the portable
 * twin where a path's file was built without its -m flags: every path the CPU
 * has must have its own kernels in this build, each saying it ran. */
static void test_every_supported_path_has_its_kernels(void **state)
{
    (void)state;
    typedef int (*soa_fn)(nrm_normalizer, float *, float *, float *, size_t);
    typedef int (*rsqrt_fn)(nrm_normalizer, const float *, float *, size_t);
    typedef int (*nlerp_fn)(nrm_normalizer, nrm_vec3, nrm_vec3, size_t, float *, float *, float *);
    const soa_fn soa[] = {nrm_normalize_soa_sse2_, nrm_normalize_soa_avx2_, nrm_normalize_soa_avx512_};
    const rsqrt_fn rs[] = {nrm_rsqrt_soa_sse2_, nrm_rsqrt_soa_avx2_, nrm_rsqrt_soa_avx512_};
    const nlerp_fn nl[] = {nrm_span_nlerp_sse2_, nrm_span_nlerp_avx2_, nrm_span_nlerp_avx512_};
    const nrm_simd paths[] = {NRM_SIMD_SSE2, NRM_SIMD_AVX2, NRM_SIMD_AVX512};
    int ran = 0;
    for (int k = 0; k < 3; k++) {
        if (!nrm_simd_supported(paths[k]))
            continue;
        float x[N], y[N], z[N], d[N], r[N];
        fill(x, y, z, 5);
        for (int i = 0; i < N; i++)
            d[i] = 1.0f + (float)i / N;
        if (!soa[k](NRM_CLASSICAL, x, y, z, N) || !rs[k](NRM_RSQRT, d, r, N) ||
            !nl[k](NRM_CLASSICAL, nrm_v3(1, 0, 0), nrm_v3(0, 1, 0), N, x, y, z))
            fail_msg("%s: the CPU has it, this build lacks its kernels", nrm_simd_name(paths[k]));
        ran++;
    }
#if defined(__x86_64__)
    assert_true(ran >= 1); /* SSE2 at least */
#endif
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
        cmocka_unit_test(test_spans_every_path),
        cmocka_unit_test(test_rsqrt_kernels_sample),
        cmocka_unit_test(test_every_supported_path_has_its_kernels),
        cmocka_unit_test(test_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
