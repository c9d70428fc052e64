/* pixel_floor_frame.c - the floor's inputs from a frame (pixel_floor_frame.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench/pixel_floor_frame.h"
#include "nrm/mat4.h"
#include "nrm/simd.h"

int floor_best_path(void)
{
    return nrm_simd_supported(NRM_SIMD_AVX512) ? 2 : nrm_simd_supported(NRM_SIMD_AVX2) ? 1 : 0;
}

const char *floor_path_name(int path) { return path == 2 ? "avx512" : path == 1 ? "avx2" : "portable"; }

void floor_run(int path, const floor_params *p, const floor_pixels *in, uint8_t *rgb)
{
    if ((path == 2 && pixel_floor_avx512(p, in, rgb)) || (path == 1 && pixel_floor_avx2(p, in, rgb)))
        return;
    pixel_floor_portable(p, in, rgb);
}

void floor_levels(int path, const floor_params *p, const float *v, int32_t *out, size_t n)
{
    if ((path == 2 && pixel_floor_levels_avx512(p, v, out, n)) || (path == 1 && pixel_floor_levels_avx2(p, v, out, n)))
        return;
    pixel_floor_levels_portable(p, v, out, n);
}

static int params_of(const char *name, const nrm_scene *s, floor_params *p)
{
    for (size_t i = 1; i < s->mesh_count; i++)
        if (s->meshes[i].material != s->meshes[0].material) {
            fprintf(stderr, "pixel_floor: %s: one material only\n", name);
            return -1;
        }
    if (s->light_count != 1 || s->lights[0].type != NRM_LIGHT_DIRECTIONAL) {
        fprintf(stderr, "pixel_floor: %s: one directional light only\n", name);
        return -1;
    }
    const nrm_light *l = &s->lights[0];
    const nrm_material *m = &s->materials[s->meshes[0].material];
    float inv[16];
    if (!nrm_mat4_invert(inv, s->camera.view)) {
        fprintf(stderr, "pixel_floor: %s: a singular view\n", name);
        return -1;
    }
    nrm_vec3 eye = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
    const float e[3] = {eye.x, eye.y, eye.z}, ld[3] = {-l->direction.x, -l->direction.y, -l->direction.z};
    for (int k = 0; k < 3; k++) {
        p->eye[k] = e[k]; p->l[k] = ld[k]; p->lc[k] = l->color[k];
        p->ka[k] = m->ambient[k]; p->kd[k] = m->diffuse[k]; p->ks[k] = m->specular[k];
    }
    p->shininess = m->shininess;
    p->specular = nrm_material_has_specular(m);
    return 0;
}

/* The frame with options o into a new framebuffer of flags; NULL on failure. */
static nrm_framebuffer *draw(const nrm_scene *s, int w, int h, unsigned flags, const nrm_raster_options *o,
                             nrm_render_stats *st)
{
    nrm_framebuffer *fb = nrm_framebuffer_create_with(w, h, flags);
    if (fb && nrm_render(s, o, fb, st) != NRM_OK) {
        nrm_framebuffer_destroy(fb);
        fb = NULL;
    }
    return fb;
}

int floor_frame_make(const char *name, const nrm_scene *s, int w, int h, floor_frame *f)
{
    memset(f, 0, sizeof *f);
    if (params_of(name, s, &f->prm))
        return -1;
    floor_srgb_tables(&f->prm, f->threshold);
    nrm_raster_options o = nrm_raster_defaults();
    nrm_render_stats st;
    nrm_framebuffer *lerp = NULL, *cls = draw(s, w, h, NRM_FB_COLOR_SRGB8, &o, &st);
    o.unnormalized = 1;
    if (cls)
        lerp = draw(s, w, h, NRM_FB_COLOR_FLOAT | NRM_FB_NORMALS, &o, NULL);
    float proj[16], vp[16], inv[16];
    nrm_render_projection(s, w, h, proj);
    nrm_mat4_mul(vp, proj, s->camera.view);
    int ok = lerp && nrm_mat4_invert(inv, vp);
    const float *depth = ok ? nrm_framebuffer_depth(lerp) : NULL, *nrm = ok ? nrm_framebuffer_normals(lerp) : NULL;
    size_t npx = (size_t)w * (size_t)h, n = 0;
    for (size_t i = 0; ok && i < npx; i++)
        n += depth[i] < 1.0f;
    size_t padded = (n + 15) / 16 * 16;
    for (int k = 0; ok && k < 7; k++)
        ok = (f->a[k] = malloc((padded ? padded : 16) * sizeof(float))) != NULL;
    ok = ok && (f->ref = malloc(3 * (n ? n : 1))) != NULL;
    if (!ok) {
        fprintf(stderr, "pixel_floor: %s at %dx%d: %s\n", name, w, h, cls && lerp ? "out of memory" : "the frame failed");
        nrm_framebuffer_destroy(cls);
        nrm_framebuffer_destroy(lerp);
        floor_frame_free(f);
        return -1;
    }
    const uint8_t *srgb = nrm_framebuffer_srgb8(cls);
    size_t j = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            if (!(depth[i] < 1.0f))
                continue;
            /* q = inv (ndc, 1) is (P/w, 1/w) itself: (P, 1) = w q and (ndc, 1) = VP (P, 1) / w */
            const double c[4] = {2.0 * (x + 0.5) / w - 1.0, 1.0 - 2.0 * (y + 0.5) / h, 2.0 * depth[i] - 1.0, 1.0};
            for (int k = 0; k < 3; k++)
                f->a[k][j] = nrm[3 * i + k];
            for (int r = 0; r < 4; r++)
                f->a[3 + r][j] = (float)(inv[r] * c[0] + inv[4 + r] * c[1] + inv[8 + r] * c[2] + inv[12 + r] * c[3]);
            memcpy(f->ref + 3 * j, srgb + 3 * i, 3);
            j++;
        }
    for (size_t i = n; i < padded; i++)
        for (int k = 0; k < 7; k++)
            f->a[k][i] = n ? f->a[k][n - 1] : 1.0f;
    f->px = (floor_pixels){f->a[0], f->a[1], f->a[2], f->a[3], f->a[4], f->a[5], f->a[6], padded};
    f->covered = n;
    f->shaded = st.pixels_shaded;
    nrm_framebuffer_destroy(cls);
    nrm_framebuffer_destroy(lerp);
    return 0;
}

void floor_frame_free(floor_frame *f)
{
    for (int k = 0; k < 7; k++)
        free(f->a[k]);
    free(f->ref);
    memset(f, 0, sizeof *f);
}

size_t floor_frame_equal(const floor_frame *f, const uint8_t *rgb, int *worst)
{
    size_t equal = 0;
    *worst = 0;
    for (size_t i = 0; i < 3 * f->covered; i += 3) {
        int same = 1;
        for (int k = 0; k < 3; k++) {
            int d = abs((int)rgb[i + k] - (int)f->ref[i + k]);
            *worst = d > *worst ? d : *worst;
            same = same && d == 0;
        }
        equal += same;
    }
    return equal;
}
