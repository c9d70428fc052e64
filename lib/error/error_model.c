/* error_model.c - nrm_error_model(): the calibrated table, the derived
 * terms (each derived where it is computed) and the exact model gaps.
 * u = 2^-24 is float's unit roundoff: |fl(x) - x| <= u |x| (Higham 2002, 2.2). */
#include <stdatomic.h>
#include <string.h>
#include <threads.h>
#include "error/error_bins.h"
#include "nrm/error_model.h"
#include "nrm/methods.h"
#include "nrm/normalize.h"

#define U_ 0x1.0p-24

/* Max over t in [0,1] of the angle between slerp and nlerp of unit endpoints
 * psi apart.  nlerp's angle is alpha(t) = atan2(t sin psi, 1 - t + t cos psi);
 * the gap t psi - alpha(t) peaks where alpha'(t) = sin(psi)/|L(t)|^2 = psi, i.e.
 * t(1-t) = (1 - sin(psi)/psi) / (2(1 - cos psi)). */
static double slerp_gap(double psi)
{
    if (psi < 1e-4)
        return psi * psi * psi / 20.0; /* the gap is ~0.016 psi^3 */
    if (psi >= M_PI)
        return M_PI / 2.0; /* nlerp jumps from a to b at the midpoint */
    double q = (1.0 - sin(psi) / psi) / (2.0 * (1.0 - cos(psi)));
    double t = 0.5 * (1.0 - sqrt(fmax(0.0, 1.0 - 4.0 * q)));
    return t * psi - atan2(t * sin(psi), 1.0 - t + t * cos(psi));
}

/* Max over pixels of |dyadic fraction - i/(M-1)|: one pass over the
 * bisection (as span_dichotomy.c makes it), kept for each M once computed
 * (idempotent, so a race only computes it twice). */
static double dyadic_offset_of(size_t M)
{
    if (M < 4)
        return 0.0;
    enum { DEPTH = 32 };
    struct { size_t lo, hi; double flo, fhi; } st[2 * DEPTH + 2];
    size_t n = 0, mid = (M - 1) / 2;
    double m1 = (double)(M - 1), worst = fabs(0.5 - (double)mid / m1);
    st[n].lo = 0; st[n].hi = mid; st[n].flo = 0.0; st[n++].fhi = 0.5;
    st[n].lo = mid; st[n].hi = M - 1; st[n].flo = 0.5; st[n++].fhi = 1.0;
    while (n > 0) {
        n--;
        size_t lo = st[n].lo, hi = st[n].hi;
        double flo = st[n].flo, fhi = st[n].fhi;
        if (hi - lo < 2)
            continue;
        size_t c = lo + (hi - lo) / 2;
        double fc = 0.5 * (flo + fhi);
        worst = fmax(worst, fabs(fc - (double)c / m1));
        st[n].lo = lo; st[n].hi = c; st[n].flo = flo; st[n++].fhi = fc;
        st[n].lo = c; st[n].hi = hi; st[n].flo = fc; st[n++].fhi = fhi;
    }
    return worst;
}

static _Atomic double dyadic_cache[NRM_ERROR_MODEL_MAX_M + 1]; /* offset + 1; 0: not yet */

static double dyadic_offset(size_t M)
{
    if (M > NRM_ERROR_MODEL_MAX_M)
        return dyadic_offset_of(M);
    double c = atomic_load_explicit(&dyadic_cache[M], memory_order_relaxed);
    if (c == 0.0) {
        c = dyadic_offset_of(M) + 1.0;
        atomic_store_explicit(&dyadic_cache[M], c, memory_order_relaxed);
    }
    return c - 1.0;
}

/* The parabola through a, the arc midpoint c and b (seed eqs. 10, 11), in the
 * plane (a, k): a = (1,0), c = (cos psi/2, sin psi/2), b = (cos psi, sin psi),
 * P(t) = La a + Lc c + Lb b (Lagrange through t = 0, 1/2, 1).  Its length and
 * its angle from slerp's S(t) = (cos t psi, sin t psi). */
static void parabola_at(double psi, double t, double *len, double *off)
{
    double ch = cos(0.5 * psi), sh = sin(0.5 * psi);
    double la = 2.0 * (t - 0.5) * (t - 1.0), lc = -4.0 * t * (t - 1.0), lb = 2.0 * t * (t - 0.5);
    double px = la + lc * ch + lb * cos(psi), py = lc * sh + lb * sin(psi);
    double sx = cos(t * psi), sy = sin(t * psi);
    *len = hypot(px, py);
    *off = fabs(atan2(px * sy - py * sx, px * sx + py * sy));
}

/* Max over t in [0, 1] of | |P(t)| - 1 | (lendev) and of P's angle from
 * slerp (offset), any M.  Both are even about t = 1/2 (the nodes and the arc
 * are symmetric), so [0, 1/2] is searched: a grid, then golden sections
 * about its best point.  For small psi the leading terms, from the
 * interpolation error e^{i psi t} - P(t) = w(t) (i psi)^3/6 (1 + i psi (3/2 + t)/4 + ...),
 * w = t (t - 1/2)(t - 1) (divided differences of the exponential): relative to
 * S(t), its radial part is t(1-t)(t-1/2)^2 psi^4 / 8, at most psi^4/512 at
 * t = 1/2 -+ 1/(2 sqrt 2), and its tangential part |w| psi^3/6, at most
 * psi^3/(72 sqrt 3) at t = 1/2 -+ 1/(2 sqrt 3). */
static void parabola_extrema(double psi, double *lendev, double *offset)
{
    if (psi < 1e-3) {
        double p2 = psi * psi;
        *lendev = 1.01 * p2 * p2 / 512.0;
        *offset = 1.01 * p2 * psi / (72.0 * sqrt(3.0));
        return;
    }
    double best[2] = {0, 0}, at[2] = {0, 0};
    enum { GRID = 32 };
    for (int i = 0; i <= GRID; i++) {
        double t = 0.5 * i / GRID, len, off;
        parabola_at(psi, t, &len, &off);
        double v[2] = {fabs(len - 1.0), off};
        for (int k = 0; k < 2; k++)
            if (v[k] > best[k]) { best[k] = v[k]; at[k] = t; }
    }
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    for (int k = 0; k < 2; k++) {
        double lo = fmax(0.0, at[k] - 0.5 / GRID), hi = fmin(0.5, at[k] + 0.5 / GRID);
        for (int it = 0; it < 40; it++) {
            double t1 = hi - g * (hi - lo), t2 = lo + g * (hi - lo), l1, o1, l2, o2;
            parabola_at(psi, t1, &l1, &o1);
            parabola_at(psi, t2, &l2, &o2);
            double v1 = k ? o1 : fabs(l1 - 1.0), v2 = k ? o2 : fabs(l2 - 1.0);
            best[k] = fmax(best[k], fmax(v1, v2));
            if (v1 > v2) hi = t2; else lo = t1;
        }
    }
    *lendev = best[0] * (1.0 + 1e-9) + 1e-15;
    *offset = best[1] * (1.0 + 1e-9) + 1e-15;
}

/* parabola_extrema() at psi_k = k pi/PARABOLA_STEPS, once: both maxima grow
 * with psi (checked on 2000 psi), so the value at the next psi_k up bounds
 * any psi. */
#define PARABOLA_STEPS 1024
static double parabola_table[PARABOLA_STEPS + 1][2];
static once_flag parabola_once = ONCE_FLAG_INIT;

static void parabola_fill(void)
{
    for (int k = 0; k <= PARABOLA_STEPS; k++)
        parabola_extrema(M_PI * k / PARABOLA_STEPS, &parabola_table[k][0], &parabola_table[k][1]);
}

static void parabola_bounds(double psi, double *lendev, double *offset)
{
    call_once(&parabola_once, parabola_fill);
    double x = ceil(psi * (PARABOLA_STEPS / M_PI));
    int k = x < 0 ? 0 : x > PARABOLA_STEPS ? PARABOLA_STEPS : (int)x;
    *lendev = parabola_table[k][0];
    *offset = parabola_table[k][1];
}

/* Max over the M pixels of the parabola's angle from slerp: exact for short
 * spans, the continuous maximum (an upper bound) for long ones. */
static double parabola_offset(double psi, size_t M)
{
    double m = 0.0, len, off, lendev;
    if (M > 64) {
        parabola_bounds(psi, &lendev, &m);
        return m;
    }
    for (size_t i = 0; i < M; i++) {
        parabola_at(psi, M < 2 ? 0.0 : (double)i / (double)(M - 1), &len, &off);
        m = fmax(m, off);
    }
    return m;
}

double nrm_model_gap(nrm_model md, double psi, size_t M)
{
    if (!(psi >= 0.0 && psi <= M_PI)) /* NaN too */
        return NAN;
    switch (md) {
    case NRM_MODEL_NLERP: return 0.0;
    case NRM_MODEL_DYADIC: /* its offset takes a walk over the M pixels' bisection */
        return M > NRM_MODEL_GAP_MAX_DYADIC_M ? NAN : slerp_gap(psi) + psi * dyadic_offset(M);
    case NRM_MODEL_PARABOLA: return slerp_gap(psi) + parabola_offset(psi, M);
    case NRM_MODEL_SLERP:
    case NRM_MODEL_COUNT:
        break;
    }
    return slerp_gap(psi); /* slerp, and any unknown model */
}

/* ---- the derived terms ---- */

/* nlerp: the angle from the exact nlerp of unit float endpoints, every
 * normalizer (each scales the lerp's components by one factor, whatever its
 * length error).  First-order rounding analysis of span_internal.h's lerp:
 *   t' = fl(i fl(1/(M-1))) = t(1 + e), |e| <= 2u; u' = fl(1 - t') = 1 - t' + h,
 *   |h| <= u/2: the lerp u'a + t'b points along the exact lerp at
 *   tau = t'/(u' + t'), |tau - t| <= 2.5u t, and nlerp turns at the rate
 *   sin(psi)/|L(tau)|^2 (|L(t)|^2 = 1 - 2t(1-t)(1 - cos psi));
 *   each component fl(fl(u'a) + fl(t'b)) is within (2u + u^2)(|u'a| + |t'b|),
 *   an angle of at most 2.1u/|L| (asin, |a|, |b| <= 1 + u);
 *   the normalizer's per-component rounding: u.
 * |L| is least at the pixel nearest t = 1/2: cos(psi/2) when M is odd (or
 * any M: M = 0), sqrt(cos^2(psi/2) + sin^2(psi/2)/(M-1)^2) when it is even.
 * So the angle is at most u (2.5 sin(psi)/Lmin^2 + 2.1/Lmin + 1.01), which
 * grows like 5u tan(psi/2) toward pi (where nlerp's midpoint is the short
 * lerp's rounding: at pi itself, and M odd, it has no direction). */
static double nlerp_direction(double psi, size_t M)
{
    double c = cos(0.5 * psi), s = sin(0.5 * psi), l2 = c * c;
    if (M >= 2 && M % 2 == 0)
        l2 += s * s / ((double)(M - 1) * (double)(M - 1));
    if (!(l2 > 0.0))
        return M_PI;
    double l = sqrt(l2);
    return fmin(M_PI, U_ * (2.5 * sin(psi) / l2 + 2.1 / l + 1.01));
}

/* The slerp-type methods' plane beyond psi = pi/2.  Each method rotates its
 * float endpoints a, b (nrm_normalize_robust: |a - A| <= u |A|) in the plane
 * of a and k, k from the part of s = fl(a + b) orthogonal to a
 * (span_arc.c), or bisects from the midpoint s/|s|.  Against the exact
 * plane's A, B: |s - (A + B)| <= 2u + u|A + B|, and the rest of k's rounding
 * is O(u |s|), so k is within asin((2u + 7u |A + B|)/sin psi) + 5u of K
 * (|P| = |B - A(A.B)| = sin psi); the midpoint within
 * (pi/2)(2u/(2 cos(psi/2)) + u).  A pixel a cos + k sin is off by its sin
 * times that.  The table's cells hold what was measured up to pi/2, where
 * 1/sin psi <= 1, and sample it beyond; this adds the rest of 2u/sin psi,
 * times pi/2 for the asin: (pi/2) 2u (1/sin psi - 1), so 3.2u (1/sin psi - 1),
 * which is pi (no direction kept) as sin psi reaches the endpoints' rounding. */
static double plane_conditioning(double psi, double c)
{
    if (psi <= 0.5 * M_PI)
        return 0.0;
    double s = sin(psi);
    return s > 0.0 ? c * U_ * (1.0 / s - 1.0) : INFINITY;
}

/* dichotomy's length there: the shared denominators take a and the midpoint
 * m = s/|s| to be unit and 2 acos(z_1/2) apart, z_1 = |s|.  With
 * |a|^2 = 1 + e_a, |b|^2 = 1 + e_b (|e| <= 2u), 2 a.m - z_1 = (e_a - e_b)/|s|
 * to first order, so the first bisection's length is off by at most
 * u/|s| <= u/sin psi; deeper levels halve what they inherit (dz_{L+1} =
 * dz_L / (2 z_{L+1})) and average their ends' lengths: 2u (1/sin psi - 1)
 * beyond what the table saw.  Past |s| < 2^-4 (1/sin psi > 16) the kernel
 * takes m and z_1 from the plane instead (span_dichotomy.c), within O(u):
 * so 2u (min(1/sin psi, 16) - 1).  A pair of unequal lengths also turns the
 * bisector by half their difference: u (min(1/sin psi, 16) - 1) on the angle. */
static double dichotomy_lengths(double psi)
{
    if (psi <= 0.5 * M_PI)
        return 0.0;
    double s = sin(psi);
    return U_ * (s > 1.0 / 16.0 ? 1.0 / s - 1.0 : 15.0);
}

/* The parabola's |G| and |P| (span_internal.h: P = 4c - 3a - b, G = 2a + 2b - 4c)
 * for unit a, b psi apart, c their arc midpoint, in the plane (a, k). */
static void parabola_coeffs(double psi, double *g, double *p)
{
    double ch = cos(0.5 * psi), sh = sin(0.5 * psi), cb = cos(psi), sb = sin(psi);
    *g = hypot(2.0 + 2.0 * cb - 4.0 * ch, 2.0 * sb - 4.0 * sh);
    *p = hypot(4.0 * ch - 3.0 - cb, 4.0 * sh - sb);
}

/* quadratic's forward differences (span_lanes_body.h), a worst-case bound
 * on |n - N| for every pixel.  Each of the W = 16 lanes takes K - 1 steps,
 * K = ceil(M/16), of n += d, d += e, H = 16/(M-1) (relative error 2u):
 *   n's K adds round by u |n| <= u each;
 *   d's adds round by u |d|, |d| <= (|P| + |G| H) H (N' = 2Gt + P is largest
 *   at the ends, |P|), and reach n summed twice: K^2/2 u |d| <= (K/2)(|P| + |G|H)(1 + H) u;
 *   e = 2 G H^2 (3u |e|) and H's own error: 3|G|(1 + H)^2 u and 2|P| u;
 *   the starting n and d (Horner at t_j, 3 roundings), G and P from a, c and
 *   b (9u and 11u), the endpoints (2u): 3(1 + |G| + |P|) + 3(2|G| + |P|) + 22 (u).
 * So |n - N| <= u (K (1 + (|P| + |G| H)(1 + H)/2) + 12|G| + 8|P| + 25); the
 * rounding is a random walk, so this is 5 to 10 times what is seen, and
 * grows like M/16 where the walk grows like its square root. */
static double forward_differences(double psi, size_t M)
{
    double g, p, H = M > 1 ? 16.0 / (double)(M - 1) : 16.0, K = ceil((double)M / 16.0);
    parabola_coeffs(psi, &g, &p);
    return U_ * (K * (1.0 + 0.5 * (p + g * H) * (1.0 + H)) + 12.0 * g + 8.0 * p + 25.0);
}

/* A three-term recurrence x_(k+1) = c x_k - x_(k-1), c = 2 cos(theta'),
 * carries an error e_j made at step j to step k as U_(k-j-1)(c/2) e_j
 * (Chebyshev polynomials of the second kind), |U_n(cos theta')| =
 * |sin((n+1) theta')/sin theta'| <= min(n + 1, 1/|sin theta'|): the sums of
 * K steps' errors. */
static double chebyshev_sum(double K, double theta, int squares)
{
    double s = fabs(sin(theta)); /* theta' within the rounding of c of theta: trust 1/s only well above it */
    double all = squares ? 0.5 * K * K : K;
    return s > 0x1p-10 ? fmin(all, (squares ? K : 1.0) / s) : all;
}

/* angular-recurrence (seed eq. 13 as printed; span_lanes_body.h): each of the
 * W = 16 lanes runs N(t + 16 phi) = c N(t) - N(t - 16 phi), theta = 16 psi/(M-1),
 * for K = ceil(M/16) pixels, a worst-case bound on |n - N|:
 *   the two starting pixels, a cos + k sin from cos and sin in double rounded
 *   to float, 4.3u each, carried by U: 8.6u min(K, 1/sin theta);
 *   each step's two roundings, u(|c x| + |n|) <= 3u, and c = fl(2 cos theta)
 *   itself (|c - 2 cos theta| <= u, times |N| = 1), summed: 4u min(K^2/2, K/sin theta);
 *   phi = fl(psi/(M-1)) and psi's rounding turn the last pixel by 2u psi;
 *   a and k themselves (a rotation carries them unamplified): 6u.
 * This is the recurrence's M^2 growth; what is seen is 5 to 10 times below it. */
static double recurrence(double psi, size_t M)
{
    double K = ceil((double)M / 16.0), theta = M > 1 ? 16.0 * psi / (double)(M - 1) : 0.0;
    return U_ * (8.6 * chebyshev_sum(K, theta, 0) + 4.0 * chebyshev_sum(K, theta, 1) + 2.0 * psi + 6.0);
}

/* angular-stable (Reinsch's form, span_angular_stable.c): in a block of
 * n = min(M, NRM_ANGULAR_ANCHOR) pixels from an anchor, phi = psi/(M-1),
 *   E += D rounds by u|E| <= u k phi at step k, and D += lambda N by
 *   u|D| <= u phi, which E sums again: u phi n^2/2 each, u phi^2 n^2/2 for
 *   lambda N's product;
 *   the anchor N_j = a cosf + k sinf (5u) and D_j (6u |D|, carried n times);
 *   lambda = -4 sinf(phi/2)^2 (8u relative, a rotation 4u slower or faster,
 *   and phi/2's own 2u: 6u psi over a block at most), t_j psi's 2u psi;
 *   the pixel's add N_j + E: u.
 * So |n - N| <= u (phi n^2 (1 + phi/2) + 6 phi n + 8 psi + 6). */
static double reinsch(double psi, size_t M)
{
    double n = (double)(M < NRM_ANGULAR_ANCHOR ? M : NRM_ANGULAR_ANCHOR), phi = M > 1 ? psi / (double)(M - 1) : 0.0;
    return U_ * (phi * n * n * (1.0 + 0.5 * phi) + 6.0 * phi * n + 8.0 * psi + 6.0);
}

/* The methods whose rounding accumulates along a recurrence: a derived bound
 * on |n - N| (a vector's distance from its model), largest at M (M > 0) or
 * anywhere in M's cell (M = 0: the ends of (2^mb, 2^(mb+1)]); -1 for the
 * others, whose rounding the table holds. */
static double derived_rounding(const nrm_method_info *in, double psi, size_t M, size_t mb)
{
    double (*f)(double, size_t) = in->method.span == NRM_SPAN_QUADRATIC ? forward_differences
                                : in->method.span == NRM_SPAN_ANGULAR_RECURRENCE ? recurrence
                                : in->method.span == NRM_SPAN_ANGULAR_STABLE ? reinsch : NULL;
    if (!f)
        return -1.0;
    if (M)
        return f(psi, M);
    size_t hi = (size_t)2 << mb, lo = mb ? hi / 2 + 1 : 1;
    return fmax(f(psi, lo), f(psi, hi));
}

/* The derived terms of method m at (psi, M) on top of its table cell b
 * (M = 0: any M in cell mb, for a whole cell).  A rounding r = |n - N|
 * turns n from N by at most asin(r/|N|) <= 1.6 r/|N| (r/|N| <= 1/2). */
static void add_derived(const nrm_method_info *in, double psi, size_t M, size_t mb, nrm_span_error *b)
{
    double cond = plane_conditioning(psi, 3.2), lendev = 0.0, offset, r = derived_rounding(in, psi, M, mb);
    if (in->model == NRM_MODEL_PARABOLA)
        parabola_bounds(psi, &lendev, &offset);
    if (r >= 0.0) { /* instead of the cell: the model's own length (the parabola's, else 1), then r */
        b->length = lendev + r;
        b->angle_model = r <= 0.5 * (1.0 - lendev) ? 1.6 * r / (1.0 - lendev) : M_PI;
    }
    switch (in->model) {
    case NRM_MODEL_NLERP:
        b->angle_model = fmax(b->angle_model, nlerp_direction(psi, M));
        /* the bit tricks' length error is their normalizer's on every d
         * (nrm/normalize.h's bounds, `make verify`), whatever CPU the table
         * was measured on: rsqrt's estimate is only architecturally bounded */
        b->length = fmax(b->length, in->method.norm == NRM_RSQRT ? NRM_RSQRT_REL_ERR
                                  : in->method.norm == NRM_FASTINV ? NRM_FASTINV_REL_ERR
                                  : in->method.norm == NRM_FASTINV_WM ? NRM_FASTINV_WM_REL_ERR : 0.0);
        break;
    case NRM_MODEL_PARABOLA:
        /* the parabola's own length (|P| < 1 between the nodes): the cell
         * holds |N| - |P| as measured (Horner); the midpoint's error (weight
         * |Lc| <= 1) moves both by cond */
        if (r < 0.0)
            b->length += lendev;
        b->length += cond;
        b->angle_model += cond / (1.0 - lendev);
        break;
    case NRM_MODEL_DYADIC:
        b->length += 2.0 * dichotomy_lengths(psi);
        b->angle_model += cond + dichotomy_lengths(psi);
        break;
    case NRM_MODEL_SLERP:
    case NRM_MODEL_COUNT:
        b->angle_model += cond;
        break;
    }
    b->angle_model = fmin(M_PI, b->angle_model);
}

/* The exact models' gap to nlerp is for exactly unit endpoints; float ones
 * are unit to within u, and Phong's lerp of lengths 1 and r runs along the
 * unit lerp at t' = t r / ((1-t) + t r), |t' - t| <= (sqrt r - 1)/(sqrt r + 1)
 * <= u/2 for r <= (1 + u)/(1 - u), where nlerp turns at most 2 tan(psi/2) per
 * unit of t (its rate sin psi/|L|^2 at t = 1/2): u tan(psi/2) more. */
static double nlerp_of_float_ends(double psi)
{
    return psi < M_PI ? 1.01 * U_ * tan(0.5 * psi) : INFINITY;
}

const nrm_error_table_row_ *nrm_error_table_row_of_(const char *name)
{
    for (size_t i = 0; name && i < nrm_error_table_rows_; i++)
        if (strcmp(nrm_error_table_[i].method, name) == 0)
            return &nrm_error_table_[i];
    return NULL;
}

/* The table's cell alone: length and angle_model as calibrated. */
static nrm_status table_cell(const nrm_method_info *in, size_t pb, size_t mb, nrm_span_error *bound)
{
    const nrm_error_table_row_ *row = in ? nrm_error_table_row_of_(in->name) : NULL;
    if (!row || pb >= NRM_PSI_BINS || mb >= NRM_M_BINS || !bound)
        return NRM_E_ARG;
    const float *cell = row->cell[pb][mb];
    bound->length = cell[0];
    bound->angle_model = cell[1];
    bound->angle_nlerp = 0.0;
    return NRM_OK;
}

nrm_status nrm_error_table_cell_(nrm_method m, size_t pb, size_t mb, nrm_span_error *bound)
{
    const nrm_method_info *in = nrm_method_info_of(m);
    nrm_status st = table_cell(in, pb, mb, bound);
    if (st != NRM_OK)
        return st;
    /* the derived terms grow with psi (at the cell's upper edge); M = 0: their largest over its M */
    add_derived(in, nrm_psi_edges_deg_[pb + 1] * (M_PI / 180.0), 0, mb, bound);
    return NRM_OK;
}

nrm_status nrm_error_model(nrm_method m, double psi, size_t M, nrm_span_error *bound)
{
    if (!(psi >= 0.0 && psi <= M_PI) || M == 0)
        return NRM_E_ARG;
    const nrm_method_info *in = nrm_method_info_of(m);
    if (!in || !bound)
        return NRM_E_ARG;
    if (M > NRM_ERROR_MODEL_MAX_M)
        return NRM_E_RANGE;
    nrm_status st = table_cell(in, nrm_psi_bin_(psi * (180.0 / M_PI)), nrm_m_bin_(M), bound);
    if (st != NRM_OK)
        return st;
    add_derived(in, psi, M, 0, bound);
    bound->angle_nlerp = in->model == NRM_MODEL_NLERP ? bound->angle_model
                       : fmin(M_PI, bound->angle_model + nrm_model_gap(in->model, psi, M) + nlerp_of_float_ends(psi));
    return NRM_OK;
}

double nrm_error_cell_gap_(nrm_model md, size_t pb, size_t mb)
{
    double psi = nrm_psi_edges_deg_[pb + 1] * (M_PI / 180.0);
    double k = (double)mb; /* M in (2^mb, 2^(mb+1)]: dyadic offsets <= depth / (2 (M-1)) <= k / 2^(k+1) */
    double lendev, offset;
    switch (md) {
    case NRM_MODEL_NLERP: return 0.0;
    case NRM_MODEL_DYADIC: return slerp_gap(psi) + psi * (mb == 0 ? 0.0 : k / ldexp(1.0, (int)mb + 1));
    case NRM_MODEL_PARABOLA:
        parabola_bounds(psi, &lendev, &offset);
        return slerp_gap(psi) + offset;
    case NRM_MODEL_SLERP:
    case NRM_MODEL_COUNT:
        break;
    }
    return slerp_gap(psi); /* slerp, and any unknown model */
}
