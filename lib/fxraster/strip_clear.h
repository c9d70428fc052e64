/* strip_clear.h - internal: the clear of a strip's buffers (nrm_fxr_strip)
 * before it is drawn, for both pipelines (fxraster.c, flraster/flraster.c):
 * colour to the background and depth to far, by whole words where it can
 * (most of a strip's stores on the M0), linear and normal to 0 where asked. */
#ifndef NRM_FXR_STRIP_CLEAR_H
#define NRM_FXR_STRIP_CLEAR_H

#include <stddef.h>
#include "nrm/fixed_raster.h"

/* The first n pixels of buf. */
void nrm_fxr_clear_strip_(const nrm_fxr_strip *buf, size_t n);

#endif
