/* test_depth_dda.c - the integer pipeline's depth along a span
 * (nrm_fxr_zdda_start_, fxraster_shade.h): at every pixel i of a span of M
 * <= NRM_FXR_SPAN_MAX pixels, the 16.16 DDA's high half is z_a + (z_b -
 * z_a) i / (M - 1) truncated toward zero, exactly, as 64-bit arithmetic
 * computes it: every length, the depth steps where the 16-bit fraction is
 * tightest (the differences near 2^16 and multiples of the length, and
 * their neighbours), the short ones, and random ones, ascending and
 * descending from either end of the depth range and from random ones. */
#include <stdlib.h>
#include "fxraster/fxraster_shade.h"
#include "testing.h"

static uint64_t rng = 0x243f6a8885a308d3u;

/* z_a to z_b over M pixels: every pixel's depth against the exact one; 0 or 1 */
static int span_exact(int32_t za, int32_t zb, int32_t M)
{
    nrm_fxr_zdda_ z = nrm_fxr_zdda_start_(za, zb, M);
    int64_t den = M > 1 ? M - 1 : 1, d = (int64_t)zb - za;
    for (int32_t i = 0; i < M; i++, z.z += z.dz) {
        int64_t q = (d < 0 ? -d : d) * i / den, want = d < 0 ? za - q : za + q;
        if (nrm_fxr_zdda_depth_(z) != want) {
            print_error("M %d, %d to %d: pixel %d's depth %d, not %lld\n", (int)M, (int)za, (int)zb, (int)i,
                        (int)nrm_fxr_zdda_depth_(z), (long long)want);
            return 0;
        }
    }
    return 1;
}

/* D = |z_b - z_a| from z_a = 0 up, from 65535 down, and between two random ends */
static int steps_exact(int32_t D, int32_t M)
{
    int32_t lo = (int32_t)(nrm_rand01(&rng) * (65536 - D));
    return span_exact(0, D, M) && span_exact(65535, 65535 - D, M) && span_exact(lo, lo + D, M) &&
           span_exact(lo + D, lo, M) && span_exact(65535 - D, 65535, M) && span_exact(D, 0, M);
}

static void test_every_length(void **state)
{
    (void)state;
    for (int32_t M = 1; M <= NRM_FXR_SPAN_MAX; M++) {
        int32_t den = M > 1 ? M - 1 : 1, ok = 1;
        for (int32_t D = 0; D < 600 && ok; D++) /* short steps, and every remainder of the short spans */
            ok = steps_exact(D, M);
        for (int32_t k = 0; k < 600 && ok; k++) /* the longest */
            ok = steps_exact(65535 - k, M);
        for (int32_t m = 65535 / den; m > 0 && ok; m -= 1 + m / 97) /* near multiples of den: a fraction of 1 - 1/den */
            ok = steps_exact(m * den, M) && (m * den > 65534 || steps_exact(m * den + 1, M)) && steps_exact(m * den - 1, M);
        for (int j = 0; j < 300 && ok; j++)
            ok = steps_exact((int32_t)(nrm_rand01(&rng) * 65536), M);
        if (!ok)
            fail_msg("the depth DDA is not exact over %d pixels", (int)M);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_length),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
