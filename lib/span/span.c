/* span.c - nrm_span(): argument checks, endpoint preparation, kernel choice. */
#include "span/span_internal.h"

static int zero3(nrm_vec3 v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

/* nlerp's endpoints where no component reaches 2^-101, both scaled by 2^37:
 * exact (a power of two), the same direction at every pixel, and their lerp
 * no longer rounds in subnormals (or vanishes: (2^-149, 0, 0) to
 * (0, 2^-149, 0)); N.N stays below FLT_MIN, so every normalizer still
 * takes nrm_normalize_robust()'s rule (nrm/normalize.h). */
static int tiny3(nrm_vec3 v) { return fabsf(v.x) < 0x1p-101f && fabsf(v.y) < 0x1p-101f && fabsf(v.z) < 0x1p-101f; }
#define LIFT_TINY_(a, b)                                                                                          \
    do {                                                                                                           \
        if (tiny3(a) && tiny3(b)) {                                                                                \
            a = nrm_v3_scale(a, 0x1p37f);                                                                          \
            b = nrm_v3_scale(b, 0x1p37f);                                                                          \
        }                                                                                                          \
    } while (0)

void nrm_span_lanes_(nrm_simd p, nrm_span_kind kind, const nrm_arc_ *arc, size_t M, float *x, float *y, float *z)
{
    switch (p) {
    case NRM_SIMD_SSE2: nrm_span_lanes_sse2_(kind, arc, M, x, y, z); break;
    case NRM_SIMD_AVX2: nrm_span_lanes_avx2_(kind, arc, M, x, y, z); break;
    case NRM_SIMD_AVX512: nrm_span_lanes_avx512_(kind, arc, M, x, y, z); break;
    default: nrm_span_lanes_portable_(kind, arc, M, x, y, z); break;
    }
}

static nrm_status span_on(nrm_simd p, nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z);

nrm_status nrm_span(nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z)
{
    /* the best path needs no CPU check; an nlerp span shorter than one AVX2
     * block runs the portable loop, whose results match (classical bit for
     * bit, the rest within the same bounds): there the vector setup and
     * padded tail cost more than they save (make bench: 2-4 px, 1.5-2x) */
    if (m.span == NRM_SPAN_NLERP && (unsigned)m.norm < NRM_NORMALIZER_COUNT && M >= 1 && M < NRM_SPAN_SIMD_MIN_ && x &&
        y && z && nrm_v3_finite(na) && nrm_v3_finite(nb)) {
        LIFT_TINY_(na, nb);
        nrm_span_nlerp_short_(m.norm, na, nb, M, x, y, z);
        return NRM_OK;
    }
    return span_on(nrm_simd_best(), m, na, nb, M, x, y, z);
}

nrm_status nrm_span_on(nrm_simd p, nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z)
{
    if ((unsigned)p >= NRM_SIMD_COUNT)
        return NRM_E_ARG;
    if (!nrm_simd_supported(p))
        return NRM_E_UNSUPPORTED;
    return span_on(p, m, na, nb, M, x, y, z);
}

static nrm_status span_on(nrm_simd p, nrm_method m, nrm_vec3 na, nrm_vec3 nb, size_t M, float *x, float *y, float *z)
{
    if ((unsigned)m.span >= NRM_SPAN_KIND_COUNT || (unsigned)m.norm >= NRM_NORMALIZER_COUNT)
        return NRM_E_ARG;
    if (M == 0 || M > NRM_SPAN_MAX || !x || !y || !z || !nrm_v3_finite(na) || !nrm_v3_finite(nb))
        return NRM_E_ARG;
    if (m.span == NRM_SPAN_NLERP) {
        LIFT_TINY_(na, nb);
        if (M == 1) {
            nrm_put_(x, y, z, 0, nrm_normalize(m.norm, na));
            return NRM_OK;
        }
        nrm_span_nlerp_(p, m.norm, na, nb, M, x, y, z);
        return NRM_OK;
    }
    if (zero3(na) || zero3(nb))
        return NRM_E_ARG;
    nrm_vec3 a = nrm_normalize_robust(na), b = nrm_normalize_robust(nb);
    if (M == 1 || (a.x == b.x && a.y == b.y && a.z == b.z)) { /* identical: Na everywhere (nrm/span.h), */
        for (size_t i = 0; i < M; i++)                        /* not a recurrence's or a bisection's rounding */
            nrm_put_(x, y, z, i, a);
        return NRM_OK;
    }
    nrm_arc_ arc;
    nrm_arc_setup_(a, b, &arc);
#define KERNEL_CASE_(ID, token, name, kernel, ...) case NRM_SPAN_##ID: nrm_span_##kernel##_(p, m.span, &arc, M, x, y, z); break;
    switch (m.span) {
    NRM_SPAN_LIST(KERNEL_CASE_)
    case NRM_SPAN_NLERP: /* handled above */
    case NRM_SPAN_KIND_COUNT: break; /* refused above */
    }
#undef KERNEL_CASE_
    return NRM_OK;
}
