/* error_model_fixed.c - nrm_fx_error_bound(): see nrm/fixed_error_model.h. */
#include <math.h>
#include <threads.h>
#include "fixed/fixed_span_internal.h"
#include "fixed/fixed_tables.h"
#include "error/fixed_bounds.h"
#include "nrm/fixed_error_model.h"

static double level_error(nrm_format f, nrm_span_kind kind)
{
    static const long long c13[3][3] = {NRM_FX13_CHEB1, NRM_FX13_CHEB2, NRM_FX13_PAPER2};
    static const long long c16[3][3] = {NRM_FX16_CHEB1, NRM_FX16_CHEB2, NRM_FX16_PAPER2};
    int F = nrm_format_frac_bits(f);
    if (kind == NRM_SPAN_DICHOTOMY || F == 0)
        return 0.0;
    int p = kind == NRM_SPAN_DICHOTOMY_CHEB1 ? 0 : kind == NRM_SPAN_DICHOTOMY_CHEB2 ? 1 : 2;
    const long long *c = F == 13 ? c13[p] : c16[p];
    double one = ldexp(1.0, F), worst = 0.0;
    long long zmin = F == 13 ? NRM_FX13_ZMIN : NRM_FX16_ZMIN;
    for (long long z = zmin; z <= 2LL << F; z++) {
        double zf = z / one, r = (c[0] + (c[1] + c[2] * zf) * zf) / one;
        worst = fmax(worst, fabs(r * sqrt(2.0 + zf) - 1.0));
    }
    return worst;
}

/* Exhaustive over the format's z values, so computed once: [q2.13, q16.16][cheb1, cheb2, paper]. */
static double level_errors[2][3];
static once_flag level_errors_once = ONCE_FLAG_INIT;

static void compute_level_errors(void)
{
    for (int f = 0; f < 2; f++)
        for (int k = 0; k < 3; k++)
            level_errors[f][k] = level_error(f ? NRM_FORMAT_Q16_16 : NRM_FORMAT_Q2_13, (nrm_span_kind)(NRM_SPAN_DICHOTOMY_CHEB1 + k));
}

double nrm_fx_dichotomy_level_error(nrm_format f, nrm_span_kind kind)
{
    if (kind < NRM_SPAN_DICHOTOMY_CHEB1 || kind > NRM_SPAN_DICHOTOMY_PAPER || nrm_format_frac_bits(f) == 0)
        return 0.0;
    call_once(&level_errors_once, compute_level_errors);
    return level_errors[f == NRM_FORMAT_Q16_16][kind - NRM_SPAN_DICHOTOMY_CHEB1];
}

/* The plane of a slerp-type method beyond psi = pi/2, in LSB (fixed_span.c's
 * arc_setup(), as error_model.c's float plane_conditioning()): the Q30 unit
 * endpoints are within 0.87 2^-30 of exact (nrm_fx_unit_: 0.5 + 2^-16 a
 * component), s = a + b is exact in Q30, and p = s - a (a.s) rounds by
 * 1.4 2^-30 more, so k is within (pi/2)(3.2 2^-30 + 3.5 2^-30 |s|)/sin psi
 * + 2^-30 of the exact plane's (|s|/sin psi <= sqrt 2 beyond pi/2), and the
 * midpoint s/|s| within (pi/2) 1.74 2^-30 / |s|: a component off by at most
 * 5.6 2^-30 (1/sin psi - 1) more than at pi/2 (where it is in the 0.51).
 * Where p is below 16 2^-30 (sin psi <= 40 2^-30) the plane is the fixed
 * perpendicular, any plane: a component off by up to 2. */
static double plane_lsb(nrm_format f, double psi)
{
    double one = ldexp(1.0, nrm_format_frac_bits(f)), s = sin(psi);
    if (psi <= 0.5 * M_PI)
        return 0.0;
    if (!(s > 40 * 0x1p-30))
        return 2.0 * one;
    return fmin(2.0 * one, 5.6 * 0x1p-30 * (1.0 / s - 1.0) * one);
}

/* nlerp with the exact normalizer, unit endpoints: the lerp (fixed_span.c)
 * is a + t'(b - a) with t' = t_i in Q30 (|t' - t| <= 2^-31), each component
 * rounded to 2^-(F+14), then normalized within 0.5001 LSB.  nlerp turns
 * at the rate sin psi/|L|^2 and a rounding of |E| turns it by |E|/|L|, |L|
 * least at the pixel nearest t = 1/2 (as error_model.c's nlerp_direction()):
 * 2^F (2^-31 sin psi/Lmin^2 + sqrt 3 2^-(F+15)/Lmin) LSB more, at most the 2
 * between two unit vectors. */
static double lerp_lsb(nrm_format f, double psi, size_t M)
{
    double one = ldexp(1.0, nrm_format_frac_bits(f)), c = cos(0.5 * psi), s = sin(0.5 * psi), l2 = c * c;
    if (M >= 2 && M % 2 == 0)
        l2 += s * s / ((double)(M - 1) * (double)(M - 1));
    if (!(l2 > 0.0))
        return 2.0 * one;
    return fmin(2.0 * one, 1.01 * (0x1p-31 * sin(psi) / l2 * one + sqrt(3.0) * 0x1p-15 / sqrt(l2)));
}

double nrm_fx_bound_rounded_(nrm_format f, nrm_method m, double psi, size_t M)
{
    return 0.51 + (m.span == NRM_SPAN_NLERP ? lerp_lsb(f, psi, M) : plane_lsb(f, psi));
}

/* newton in k steps and taylor: 2 LSB (the lerp, e for taylor, and the
 * formula each round) plus the length error of the formula at the span's
 * midpoint, where |1 - d| is largest: d = u^2, u = cos(psi/2) for unit
 * endpoints, and for endpoints rounded to the format (each within
 * NRM_FX_UNIT_SLACK of unit length) down to cos(psi/2) - that slack.  Each
 * formula's length grows with u on [0, 1], so the shortest u is its worst;
 * near psi = pi the slack is amplified 1.5^k times by newton's k steps. */
static double near_unit_bound(nrm_format f, double len)
{
    return 2.0 + fabs(len - 1.0) * ldexp(1.0, nrm_format_frac_bits(f));
}
static double shortest_midpoint(nrm_format f, double psi)
{
    double u = cos(psi / 2) - NRM_FX_UNIT_SLACK * ldexp(1.0, -nrm_format_frac_bits(f));
    return u > 0 ? u : 0;
}
static double newton_length(nrm_format f, int k, double psi)
{
    double u = shortest_midpoint(f, psi); /* y0 sqrt(d) with y0 = 1 */
    for (int j = 0; j < k; j++)
        u = u * (3 - u * u) / 2;
    return u;
}
#define NEWTON_BOUND_(k)                                                                                               \
    double nrm_fx_bound_newton##k##_(nrm_format f, nrm_method m, double psi, size_t M)                                \
    {                                                                                                                  \
        (void)m; (void)M;                                                                                              \
        return near_unit_bound(f, newton_length(f, k, psi));                                                           \
    }
NEWTON_BOUND_(1)
NEWTON_BOUND_(2)
NEWTON_BOUND_(3)

double nrm_fx_bound_taylor_(nrm_format f, nrm_method m, double psi, size_t M)
{
    (void)m; (void)M;
    double u = shortest_midpoint(f, psi), e = u * u - 1;
    return near_unit_bound(f, u * (1 - e / 2 + 3 * e * e / 8));
}

double nrm_fx_bound_re_anchored_(nrm_format f, nrm_method m, double psi, size_t M)
{
    (void)m; (void)M;
    return 1.0 + plane_lsb(f, psi);
}

double nrm_fx_bound_forward_differences_(nrm_format f, nrm_method m, double psi, size_t M)
{
    (void)m;
    return 0.51 + (double)M * (double)M / 4294967296.0 + plane_lsb(f, psi);
}

double nrm_fx_bound_recurrence_(nrm_format f, nrm_method m, double psi, size_t M)
{
    (void)m; /* until it saturates at the format's edge; (13) carries a plane's error unamplified */
    return fmin(0.5 + (double)M * (double)M / 2, ldexp(1.0, nrm_format_frac_bits(f)) + nrm_format_raw_max(f)) +
           plane_lsb(f, psi);
}

/* Each bisection out = round((N_lo + N_hi) r_L) against the model's
 * (M_lo + M_hi) rho_L, rho_L = 1/sqrt(2 + 2 cos(psi/2^L)), unit M: a
 * component's error e_L <= 2 r_L e_(L-1) + |r_L/rho_L - 1| 2^F + 0.5 LSB
 * ((M_lo + M_hi) has components up to 1/rho_L), e_0 = 0.5 + 2^(F-29) for
 * the ends and the midpoint (Q30 unit vectors rounded to F bits).  The kernel's r_L follow from z_1 = |a + b| in F
 * bits by z_(L+1) = round((2 + z_L) r_L), which this replays for each z_1
 * the Q30 endpoints can give (within 1 of 2 cos(psi/2) 2^F, rounded): the
 * polynomials' error (nrm_fx_dichotomy_level_error()) at the z_L the span
 * meets, compounded level by level, and the rounding of z_L, r_L themselves. */
double nrm_fx_bound_dichotomy_(nrm_format f, nrm_method m, double psi, size_t M)
{
    int F = nrm_format_frac_bits(f), L = 1;
    while (L < 24 && ((size_t)1 << L) < M - 1)
        L++;
    double one = ldexp(1.0, F), e0 = 0.5 + ldexp(1.0, F - 29), worst = e0;
    if (M >= 3) {
        double z1 = 2.0 * cos(0.5 * psi) * one;
        for (int64_t z0 = (int64_t)floor(z1) - 1; z0 <= (int64_t)floor(z1) + 2; z0++) {
            int64_t z = z0 < 0 ? 0 : z0 > (2 << F) ? (2 << F) : z0;
            double e = e0;
            for (int l = 1; l <= L; l++) {
                int64_t r = nrm_fx_dichotomy_reciprocal_(m.span, F, z);
                double rr = (double)r / one, rho = 1.0 / sqrt(2.0 + 2.0 * cos(ldexp(psi, -l)));
                e = 2.0 * rr * e + fabs(rr / rho - 1.0) * one + 0.5;
                z = nrm_fx_round_shift_((((int64_t)2 << F) + z) * r, F);
            }
            worst = fmax(worst, e);
        }
    }
    return worst * (1.0 + 1e-9) + plane_lsb(f, psi);
}

double nrm_fx_error_bound(nrm_format f, nrm_method m, double psi, size_t M)
{
    const nrm_method_info *r = nrm_method_info_of(m);
    if (f == NRM_FORMAT_F32 || !nrm_format_supports(f, m) || M == 0 || M > ((size_t)1 << 20) || !r || !r->fixed_bound ||
        !(psi >= 0.0 && psi <= M_PI)) /* the domain the bounds are stated for; NaN too */
        return -1.0;
    return r->fixed_bound(f, m, psi, M);
}
