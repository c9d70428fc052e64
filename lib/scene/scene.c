/* scene.c - building and framing a scene. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nrm/mat4.h"
#include "nrm/normalize.h"
#include "nrm/scene.h"

nrm_scene *nrm_scene_create(void) { return calloc(1, sizeof(nrm_scene)); }

void nrm_scene_destroy(nrm_scene *s)
{
    if (!s)
        return;
    for (size_t i = 0; i < s->mesh_count; i++) {
        free(s->meshes[i].positions);
        free(s->meshes[i].normals);
        free(s->meshes[i].indices);
    }
    free(s->meshes);
    free(s->materials);
    free(s->lights);
    free(s);
}

/* Room for element n of an array of n elements of size sz; NULL when out of
 * memory.  The capacity doubles at each power of two, so it follows from n
 * alone (the next power of two at or above it) and adding N elements costs
 * O(N) copies, not O(N^2): 10^4 instances used to take 30 s under ASan. */
static void *grow(void *p, size_t n, size_t sz)
{
    if (n & (n - 1))
        return p; /* not a power of two: the last doubling left room */
    return realloc(p, (n ? 2 * n : 1) * sz);
}

nrm_status nrm_scene_add_mesh(nrm_scene *s, const float *positions, const float *normals, size_t vertex_count,
                              const uint32_t *indices, size_t triangle_count, const float model[16],
                              uint32_t material)
{
    if (!s || !positions || !indices || !model || vertex_count == 0 || triangle_count == 0 ||
        material >= s->material_count)
        return NRM_E_ARG;
    if (vertex_count > NRM_SCENE_MAX_VERTICES || triangle_count > NRM_SCENE_MAX_TRIANGLES)
        return NRM_E_RANGE;
    for (size_t i = 0; i < 3 * vertex_count; i++)
        if (!isfinite(positions[i]) || (normals && !isfinite(normals[i])))
            return NRM_E_ARG;
    for (size_t i = 0; i < 3 * triangle_count; i++)
        if (indices[i] >= vertex_count)
            return NRM_E_ARG;
    for (int i = 0; i < 16; i++)
        if (!isfinite(model[i]))
            return NRM_E_ARG;
    nrm_mesh m = {0};
    m.positions = malloc(3 * vertex_count * sizeof(float));
    m.normals = calloc(3 * vertex_count, sizeof(float));
    m.indices = malloc(3 * triangle_count * sizeof(uint32_t));
    nrm_mesh *arr = grow(s->meshes, s->mesh_count, sizeof *arr);
    if (arr)
        s->meshes = arr;
    if (!m.positions || !m.normals || !m.indices || !arr) {
        free(m.positions); free(m.normals); free(m.indices);
        return NRM_E_NOMEM;
    }
    memcpy(m.positions, positions, 3 * vertex_count * sizeof(float));
    if (normals)
        memcpy(m.normals, normals, 3 * vertex_count * sizeof(float));
    memcpy(m.indices, indices, 3 * triangle_count * sizeof(uint32_t));
    memcpy(m.model, model, sizeof m.model);
    m.vertex_count = vertex_count;
    m.triangle_count = triangle_count;
    m.material = material;
    s->meshes[s->mesh_count++] = m;
    return NRM_OK;
}

static int finite3(const float v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

nrm_status nrm_scene_add_material(nrm_scene *s, const nrm_material *m)
{
    if (!s || !m || !finite3(m->ambient) || !finite3(m->diffuse) || !finite3(m->specular) || !(m->shininess >= 0) ||
        !isfinite(m->shininess))
        return NRM_E_ARG;
    nrm_material *arr = grow(s->materials, s->material_count, sizeof *arr);
    if (!arr)
        return NRM_E_NOMEM;
    s->materials = arr;
    s->materials[s->material_count++] = *m;
    return NRM_OK;
}

nrm_status nrm_scene_add_light(nrm_scene *s, const nrm_light *l)
{
    if (!s || !l || !finite3(l->color))
        return NRM_E_ARG;
    const nrm_vec3 d = l->direction;
    int directional_ok = nrm_v3_finite(d) && (d.x != 0 || d.y != 0 || d.z != 0);
    if (l->type == NRM_LIGHT_DIRECTIONAL ? !directional_ok : l->type != NRM_LIGHT_POINT || !nrm_v3_finite(l->position))
        return NRM_E_ARG;
    nrm_light *arr = grow(s->lights, s->light_count, sizeof *arr);
    if (!arr)
        return NRM_E_NOMEM;
    s->lights = arr;
    s->lights[s->light_count++] = *l;
    return NRM_OK;
}

int nrm_mesh_back_sign(const nrm_scene *s, const nrm_mesh *m)
{
    if (!s->materials[m->material].single_sided)
        return 0;
    return nrm_mat4_det3(m->model) < 0 ? -1 : 1;
}

int nrm_scene_bounds(const nrm_scene *s, nrm_vec3 *lo, nrm_vec3 *hi)
{
    int any = 0;
    for (size_t i = 0; i < s->mesh_count; i++) {
        const nrm_mesh *m = &s->meshes[i];
        for (size_t v = 0; v < m->vertex_count; v++) {
            nrm_vec3 p = nrm_mat4_point(m->model, nrm_v3(m->positions[3 * v], m->positions[3 * v + 1], m->positions[3 * v + 2]));
            if (!any) { *lo = *hi = p; any = 1; }
            lo->x = fminf(lo->x, p.x); lo->y = fminf(lo->y, p.y); lo->z = fminf(lo->z, p.z);
            hi->x = fmaxf(hi->x, p.x); hi->y = fmaxf(hi->y, p.y); hi->z = fmaxf(hi->z, p.z);
        }
    }
    return any;
}

size_t nrm_scene_triangle_count(const nrm_scene *s)
{
    size_t n = 0;
    for (size_t i = 0; i < s->mesh_count; i++)
        n += s->meshes[i].triangle_count;
    return n;
}

nrm_status nrm_scene_frame_camera(nrm_scene *s)
{
    nrm_vec3 lo, hi;
    if (!s || !nrm_scene_bounds(s, &lo, &hi))
        return NRM_E_ARG;
    nrm_vec3 c = nrm_v3_scale(nrm_v3_add(lo, hi), 0.5f);
    nrm_vec3 ext = nrm_v3_sub(hi, lo);
    float r = 0.5f * sqrtf(nrm_v3_dot(ext, ext));
    if (!(r > 0.0f))
        r = 1.0f;
    float yfov = (float)(M_PI / 4);
    float dist = 1.1f * r / sinf(0.5f * yfov);
    nrm_vec3 dir = nrm_normalize_robust(nrm_v3(0.45f, 0.35f, 1.0f));
    nrm_vec3 eye = nrm_v3_add(c, nrm_v3_scale(dir, dist));
    if (!isfinite(dist) || !nrm_v3_finite(eye) || !nrm_v3_finite(c))
        return NRM_E_RANGE; /* bounds too large for float: no camera can frame them */
    if (!nrm_mat4_look_at(s->camera.view, eye, c, nrm_v3(0, 1, 0)))
        return NRM_E_ARG;
    s->camera.yfov = yfov;
    s->camera.znear = fmaxf(dist - 1.5f * r, 1e-3f * dist);
    s->camera.zfar = dist + 1.5f * r;
    s->has_camera = 1;
    return NRM_OK;
}

nrm_status nrm_scene_add_default_light(nrm_scene *s)
{
    if (!s || !s->has_camera)
        return NRM_E_ARG;
    /* from over the viewer's left shoulder: eye-space direction (1, -1, -1.5) */
    float inv[16];
    if (!nrm_mat4_invert(inv, s->camera.view))
        return NRM_E_ARG;
    nrm_light l = {NRM_LIGHT_DIRECTIONAL, {1, 1, 1}, nrm_v3(0, 0, 0),
                   nrm_normalize_robust(nrm_mat4_dir(inv, nrm_v3(1.0f, -1.0f, -1.5f)))};
    return nrm_scene_add_light(s, &l);
}
