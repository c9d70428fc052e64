/* fixed_core.c - integer square root, rounding, exact normalization and
 * CORDIC for the fixed-point core.  No floating point. */
#include "fixed/fixed_internal.h"
#include "fixed/fixed_tables.h"

const uint8_t nrm_fx_bits8_[256] = { /* the bit length of each byte */
    0, 1, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5,
    6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8,
    8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8,
    8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8,
    8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8,
};

uint32_t nrm_fx_isqrt64_(uint64_t n)
{
    uint64_t res = 0, bit = (uint64_t)1 << 62;
    while (bit > n)
        bit >>= 2;
    while (bit) { /* branch-free: the digit is data-dependent and unpredictable */
        uint64_t take = (uint64_t)0 - (uint64_t)(n >= res + bit);
        n -= (res + bit) & take;
        res = (res >> 1) + (bit & take);
        bit >>= 2;
    }
    return (uint32_t)res;
}

/* The reciprocal square root of x = d >> 30, Q30 in [1, 4), to one Newton
 * step: y (3 - x y^2) / 2 (seed eq. (4), corrected) from the table's seed
 * y = s 2^15 (Q31, within 2^-8), so within 1.5 2^-16 + 2^-24 of it,
 * relatively (the error squares, times 3/2).  The step's products with
 * y = s 2^15 are the same bits in 32-bit pieces: y^2 rounded is
 * (s^2 + 1) / 2, and y w rounded is s w / 2^16. */
NRM_FX_INLINE_ uint32_t rsqrt1_of_q30(uint32_t x)
{
    uint32_t s = nrm_fx_rsqrt_seed_[(x >> 24) - 64];
    uint32_t y2 = (s * s + 1) >> 1;                           /* Q31 */
    uint32_t w = (3u << 30) - nrm_fx_mul_rs_(x, y2, 31);       /* 3 - x y^2, Q30 */
    return s * (w >> 16) + ((s * (w & 0xffffu) + (1u << 15)) >> 16); /* Q31 */
}

/* The same, to two Newton steps: all of d that nrm_fx_rsqrt_q31_() reads.
 * Each rounded product is below 2^32 (x y^2 and y (3 - x y^2) near 1 in
 * Q30 and Q31, y^2 <= 2^62): nrm_fx_mul_rs_'s 32-bit pieces on the M0. */
static uint32_t rsqrt_of_q30(uint32_t x)
{
    uint32_t y = rsqrt1_of_q30(x), y2 = nrm_fx_mul_rs_(y, y, 31);
    uint32_t xy2 = nrm_fx_mul_rs_(x, y2, 31); /* Q30, near 1 */
    return nrm_fx_mul_rs_(y, (3u << 30) - xy2, 31);
}

uint32_t nrm_fx_rsqrt_q31_(uint64_t d) { return rsqrt_of_q30((uint32_t)(d >> 30)); }

/* nrm_fx_unit_() for components below 2^15 (H, a sum of two Q13 unit
 * vectors; V, mostly) and an output shift in [16, 47]: the same bits in 32-bit
 * arithmetic.  N.N < 3 2^30; c R rounded by 2^shift is, with R = 2^16 Rh + Rl,
 * floor((c Rh + 2^(shift-17) + floor(c Rl / 2^16)) / 2^(shift-16)) (shift >= 17). */
static int unit_small(uint32_t ax, uint32_t ay, uint32_t az, int frac, uint32_t out[3])
{
    uint32_t d = ax * ax + ay * ay + az * az;
    int sh = (62 - nrm_fx_bits32_(d)) >> 1, shift = 61 - frac - sh; /* sh >= 15 */
    if (shift < 16 || shift > 47)
        return 0;
    uint32_t R = rsqrt_of_q30(d << (2 * sh - 30)), Rh = R >> 16, Rl = R & 0xffffu;
    const uint32_t c[3] = {ax, ay, az};
    for (int k = 0; k < 3; k++)
        out[k] = shift == 16 ? c[k] * Rh + ((c[k] * Rl + (1u << 15)) >> 16)
                             : (c[k] * Rh + (1u << (shift - 17)) + ((c[k] * Rl) >> 16)) >> (shift - 16);
    return 1;
}

/* floor(c R / 2^32) for c < 2^28 and R = 2^16 Rh + Rl < 2^31 + 2^16 (the
 * rsqrt's is at most 2^31): with c = 2^16 ch + cl, ch Rl < 2^28 and
 * cl Rh < 2^31 + 2^16, so ch Rl + cl Rh + (cl Rl >> 16) < 2^32 and the
 * middle sum needs no carry (nrm_fx_umulhi32_'s, for any a b). */
NRM_FX_INLINE_ uint32_t hi28(uint32_t c, uint32_t Rh, uint32_t Rl)
{
    uint32_t ch = c >> 16, cl = c & 0xffffu;
    return ch * Rh + ((ch * Rl + cl * Rh + ((cl * Rl) >> 16)) >> 16);
}

/* nrm_fx_unit_() for 2^15 <= max |c| < 2^28 and frac 13 (q2.13's exact
 * lerp in Q27, and V far from the eye): the same bits in 32-bit arithmetic.
 * With c = 2^14 h + l, N.N = 2^28 A + 2^15 B + C, each sum of three below
 * 2^30, into two words; then nrm_fx_unit_'s shifts (sh in [2, 15], so the
 * rounding by 2^(48 - sh) reads the product's high word alone). */
NRM_FX_INLINE_ int unit28(uint32_t ax, uint32_t ay, uint32_t az, uint32_t out[3], int near)
{
    uint32_t hx = ax >> 14, hy = ay >> 14, hz = az >> 14, lx = ax & 0x3fffu, ly = ay & 0x3fffu, lz = az & 0x3fffu;
    uint32_t A = hx * hx + hy * hy + hz * hz, B = hx * lx + hy * ly + hz * lz, C = lx * lx + ly * ly + lz * lz;
    uint32_t t = B << 15, lo = (A << 28) + t, hi = (A >> 4) + (B >> 17) + (lo < t);
    lo += C;
    hi += lo < C;
    int bd = hi ? 32 + nrm_fx_bits32_(hi) : nrm_fx_bits32_(lo), sh = (62 - bd) >> 1, rs = 30 - 2 * sh;
    uint32_t xq = rs ? lo >> rs | hi << (32 - rs) : lo; /* d < 2^32 where rs = 0 */
    uint32_t R = near ? rsqrt1_of_q30(xq) : rsqrt_of_q30(xq);
    int k = 16 - sh;                                                   /* the shift 48 - sh, less 32 */
    uint32_t Rh = R >> 16, Rl = R & 0xffffu, h = 1u << (k - 1);
    out[0] = (hi28(ax, Rh, Rl) + h) >> k;
    out[1] = (hi28(ay, Rh, Rl) + h) >> k;
    out[2] = (hi28(az, Rh, Rl) + h) >> k;
    return 1;
}

/* unit_small() at frac 13, where the shift 48 - sh is in [18, 33]: unrolled. */
NRM_FX_INLINE_ void unit_small13(uint32_t ax, uint32_t ay, uint32_t az, uint32_t out[3], int near)
{
    uint32_t d = ax * ax + ay * ay + az * az;
    int sh = (62 - nrm_fx_bits32_(d)) >> 1, k = 32 - sh; /* the shift less 16 */
    uint32_t xq = d << (2 * sh - 30), R = near ? rsqrt1_of_q30(xq) : rsqrt_of_q30(xq);
    uint32_t Rh = R >> 16, Rl = R & 0xffffu, h = 1u << (k - 1);
    out[0] = (ax * Rh + h + ((ax * Rl) >> 16)) >> k;
    out[1] = (ay * Rh + h + ((ay * Rl) >> 16)) >> k;
    out[2] = (az * Rh + h + ((az * Rl) >> 16)) >> k;
}

/* nrm_fx_unit13_() (near = 0) and nrm_fx_unit13_near_() (near = 1). */
NRM_FX_INLINE_ void unit13(int32_t x, int32_t y, int32_t z, int32_t out[3], int near)
{
    uint32_t ax = nrm_fx_mag32_(x), ay = nrm_fx_mag32_(y), az = nrm_fx_mag32_(z), q[3], m = ax | ay | az;
    if (m && !(m >> 15)) {
        unit_small13(ax, ay, az, q, near);
    } else if (m >> 15 && !(m >> 28)) {
        unit28(ax, ay, az, q, near);
    } else {
        nrm_fq3_ u = nrm_fx_unit_(x, y, z, 13);
        out[0] = (int32_t)u.x; out[1] = (int32_t)u.y; out[2] = (int32_t)u.z;
        return;
    }
    out[0] = x < 0 ? -(int32_t)q[0] : (int32_t)q[0];
    out[1] = y < 0 ? -(int32_t)q[1] : (int32_t)q[1];
    out[2] = z < 0 ? -(int32_t)q[2] : (int32_t)q[2];
}

void nrm_fx_unit13_(int32_t x, int32_t y, int32_t z, int32_t out[3]) { unit13(x, y, z, out, 0); }
void nrm_fx_unit13_near_(int32_t x, int32_t y, int32_t z, int32_t out[3]) { unit13(x, y, z, out, 1); }

nrm_fq3_ nrm_fx_unit_(int64_t x, int64_t y, int64_t z, int frac)
{
    nrm_fq3_ r = {0, 0, 0};
    /* bring every component below 2^31 so that N.N fits uint64 */
    uint64_t m = nrm_fx_mag_(x) | nrm_fx_mag_(y) | nrm_fx_mag_(z);
    if (m == 0)
        return r;
    int pre = nrm_fx_bits64_(m) - 31; /* the least pre with m >> pre < 2^31 */
    if (pre > 0) {
        x = nrm_fx_round_shift_(x, pre);
        y = nrm_fx_round_shift_(y, pre);
        z = nrm_fx_round_shift_(z, pre);
    }
    uint64_t d;
    uint32_t ax = nrm_fx_mag32_(x), ay = nrm_fx_mag32_(y), az = nrm_fx_mag32_(z); /* now <= 2^31 */
    uint32_t q[3];
    if ((m < (1u << 15) && unit_small(ax, ay, az, frac, q)) ||
        (frac == 13 && m >> 15 && m < (1u << 28) && unit28(ax, ay, az, q, 0))) {
        r.x = x < 0 ? -(int64_t)q[0] : (int64_t)q[0];
        r.y = y < 0 ? -(int64_t)q[1] : (int64_t)q[1];
        r.z = z < 0 ? -(int64_t)q[2] : (int64_t)q[2];
        return r;
    }
    int small = m < (1u << 16); /* V and H: 32-bit squares, and 16 x 32-bit products below */
    if (small)
        d = (uint64_t)(ax * ax) + ay * ay + (uint64_t)(az * az);
    else
        d = nrm_fx_usq_(ax) + nrm_fx_usq_(ay) + nrm_fx_usq_(az);
    /* d * 4^sh in [2^60, 2^62): l = sqrt(d) 2^sh in [2^30, 2^31); the bit
     * length after the shift is 61 or 62 */
    int bd = nrm_fx_bits64_(d), sh = bd > 62 ? -1 : (62 - bd) >> 1;
    /* the rsqrt reads x = (d 4^sh) >> 30, the top of it: a 32-bit word's shifts, not libgcc's 64-bit ones */
    int rs = 30 - 2 * sh; /* x = d >> rs (rs >= 0) or d << -rs */
    uint32_t lo = (uint32_t)d, hi = (uint32_t)(d >> 32);
    uint32_t xq = rs <= 0 ? lo << -rs : rs >= 32 ? hi >> (rs - 32) : lo >> rs | hi << (32 - rs);
    uint32_t R = rsqrt_of_q30(xq); /* 2^61 / sqrt(d 4^sh), in (2^30, 2^31] */
    /* c / |N| = c R 2^sh / 2^61; |c| R < 2^62 */
    int shift = 61 - frac - sh;
    uint64_t px = small ? nrm_fx_umul16_(ax, R) : nrm_fx_umul32_(ax, R);
    uint64_t py = small ? nrm_fx_umul16_(ay, R) : nrm_fx_umul32_(ay, R);
    uint64_t pz = small ? nrm_fx_umul16_(az, R) : nrm_fx_umul32_(az, R);
    if (shift >= 33 && shift <= 63) {
        /* round(p / 2^shift) from the high word alone: the half is there, and the low word cannot carry */
        uint32_t h = 1u << (shift - 33);
        int k = shift - 32;
        uint32_t qx = ((uint32_t)(px >> 32) + h) >> k, qy = ((uint32_t)(py >> 32) + h) >> k;
        uint32_t qz = ((uint32_t)(pz >> 32) + h) >> k;
        r.x = x < 0 ? -(int64_t)qx : (int64_t)qx;
        r.y = y < 0 ? -(int64_t)qy : (int64_t)qy;
        r.z = z < 0 ? -(int64_t)qz : (int64_t)qz;
        return r;
    }
    r.x = nrm_fx_round_shift_(x < 0 ? -(int64_t)px : (int64_t)px, shift);
    r.y = nrm_fx_round_shift_(y < 0 ? -(int64_t)py : (int64_t)py, shift);
    r.z = nrm_fx_round_shift_(z < 0 ? -(int64_t)pz : (int64_t)pz, shift);
    return r;
}

nrm_fq3_ nrm_fx_perpendicular_(nrm_fq3_ n)
{
    uint64_t ax = nrm_fx_mag_(n.x), ay = nrm_fx_mag_(n.y), az = nrm_fx_mag_(n.z);
    /* n x e for the axis e of the smallest component */
    if (ax <= ay && ax <= az) return nrm_fx_unit_(0, n.z, -n.y, 30);
    if (ay <= az) return nrm_fx_unit_(-n.z, 0, n.x, 30);
    return nrm_fx_unit_(n.y, -n.x, 0, 30);
}

int64_t nrm_fx_dot30_(nrm_fq3_ a, nrm_fq3_ b)
{
    return nrm_fx_round_shift_(a.x * b.x + a.y * b.y + a.z * b.z, 30);
}

void nrm_fx_sincos_(int32_t angle, int64_t *c, int64_t *s)
{
    int flip = 0;
    if (angle > NRM_FX_HALF_PI_Q29) { angle = NRM_FX_PI_Q29 - angle; flip = 1; }
    else if (angle < -NRM_FX_HALF_PI_Q29) { angle = -NRM_FX_PI_Q29 - angle; flip = 1; }
    int64_t x = NRM_FX_CORDIC_K_Q30, y = 0, zz = angle;
    for (int i = 0; i < NRM_FX_CORDIC_N; i++) {
        /* rotate by -sign(zz) atan(2^-i), branch-free: sg = -1 when zz < 0 */
        int64_t sg = -(int64_t)(zz < 0), dx = y >> i, dy = x >> i, da = nrm_fx_atan_q29_[i];
        x -= (dx ^ sg) - sg;
        y += (dy ^ sg) - sg;
        zz -= (da ^ sg) - sg;
    }
    *c = flip ? -x : x;
    *s = y;
}

int32_t nrm_fx_atan2_(int64_t y, int64_t x)
{
    if (x == 0 && y == 0)
        return 0;
    int64_t zz = 0;
    for (int i = 0; i < NRM_FX_CORDIC_N; i++) {
        int64_t sg = -(int64_t)(y <= 0), dx = y >> i, dy = x >> i, da = nrm_fx_atan_q29_[i];
        x += (dx ^ sg) - sg;
        y -= (dy ^ sg) - sg;
        zz += (da ^ sg) - sg;
    }
    return (int32_t)zz;
}
