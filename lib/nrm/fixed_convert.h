/* nrm/fixed_convert.h - float vectors to and from a fixed format's raw
 * values, for hosts that have floating point (the fixed core itself,
 * nrm/fixed.h, has none).  To raw: round to nearest, half away from zero as
 * the fixed core rounds (whatever the FPU's rounding mode), then saturate to
 * the format's range; NaN becomes 0, +-Inf the range's ends.  Back to float:
 * exact where the raw value has at most 24 significant bits (every q2.13
 * value, and q16.16's below 2^8 in magnitude, unit normals among them); a
 * larger q16.16 value rounds to float's 24 bits (INT32_MAX reads 32768).
 * f32 is not a fixed format: NRM_FORMAT_F32 converts with F = 0. */
#ifndef NRM_FIXED_CONVERT_H
#define NRM_FIXED_CONVERT_H

#include "nrm/fixed.h"
#include "nrm/vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

nrm_fx3 nrm_fx_from_vec3(nrm_format f, nrm_vec3 v);
nrm_vec3 nrm_fx_to_vec3(nrm_format f, nrm_fx3 q);
/* v as format f holds it: nrm_fx_to_vec3(f, nrm_fx_from_vec3(f, v)); v itself for f32. */
nrm_vec3 nrm_fx_round_vec3(nrm_format f, nrm_vec3 v);

#ifdef __cplusplus
}
#endif

#endif
