/* test_highlight_bound.c - the bound by which the integer pipeline skips
 * the specular term of a triangle or span (lib/fxraster/highlight_bound.c):
 * random triangles, eyes, lights, normals and shininesses; wherever the
 * bound says dark, every sampled point of the triangle (its world point and
 * its normal drawn independently, each a convex combination of the
 * vertices') has, in double, its normal's length (newton's at most 1 +
 * 2^-10; taylor's y |n| along the span's lerp) times N.H plus 2^-9 below
 * the pow table's first nonzero step: half the bound's 2^-8 left for the
 * pixel's roundings.  And the bound says dark often enough
 * that the test measures something; and the pow table's step itself. */
#include <math.h>
#include <stdlib.h>
#include "fxraster/highlight_bound.h"
#include "fxraster/fxraster_shade.h"
#include "testing.h"

static uint64_t rng = 0x9e3779b97f4a7c15u;
static double uniform(void) { return nrm_rand01(&rng); }

static void unit_random(double v[3]) { rand_unit3(&rng, v); }

static void normalize3(double v[3])
{
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; k++)
        v[k] /= n;
}

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* Random convex weights, sometimes on an edge or a vertex. */
static void weights(double b[3])
{
    double s = 0;
    for (int i = 0; i < 3; i++) {
        b[i] = uniform() < 0.2 ? 0 : uniform();
        s += b[i];
    }
    if (s == 0) {
        b[0] = 1;
        return;
    }
    for (int i = 0; i < 3; i++)
        b[i] /= s;
}

typedef struct case_ {
    nrm_fxr_vertex v[3];
    int16_t eye[3];
    int32_t l[3];
    uint32_t pow_zero;
    int lengths;
} case_;

/* H at the world point of weights b (Q12 positions), in double. */
static void half_at(const case_ *c, const double b[3], double h[3])
{
    double v[3], l[3];
    for (int k = 0; k < 3; k++) {
        double p = 0;
        for (int i = 0; i < 3; i++)
            p += b[i] * c->v[i].p[k];
        v[k] = (c->eye[k] - p) / 4096;
        l[k] = c->l[k] / 8192.0;
    }
    normalize3(v);
    for (int k = 0; k < 3; k++)
        h[k] = l[k] + v[k];
    normalize3(h);
}

/* Fails where n's pixel could take a specular term: its normal's length
 * (the method's scale times |n|: 1 + 2^-10 at most for lengths 1, taylor's
 * y |n| for 2) times N.H, plus 2^-9, at or over pow_zero. */
static void check_dark(const case_ *c, const double n[3], const double h[3], int round, const char *what)
{
    double nn[3] = {n[0], n[1], n[2]}, s = dot3(n, n), e = s - 1;
    normalize3(nn);
    double f = c->lengths == 2 ? (1 - e / 2 + 3 * e * e / 8) * sqrt(s) : 1 + 1.0 / 1024, v = f * dot3(nn, h) + 1.0 / 512;
    if (!(v < c->pow_zero / 65536.0))
        fail_msg("round %d, %s: %.6f N.H + 2^-9 = %.6f reaches %.6f", round, what, f, v, c->pow_zero / 65536.0);
}

static void random_case(case_ *c, uint16_t *T)
{
    static const double shininess[6] = {4, 16, 32, 64, 128, 400};
    double s = shininess[rand() % 6];
    for (int x = 0; x <= NRM_FXR_POW_N; x++) /* as nrm/bake.h builds it */
        T[x] = (uint16_t)fmin(65535, nearbyint(65536 * pow((double)x / NRM_FXR_POW_N, s)));
    c->pow_zero = nrm_fxr_pow_zero_(T);
    c->lengths = 1 + rand() % 2;
    double centre[3], size = 0.02 + uniform() * (uniform() < 0.5 ? 0.3 : 1.5), base[3], eye[3], l[3];
    for (int k = 0; k < 3; k++) {
        centre[k] = 3 * uniform() - 1.5;
        eye[k] = 6 * uniform() - 3;
    }
    unit_random(base);
    unit_random(l);
    double spread = uniform() < 0.5 ? 0.05 : 0.6;
    for (int i = 0; i < 3; i++) {
        double o[3], n[3];
        unit_random(o);
        unit_random(n);
        for (int k = 0; k < 3; k++) {
            c->v[i].p[k] = (int16_t)lround(4096 * (centre[k] + size * o[k]));
            n[k] = base[k] + spread * n[k];
        }
        normalize3(n);
        for (int k = 0; k < 3; k++)
            c->v[i].n[k] = (int16_t)lround(16384 * n[k]);
    }
    for (int k = 0; k < 3; k++) {
        c->eye[k] = (int16_t)lround(4096 * eye[k]);
        c->l[k] = (int32_t)lround(8192 * l[k]);
    }
}

/* A span end as the pipeline makes it: a convex combination of the
 * normals, of length 0.75 to 1.25, in format f. */
static nrm_fx3 random_end(const case_ *c, nrm_format f, double out[3])
{
    double b[3];
    weights(b);
    for (int k = 0; k < 3; k++)
        out[k] = b[0] * c->v[0].n[k] + b[1] * c->v[1].n[k] + b[2] * c->v[2].n[k];
    normalize3(out);
    double len = 0.75 + 0.5 * uniform(), one = f == NRM_FORMAT_Q2_13 ? 8192 : 65536;
    int32_t q[3];
    for (int k = 0; k < 3; k++) {
        q[k] = (int32_t)lround(one * len * out[k]);
        out[k] = q[k] / one;
    }
    return (nrm_fx3){q[0], q[1], q[2]};
}

static void test_dark_is_dark(void **state)
{
    (void)state;
    static uint16_t T[NRM_FXR_POW_N + 1];
    srand(11);
    int tris = 0, dark_tris = 0, spans = 0, dark_spans = 0;
    for (int round = 0; round < 60000; round++) {
        case_ c;
        random_case(&c, T);
        const nrm_fxr_vertex *v[3] = {&c.v[0], &c.v[1], &c.v[2]};
        nrm_fxr_hbound_ hl;
        int dark = nrm_fxr_tri_highlight_(c.eye, v, c.l, c.pow_zero, c.lengths, &hl);
        tris++;
        dark_tris += dark;
        for (int j = 0; dark && j < 64; j++) {
            double b[3], w[3], n[3], h[3];
            weights(b);
            weights(w);
            for (int k = 0; k < 3; k++)
                n[k] = w[0] * c.v[0].n[k] + w[1] * c.v[1].n[k] + w[2] * c.v[2].n[k];
            half_at(&c, b, h);
            if (c.lengths == 2) { /* taylor's: its spans' ends within 1.25, so n up to that long */
                double len = 0.75 + 0.5 * uniform(), nn = sqrt(dot3(n, n));
                for (int k = 0; k < 3; k++)
                    n[k] *= len / nn;
            }
            check_dark(&c, n, h, round, "a dark triangle");
        }
        if (dark || hl.x <= 0)
            continue;
        for (int j = 0; j < 8; j++) {
            nrm_format f = j % 2 && c.lengths == 1 ? NRM_FORMAT_Q16_16 : NRM_FORMAT_Q2_13; /* taylor's: q2.13 */
            double a[3], bb[3];
            nrm_fx3 A = random_end(&c, f, a), B = random_end(&c, f, bb);
            int ds = nrm_fxr_span_dark_(&hl, f, A, B);
            spans++;
            dark_spans += ds;
            if (ds && c.lengths == 2 && fmax(dot3(a, a), dot3(bb, bb)) > 1.21 + 1e-9) /* taylor's premise */
                fail_msg("round %d: a dark taylor span with an end over 1.1 long", round);
            for (int i = 0; ds && i <= 32; i++) {
                double t = i / 32.0, n[3], wp[3], h[3];
                for (int k = 0; k < 3; k++)
                    n[k] = a[k] + t * (bb[k] - a[k]);
                weights(wp);
                half_at(&c, wp, h);
                check_dark(&c, n, h, round, "a dark span");
            }
        }
    }
    print_message("dark: %d of %d triangles, %d of %d spans of the others\n", dark_tris, tris, dark_spans, spans);
    assert_true(dark_tris > tris / 10);
    assert_true(dark_spans > spans / 10);
}

/* Taylor's scale y = 1 - e/2 + 3e^2/8 (e = s - 1) keeps y sqrt(s) within
 * 1 + 2^-8 for s up to 1.21 (ends within 1.1), the bound's premise; not
 * for s = 1.5625 (1.25). */
static void test_taylor_lengths(void **state)
{
    (void)state;
    double worst = 0;
    for (int i = 0; i <= 12100; i++) {
        double s = i / 10000.0, e = s - 1;
        worst = fmax(worst, (1 - e / 2 + 3 * e * e / 8) * sqrt(s));
    }
    assert_le(worst, 1 + 1.0 / 256, "taylor's y |n| for |n| <= 1.1");
    double e = 0.5625;
    assert_true((1 - e / 2 + 3 * e * e / 8) * 1.25 > 1 + 1.0 / 256);
}

/* Below pow_zero every lookup's power (>> 1, Q15) is 0, and 64 past it
 * (the next entry) it is not: pow_zero is the largest such N.H to the
 * table's step, for every shininess (each table ends at 65535). */
static void test_pow_zero(void **state)
{
    (void)state;
    static uint16_t T[NRM_FXR_POW_N + 1];
    for (double s = 0; s <= 2000; s = s < 1 ? s + 0.25 : s * 1.37) {
        for (int x = 0; x <= NRM_FXR_POW_N; x++)
            T[x] = (uint16_t)fmin(65535, nearbyint(65536 * pow((double)x / NRM_FXR_POW_N, s)));
        if (s == 0)
            T[0] = 65535;
        uint32_t z = nrm_fxr_pow_zero_(T);
        for (uint32_t nh = 0; nh < z && nh < 65536; nh++)
            if (nrm_fxr_pow_lookup_(T, nh) >> 1)
                fail_msg("shininess %g: the power at N.H = %u, below %u, is %u", s, nh, z, nrm_fxr_pow_lookup_(T, nh) >> 1);
        assert_true(z < 65536);
        if (!(nrm_fxr_pow_lookup_(T, z + 64) >> 1)) /* the first entry over 1 */
            fail_msg("shininess %g: the power at N.H = %u, past %u, is 0", s, z + 64, z);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dark_is_dark),
        cmocka_unit_test(test_taylor_lengths),
        cmocka_unit_test(test_pow_zero),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
