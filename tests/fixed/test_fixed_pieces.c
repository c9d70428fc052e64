/* test_fixed_pieces.c - the fixed-point core's 32-bit forms (fixed_internal.h,
 * written for the Cortex-M0, which multiplies 32 x 32 -> 32 and has no
 * divide) give the bits of the plain 64-bit forms they replace: the
 * rounded split product, the channel clamp, the small divide, the divide by a reciprocal, a span's t steps, the first
 * Newton step of the reciprocal square root, the exact unit vector's
 * shifts and small inputs, newton's and taylor's nlerp in both formats, and
 * newton-2's and newton-3's in q2.13.  Each oracle below is the 64-bit code as it was. */
#include <stdlib.h>
#include "fixed/fixed_internal.h"
#include "fixed/fixed_span_internal.h"
#include "nrm/methods.h"
#include "testing.h"

__extension__ typedef __int128 i128;

static uint32_t rand32(uint64_t *r) { return (uint32_t)(nrm_rand01(r) * 4294967296.0); }

static void test_mul_round(void **state)
{
    (void)state;
    uint64_t r = 3;
    for (int k = 0; k < 1 << 20; k++) {
        uint32_t a = rand32(&r) >> 16, m = rand32(&r) >> (k & 1 ? 1 : 5); /* m >> 15 < 2^32 / a */
        assert_int_equal(nrm_fx_mul_round_(a, m, 30), (uint32_t)(((uint64_t)a * m + (1u << 29)) >> 30));
        assert_int_equal(nrm_fx_mul_round_(a, m >> 4, 26), (uint32_t)(((uint64_t)a * (m >> 4) + (1u << 25)) >> 26));
    }
    assert_int_equal(nrm_fx_mul_round_(65535, 1u << 30, 30), 65535);
}

/* A channel's Q16 clamp, every x < 2^17 and random ones up to 2^31 - 1
 * (on ARMv7E-M one USAT, whose frames the target tests hold to the host's). */
static void test_min16(void **state)
{
    (void)state;
    for (int32_t x = 0; x < 1 << 17; x++)
        assert_int_equal(nrm_fx_min16_(x), x > 65535 ? 65535 : x);
    uint64_t r = 5;
    for (int k = 0; k < 1 << 16; k++) {
        int32_t x = (int32_t)(rand32(&r) >> 1);
        assert_int_equal(nrm_fx_min16_(x), x > 65535 ? 65535 : (uint32_t)x);
    }
    assert_int_equal(nrm_fx_min16_(INT32_MAX), 65535);
}

/* Every n < 2^16 for every divisor a span can have. */
static void test_div_small_exhaustive(void **state)
{
    (void)state;
    for (uint32_t den = 1; den < 512; den++)
        for (uint32_t n = 0; n < 1u << 16; n++)
            if (nrm_fx_div_small_(n, den) != n / den)
                fail_msg("nrm_fx_div_small_(%u, %u) = %u", n, den, nrm_fx_div_small_(n, den));
}

static void test_recip30_16_exhaustive(void **state)
{
    (void)state;
    for (uint32_t d = 1u << 15; d < 1u << 16; d++)
        if (nrm_fx_recip30_16_(d) != (1u << 30) / d)
            fail_msg("nrm_fx_recip30_16_(%u) = %u", d, nrm_fx_recip30_16_(d));
}

/* w against the 64-bit divide, 0 when they agree. */
static int recip58_wrong(uint32_t w)
{
    return nrm_fx_recip58_(w) != (uint32_t)(((uint64_t)1 << 58) / w);
}

/* nrm_fx_recip58_ over its domain's edges, around each change of the
 * normalizing shift, at both sides of exact quotients (where the floor
 * steps), and at random. */
static void test_recip58(void **state)
{
    (void)state;
    const uint64_t centre[] = {(uint64_t)1 << 29, (uint64_t)1 << 30, (uint64_t)1 << 31};
    for (uint32_t i = 0; i < 1u << 20; i++) {
        uint32_t w[] = {(1u << 28) + i, 0xffffffffu - i};
        for (int k = 0; k < 2; k++)
            if (recip58_wrong(w[k]))
                fail_msg("nrm_fx_recip58_(%u) = %u", w[k], nrm_fx_recip58_(w[k]));
        for (int k = 0; k < 3; k++) {
            uint32_t c = (uint32_t)(centre[k] - (1u << 19) + i);
            if (recip58_wrong(c))
                fail_msg("nrm_fx_recip58_(%u) = %u", c, nrm_fx_recip58_(c));
        }
    }
    uint64_t r = 58;
    for (int k = 0; k < 1 << 21; k++) {
        uint64_t q = ((uint64_t)1 << 26) + 1 + rand32(&r) % (((uint64_t)1 << 30) - ((uint64_t)1 << 26));
        uint64_t at = ((((uint64_t)1 << 58) + q - 1) / q); /* the least w whose quotient is below q */
        for (uint64_t w = at - 1; w <= at + 1; w++)
            if (w >= 1u << 28 && w <= 0xffffffffu && recip58_wrong((uint32_t)w))
                fail_msg("nrm_fx_recip58_(%u) = %u", (uint32_t)w, nrm_fx_recip58_((uint32_t)w));
        uint32_t w = rand32(&r) >> (3 - (k & 3)) | 1u << (28 + (k & 3)); /* top bit 28 .. 31: each shift */
        if (recip58_wrong(w))
            fail_msg("nrm_fx_recip58_(%u) = %u", w, nrm_fx_recip58_(w));
    }
}

static void test_div_recip(void **state)
{
    (void)state;
    uint64_t r = 17;
    for (int k = 0; k < 1 << 21; k++) {
        uint32_t n = rand32(&r), d = k < 1 << 16 ? (uint32_t)k + 1 : rand32(&r) >> (k % 32);
        if (d == 0)
            d = 1;
        if (k & 1)
            n = n / d * d - (n >= d); /* just below a multiple */
        if (nrm_fx_div_recip_(n, d, 0xffffffffu / d) != n / d)
            fail_msg("nrm_fx_div_recip_(%u, %u)", n, d);
    }
}

static void test_tstep(void **state)
{
    (void)state;
    for (size_t M = 2; M <= 1100; M++) {
        nrm_fx_tstep_ s = nrm_fx_tstep_start_(M);
        uint32_t den = (uint32_t)M - 1;
        assert_int_equal(s.dq, (1u << 30) / den);
        assert_int_equal(s.dr, (1u << 30) % den);
        for (size_t i = 1; i < M; i++)
            nrm_fx_tstep_next_(&s);
        assert_int_equal(s.t, 1u << 30); /* the DDA ends on 1 exactly */
    }
}

/* nrm_fx_rsqrt_q31_ with both Newton steps in full 32 x 32 -> 64 products. */
static uint32_t rsqrt_oracle(uint64_t d)
{
    uint32_t x = (uint32_t)(d >> 30);
    uint32_t y = (uint32_t)nrm_fx_rsqrt_seed_[(x >> 24) - 64] << 15;
    for (int k = 0; k < 2; k++) {
        uint32_t y2 = (uint32_t)(((uint64_t)y * y + (1u << 30)) >> 31);
        uint32_t xy2 = (uint32_t)(((uint64_t)x * y2 + (1u << 30)) >> 31);
        y = (uint32_t)(((uint64_t)y * ((3u << 30) - xy2) + (1u << 30)) >> 31);
    }
    return y;
}

static void test_rsqrt_first_step(void **state)
{
    (void)state;
    uint64_t r = 5;
    for (int k = 0; k < 1 << 20; k++) {
        uint64_t d = ((uint64_t)1 << 60) + ((uint64_t)rand32(&r) << 29 | rand32(&r) >> 3) % ((uint64_t)3 << 60);
        assert_int_equal(nrm_fx_rsqrt_q31_(d), rsqrt_oracle(d));
    }
    for (uint64_t i = 64; i < 256; i++) { /* each seed cell's ends */
        uint64_t d = i << 54;
        assert_int_equal(nrm_fx_rsqrt_q31_(d), rsqrt_oracle(d));
        assert_int_equal(nrm_fx_rsqrt_q31_(d - (i > 64)), rsqrt_oracle(d - (i > 64)));
    }
}

/* nrm_fx_unit_() as the plain 64-bit code: shifts found by loops, products
 * and rounding in 128 bits. */
static nrm_fq3_ unit_oracle(int64_t x, int64_t y, int64_t z, int frac)
{
    int64_t c[3] = {x, y, z};
    uint64_t m = nrm_fx_mag_(x) | nrm_fx_mag_(y) | nrm_fx_mag_(z);
    nrm_fq3_ r = {0, 0, 0};
    if (m == 0)
        return r;
    int pre = 0;
    while ((m >> pre) >= ((uint64_t)1 << 31))
        pre++;
    uint64_t d = 0;
    for (int j = 0; j < 3; j++) {
        c[j] = nrm_fx_round_shift_(c[j], pre);
        d += (uint64_t)(c[j] * c[j]);
    }
    int sh = 0;
    while (d < ((uint64_t)1 << 60)) { d <<= 2; sh++; }
    while (d >= ((uint64_t)1 << 62)) { d >>= 2; sh--; }
    i128 R = nrm_fx_rsqrt_q31_(d), h = (i128)1 << (61 - frac - sh - 1);
    int64_t o[3];
    for (int j = 0; j < 3; j++) {
        i128 p = c[j] * R;
        o[j] = (int64_t)(p >= 0 ? (p + h) >> (61 - frac - sh) : -((-p + h) >> (61 - frac - sh)));
    }
    r.x = o[0]; r.y = o[1]; r.z = o[2];
    return r;
}

/* Every size of input: below 2^15 (V and H, 32-bit), 2^16, 2^28 (q2.13's exact lerp), 2^31 and beyond. */
static void test_unit_forms(void **state)
{
    (void)state;
    uint64_t r = 13;
    const int fracs[] = {13, 16, 30};
    for (int k = 0; k < 1 << 19; k++) {
        int bits = 1 + k % 40, frac = fracs[k % 3];
        int64_t lim = (int64_t)1 << bits, v[3];
        for (int j = 0; j < 3; j++)
            v[j] = (int64_t)(nrm_rand01(&r) * 2.0 * (double)lim) - lim;
        nrm_fq3_ a = nrm_fx_unit_(v[0], v[1], v[2], frac), b = unit_oracle(v[0], v[1], v[2], frac);
        if (a.x != b.x || a.y != b.y || a.z != b.z)
            fail_msg("nrm_fx_unit_(%lld, %lld, %lld, %d)", (long long)v[0], (long long)v[1], (long long)v[2], frac);
        if (bits <= 31 && frac == 13) { /* the 32-bit entry: below 2^15, 2^28 and 2^31 */
            int32_t u[3];
            nrm_fx_unit13_((int32_t)v[0], (int32_t)v[1], (int32_t)v[2], u);
            if (u[0] != b.x || u[1] != b.y || u[2] != b.z)
                fail_msg("nrm_fx_unit13_(%lld, %lld, %lld)", (long long)v[0], (long long)v[1], (long long)v[2]);
        }
    }
}

/* nrm_fx_unit13_near_ (V, L and H in the integer pipeline): every component
 * within 0.7 of a unit of q2.13 of the exact unit vector's, at every size
 * of input (below 2^15, 2^28, and beyond: there exact), and zero for zero. */
static void test_unit13_near(void **state)
{
    (void)state;
    uint64_t r = 29;
    double worst = 0;
    for (int k = 0; k < 1 << 19; k++) {
        int bits = 1 + k % 31;
        int64_t lim = (int64_t)1 << bits;
        int32_t v[3], u[3];
        for (int j = 0; j < 3; j++)
            v[j] = (int32_t)((int64_t)(nrm_rand01(&r) * 2.0 * (double)lim) - lim);
        nrm_fx_unit13_near_(v[0], v[1], v[2], u);
        double n = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
        for (int j = 0; j < 3; j++) {
            double e = fabs(u[j] - (n > 0 ? 8192.0 * v[j] / n : 0));
            worst = e > worst ? e : worst;
            if (e > 0.7)
                fail_msg("nrm_fx_unit13_near_(%d, %d, %d): component %d off by %.3f", v[0], v[1], v[2], j, e);
        }
    }
    int32_t z[3] = {1, 1, 1};
    nrm_fx_unit13_near_(0, 0, 0, z);
    assert_true(z[0] == 0 && z[1] == 0 && z[2] == 0);
    assert_true(worst > 0.5); /* one step: not always the exact rounding */
}

/* fixed_normalize.c's newton and taylor in 64-bit arithmetic; 0 outside (0, 3). */
static int near_unit_oracle(nrm_format f, int taylor, nrm_fx3 v, nrm_fx3 *out)
{
    int F = nrm_format_frac_bits(f);
    int64_t c[3] = {v.x, v.y, v.z};
    uint64_t d = 0;
    for (int j = 0; j < 3; j++)
        d += (uint64_t)(c[j] * c[j]);
    uint64_t three = (uint64_t)3 << (2 * F);
    if (d == 0 || d >= three)
        return 0;
    i128 s;
    if (!taylor) {
        s = nrm_fx_round_shift_((int64_t)(three - d), 1);
    } else {
        int64_t e = nrm_fx_round_shift_((int64_t)d - ((int64_t)1 << (2 * F)), F);
        s = (((int64_t)1 << F) - nrm_fx_round_shift_(e, 1) + nrm_fx_round_shift_(3 * e * e, F + 3)) * ((int64_t)1 << F);
    }
    int32_t o[3];
    for (int j = 0; j < 3; j++) {
        i128 p = c[j] * s, h = (i128)1 << (2 * F - 1);
        int64_t q = (int64_t)(p >= 0 ? (p + h) >> (2 * F) : -((-p + h) >> (2 * F)));
        o[j] = nrm_fx_saturate_(f, q);
    }
    *out = (nrm_fx3){o[0], o[1], o[2]};
    return 1;
}

static void check_near_unit(nrm_format f, int taylor, nrm_fx3 v)
{
    nrm_fx3 a, b;
    int in = near_unit_oracle(f, taylor, v, &b);
    int got = f == NRM_FORMAT_Q2_13 ? nrm_fx_near_unit13_(taylor, v.x, v.y, v.z, &a)
                                    : nrm_fx_near_unit16_(taylor, v.x, v.y, v.z, &a);
    if (f == NRM_FORMAT_Q2_13 || ((nrm_fx_mag32_(v.x) | nrm_fx_mag32_(v.y) | nrm_fx_mag32_(v.z)) >> 18) == 0)
        assert_int_equal(got, in);
    if (got && (a.x != b.x || a.y != b.y || a.z != b.z))
        fail_msg("%s %s (%d, %d, %d): (%d, %d, %d), not (%d, %d, %d)", nrm_format_name(f), taylor ? "taylor" : "newton",
                 v.x, v.y, v.z, a.x, a.y, a.z, b.x, b.y, b.z);
}

static void test_near_unit_forms(void **state)
{
    (void)state;
    uint64_t r = 7;
    for (int taylor = 0; taylor < 2; taylor++) {
        for (int k = 0; k < 1 << 19; k++) {
            int32_t lim = k & 1 ? 32768 : 16384; /* all of q2.13, and near unit */
            nrm_fx3 v = {(int32_t)(rand32(&r) % (2u * lim)) - lim, (int32_t)(rand32(&r) % (2u * lim)) - lim,
                         (int32_t)(rand32(&r) % (2u * lim)) - lim};
            check_near_unit(NRM_FORMAT_Q2_13, taylor, v);
            nrm_fx3 w = {v.x * 8 + (int32_t)(rand32(&r) & 7), v.y * 8 - (int32_t)(rand32(&r) & 7), v.z * 8};
            check_near_unit(NRM_FORMAT_Q16_16, taylor, w); /* q16.16 up to 2^18 */
        }
        check_near_unit(NRM_FORMAT_Q2_13, taylor, (nrm_fx3){-32768, -32768, -32768});
        for (int32_t c = 14100; c < 14190; c++) { /* N.N just below 3 on an axis: taylor's largest output */
            check_near_unit(NRM_FORMAT_Q2_13, taylor, (nrm_fx3){c, 0, 0});
            check_near_unit(NRM_FORMAT_Q2_13, taylor, (nrm_fx3){0, -c, 0});
            check_near_unit(NRM_FORMAT_Q2_13, taylor, (nrm_fx3){c / 2, c / 2, c / 2 + 1});
        }
        check_near_unit(NRM_FORMAT_Q2_13, taylor, (nrm_fx3){0, 0, 0});
        check_near_unit(NRM_FORMAT_Q16_16, taylor, (nrm_fx3){-262143, 0, 1});
    }
}

/* The bit length by its top byte's table, at every power of two and between. */
static void test_bits(void **state)
{
    (void)state;
    uint64_t r = 31;
    assert_int_equal(nrm_fx_bits32_(0), 0);
    for (int b = 1; b <= 32; b++) {
        uint32_t lo = 1u << (b - 1), hi = b == 32 ? 0xffffffffu : (1u << b) - 1;
        assert_int_equal(nrm_fx_bits32_(lo), b);
        assert_int_equal(nrm_fx_bits32_(hi), b);
        for (int k = 0; k < 1000; k++)
            assert_int_equal(nrm_fx_bits32_(lo | (rand32(&r) & (hi >> 1))), b);
    }
    assert_int_equal(nrm_fx_bits64_((uint64_t)1 << 40), 41);
}

/* The split product against the 64-bit one, for every shift. */
static void test_mul_rs(void **state)
{
    (void)state;
    uint64_t r = 19;
    for (int k = 0; k < 1 << 21; k++) {
        uint32_t a = rand32(&r) >> (k % 16), b = rand32(&r) >> (k / 16 % 8);
        int S = 17 + k % 15;
        uint64_t p = ((uint64_t)a * b + (1u << (S - 1))) >> S; /* past 2^32: both keep its low word */
        if (nrm_fx_mul_rs32_(a, b, S) != (uint32_t)p || nrm_fx_mul_rs_(a, b, S) != (uint32_t)p)
            fail_msg("nrm_fx_mul_rs32_(%u, %u, %d)", a, b, S);
    }
}

/* fixed_normalize.c's newton_steps for q2.13 in 64-bit arithmetic; 0 outside (0, 3). */
static int newton_steps_oracle(int k, nrm_fx3 v, nrm_fx3 *out)
{
    uint64_t d = (uint64_t)((int64_t)v.x * v.x + (int64_t)v.y * v.y + (int64_t)v.z * v.z);
    if (!(d > 0 && d < (uint64_t)3 << 26))
        return 0;
    uint32_t d30 = (uint32_t)(d << 4), y = (uint32_t)(((3ull << 30) - d30 + 1) >> 1);
    for (int j = 1; j < k; j++) {
        uint32_t dy = (uint32_t)(((uint64_t)d30 * y + (1u << 29)) >> 30);
        uint32_t dy2 = (uint32_t)(((uint64_t)dy * y + (1u << 29)) >> 30);
        y = (uint32_t)(((uint64_t)y * ((3u << 30) - dy2) + (1u << 30)) >> 31);
    }
    const int32_t c[3] = {v.x, v.y, v.z};
    int32_t o[3];
    for (int j = 0; j < 3; j++)
        o[j] = nrm_fx_saturate_(NRM_FORMAT_Q2_13, nrm_fx_round_shift_((int64_t)c[j] * y, 30));
    *out = (nrm_fx3){o[0], o[1], o[2]};
    return 1;
}

static void check_newton_steps(int k, nrm_fx3 v)
{
    nrm_fx3 a, b;
    int in = newton_steps_oracle(k, v, &b), got = nrm_fx_newton_steps13_(k, v.x, v.y, v.z, &a);
    assert_int_equal(got, in);
    if (got && (a.x != b.x || a.y != b.y || a.z != b.z))
        fail_msg("newton-%d (%d, %d, %d): (%d, %d, %d), not (%d, %d, %d)", k, v.x, v.y, v.z, a.x, a.y, a.z, b.x, b.y,
                 b.z);
    nrm_fx3 n = nrm_fx_normalize_checked_(NRM_FORMAT_Q2_13, k == 2 ? NRM_NEWTON2 : NRM_NEWTON3, v);
    if (got && (n.x != b.x || n.y != b.y || n.z != b.z))
        fail_msg("normalize newton-%d (%d, %d, %d)", k, v.x, v.y, v.z);
}

static void test_newton_steps_forms(void **state)
{
    (void)state;
    uint64_t r = 23;
    for (int k = 2; k <= 3; k++) {
        for (int i = 0; i < 1 << 19; i++) {
            int32_t lim = i % 3 == 0 ? 32768 : i % 3 == 1 ? 16384 : 9000; /* all of q2.13, and near unit */
            nrm_fx3 v = {(int32_t)(rand32(&r) % (2u * lim)) - lim, (int32_t)(rand32(&r) % (2u * lim)) - lim,
                         (int32_t)(rand32(&r) % (2u * lim)) - lim};
            check_newton_steps(k, v);
        }
        for (int32_t c = 1; c < 14200; c++) { /* every length on an axis: N.N from 0 to past 3 */
            check_newton_steps(k, (nrm_fx3){c, 0, 0});
            check_newton_steps(k, (nrm_fx3){0, -c, 0});
            check_newton_steps(k, (nrm_fx3){c / 2, -(c / 2), c / 2 + 1});
        }
        check_newton_steps(k, (nrm_fx3){0, 0, 0});
        check_newton_steps(k, (nrm_fx3){-32768, -32768, -32768});
    }
}

/* A vector of components in [-lim, lim), from r. */
static nrm_fx3 random_fx3(uint64_t *r, int32_t lim)
{
    int32_t x = (int32_t)(rand32(r) % (2u * lim)) - lim, y = (int32_t)(rand32(r) % (2u * lim)) - lim;
    return (nrm_fx3){x, y, (int32_t)(rand32(r) % (2u * lim)) - lim};
}

/* An oracle's normalized value of the lerp l (format f, the method's parameter
 * p): 0 where it declines the pixel (left to the exact normalizer's test). */
typedef int (*lerp_oracle)(nrm_format f, int p, nrm_fx3 l, nrm_fx3 *out);
static int newton_k_oracle(nrm_format f, int k, nrm_fx3 l, nrm_fx3 *out)
{
    (void)f; /* q2.13 */
    return newton_steps_oracle(k, l, out);
}

/* One random span of m in format f, ends within [-1, 1): every pixel the
 * oracle gives is the span's, on the 64-bit lerp at that pixel's t. */
static void check_near_unit_span(uint64_t *r, nrm_format f, nrm_method m, lerp_oracle oracle, int p)
{
    int32_t x[64], y[64], z[64], one = 1 << nrm_format_frac_bits(f);
    nrm_fx3 a = random_fx3(r, one), b = random_fx3(r, one);
    size_t M = 2 + rand32(r) % 63;
    assert_int_equal(nrm_fx_span(f, m, a, b, M, x, y, z), NRM_OK);
    nrm_fx_tstep_ t = nrm_fx_tstep_start_(M);
    const int64_t ea[3] = {a.x, a.y, a.z}, eb[3] = {b.x, b.y, b.z};
    for (size_t i = 0; i < M; i++, nrm_fx_tstep_next_(&t)) {
        int32_t l[3];
        for (int j = 0; j < 3; j++)
            l[j] = (int32_t)(ea[j] + nrm_fx_round_shift_((eb[j] - ea[j]) * (int64_t)t.t, 30));
        nrm_fx3 want;
        if (!oracle(f, p, (nrm_fx3){l[0], l[1], l[2]}, &want))
            continue;
        if (x[i] != want.x || y[i] != want.y || z[i] != want.z)
            fail_msg("%s %s M %zu pixel %zu", nrm_method_name(m), nrm_format_name(f), M, i);
    }
}

/* A span's nlerp against the 64-bit lerp and oracle: newton and taylor in
 * both formats, classical, newton-2 and newton-3 in q2.13. */
static void test_nlerp_spans(void **state)
{
    (void)state;
    uint64_t r = 11;
    int32_t x[64], y[64], z[64];
    for (int fi = 0; fi < 2; fi++)
        for (int taylor = 0; taylor < 2; taylor++)
            for (int k = 0; k < 4000; k++)
                check_near_unit_span(&r, fi ? NRM_FORMAT_Q16_16 : NRM_FORMAT_Q2_13,
                                     (nrm_method){NRM_SPAN_NLERP, taylor ? NRM_TAYLOR : NRM_NEWTON}, near_unit_oracle, taylor);
    for (int n = 0; n < 4000; n++) { /* classical, q2.13: the Q27 lerp in 32 bits and nrm_fx_unit13_ */
        const int32_t lim = n & 1 ? 32768 : 1 << 13;
        nrm_fx3 a = random_fx3(&r, lim), b = random_fx3(&r, lim);
        size_t M = 2 + rand32(&r) % 63;
        assert_int_equal(nrm_fx_span(NRM_FORMAT_Q2_13, (nrm_method){NRM_SPAN_NLERP, NRM_CLASSICAL}, a, b, M, x, y, z),
                         NRM_OK);
        nrm_fx_tstep_ t = nrm_fx_tstep_start_(M);
        const int64_t ea[3] = {a.x, a.y, a.z}, eb[3] = {b.x, b.y, b.z};
        for (size_t i = 0; i < M; i++, nrm_fx_tstep_next_(&t)) {
            int64_t l[3];
            for (int j = 0; j < 3; j++)
                l[j] = ea[j] * (1 << 14) + nrm_fx_round_shift_((eb[j] - ea[j]) * (int64_t)t.t, 16);
            nrm_fq3_ want = unit_oracle(l[0], l[1], l[2], 13);
            if (x[i] != nrm_fx_saturate_(NRM_FORMAT_Q2_13, want.x) || y[i] != nrm_fx_saturate_(NRM_FORMAT_Q2_13, want.y) ||
                z[i] != nrm_fx_saturate_(NRM_FORMAT_Q2_13, want.z))
                fail_msg("classical M %zu pixel %zu", M, i);
        }
    }
    for (int k = 2; k <= 3; k++) /* newton-2 and newton-3, q2.13 */
        for (int n = 0; n < 4000; n++)
            check_near_unit_span(&r, NRM_FORMAT_Q2_13, (nrm_method){NRM_SPAN_NLERP, k == 2 ? NRM_NEWTON2 : NRM_NEWTON3},
                                 newton_k_oracle, k);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mul_round),
        cmocka_unit_test(test_min16),
        cmocka_unit_test(test_div_small_exhaustive),
        cmocka_unit_test(test_recip30_16_exhaustive),
        cmocka_unit_test(test_recip58),
        cmocka_unit_test(test_div_recip),
        cmocka_unit_test(test_tstep),
        cmocka_unit_test(test_rsqrt_first_step),
        cmocka_unit_test(test_unit_forms),
        cmocka_unit_test(test_unit13_near),
        cmocka_unit_test(test_near_unit_forms),
        cmocka_unit_test(test_bits),
        cmocka_unit_test(test_mul_rs),
        cmocka_unit_test(test_newton_steps_forms),
        cmocka_unit_test(test_nlerp_spans),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
