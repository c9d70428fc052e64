/* test_mesh_normals.c - face and vertex normals, each weighting against a
 * value worked out by hand, creases, and degenerate faces. */
#include <stdlib.h>
#include "nrm/mat4.h"
#include "nrm/mesh_normals.h"
#include "testing.h"

/* The unit cube on 8 shared corners, two triangles a face (outward). */
static nrm_scene *cube(void)
{
    float p[24];
    for (int i = 0; i < 8; i++) {
        p[3 * i] = i & 1 ? 1.0f : -1.0f;
        p[3 * i + 1] = i & 2 ? 1.0f : -1.0f;
        p[3 * i + 2] = i & 4 ? 1.0f : -1.0f;
    }
    static const uint32_t f[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    uint32_t ix[36];
    for (int i = 0; i < 6; i++) {
        const uint32_t t[6] = {f[i][0], f[i][1], f[i][2], f[i][0], f[i][2], f[i][3]};
        for (int k = 0; k < 6; k++) ix[6 * i + k] = t[k];
    }
    nrm_scene *s = nrm_scene_create();
    nrm_material m = {{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 1, 0};
    float id[16];
    nrm_mat4_identity(id);
    assert_int_equal(nrm_scene_add_material(s, &m), NRM_OK);
    assert_int_equal(nrm_scene_add_mesh(s, p, NULL, 8, ix, 12, id, 0), NRM_OK);
    return s;
}

static double corner_error(const nrm_mesh *m)
{
    double worst = 0;
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float *p = m->positions + 3 * v, *n = m->normals + 3 * v;
        nrm_dvec3 a = {n[0], n[1], n[2]}, b = {p[0], p[1], p[2]}; /* the corner's diagonal */
        worst = fmax(worst, nrm_dangle(a, b));
    }
    return worst;
}

static void test_face_normal_is_seed_eq3(void **state)
{
    (void)state;
    nrm_vec3 n = nrm_face_normal(nrm_v3(0, 0, 0), nrm_v3(2, 0, 0), nrm_v3(0, 3, 0));
    /* (v1-v2) x (v2-v3) = (-2,0,0) x (2,-3,0) = (0,0,6): twice the area 3 */
    assert_true(n.x == 0 && n.y == 0 && n.z == 6);
}

/* At a cube corner three faces meet at 90 deg each, split into 1 or 2
 * triangles: angle weighting gives the diagonal exactly whatever the
 * triangulation; uniform (per triangle) weighting does not. */
static void test_angle_weighting_ignores_triangulation(void **state)
{
    (void)state;
    nrm_scene *s = cube();
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_ANGLE, M_PI), NRM_OK);
    assert_int_equal(s->meshes[0].vertex_count, 8);
    assert_le(corner_error(&s->meshes[0]), 1e-6, "angle-weighted corner");
    nrm_scene_destroy(s);
    s = cube();
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_UNIFORM, M_PI), NRM_OK);
    assert_true(corner_error(&s->meshes[0]) > 0.1); /* some corners count a face twice */
    nrm_scene_destroy(s);
    s = cube();
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_AREA, M_PI), NRM_OK);
    assert_true(corner_error(&s->meshes[0]) > 0.1); /* each face's area split unevenly per corner */
    nrm_scene_destroy(s);
}

static void check_axis_normals(const nrm_mesh *m)
{
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float *n = m->normals + 3 * v;
        int ones = (fabsf(n[0]) == 1.0f) + (fabsf(n[1]) == 1.0f) + (fabsf(n[2]) == 1.0f);
        int zeros = (n[0] == 0.0f) + (n[1] == 0.0f) + (n[2] == 0.0f);
        assert_true(ones == 1 && zeros == 2);
    }
}

/* A 30 deg crease keeps every cube edge hard: 24 vertices, face normals. */
static void test_crease_and_flat(void **state)
{
    (void)state;
    nrm_scene *s = cube();
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_ANGLE, 30 * M_PI / 180), NRM_OK);
    assert_int_equal(s->meshes[0].vertex_count, 24);
    check_axis_normals(&s->meshes[0]);
    nrm_scene_destroy(s);
    s = cube();
    assert_int_equal(nrm_mesh_flat_normals(&s->meshes[0]), NRM_OK);
    assert_int_equal(s->meshes[0].vertex_count, 24);
    check_axis_normals(&s->meshes[0]);
    /* what they refuse, leaving the mesh as it was */
    assert_int_equal(nrm_mesh_flat_normals(NULL), NRM_E_ARG);
    assert_int_equal(nrm_mesh_smooth_normals(NULL, NRM_WEIGHT_ANGLE, M_PI), NRM_E_ARG);
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], (nrm_normal_weight)9, M_PI), NRM_E_ARG);
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_ANGLE, NAN), NRM_E_ARG);
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_ANGLE, -0.1), NRM_E_ARG);
    assert_int_equal(s->meshes[0].vertex_count, 24);
    check_axis_normals(&s->meshes[0]);
    nrm_scene_destroy(s);
}

/* A fan around the origin: a big face tilted +x and a small face tilted -x.
 * Area weighting leans toward the big one by exactly its share of the area. */
static void test_area_weighting_and_degenerate_faces(void **state)
{
    (void)state;
    /* triangles (0, 1, 2) in the plane z = 0.5 x (big) and (0, 3, 4) in z = -0.5 x (small) */
    const float p[] = {0, 0, 0, 2, 0, 1, 0, 2, 0, 0, 1, 0, -1, 0, 0.5f,
                       0, 0, 0, 0, 0, 0}; /* and a zero-area triangle (0, 5, 6) */
    const uint32_t ix[] = {0, 1, 2, 0, 3, 4, 0, 5, 6};
    nrm_scene *s = nrm_scene_create();
    nrm_material m = {{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 1, 0};
    float id[16];
    nrm_mat4_identity(id);
    nrm_scene_add_material(s, &m);
    assert_int_equal(nrm_scene_add_mesh(s, p, NULL, 7, ix, 3, id, 0), NRM_OK);
    assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_AREA, M_PI), NRM_OK);
    /* face normals (-0.5, 0, 1)/|.| with area 2|.|/2 ... by hand: n1 = (-1,0,2) area sqrt5, n2 = (1,0,2)/... */
    nrm_dvec3 n1 = {-1, 0, 2}, n2 = {1, 0, 2};
    double a1 = 0.5 * 2 * 2 * sqrt(1.25), a2 = 0.5 * 1 * 1 * sqrt(1.25);
    nrm_dvec3 want = {a1 * n1.x / sqrt(5) + a2 * n2.x / sqrt(5), 0, a1 * n1.z / sqrt(5) + a2 * n2.z / sqrt(5)};
    const nrm_mesh *me = &s->meshes[0];
    int found = 0;
    for (size_t v = 0; v < me->vertex_count; v++) {
        const float *q = me->positions + 3 * v, *n = me->normals + 3 * v;
        assert_true(isfinite(n[0]) && isfinite(n[1]) && isfinite(n[2]));
        if (q[0] == 0 && q[1] == 0 && q[2] == 0) { /* the shared corner: the zero-area face has no vote */
            assert_le(nrm_dangle((nrm_dvec3){n[0], n[1], n[2]}, want), 1e-6, "area-weighted");
            found++;
        }
    }
    assert_int_equal(found, 1); /* all corners at the origin weld: the degenerate face took the same normal */
    nrm_scene_destroy(s);
}

/* Max's weights are exact for a sphere: better than uniform on a coarse one. */
static void test_max_weighting_on_a_sphere(void **state)
{
    (void)state;
    enum { NU = 7, NV = 5 };
    float p[3 * (NU * (NV - 1) + 2)];
    uint32_t ix[3 * 2 * NU * (NV - 1)];
    size_t nv = 0, nt = 0;
    for (int j = 1; j < NV; j++)
        for (int i = 0; i < NU; i++) {
            double th = 2 * M_PI * (i + 0.37 * (j % 2)) / NU, ph = M_PI * j / NV - M_PI / 2;
            p[3 * nv] = (float)(cos(ph) * sin(th)); p[3 * nv + 1] = (float)sin(ph); p[3 * nv + 2] = (float)(cos(ph) * cos(th));
            nv++;
        }
    uint32_t south = (uint32_t)nv++, north = (uint32_t)nv++;
    p[3 * south] = 0; p[3 * south + 1] = -1; p[3 * south + 2] = 0;
    p[3 * north] = 0; p[3 * north + 1] = 1; p[3 * north + 2] = 0;
    for (int j = 0; j + 1 < NV - 1; j++)
        for (int i = 0; i < NU; i++) {
            uint32_t a = (uint32_t)(j * NU + i), b = (uint32_t)(j * NU + (i + 1) % NU), c = a + NU, d = b + NU;
            ix[3 * nt] = a; ix[3 * nt + 1] = b; ix[3 * nt + 2] = d; nt++;
            ix[3 * nt] = a; ix[3 * nt + 1] = d; ix[3 * nt + 2] = c; nt++;
        }
    for (int i = 0; i < NU; i++) {
        ix[3 * nt] = south; ix[3 * nt + 1] = (uint32_t)((i + 1) % NU); ix[3 * nt + 2] = (uint32_t)i; nt++;
        uint32_t top = (uint32_t)((NV - 2) * NU);
        ix[3 * nt] = north; ix[3 * nt + 1] = top + (uint32_t)i; ix[3 * nt + 2] = top + (uint32_t)((i + 1) % NU); nt++;
    }
    double err[4];
    for (int w = 0; w < 4; w++) {
        nrm_scene *s = nrm_scene_create();
        nrm_material m = {{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 1, 0};
        float id[16];
        nrm_mat4_identity(id);
        nrm_scene_add_material(s, &m);
        assert_int_equal(nrm_scene_add_mesh(s, p, NULL, nv, ix, nt, id, 0), NRM_OK);
        assert_int_equal(nrm_mesh_smooth_normals(&s->meshes[0], (nrm_normal_weight)w, M_PI), NRM_OK);
        err[w] = corner_error(&s->meshes[0]); /* on a unit sphere the position is the true normal */
        nrm_scene_destroy(s);
    }
    print_message("coarse sphere, worst normal error (deg): uniform %.3g, area %.3g, angle %.3g, max %.3g\n",
                  err[0] * 180 / M_PI, err[1] * 180 / M_PI, err[2] * 180 / M_PI, err[3] * 180 / M_PI);
    assert_le(err[3], 1e-5, "Max 1999 weights are exact on a sphere");
    assert_true(err[0] > 100 * err[3]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_face_normal_is_seed_eq3),
        cmocka_unit_test(test_angle_weighting_ignores_triangulation),
        cmocka_unit_test(test_crease_and_flat),
        cmocka_unit_test(test_area_weighting_and_degenerate_faces),
        cmocka_unit_test(test_max_weighting_on_a_sphere),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
