/* test_dichotomy_coeffs.c - the committed Chebyshev/minimax coefficients are
 * the ones the Remez exchange derives, they equioscillate, and the paper's
 * printed ones miss its claimed bounds on the same domain. */
#include "span/dichotomy_coeffs.h"
#include "gen/minimax.h"
#include "testing.h"

static void test_committed_coefficients_rederive(void **state)
{
    (void)state;
    double c1[2], c2[3], e1, e2;
    assert_int_equal(nrm_minimax_rsqrt2(1, sqrt(2.0), 2.0, c1, &e1), 0);
    assert_int_equal(nrm_minimax_rsqrt2(2, sqrt(2.0), 2.0, c2, &e2), 0);
    assert_true((float)c1[0] == NRM_CHEB1_C0 && (float)c1[1] == NRM_CHEB1_C1);
    assert_true((float)c2[0] == NRM_CHEB2_C0 && (float)c2[1] == NRM_CHEB2_C1 && (float)c2[2] == NRM_CHEB2_C2);
    /* and their errors are the header's (printed to 4 digits) */
    assert_le(fabs(e1 - NRM_CHEB1_REL_ERR), 1e-3 * NRM_CHEB1_REL_ERR, "degree 1 Remez error");
    assert_le(fabs(e2 - NRM_CHEB2_REL_ERR), 1e-3 * NRM_CHEB2_REL_ERR, "degree 2 Remez error");
    /* the equal-ripple property: the error at both ends has the full size */
    for (int end = 0; end < 2; end++) {
        double z = end ? 2.0 : sqrt(2.0);
        assert_true(fabs(fabs((c1[0] + c1[1] * z) * sqrt(2 + z) - 1) - e1) < 1e-3 * e1);
        assert_true(fabs(fabs((c2[0] + (c2[1] + c2[2] * z) * z) * sqrt(2 + z) - 1) - e2) < 1e-3 * e2);
    }
}

static void test_paper_claims_on_the_domain(void **state)
{
    (void)state;
    double p1[2] = {0.64, -0.07}, p2[3] = {0.681, -0.119, 0.014};
    double e1 = nrm_poly_rel_err(1, p1, sqrt(2.0), 2.0), e2 = nrm_poly_rel_err(2, p2, sqrt(2.0), 2.0);
    print_message("paper (8): %.4g%% (claimed 0.12%%), paper (9): %.4g%% (claimed 0.004%%)\n", 100 * e1, 100 * e2);
    assert_true(e1 > 0.0012);             /* (8) as printed misses its claim */
    assert_true(e2 > 10 * 0.00004);       /* (9) as printed misses its claim by 50x */
    /* the header's paper constants are those coefficients and their errors */
    assert_true(NRM_PAPER1_C0 == (float)p1[0] && NRM_PAPER1_C1 == (float)p1[1]);
    assert_true(NRM_PAPER2_C0 == (float)p2[0] && NRM_PAPER2_C1 == (float)p2[1] && NRM_PAPER2_C2 == (float)p2[2]);
    assert_le(fabs(e1 - NRM_PAPER1_REL_ERR), 1e-3 * NRM_PAPER1_REL_ERR, "paper (8) error");
    assert_le(fabs(e2 - NRM_PAPER2_REL_ERR), 1e-2 * NRM_PAPER2_REL_ERR, "paper (9) error");
    /* the committed coefficients, as the floats the kernels use, meet the claims on the same domain */
    double q1[2] = {NRM_CHEB1_C0, NRM_CHEB1_C1}, q2[3] = {NRM_CHEB2_C0, NRM_CHEB2_C1, NRM_CHEB2_C2};
    double r1 = nrm_poly_rel_err(1, q1, NRM_CHEB_ZMIN, 2.0), r2 = nrm_poly_rel_err(2, q2, NRM_CHEB_ZMIN, 2.0);
    print_message("committed degree 1: %.4g%%, degree 2: %.4g%%\n", 100 * r1, 100 * r2);
    assert_true(r2 < 0.00004); /* the derived degree 2 meets (9)'s claim */
    assert_true(r1 < 0.0012);  /* and degree 1 meets (8)'s 0.12% */
    /* and their errors are the header's, to the rounding of the coefficients to float */
    assert_le(fabs(r1 - NRM_CHEB1_REL_ERR), 1e-2 * NRM_CHEB1_REL_ERR, "committed degree 1");
    assert_le(fabs(r2 - NRM_CHEB2_REL_ERR), 1e-2 * NRM_CHEB2_REL_ERR, "committed degree 2");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_committed_coefficients_rederive),
        cmocka_unit_test(test_paper_claims_on_the_domain),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
