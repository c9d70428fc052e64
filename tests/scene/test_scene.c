/* test_scene.c - glTF loading: every scene in data/ with its counts and
 * normals checked against independent computation, the malformed files and
 * hand-made broken ones rejected cleanly, and save/load round trips. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "io/gltf_io.h"
#include "input/scene_shapes.h"
#include "nrm/mat4.h"
#include "nrm/mesh_normals.h"
#include "testing.h"

static nrm_scene *load_ok(const char *path)
{
    nrm_scene *s;
    gltf_report r;
    char err[256];
    nrm_status st = gltf_load(path, &s, &r, err, sizeof err);
    if (st != NRM_OK)
        fail_msg("%s: %s", path, err);
    return s;
}

static nrm_vec3 P(const nrm_mesh *m, size_t i) { return nrm_v3(m->positions[3 * i], m->positions[3 * i + 1], m->positions[3 * i + 2]); }
static nrm_vec3 N(const nrm_mesh *m, size_t i) { return nrm_v3(m->normals[3 * i], m->normals[3 * i + 1], m->normals[3 * i + 2]); }
static double angle(nrm_vec3 a, nrm_vec3 b) { return nrm_dangle((nrm_dvec3){a.x, a.y, a.z}, (nrm_dvec3){b.x, b.y, b.z}); }

/* Every vertex normal is unit and on the front side of every face that uses it
 * (up to max_angle from the face normal). */
static void check_normals_agree_with_faces(const char *name, const nrm_mesh *m, double max_angle)
{
    for (size_t v = 0; v < m->vertex_count; v++)
        assert_le(fabs(len3(N(m, v)) - 1.0), 1e-6, name);
    for (size_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *ix = m->indices + 3 * t;
        nrm_vec3 f = nrm_face_normal(P(m, ix[0]), P(m, ix[1]), P(m, ix[2]));
        for (int k = 0; k < 3; k++)
            if (!(angle(f, N(m, ix[k])) <= max_angle))
                fail_msg("%s: triangle %zu corner %d: normal %.3g deg from its face", name, t, k,
                         angle(f, N(m, ix[k])) * 180 / M_PI);
    }
}

/* nrm_scene_add_mesh() takes a good mesh and refuses, with NRM_E_ARG and
 * nothing added, each documented bad argument: NULL arrays, zero counts, an
 * index past the vertices, a material not yet added, and a NaN or an
 * infinity in the positions, the normals or the model. */
static void test_add_mesh_arguments(void **state)
{
    (void)state;
    nrm_scene *s = nrm_scene_create();
    nrm_material mat = {{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1, 0};
    assert_int_equal(nrm_scene_add_material(s, &mat), NRM_OK);
    float id[16], pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, nrm[9] = {0, 0, 1, 0, 0, 2, 0, 0, 1};
    nrm_mat4_identity(id);
    const uint32_t ix[3] = {0, 1, 2}, bad_ix[3] = {0, 1, 3};
    assert_int_equal(nrm_scene_add_mesh(NULL, pos, nrm, 3, ix, 1, id, 0), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_mesh(s, NULL, nrm, 3, ix, 1, id, 0), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 3, NULL, 1, id, 0), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 3, ix, 1, NULL, 0), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 0, ix, 1, id, 0), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 3, ix, 0, id, 0), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 3, bad_ix, 1, id, 0), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 3, ix, 1, id, 1), NRM_E_ARG);
    const float specials[3] = {NAN, INFINITY, -INFINITY};
    for (int k = 0; k < 3; k++) {
        float p2[9], n2[9], m2[16];
        memcpy(p2, pos, sizeof p2);
        memcpy(n2, nrm, sizeof n2);
        memcpy(m2, id, sizeof m2);
        p2[4] = specials[k];
        assert_int_equal(nrm_scene_add_mesh(s, p2, nrm, 3, ix, 1, id, 0), NRM_E_ARG);
        n2[7] = specials[k];
        assert_int_equal(nrm_scene_add_mesh(s, pos, n2, 3, ix, 1, id, 0), NRM_E_ARG);
        m2[13] = specials[k];
        assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 3, ix, 1, m2, 0), NRM_E_ARG);
    }
    assert_int_equal(s->mesh_count, 0);
    assert_int_equal(nrm_scene_add_mesh(s, pos, nrm, 3, ix, 1, id, 0), NRM_OK);
    assert_int_equal(nrm_scene_add_mesh(s, pos, NULL, 3, ix, 1, id, 0), NRM_OK);
    assert_int_equal(s->mesh_count, 2);
    nrm_scene_destroy(s);
}

/* Materials and lights refuse what no renderer can draw, as meshes do; the
 * matrix helpers refuse non-finite input. */
static void test_materials_lights_and_matrices(void **state)
{
    (void)state;
    nrm_scene *s = nrm_scene_create();
    const float specials[3] = {NAN, INFINITY, -INFINITY};
    nrm_material ok = {{0.1f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.5f}, {0.2f, 0.2f, 0.2f}, 32, 1};
    nrm_light dir = {NRM_LIGHT_DIRECTIONAL, {1, 1, 1}, {0, 0, 0}, {0, 0, -1}};
    nrm_light point = {NRM_LIGHT_POINT, {1, 1, 1}, {1, 2, 3}, {0, 0, 0}};
    assert_int_equal(nrm_scene_add_material(NULL, &ok), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_light(s, NULL), NRM_E_ARG);
    for (int k = 0; k < 3; k++) {
        nrm_material m = ok;
        m.specular[2] = specials[k];
        assert_int_equal(nrm_scene_add_material(s, &m), NRM_E_ARG);
        m = ok;
        m.shininess = specials[k];
        assert_int_equal(nrm_scene_add_material(s, &m), NRM_E_ARG);
        nrm_light l = dir;
        l.color[1] = specials[k];
        assert_int_equal(nrm_scene_add_light(s, &l), NRM_E_ARG);
        l = dir;
        l.direction.y = specials[k];
        assert_int_equal(nrm_scene_add_light(s, &l), NRM_E_ARG);
        l = point;
        l.position.z = specials[k];
        assert_int_equal(nrm_scene_add_light(s, &l), NRM_E_ARG);
        l = point;
        l.direction.x = specials[k]; /* a point light has no direction */
        assert_int_equal(nrm_scene_add_light(s, &l), NRM_OK);
    }
    nrm_material neg = ok;
    neg.shininess = -1;
    assert_int_equal(nrm_scene_add_material(s, &neg), NRM_E_ARG);
    nrm_light zero = dir, unknown = dir;
    zero.direction = nrm_v3(0, 0, 0);
    unknown.type = (nrm_light_type)7;
    assert_int_equal(nrm_scene_add_light(s, &zero), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_light(s, &unknown), NRM_E_ARG);
    assert_int_equal(nrm_scene_add_material(s, &ok), NRM_OK);
    assert_int_equal(nrm_scene_add_light(s, &dir), NRM_OK);
    assert_int_equal(s->material_count, 1);
    assert_int_equal(s->light_count, 4);
    nrm_scene_destroy(s);
    /* the matrices */
    float id[16], out[16], nm[9];
    nrm_mat4_identity(id);
    for (int k = 0; k < 3; k++) {
        float m[16];
        memcpy(m, id, sizeof m);
        m[5] = specials[k];
        out[0] = 42;
        assert_int_equal(nrm_mat4_invert(out, m), 0);
        assert_int_equal(nrm_mat4_normal_matrix(nm, m), 0);
        assert_true(out[0] == 42); /* untouched */
        assert_int_equal(nrm_mat4_look_at(out, nrm_v3(specials[k], 0, 5), nrm_v3(0, 0, 0), nrm_v3(0, 1, 0)), 0);
        assert_int_equal(nrm_mat4_look_at(out, nrm_v3(0, 0, 5), nrm_v3(0, 0, 0), nrm_v3(0, specials[k], 0)), 0);
    }
    assert_int_equal(nrm_mat4_invert(out, id), 1);
    assert_int_equal(nrm_mat4_look_at(out, nrm_v3(0, 0, 5), nrm_v3(0, 0, 0), nrm_v3(0, 1, 0)), 1);
    assert_int_equal(nrm_mat4_look_at(out, nrm_v3(0, 0, 5), nrm_v3(0, 0, 0), nrm_v3(0, 0, 1)), 0); /* up along the view */
}

/* Counts from the generators' closed forms and, for the Khronos models, from
 * their accessors as Python's json module reads them. */
static void test_every_scene_in_data(void **state)
{
    (void)state;
    const struct { const char *file; size_t v, t; double face_angle_deg; } sc[] = {
        {"data/sphere-coarse.gltf", 9 * 5, 8 * 2 * 2 + 2 * 8, 50}, {"data/sphere-fine.gltf", 97 * 49, 96 * 46 * 2 + 2 * 96, 5},
        {"data/torus.gltf", 65 * 33, 64 * 32 * 2, 8},          {"data/torus-1k.gltf", 32 * 16, 32 * 16 * 2, 16},          {"data/paper-surface.gltf", 33 * 33, 32 * 32 * 2, 6},
        {"data/cube-hard.gltf", 24, 12, 1e-4},                 {"data/big-triangles.gltf", 4, 2, 40.01},
        {"data/near-parallel.gltf", 4, 2, 0.01},               {"data/near-antiparallel.gltf", 4, 2, 89.96},
        {"data/Box.glb", 24, 12, 1e-4},                        {"data/BoxVertexColors.gltf", 24, 12, 1e-4},
        {"data/RiggedSimple.gltf", 96, 188, 90}};
    for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
        nrm_scene *s = load_ok(sc[i].file);
        assert_int_equal(s->mesh_count, 1);
        if (s->meshes[0].vertex_count != sc[i].v || s->meshes[0].triangle_count != sc[i].t)
            fail_msg("%s: %zu vertices, %zu triangles; expected %zu, %zu", sc[i].file, s->meshes[0].vertex_count,
                     s->meshes[0].triangle_count, sc[i].v, sc[i].t);
        check_normals_agree_with_faces(sc[i].file, &s->meshes[0], sc[i].face_angle_deg * M_PI / 180);
        nrm_scene_destroy(s);
    }
}

/* Analytic normals, computed here from the positions alone. */
static void test_analytic_normals(void **state)
{
    (void)state;
    nrm_scene *s = load_ok("data/sphere-fine.gltf");
    const nrm_mesh *m = &s->meshes[0];
    for (size_t v = 0; v < m->vertex_count; v++)
        assert_le(angle(N(m, v), P(m, v)), 1e-6, "sphere normal = position");
    nrm_scene_destroy(s);
    s = load_ok("data/torus.gltf");
    m = &s->meshes[0];
    for (size_t v = 0; v < m->vertex_count; v++) { /* p - R * (its direction in the xz plane) */
        nrm_vec3 p = P(m, v);
        double r = sqrt((double)p.x * p.x + (double)p.z * p.z);
        nrm_vec3 n = nrm_v3((float)(p.x - p.x / r), p.y, (float)(p.z - p.z / r));
        assert_le(angle(N(m, v), n), 1e-5, "torus normal");
    }
    nrm_scene_destroy(s);
    s = load_ok("data/paper-surface.gltf");
    m = &s->meshes[0];
    for (size_t v = 0; v < m->vertex_count; v++) { /* s = x/2, t = sqrt(y): (-4t^2, -4s, 4t) */
        nrm_vec3 p = P(m, v);
        double ss = p.x / 2.0, t = sqrt(p.y);
        assert_le(angle(N(m, v), nrm_v3((float)(-4 * t * t), (float)(-4 * ss), (float)(4 * t))), 1e-5, "paper surface");
    }
    nrm_scene_destroy(s);
}

static void expect_rejected(const char *path, const char *needle)
{
    nrm_scene *s = (nrm_scene *)1;
    gltf_report r;
    char err[256] = "";
    nrm_status st = gltf_load(path, &s, &r, err, sizeof err);
    if (st == NRM_OK || s != NULL || !err[0] || strchr(err, '\n') || (needle && !strstr(err, needle)))
        fail_msg("%s: status %d, error '%s' (expected one line containing '%s')", path, st, err, needle ? needle : "");
}

static void test_malformed_files_rejected(void **state)
{
    (void)state;
    expect_rejected("tests/malformed/integer-out-of-bounds.gltf", NULL);
    expect_rejected("tests/malformed/invalid-buffer-index.gltf", NULL);
    expect_rejected("tests/malformed/invalid-buffer-view-index.gltf", NULL);
    expect_rejected("tests/malformed/invalid-primitive-indices.gltf", NULL);
    expect_rejected("tests/malformed/simpleTriangle.bin", NULL);
    /* input that controls recursion or expansion: refused before either */
    expect_rejected("tests/malformed/deep-nesting.gltf", "nests deeper than 64");
    expect_rejected("tests/malformed/deep-nesting.glb", "nests deeper than 64");
    expect_rejected("tests/malformed/dag-instances.gltf", "draws 1000000000 primitives");
    expect_rejected("tests/malformed/dag-empty-nodes.gltf", "scene is 5, out of range (1 scenes)"); /* was scene 0 */
    expect_rejected("tests/malformed/zero-byte-length.gltf", "buffers[0].byteLength is 0"); /* was a C++ exception's text */
    /* strict where the spec is, each case naming the field */
    expect_rejected("tests/malformed/glb-version-1.glb", "version 1");
    expect_rejected("tests/malformed/negative-byte-offset.gltf", "bufferViews[0].byteOffset");
    expect_rejected("tests/malformed/matrix-15.gltf", "nodes[0].matrix has 15 elements");
    expect_rejected("tests/malformed/matrix-projective.gltf", "nodes[0].matrix is not affine: its last row is 0.5 0 0 1"); /* was drawn affine */
    expect_rejected("tests/malformed/rotation-length-3.gltf", "nodes[0].rotation is not a unit quaternion: its length is 3.16228");
    expect_rejected("tests/malformed/asset-version-1.0.gltf", "asset.version is \"1.0\", not glTF 2's (2.0)");
    expect_rejected("tests/malformed/zfar-below-znear.gltf", "camera 0 has znear 10 and zfar 2; a perspective camera needs 0 < znear < zfar");
    expect_rejected("tests/malformed/znear-0.gltf", "camera 0 has znear 0 and zfar 100; a perspective camera needs 0 < znear"); /* was dropped */
    expect_rejected("tests/malformed/extras-phong-100.gltf", "material extras.phong is not an object"); /* was an abort */
    expect_rejected("tests/malformed/misaligned-accessor.gltf", "not aligned");
    expect_rejected("tests/malformed/yfov-10-rad.gltf", "yfov");
    expect_rejected("tests/malformed/yfov-1e-30-rad.gltf", "yfov"); /* degenerate: GL draws noise from it */
    /* issue 37: read past the GLB, silent acceptance, memory out of proportion, a path escape, Draco */
    expect_rejected("tests/malformed/glb-bin-length-counts-header.glb", "GLB chunk 1 (at byte 452) says 52 bytes, 8 past the end");
    expect_rejected("tests/malformed/glb-bin-type-wrong.glb", "not BIN");
    expect_rejected("tests/malformed/mesh-2e40.gltf", "nodes[0].mesh is 1099511627776, out of range (1 meshes)");
    expect_rejected("tests/malformed/scene-nodes-2e40.gltf", "scenes[0].nodes[1] is 1099511627776, out of range (1 nodes)");
    expect_rejected("tests/malformed/scene-minus-5.gltf", "scene is -5, out of range (1 scenes)");
    expect_rejected("tests/malformed/mesh-1.0.gltf", "nodes[0].mesh is 0 written with a fraction or an exponent");
    expect_rejected("tests/malformed/duplicate-nodes-matrix-3.gltf", "its top-level object has two \"nodes\" keys");
    expect_rejected("tests/malformed/duplicate-accessors-byte-offset-half.gltf", "has two \"accessors\" keys");
    expect_rejected("tests/malformed/duplicate-key-in-node.gltf", "nodes[0] has two \"mesh\" keys");
    expect_rejected("tests/malformed/nul-in-key.gltf", "\\u0000");
    expect_rejected("tests/malformed/sparse-no-view-50M.gltf", "has 50331648 vertices (accessors[0].count); the budget is 4194304");
    expect_rejected("tests/malformed/dag-65536-instances-256-primitives.gltf", "draws 16777216 primitives");
    expect_rejected("tests/malformed/external-2GiB.gltf", "its buffers declare 2147483648 bytes; the budget is 536870912");
    expect_rejected("tests/malformed/buffer-uri-etc-passwd.gltf", "'../../../../../../../etc/passwd' leaves the model's directory");
    expect_rejected("tests/malformed/buffer-uri-absolute.gltf", "'/etc/passwd' is an absolute path");
    expect_rejected("tests/malformed/draco-required.gltf", "Draco-compressed (KHR_draco_mesh_compression)");
    expect_rejected("tests/malformed/light-intensity-1e300.gltf", "light 0 has a colour, intensity, position or direction that is not finite");
    /* no exception text and no raw bytes from the file */
    expect_rejected("tests/malformed/raw-bytes-in-name.gltf", "parse error");
    {
        nrm_scene *s;
        gltf_report r;
        char err[256];
        assert_int_not_equal(gltf_load("tests/malformed/raw-bytes-in-name.gltf", &s, &r, err, sizeof err), NRM_OK);
        for (const char *p = err; *p; p++)
            assert_true(*p >= 0x20 && *p < 0x7f);
        assert_null(strstr(err, "json.exception"));
    }
    expect_rejected("tests/no-such-file.gltf", "cannot open");
    /* valid after all (see tests/malformed/SOURCES.md) */
    nrm_scene *s = load_ok("tests/malformed/zero-sized-bin-chunk-issue-440.glb");
    assert_int_equal(s->meshes[0].triangle_count, 1);
    nrm_scene_destroy(s);
}

/* Truncations of a real GLB: every prefix is rejected, none crashes. */
static void test_truncated_files(void **state)
{
    (void)state;
    FILE *f = fopen("data/Box.glb", "rb");
    assert_non_null(f);
    unsigned char buf[4096];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    char path[] = "build/truncated.glb";
    for (size_t len = 0; len < n; len += len < 64 ? 1 : 37) {
        FILE *o = fopen(path, "wb");
        fwrite(buf, 1, len, o);
        fclose(o);
        expect_rejected(path, NULL);
    }
    remove(path);
}

/* Hand-made files: a 3-vertex buffer (positions, then indices) and the JSON
 * around it, broken one way each. */
static void write_gltf_prim(const char *accessors, const char *primitive, const char *nodes, const char *extra,
                            const float pos[9], const uint16_t idx[3])
{
    FILE *b = fopen("build/case.bin", "wb");
    fwrite(pos, 4, 9, b);
    fwrite(idx, 2, 3, b);
    fclose(b);
    FILE *g = fopen("build/case.gltf", "w");
    fprintf(g, "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"uri\":\"case.bin\",\"byteLength\":42}],"
               "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":6}],"
               "\"accessors\":[%s],\"meshes\":[{\"primitives\":[%s]}],"
               "\"nodes\":%s,\"scenes\":[{\"nodes\":[0]}]%s}",
            accessors, primitive, nodes, extra);
    fclose(g);
}

static void write_gltf(const char *accessors, const char *nodes, const char *extra, const float pos[9], const uint16_t idx[3])
{
    write_gltf_prim(accessors, "{\"attributes\":{\"POSITION\":0},\"indices\":1}", nodes, extra, pos, idx);
}

static const char *const good_pos = "{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]}";
static const char *const good_idx = "{\"bufferView\":1,\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"}";
static const float tri_pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
static const uint16_t tri_idx[3] = {0, 1, 2};

static void write_case(const char *accessors, const float pos[9], const uint16_t idx[3])
{
    write_gltf(accessors, "[{\"mesh\":0}]", "", pos, idx);
}

static void test_broken_accessors(void **state)
{
    (void)state;
    const float *pos = tri_pos;
    const uint16_t *idx = tri_idx, bad_idx[3] = {0, 1, 7};
    char acc[512];
    snprintf(acc, sizeof acc, "%s,%s", good_pos, good_idx);
    write_case(acc, pos, idx);
    nrm_scene *s = load_ok("build/case.gltf");
    assert_int_equal(s->meshes[0].triangle_count, 1);
    nrm_scene_destroy(s);
    /* non-indexed triangles, and a points primitive beside them (skipped, counted) */
    write_gltf_prim(acc, "{\"attributes\":{\"POSITION\":0}},{\"attributes\":{\"POSITION\":0},\"mode\":0}",
                    "[{\"mesh\":0}]", "", pos, idx);
    gltf_report rep;
    char err[256];
    assert_int_equal(gltf_load("build/case.gltf", &s, &rep, err, sizeof err), NRM_OK);
    assert_true(s->meshes[0].triangle_count == 1 && rep.primitives_skipped == 1 && rep.normals_generated == 1);
    nrm_scene_destroy(s);
    /* indices out of range */
    write_case(acc, pos, bad_idx);
    expect_rejected("build/case.gltf", "past the 3 vertices");
    /* wrong type, wrong component type, too many elements for the view */
    snprintf(acc, sizeof acc, "%s,%s", "{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC2\"}", good_idx);
    write_case(acc, pos, idx);
    expect_rejected("build/case.gltf", "wrong type");
    snprintf(acc, sizeof acc, "%s,%s", good_pos, "{\"bufferView\":1,\"componentType\":5126,\"count\":3,\"type\":\"SCALAR\"}");
    write_case(acc, pos, idx);
    expect_rejected("build/case.gltf", "component type");
    snprintf(acc, sizeof acc, "%s,%s", "{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]}", good_idx);
    write_case(acc, pos, idx);
    expect_rejected("build/case.gltf", NULL);
    /* a NaN position */
    const float nan_pos[9] = {0, 0, 0, NAN, 0, 0, 0, 1, 0};
    snprintf(acc, sizeof acc, "%s,%s", good_pos, good_idx);
    write_case(acc, nan_pos, idx);
    expect_rejected("build/case.gltf", "not finite");
    /* a zero-area triangle loads, and its flat normal is finite */
    const float flat[9] = {0, 0, 0, 1, 0, 0, 2, 0, 0};
    write_case(acc, flat, idx);
    s = load_ok("build/case.gltf");
    for (int i = 0; i < 3 * (int)s->meshes[0].vertex_count; i++)
        assert_true(isfinite(s->meshes[0].normals[i]));
    nrm_scene_destroy(s);
    remove("build/case.gltf");
    remove("build/case.bin");
}

/* Node trees: transforms compose parent to child, cameras and lights take
 * their node's transform, and a cycle is an error, not a hang. */
static void write_nodes(const char *nodes, const char *extra)
{
    char acc[512];
    snprintf(acc, sizeof acc, "%s,%s", good_pos, good_idx);
    write_gltf(acc, nodes, extra, tri_pos, tri_idx);
}

static void test_node_tree_camera_lights(void **state)
{
    (void)state;
    write_nodes("[{\"children\":[1,2,3],\"translation\":[10,0,0]},{\"mesh\":0,\"scale\":[2,2,2]},"
                "{\"camera\":0,\"translation\":[0,0,5]},"
                "{\"rotation\":[-0.7071068,0,0,0.7071068],\"extensions\":{\"KHR_lights_punctual\":{\"light\":0}}}]",
                ",\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.8,\"znear\":0.5,\"zfar\":50}}],"
                "\"extensionsUsed\":[\"KHR_lights_punctual\"],"
                "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":[{\"type\":\"directional\",\"intensity\":2,"
                "\"color\":[1,0.5,0.25]}]}}");
    nrm_scene *s = load_ok("build/case.gltf");
    nrm_vec3 lo, hi;
    assert_true(nrm_scene_bounds(s, &lo, &hi));
    assert_true(lo.x == 10 && hi.x == 12 && lo.y == 0 && hi.y == 2); /* parent's translation after child's scale */
    assert_true(s->has_camera);
    float inv[16];
    nrm_mat4_invert(inv, s->camera.view);
    nrm_vec3 eye = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
    assert_le(fabs(eye.x - 10) + fabs(eye.y) + fabs(eye.z - 5), 1e-5, "camera at its node");
    assert_true(fabsf(s->camera.yfov - 0.8f) < 1e-6f && s->camera.znear == 0.5f && s->camera.zfar == 50.0f);
    assert_int_equal(s->light_count, 1);
    /* -z rotated -90 deg about x points down: the light shines along -y */
    assert_le(angle(s->lights[0].direction, nrm_v3(0, -1, 0)), 1e-6, "light direction");
    assert_true(s->lights[0].color[0] == 2 && s->lights[0].color[1] == 1 && s->lights[0].color[2] == 0.5f);
    nrm_scene_destroy(s);
    write_nodes("[{\"children\":[1]},{\"children\":[0],\"mesh\":0}]", "");
    expect_rejected("build/case.gltf", NULL); /* tinygltf or our walk: a cycle either way */
    remove("build/case.gltf");
    remove("build/case.bin");
}

/* gltf_save then gltf_load gives back the scene. */
static void test_round_trip(void **state)
{
    (void)state;
    nrm_scene *a = shape_scene("torus");
    assert_non_null(a);
    char err[256];
    assert_int_equal(gltf_save("build/roundtrip.gltf", a, err, sizeof err), NRM_OK);
    nrm_scene *b = load_ok("build/roundtrip.gltf");
    assert_int_equal(a->meshes[0].vertex_count, b->meshes[0].vertex_count);
    assert_memory_equal(a->meshes[0].positions, b->meshes[0].positions, 12 * a->meshes[0].vertex_count);
    assert_memory_equal(a->meshes[0].indices, b->meshes[0].indices, 12 * a->meshes[0].triangle_count);
    for (size_t i = 0; i < a->meshes[0].vertex_count; i++)
        assert_le(angle(N(&a->meshes[0], i), N(&b->meshes[0], i)), 1e-6, "normal round trip");
    assert_true(b->has_camera && b->light_count == 1);
    assert_memory_equal(a->materials[0].diffuse, b->materials[0].diffuse, sizeof(float) * 3);
    assert_true(a->materials[0].shininess == b->materials[0].shininess);
    for (int i = 0; i < 16; i++)
        assert_le(fabs(a->camera.view[i] - b->camera.view[i]), 1e-5, "camera");
    assert_le(angle(a->lights[0].direction, b->lights[0].direction), 1e-6, "light direction");
    nrm_scene_destroy(a);
    nrm_scene_destroy(b);
    remove("build/roundtrip.gltf");
}

/* Valid glTF that real viewers draw: strips and fans as triangle lists,
 * quantized (normalized integer) positions and normals, sparse accessors. */
static void test_strips_quantized_sparse(void **state)
{
    (void)state;
    nrm_vec3 lo, hi;
    nrm_scene *s = load_ok("tests/models/StripsAndFans.gltf");
    assert_int_equal(nrm_scene_triangle_count(s), 24 + 16); /* a strip of 26 vertices, a fan of 18 */
    nrm_scene_destroy(s);
    s = load_ok("tests/models/BoxQuantized.gltf");
    assert_int_equal(nrm_scene_triangle_count(s), 12);
    assert_true(nrm_scene_bounds(s, &lo, &hi));
    assert_true(fabsf(lo.x + 0.5f) < 1e-4f && fabsf(hi.y - 0.5f) < 1e-4f); /* int16 32767 -> 1, scaled by the node */
    for (size_t v = 0; v < s->meshes[0].vertex_count; v++) { /* int8 normals, unit after loading */
        const float *n = s->meshes[0].normals + 3 * v;
        assert_true(fabsf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] - 1) < 1e-5f);
    }
    nrm_scene_destroy(s);
    s = load_ok("tests/models/SimpleSparseAccessor.gltf");
    assert_int_equal(nrm_scene_triangle_count(s), 12);
    assert_true(nrm_scene_bounds(s, &lo, &hi));
    assert_true(fabsf(hi.y - 4.0f) < 1e-6f); /* the sparse values lift three vertices, the highest to 4 */
    nrm_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_add_mesh_arguments),
        cmocka_unit_test(test_materials_lights_and_matrices),
        cmocka_unit_test(test_every_scene_in_data),
        cmocka_unit_test(test_analytic_normals),
        cmocka_unit_test(test_malformed_files_rejected),
        cmocka_unit_test(test_strips_quantized_sparse),
        cmocka_unit_test(test_truncated_files),
        cmocka_unit_test(test_broken_accessors),
        cmocka_unit_test(test_node_tree_camera_lights),
        cmocka_unit_test(test_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
