/* raster_shade.h - internal: Blinn-Phong (Blinn 1977) at one pixel, as
 * nrm/raster.h states it: L, V and H normalized exactly, N as the span's
 * method gave it. */
#ifndef NRM_RASTER_SHADE_H
#define NRM_RASTER_SHADE_H

#include <math.h>
#include "nrm/normalize.h"
#include "nrm/scene.h"

/* The linear RGB at world position p with surface normal n, eye at eye, into rgb[3]. */
static inline void nrm_raster_shade_(const nrm_scene *s, const nrm_material *mt, nrm_vec3 eye, nrm_vec3 p,
                                     nrm_vec3 n, float *rgb)
{
    nrm_vec3 v = nrm_normalize_classical(nrm_v3_sub(eye, p));
    float c[3] = {mt->ambient[0], mt->ambient[1], mt->ambient[2]};
    for (size_t i = 0; i < s->light_count; i++) {
        const nrm_light *l = &s->lights[i];
        nrm_vec3 L = l->type == NRM_LIGHT_DIRECTIONAL ? nrm_v3_scale(l->direction, -1.0f)
                                                      : nrm_normalize_classical(nrm_v3_sub(l->position, p));
        float d = nrm_v3_dot(n, L);
        if (!(d > 0.0f))
            continue;
        nrm_vec3 h = nrm_normalize_classical(nrm_v3_add(L, v));
        float nh = nrm_v3_dot(n, h), sp = nh > 0.0f ? powf(nh, mt->shininess) : 0.0f;
        for (int k = 0; k < 3; k++)
            c[k] += l->color[k] * (mt->diffuse[k] * d + mt->specular[k] * sp);
    }
    rgb[0] = c[0]; rgb[1] = c[1]; rgb[2] = c[2];
}

#endif
