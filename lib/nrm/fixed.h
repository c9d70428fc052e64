/* nrm/fixed.h - libnormal in fixed point, for targets without an FPU.
 *
 * Formats (values are raw integers; value = raw / 2^F):
 *   q2.13   16-bit, F = 13, range [-4, 4): unit normal components with room
 *           for the unnormalized sums the methods form (Na + Nb reaches |2|,
 *           which Q1.14 cannot hold) at 1.2e-4 resolution, enough for 8-bit
 *           shading.  Raw values are int16 carried in int32_t.
 *   q16.16  32-bit, F = 16, range [-32768, 32768): general values.
 * Arithmetic: products and state use 64-bit integers; N.N of any
 * representable vector fits uint64 (3 * 2^62), so it cannot overflow.
 * Every result is rounded to nearest (half away from zero) and then
 * *saturated* to the format's range: a slight overshoot (the parabola, a
 * drifting recurrence) clamps rather than wrapping to the opposite sign.
 * The fixed-point code uses no floating point, no libm and no malloc (make
 * check builds it with -mgeneral-regs-only and for a Cortex-M0).
 *
 * Methods keep their float names.  Supported: the normalizers classical
 * (exact: 1/sqrt from a seed table and two Newton steps, three multiplies,
 * no divide; robust is the
 * same), newton and taylor; the spans nlerp, dichotomy*, quadratic*, angular
 * (CORDIC per pixel), angular-recurrence (13) as printed in the format, and
 * angular-stable (Reinsch in Q30 state, re-anchored by CORDIC every 64 pixels).
 * Not supported: fastinv, fastinv-wm and rsqrt (float bit tricks) and slerp
 * (its direct form divides by sin psi; angular computes the same model). */
#ifndef NRM_FIXED_H
#define NRM_FIXED_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/method_id.h"
#include "nrm/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nrm_format { NRM_FORMAT_F32, NRM_FORMAT_Q2_13, NRM_FORMAT_Q16_16, NRM_FORMAT_COUNT } nrm_format;

/* Raw components in a fixed format. */
typedef struct nrm_fx3 { int32_t x, y, z; } nrm_fx3;

/* Fraction bits F (13, 16; 0 for f32 or an unknown format). */
int nrm_format_frac_bits(nrm_format f);
/* "f32", "q2.13", "q16.16"; NULL if unknown. */
const char *nrm_format_name(nrm_format f);
/* One of those names, exactly as written; NRM_E_UNKNOWN
 * otherwise, NRM_E_ARG for a NULL argument. */
nrm_status nrm_format_parse(const char *name, nrm_format *out);
/* Raw range of a fixed format: [raw_min, raw_max] (q16.16's for f32 or an
 * unknown format). */
int32_t nrm_format_raw_min(nrm_format f);
int32_t nrm_format_raw_max(nrm_format f);
/* Which methods run in which format: nrm_format_supports() in nrm/methods.h. */

/* Normalize v (raw, format f) with normalizer m into *out (raw, format f).
 * Zero gives zero.  classical and robust: within 0.5001 LSB of exact for
 * every representable input (rounding plus the reciprocal square root's
 * error: 0.50006 LSB the worst found in q16.16, 0.500004 in q2.13).  newton, taylor: their formulas for
 * N.N < 3, the exact result beyond.  NRM_E_UNSUPPORTED for other methods,
 * NRM_E_RANGE for raw components outside the format, NRM_E_ARG otherwise. */
nrm_status nrm_fx_normalize(nrm_format f, nrm_normalizer m, nrm_fx3 v, nrm_fx3 *out);

/* A span of M pixels in format f, as nrm_span() (nrm/span.h) with the same
 * rules for M, zero, identical and antiparallel endpoints; raw outputs. */
nrm_status nrm_fx_span(nrm_format f, nrm_method m, nrm_fx3 na, nrm_fx3 nb, size_t M, int32_t *x, int32_t *y,
                       int32_t *z);

#ifdef __cplusplus
}
#endif

#endif
