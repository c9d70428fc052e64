/* fixed_convert.c - float <-> fixed-format conversion (nrm/fixed_convert.h). */
#include <math.h>
#include "nrm/fixed_convert.h"

static int32_t to_raw(nrm_format f, float c)
{
    double q = round(ldexp((double)c, nrm_format_frac_bits(f))); /* half away from zero, in any rounding mode */
    double lo = nrm_format_raw_min(f), hi = nrm_format_raw_max(f);
    return (int32_t)(q != q ? 0 : q < lo ? lo : q > hi ? hi : q);
}

nrm_fx3 nrm_fx_from_vec3(nrm_format f, nrm_vec3 v)
{
    nrm_fx3 r = {to_raw(f, v.x), to_raw(f, v.y), to_raw(f, v.z)};
    return r;
}

nrm_vec3 nrm_fx_to_vec3(nrm_format f, nrm_fx3 q)
{
    int F = nrm_format_frac_bits(f);
    return nrm_v3((float)ldexp(q.x, -F), (float)ldexp(q.y, -F), (float)ldexp(q.z, -F));
}

nrm_vec3 nrm_fx_round_vec3(nrm_format f, nrm_vec3 v)
{
    return f == NRM_FORMAT_F32 ? v : nrm_fx_to_vec3(f, nrm_fx_from_vec3(f, v));
}
