/* tgx_scene.c - a scene for the tgx harness (tools/bench/tgx_race.cpp): the
 * float data that `shellrender bake` quantizes for our firmware, as a C
 * header.  Usage: tgx_scene SCENE OUT.h
 *
 * What it writes, from the same loader as bake (scene_open, normals kept):
 *   positions  world space (each mesh's model applied), float;
 *   normals    the normal matrix applied, then normalized (bake's vertex
 *              stage, before its Q14 rounding);
 *   indices    every mesh's triangles in one array, wound so that a front
 *              face is counter-clockwise in world space (tgx's setCulling(1));
 *   chains     the same triangles as tgx Mesh3D triangle chains (greedy);
 *   camera     the view matrix (column-major), yfov in degrees, near, far;
 *   lights     directional only: the way each travels, and its colour times
 *              the material's diffuse and specular colours;
 *   material   ambient colour and the Blinn-Phong exponent, rounded to tgx's
 *              integer one.
 * tgx lights as colour = objectColor (ambientLight ka + diffuse kd N.L +
 * specular ks (N.H)^e); with objectColor white and ka = kd = ks = 1 these
 * are our terms, ambient + light (diffuse N.L + specular (N.H)^s).  One
 * material for every mesh (tgx's renderer takes one at a time), and every
 * mesh single-sided or every one double-sided; else exit 65. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "input/scene_source.h"
#include "nrm/fixed_raster.h"
#include "nrm/mat4.h"
#include "nrm/normalize.h"

#define TGX_MAX_VERTICES 32767 /* Mesh3D's 15-bit vertex index */

typedef struct edges { uint32_t *key, *tri; uint32_t mask; } edges;

static uint32_t hash(uint32_t k) { return (k * 2654435761u) >> 7; }

static int edges_put(edges *e, uint32_t a, uint32_t b, uint32_t t)
{
    uint32_t k = a << 16 | b, i = hash(k) & e->mask;
    while (e->key[i] != UINT32_MAX) {
        if (e->key[i] == k)
            return 0; /* a directed edge twice: not an oriented manifold there */
        i = (i + 1) & e->mask;
    }
    e->key[i] = k;
    e->tri[i] = t;
    return 1;
}

static uint32_t edges_get(const edges *e, uint32_t a, uint32_t b)
{
    uint32_t k = a << 16 | b, i = hash(k) & e->mask;
    while (e->key[i] != UINT32_MAX) {
        if (e->key[i] == k)
            return e->tri[i];
        i = (i + 1) & e->mask;
    }
    return UINT32_MAX;
}

/* The unused triangle holding the directed edge a -> b (the neighbour across
 * an edge that ours holds as b -> a), or UINT32_MAX. */
static uint32_t across(const edges *e, const uint8_t *used, uint32_t a, uint32_t b)
{
    uint32_t t = edges_get(e, a, b);
    return t != UINT32_MAX && !used[t] ? t : UINT32_MAX;
}

static uint32_t third(const uint16_t *ix, uint32_t t, uint32_t a, uint32_t b)
{
    for (int k = 0; k < 3; k++) {
        uint32_t v = ix[3 * t + k];
        if (v != a && v != b)
            return v;
    }
    return ix[3 * t];
}

/* One chain from triangle t in rotation r, its triangles marked in used:
 * its length, and its Mesh3D elements in out (vertex | DBIT << 15, then the
 * normal index).  After [V1, V2, V3], DBIT 0 is [V1, V3, V4] (the
 * neighbour holding V1 -> V3), DBIT 1 is [V3, V2, V4] (holding V3 -> V2);
 * where both are free the chain zigzags. */
static uint32_t chain(const edges *e, const uint16_t *ix, uint8_t *used, uint32_t t, int r, uint16_t *out)
{
    uint32_t v1 = ix[3 * t + r], v2 = ix[3 * t + (r + 1) % 3], v3 = ix[3 * t + (r + 2) % 3];
    uint8_t *mark = used;
    uint32_t n = 1, w = 0;
    mark[t] = 1;
    out[w++] = (uint16_t)v1; out[w++] = (uint16_t)v1;
    out[w++] = (uint16_t)v2; out[w++] = (uint16_t)v2;
    out[w++] = (uint16_t)v3; out[w++] = (uint16_t)v3;
    int last = 1;
    for (;;) {
        uint32_t a = across(e, mark, v1, v3), b = across(e, mark, v3, v2);
        int d;
        if (a != UINT32_MAX && b != UINT32_MAX) d = !last;
        else if (a != UINT32_MAX) d = 0;
        else if (b != UINT32_MAX) d = 1;
        else break;
        uint32_t nt = d ? b : a, v4 = d ? third(ix, nt, v3, v2) : third(ix, nt, v1, v3);
        mark[nt] = 1;
        out[w++] = (uint16_t)(v4 | (uint32_t)d << 15);
        out[w++] = (uint16_t)v4;
        if (d) { v1 = v3; v3 = v4; } /* [V3, V2, V4] */
        else { v2 = v3; v3 = v4; }   /* [V1, V3, V4] */
        last = d;
        n++;
    }
    return n;
}

/* Greedy chains over every triangle: each from the first unused one, in the
 * rotation whose chain is longest (tried on a copy of the marks). */
static size_t make_chains(const uint16_t *ix, uint32_t nt, uint16_t *out, uint32_t *chains, edges *e)
{
    uint8_t *used = calloc(nt, 1), *trial = malloc(nt);
    uint16_t *buf = malloc((2 * (size_t)nt + 4) * 2 * sizeof *buf);
    size_t w = 0;
    *chains = 0;
    if (!used || !trial || !buf) {
        free(used); free(trial); free(buf);
        return 0;
    }
    for (uint32_t t = 0; t < nt; t++) {
        if (used[t])
            continue;
        int best = 0;
        uint32_t best_n = 0;
        for (int r = 0; r < 3; r++) {
            memcpy(trial, used, nt);
            uint32_t n = chain(e, ix, trial, t, r, buf);
            if (n > best_n) { best_n = n; best = r; }
        }
        uint32_t n = chain(e, ix, used, t, best, buf);
        out[w++] = (uint16_t)n;
        memcpy(out + w, buf, (2 * (size_t)n + 4) * sizeof *out);
        w += 2 * (size_t)n + 4;
        ++*chains;
    }
    out[w++] = 0; /* the end tag */
    free(used); free(trial); free(buf);
    return w;
}

/* A triangle as one number, rotated to start at its least vertex (winding kept). */
static uint64_t tri_key(uint32_t a, uint32_t b, uint32_t c)
{
    if (b < a && b < c) { uint32_t t = a; a = b; b = c; c = t; }
    else if (c < a && c < b) { uint32_t t = a; a = c; c = b; b = t; }
    return (uint64_t)a << 32 | (uint64_t)b << 16 | c;
}

static int cmp_u64(const void *x, const void *y)
{
    uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
    return (a > b) - (a < b);
}

/* 1 when the chains decode (as tgx decodes them) to exactly the triangles of ix. */
static int chains_agree(const uint16_t *ix, uint32_t nt, const uint16_t *face)
{
    uint64_t *want = malloc(nt * sizeof *want), *got = malloc(nt * sizeof *got);
    uint32_t n = 0;
    int ok = want && got;
    for (uint32_t t = 0; ok && t < nt; t++)
        want[t] = tri_key(ix[3 * t], ix[3 * t + 1], ix[3 * t + 2]);
    for (const uint16_t *p = face; ok && *p; ) {
        uint32_t len = *p++, v1 = p[0] & 0x7fff, v2 = p[2] & 0x7fff, v3 = p[4] & 0x7fff;
        ok = n + len <= nt && !((p[0] | p[2] | p[4]) >> 15);
        p += 6;
        if (ok) got[n++] = tri_key(v1, v2, v3);
        for (uint32_t k = 1; ok && k < len; k++, p += 2) {
            uint32_t v4 = p[0] & 0x7fff;
            if (p[0] >> 15) { v1 = v3; v3 = v4; } else { v2 = v3; v3 = v4; }
            got[n++] = tri_key(v1, v2, v3);
        }
    }
    if (ok && n == nt) {
        qsort(want, nt, sizeof *want, cmp_u64);
        qsort(got, nt, sizeof *got, cmp_u64);
        ok = memcmp(want, got, nt * sizeof *want) == 0;
    } else ok = 0;
    free(want); free(got);
    return ok;
}

static void floats(FILE *f, const char *name, const float *v, size_t n)
{
    fprintf(f, "static const float %s[%zu] = {", name, n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%s%.9g%s", i % 6 ? " " : "\n    ", (double)v[i], i + 1 < n ? "," : "");
    fprintf(f, "};\n");
}

static void shorts(FILE *f, const char *name, const uint16_t *v, size_t n)
{
    fprintf(f, "static const uint16_t %s[%zu] = {", name, n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%s%u%s", i % 12 ? " " : "\n    ", v[i], i + 1 < n ? "," : "");
    fprintf(f, "};\n");
}

int main(int argc, char **argv)
{
    if (argc != 3)
        return cli_fail(EXIT_USAGE, "tgx_scene", "usage: tgx_scene SCENE OUT.h");
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    nrm_scene *s;
    int rc;
    if ((rc = scene_open("tgx_scene", argv[1], &no, &s)))
        return rc;
    size_t nv = 0, nt = 0;
    for (size_t i = 0; i < s->mesh_count; i++) {
        nv += s->meshes[i].vertex_count;
        nt += s->meshes[i].triangle_count;
        if (s->meshes[i].material != s->meshes[0].material)
            rc = cli_fail(EXIT_DATA, "tgx_scene", "%s: meshes with different materials (the harness draws one)", argv[1]);
    }
    if (!rc && (!nv || nv > TGX_MAX_VERTICES || nt > UINT16_MAX))
        rc = cli_fail(EXIT_DATA, "tgx_scene", "%s: %zu vertices, %zu triangles: tgx's Mesh3D takes 1 to %d vertices", argv[1], nv,
                      nt, TGX_MAX_VERTICES);
    if (!rc && (!s->light_count || s->light_count > NRM_FXR_MAX_LIGHTS))
        rc = cli_fail(EXIT_DATA, "tgx_scene", "%s: %zu lights (1 to %d)", argv[1], s->light_count, NRM_FXR_MAX_LIGHTS);
    for (size_t i = 0; !rc && i < s->light_count; i++)
        if (s->lights[i].type != NRM_LIGHT_DIRECTIONAL)
            rc = cli_fail(EXIT_DATA, "tgx_scene", "%s: a point light (the harness lights with tgx's directional lights)", argv[1]);
    if (rc) {
        nrm_scene_destroy(s);
        return rc;
    }
    const nrm_material *mt = &s->materials[s->meshes[0].material];
    float *pos = malloc(3 * nv * sizeof *pos), *nrm = malloc(3 * nv * sizeof *nrm);
    uint16_t *ix = malloc(3 * nt * sizeof *ix), *face = malloc((8 * nt + 8) * sizeof *face);
    uint32_t cap = 1;
    while (cap < 6 * nt + 2) cap <<= 1;
    edges e = {malloc(cap * sizeof *e.key), malloc(cap * sizeof *e.tri), cap - 1};
    if (!pos || !nrm || !ix || !face || !e.key || !e.tri) {
        nrm_scene_destroy(s);
        return cli_fail(EXIT_INTERNAL, "tgx_scene", "out of memory");
    }
    memset(e.key, 0xff, cap * sizeof *e.key);
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    size_t v0 = 0, t0 = 0;
    int sided = -1;
    for (size_t i = 0; i < s->mesh_count; i++) {
        const nrm_mesh *m = &s->meshes[i];
        float nm[9];
        int back = nrm_mesh_back_sign(s, m);
        if (sided >= 0 && sided != (back != 0))
            rc = cli_fail(EXIT_DATA, "tgx_scene", "%s: single- and double-sided meshes together", argv[1]);
        sided = back != 0;
        if (!nrm_mat4_normal_matrix(nm, m->model))
            rc = cli_fail(EXIT_DATA, "tgx_scene", "%s: a singular model transform", argv[1]);
        for (size_t v = 0; v < m->vertex_count; v++) {
            const float *p = m->positions + 3 * v, *q = m->normals + 3 * v;
            nrm_vec3 w = nrm_mat4_point(m->model, nrm_v3(p[0], p[1], p[2]));
            nrm_vec3 n = nrm_normalize_robust(nrm_mat3_apply(nm, q));
            float wp[3] = {w.x, w.y, w.z}, wn[3] = {n.x, n.y, n.z};
            for (int k = 0; k < 3; k++) {
                pos[3 * (v0 + v) + k] = wp[k];
                nrm[3 * (v0 + v) + k] = wn[k];
                lo[k] = fminf(lo[k], wp[k]);
                hi[k] = fmaxf(hi[k], wp[k]);
            }
        }
        int flip = nrm_mat4_det3(m->model) < 0; /* object-space CCW turns CW in world space */
        for (size_t t = 0; t < m->triangle_count; t++)
            for (int k = 0; k < 3; k++)
                ix[3 * (t0 + t) + k] = (uint16_t)(v0 + m->indices[3 * t + (flip && k ? 3 - k : k)]);
        v0 += m->vertex_count;
        t0 += m->triangle_count;
    }
    for (uint32_t t = 0; !rc && t < nt; t++)
        for (int k = 0; k < 3 && !rc; k++)
            if (!edges_put(&e, ix[3 * t + k], ix[3 * t + (k + 1) % 3], t))
                rc = cli_fail(EXIT_DATA, "tgx_scene", "%s: an edge shared by two triangles in the same direction", argv[1]);
    uint32_t chains = 0;
    size_t len = rc ? 0 : make_chains(ix, (uint32_t)nt, face, &chains, &e);
    if (!rc && !len)
        rc = cli_fail(EXIT_INTERNAL, "tgx_scene", "out of memory");
    if (!rc && !chains_agree(ix, (uint32_t)nt, face))
        rc = cli_fail(EXIT_INTERNAL, "tgx_scene", "%s: the chains do not decode to the mesh's triangles", argv[1]);
    FILE *f = rc ? NULL : fopen(argv[2], "w");
    if (!rc && !f)
        rc = cli_fail(66, "tgx_scene", "%s: cannot write", argv[2]);
    if (f) {
        fprintf(f, "/* %s: scene %s for tools/bench/tgx_race.cpp, written by tools/bench/tgx_scene.c */\n", argv[2], argv[1]);
        fprintf(f, "#define RACE_SCENE \"%s\"\n#define RACE_VERTICES %zu\n#define RACE_TRIANGLES %zu\n", argv[1], nv, nt);
        fprintf(f, "#define RACE_CHAINS %u\n#define RACE_FACE_LEN %zu\n#define RACE_LIGHTS %zu\n", chains, len, s->light_count);
        fprintf(f, "#define RACE_CULL %d /* 1: back faces culled */\n", sided);
        fprintf(f, "#define RACE_EXPONENT %d /* shininess %.9g */\n", (int)lround(mt->shininess), (double)mt->shininess);
        fprintf(f, "#define RACE_BACKGROUND 0x%04xu\n", NRM_FXR_BACKGROUND);
        floats(f, "race_position", pos, 3 * nv);
        floats(f, "race_normal", nrm, 3 * nv);
        shorts(f, "race_index", ix, 3 * nt);
        shorts(f, "race_face", face, len);
        floats(f, "race_view", s->camera.view, 16);
        float cam[3] = {s->camera.yfov * (float)(180 / M_PI), s->camera.znear, s->camera.zfar};
        floats(f, "race_camera", cam, 3);
        float box[6] = {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]};
        floats(f, "race_box", box, 6);
        floats(f, "race_ambient", mt->ambient, 3);
        float *ld = malloc(9 * s->light_count * sizeof *ld);
        for (size_t i = 0; ld && i < s->light_count; i++) {
            const nrm_light *L = &s->lights[i];
            float d[3] = {L->direction.x, L->direction.y, L->direction.z};
            for (int k = 0; k < 3; k++) {
                ld[3 * i + k] = d[k];
                ld[3 * (s->light_count + i) + k] = L->color[k] * mt->diffuse[k];
                ld[3 * (2 * s->light_count + i) + k] = L->color[k] * mt->specular[k];
            }
        }
        if (ld) {
            floats(f, "race_light_direction", ld, 3 * s->light_count);
            floats(f, "race_light_diffuse", ld + 3 * s->light_count, 3 * s->light_count);
            floats(f, "race_light_specular", ld + 6 * s->light_count, 3 * s->light_count);
        }
        free(ld);
        if (ferror(f) | fclose(f) || !ld)
            rc = cli_fail(EXIT_INTERNAL, "tgx_scene", "%s: write failed", argv[2]);
        else
            printf("%s: %zu vertices, %zu triangles in %u chains, %zu lights -> %s\n", argv[1], nv, nt, chains, s->light_count,
                   argv[2]);
    }
    free(pos); free(nrm); free(ix); free(face); free(e.key); free(e.tri);
    nrm_scene_destroy(s);
    return rc;
}
