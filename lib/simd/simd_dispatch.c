/* simd_dispatch.c - detect the CPU's SIMD paths once, at first use.
 * The cached value is one of the library's two pieces of global state, both
 * written once and never changed (the other: the dichotomy polynomials'
 * level errors, lib/error/error_model_fixed.c, filled under call_once).  It
 * is atomic and written with the same value by any thread that races to
 * fill it. */
#include <string.h>
#include "nrm/simd.h"

static const char *const simd_names[NRM_SIMD_COUNT] = {"portable", "sse2", "avx2", "avx512"};

int nrm_simd_supported(nrm_simd p)
{
    switch (p) {
    case NRM_SIMD_PORTABLE: return 1;
#if defined(__x86_64__) || defined(__i386__)
    case NRM_SIMD_SSE2: return __builtin_cpu_supports("sse2");
    case NRM_SIMD_AVX2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case NRM_SIMD_AVX512: return __builtin_cpu_supports("avx512f");
#endif
    default: return 0;
    }
}

nrm_simd nrm_simd_best(void)
{
    static _Atomic int cached = -1;
    int v = cached;
    if (v < 0) {
        v = NRM_SIMD_PORTABLE;
        for (int p = NRM_SIMD_COUNT - 1; p > NRM_SIMD_PORTABLE; p--)
            if (nrm_simd_supported((nrm_simd)p)) { v = p; break; }
        cached = v;
    }
    return (nrm_simd)v;
}

const char *nrm_simd_name(nrm_simd p)
{
    return (unsigned)p < NRM_SIMD_COUNT ? simd_names[p] : NULL;
}

nrm_status nrm_simd_parse(const char *name, nrm_simd *out)
{
    if (!name || !out)
        return NRM_E_ARG;
    for (int p = 0; p < NRM_SIMD_COUNT; p++)
        if (strcmp(name, simd_names[p]) == 0) { *out = (nrm_simd)p; return NRM_OK; }
    return NRM_E_UNKNOWN;
}
