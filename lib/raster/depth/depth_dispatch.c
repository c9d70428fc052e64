/* depth_dispatch.c - nrm_depth_kernels_on_(): the path's kernels, else the portable twin's. */
#include "raster/depth/depth_kernels.h"

nrm_depth_kernels_ nrm_depth_kernels_on_(nrm_simd p)
{
    if (p == NRM_SIMD_AVX512 && nrm_simd_supported(p) && nrm_depth_ready_avx512_())
        return (nrm_depth_kernels_){nrm_depth_first_avx512_, nrm_depth_write_avx512_};
    if (p == NRM_SIMD_AVX2 && nrm_simd_supported(p) && nrm_depth_ready_avx2_())
        return (nrm_depth_kernels_){nrm_depth_first_avx2_, nrm_depth_write_avx2_};
    return (nrm_depth_kernels_){nrm_depth_first_portable_, nrm_depth_write_portable_};
}
