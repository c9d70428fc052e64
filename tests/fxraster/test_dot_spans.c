/* test_dot_spans.c - nlerp spans shaded in dot-product space
 * (lib/fxraster/shade_dots.c) against the same spans shaded from the
 * kernel's normals (nrm_fx_span, then the shader), in q2.13: random ends,
 * lights, materials and lengths up to NRM_FXR_MAX_SIZE.  Both compute
 * ambient + kd (N.L) y + ks pow((N.H) y) with y newton's or taylor's scale
 * of |N|^2, so their linear colours differ only by their roundings: the
 * kernel's q2.13 normal (2^-14 a component) and the dots' Q15 (a few 2^-15,
 * and |N|^2's second differences, i^2 2^-30 at pixel i).  And the colours
 * are the same with the linear colours and normals asked for (the host's
 * error measures) as without (the firmware). */
#include <math.h>
#include <stdlib.h>
#include "fixed/fixed_internal.h"
#include "fxraster/fxraster_span.h"
#include "testing.h"

#define POW_S 16

static uint16_t pow_table[NRM_FXR_POW_N + 1];

static double uniform(void) { return (double)rand() / RAND_MAX; }

/* A unit vector in Q13 times len, rounded. */
static void random_q13(double len, int32_t out[3])
{
    static uint64_t rng = 7;
    double v[3];
    rand_unit3(&rng, v);
    for (int k = 0; k < 3; k++)
        out[k] = (int32_t)lround(8192 * len * v[k]);
}

static void random_shader(nrm_fxr_shader_ *sh, int spec)
{
    sh->n = 1;
    sh->pow = spec ? pow_table : NULL;
    for (int k = 0; k < 3; k++)
        sh->ambient[k] = ((uint32_t)(uniform() * 4096) << 11) + 1024; /* Q27, its half */
    nrm_fxr_light_term_ *t = &sh->light[0];
    random_q13(1, t->l);
    random_q13(1, t->h);
    for (int k = 0; k < 3; k++) {
        t->kd[k] = (uint32_t)(uniform() * 4096); /* Q12, up to 1 */
        t->ks[k] = spec ? (uint32_t)(uniform() * 4096) : 0;
    }
}

/* Dots' colours (linear, or none where lin is NULL) of a span of M pixels from A to B. */
static uint32_t draw_dots(const nrm_fxr_shader_ *sh, nrm_normalizer m, nrm_fx3 A, nrm_fx3 B, int32_t M,
                          uint16_t *color, uint16_t *lin)
{
    static uint16_t depth[NRM_FXR_MAX_SIZE];
    static int32_t nrm[3 * NRM_FXR_MAX_SIZE];
    for (int32_t i = 0; i < M; i++)
        depth[i] = 0xffff;
    nrm_fxr_zdda_ z = {0, 0};
    nrm_fxr_span_ px = {NULL, NULL, NULL, 3, 0, depth, color, lin, lin ? nrm : NULL, {0, 0, 0, 0, 0, 0, 0}};
    return nrm_fxr_shade_dots_(sh, m, &A, &B, &px, &z, M);
}

static void test_dots_match_kernel(void **state)
{
    (void)state;
    for (int i = 0; i <= NRM_FXR_POW_N; i++) /* x^s, Q16, as nrm/bake.h builds it */
        pow_table[i] = (uint16_t)fmin(65535, lround(65536 * pow((double)i / NRM_FXR_POW_N, POW_S)));
    static const nrm_normalizer norms[4] = {NRM_NEWTON, NRM_NEWTON2, NRM_NEWTON3, NRM_TAYLOR};
    static int32_t X[NRM_FXR_MAX_SIZE], Y[NRM_FXR_MAX_SIZE], Z[NRM_FXR_MAX_SIZE];
    static uint16_t depth[NRM_FXR_MAX_SIZE], color[NRM_FXR_MAX_SIZE], kcolor[NRM_FXR_MAX_SIZE],
        dcolor[NRM_FXR_MAX_SIZE], lin[3 * NRM_FXR_MAX_SIZE], klin[3 * NRM_FXR_MAX_SIZE];
    static int32_t knrm[3 * NRM_FXR_MAX_SIZE];
    srand(7);
    double worst = 0;
    for (int round = 0; round < 4000; round++) {
        nrm_fxr_shader_ sh;
        random_shader(&sh, round % 3 != 0);
        int32_t a[3], b[3], M = round % 5 == 0 ? 1 + rand() % NRM_FXR_MAX_SIZE : 1 + rand() % 40;
        random_q13(0.8 + 0.45 * uniform(), a); /* the pipeline's ends lie within 1.25 */
        random_q13(0.8 + 0.45 * uniform(), b);
        if (round % 7 == 0) /* wide spans, up to near antiparallel */
            for (int k = 0; k < 3; k++)
                b[k] = -b[k] / 2 + a[k] / 3;
        nrm_fx3 A = {a[0], a[1], a[2]}, B = {b[0], b[1], b[2]};
        nrm_normalizer m = norms[round % 4];
        /* the kernel's normals and the shader, with the linear colours out */
        nrm_method mm = {NRM_SPAN_NLERP, m};
        assert_int_equal(nrm_fx_span_checked_(NRM_FORMAT_Q2_13, mm, A, B, (size_t)M, X, Y, Z), NRM_OK);
        for (int32_t i = 0; i < M; i++)
            depth[i] = 0xffff;
        nrm_fxr_zdda_ z = {0, 0};
        nrm_fxr_span_ kp = {X, Y, Z, 3, 0, depth, kcolor, klin, knrm, {0, 0, 0, 0, 0, 0, 0}};
        assert_int_equal(nrm_fxr_shade_span_(&sh, &kp, &z, M), (uint32_t)M);
        assert_int_equal(draw_dots(&sh, m, A, B, M, color, lin), (uint32_t)M);
        assert_int_equal(draw_dots(&sh, m, A, B, M, dcolor, NULL), (uint32_t)M);
        for (int32_t i = 0; i < M; i++) {
            if (color[i] != dcolor[i])
                fail_msg("round %d pixel %d: %04x with the linear colours out, %04x without", round, i, color[i],
                         dcolor[i]);
            /* the bound: |d(N.L y)| <= 2^-11 + i^2 2^-30, kd times it, and ks s (N.H)^(s-1) times it */
            double e = 1.0 / 2048 + (double)i * i / 1073741824.0;
            for (int k = 0; k < 3; k++) {
                double tol = 65536 * e * (sh.light[0].kd[k] + (sh.pow ? POW_S * sh.light[0].ks[k] : 0)) / 4096 + 40;
                double d = fabs((double)lin[3 * i + k] - klin[3 * i + k]);
                worst = fmax(worst, d / tol);
                if (d > tol)
                    fail_msg("round %d (%s, M %d) pixel %d channel %d: dots %u, kernel %u, over %.0f", round,
                             nrm_normalizer_name(m), M, i, k, lin[3 * i + k], klin[3 * i + k], tol);
            }
        }
    }
    print_message("worst difference: %.3f of the bound\n", worst);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dots_match_kernel),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
