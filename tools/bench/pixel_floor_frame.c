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

/* 4x4 inverse in double, column-major (cofactors); 0 if singular. */
static int invert4(double o[16], const float m[16])
{
    double a[16], inv[16];
    for (int i = 0; i < 16; i++) a[i] = m[i];
    inv[0] = a[5] * a[10] * a[15] - a[5] * a[11] * a[14] - a[9] * a[6] * a[15] + a[9] * a[7] * a[14] + a[13] * a[6] * a[11] - a[13] * a[7] * a[10];
    inv[4] = -a[4] * a[10] * a[15] + a[4] * a[11] * a[14] + a[8] * a[6] * a[15] - a[8] * a[7] * a[14] - a[12] * a[6] * a[11] + a[12] * a[7] * a[10];
    inv[8] = a[4] * a[9] * a[15] - a[4] * a[11] * a[13] - a[8] * a[5] * a[15] + a[8] * a[7] * a[13] + a[12] * a[5] * a[11] - a[12] * a[7] * a[9];
    inv[12] = -a[4] * a[9] * a[14] + a[4] * a[10] * a[13] + a[8] * a[5] * a[14] - a[8] * a[6] * a[13] - a[12] * a[5] * a[10] + a[12] * a[6] * a[9];
    inv[1] = -a[1] * a[10] * a[15] + a[1] * a[11] * a[14] + a[9] * a[2] * a[15] - a[9] * a[3] * a[14] - a[13] * a[2] * a[11] + a[13] * a[3] * a[10];
    inv[5] = a[0] * a[10] * a[15] - a[0] * a[11] * a[14] - a[8] * a[2] * a[15] + a[8] * a[3] * a[14] + a[12] * a[2] * a[11] - a[12] * a[3] * a[10];
    inv[9] = -a[0] * a[9] * a[15] + a[0] * a[11] * a[13] + a[8] * a[1] * a[15] - a[8] * a[3] * a[13] - a[12] * a[1] * a[11] + a[12] * a[3] * a[9];
    inv[13] = a[0] * a[9] * a[14] - a[0] * a[10] * a[13] - a[8] * a[1] * a[14] + a[8] * a[2] * a[13] + a[12] * a[1] * a[10] - a[12] * a[2] * a[9];
    inv[2] = a[1] * a[6] * a[15] - a[1] * a[7] * a[14] - a[5] * a[2] * a[15] + a[5] * a[3] * a[14] + a[13] * a[2] * a[7] - a[13] * a[3] * a[6];
    inv[6] = -a[0] * a[6] * a[15] + a[0] * a[7] * a[14] + a[4] * a[2] * a[15] - a[4] * a[3] * a[14] - a[12] * a[2] * a[7] + a[12] * a[3] * a[6];
    inv[10] = a[0] * a[5] * a[15] - a[0] * a[7] * a[13] - a[4] * a[1] * a[15] + a[4] * a[3] * a[13] + a[12] * a[1] * a[7] - a[12] * a[3] * a[5];
    inv[14] = -a[0] * a[5] * a[14] + a[0] * a[6] * a[13] + a[4] * a[1] * a[14] - a[4] * a[2] * a[13] - a[12] * a[1] * a[6] + a[12] * a[2] * a[5];
    inv[3] = -a[1] * a[6] * a[11] + a[1] * a[7] * a[10] + a[5] * a[2] * a[11] - a[5] * a[3] * a[10] - a[9] * a[2] * a[7] + a[9] * a[3] * a[6];
    inv[7] = a[0] * a[6] * a[11] - a[0] * a[7] * a[10] - a[4] * a[2] * a[11] + a[4] * a[3] * a[10] + a[8] * a[2] * a[7] - a[8] * a[3] * a[6];
    inv[11] = -a[0] * a[5] * a[11] + a[0] * a[7] * a[9] + a[4] * a[1] * a[11] - a[4] * a[3] * a[9] - a[8] * a[1] * a[7] + a[8] * a[3] * a[5];
    inv[15] = a[0] * a[5] * a[10] - a[0] * a[6] * a[9] - a[4] * a[1] * a[10] + a[4] * a[2] * a[9] + a[8] * a[1] * a[6] - a[8] * a[2] * a[5];
    double det = a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12];
    if (det == 0)
        return 0;
    for (int i = 0; i < 16; i++) o[i] = inv[i] / det;
    return 1;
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
    float proj[16], vp[16];
    double inv[16];
    nrm_render_projection(s, w, h, proj);
    nrm_mat4_mul(vp, proj, s->camera.view);
    int ok = lerp && invert4(inv, vp);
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
            double c[4] = {2.0 * (x + 0.5) / w - 1.0, 1.0 - 2.0 * (y + 0.5) / h, 2.0 * depth[i] - 1.0, 1.0}, P[4];
            for (int r = 0; r < 4; r++)
                P[r] = inv[r] * c[0] + inv[4 + r] * c[1] + inv[8 + r] * c[2] + inv[12 + r] * c[3];
            double X = P[0] / P[3], Y = P[1] / P[3], Z = P[2] / P[3];
            double cw = vp[3] * X + vp[7] * Y + vp[11] * Z + vp[15], iw = 1.0 / cw; /* clip w */
            const double v[7] = {nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2], X * iw, Y * iw, Z * iw, iw};
            for (int k = 0; k < 7; k++)
                f->a[k][j] = (float)v[k];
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
