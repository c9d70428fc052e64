/* fixed_srgb565.h - internal: sRGB encoding to 5 and 6 bits by thresholds.
 * Level k of n = 2^b - 1 is taken from linear Q16 value c (c / 65536) when
 * c >= t[k - 1] = ceil(65536 lin((k - 1/2) / n)), lin the inverse of the sRGB
 * transfer function (IEC 61966-2-1): so the level is round(n srgb(c / 65536))
 * exactly.  tests/test_fixed_raster.c recomputes both tables in double. */
#ifndef NRM_FIXED_SRGB565_H
#define NRM_FIXED_SRGB565_H

#include <stdint.h>

static const uint16_t nrm_fxr_srgb5_[31] = {
    82, 249, 477, 796, 1214, 1737, 2373, 3127, 4005, 5012, 6154, 7434,
    8857, 10428, 12150, 14028, 16065, 18265, 20631, 23167, 25876, 28761, 31826, 35074,
    38506, 42128, 45940, 49947, 54150, 58553, 63158
};
static const uint16_t nrm_fxr_srgb6_[63] = {
    41, 121, 202, 292, 403, 536, 690, 868, 1070, 1297, 1551, 1830,
    2138, 2473, 2838, 3232, 3656, 4111, 4597, 5115, 5666, 6250, 6868, 7520,
    8207, 8928, 9686, 10480, 11311, 12179, 13084, 14028, 15010, 16031, 17092, 18192,
    19333, 20514, 21737, 23001, 24307, 25655, 27045, 28479, 29956, 31477, 33042, 34651,
    36305, 38005, 39749, 41540, 43377, 45261, 47191, 49169, 51194, 53267, 55388, 57557,
    59775, 62043, 64359
};

#endif
