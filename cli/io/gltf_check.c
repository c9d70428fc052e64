/* gltf_check.c - the checks gltf_io.cpp runs before tinygltf parses (gltf_check.h). */
#define _GNU_SOURCE /* realpath's PATH_MAX, O_CLOEXEC */
#include <cjson/cJSON.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "io/gltf_check.h"

#define GLTF_MAX_BUFFER_FILES 4096
#define MAX_NUMBER 9007199254740992.0 /* 2^53: every whole number below is exact in a double */

/* The arrays an index may point into: the document's, KHR_lights_punctual's
 * lights, and the samplers of the animation being checked. */
enum {
    A_ACCESSORS, A_ANIMATIONS, A_BUFFERS, A_BUFFER_VIEWS, A_CAMERAS, A_IMAGES, A_MATERIALS, A_MESHES, A_NODES,
    A_SAMPLERS, A_SCENES, A_SKINS, A_TEXTURES, A_LIGHTS, A_ANIMATION_SAMPLERS, A_COUNT
};
static const char *const array_names[A_COUNT] = {
    "accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials", "meshes", "nodes",
    "samplers", "scenes", "skins", "textures", "lights (KHR_lights_punctual)", "samplers of the animation"};

typedef struct ctx {
    const cJSON *root, *array[A_COUNT];
    const cJSON **elem[A_COUNT]; /* each array's elements, for indexing in O(1) */
    int len[A_COUNT];
    const gltf_policy *policy;
    gltf_checked *out;
    char *err;
    size_t errlen;
    nrm_status st;
} ctx;

static int bad(ctx *c, nrm_status st, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int bad(ctx *c, nrm_status st, const char *fmt, ...)
{
    if (c->st == NRM_OK) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(c->err, c->errlen, fmt, ap);
        va_end(ap);
        c->st = st;
    }
    return 0;
}

static uint32_t le32(const unsigned char *p) { return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }

/* --- GLB (glTF 2.0, 4.4): a 12-byte header, then chunks of 8-byte headers --- */

static int check_glb(ctx *c, const unsigned char *b, size_t n)
{
    if (n < 12)
        return bad(c, NRM_E_ARG, "its GLB header is cut short (%zu of 12 bytes)", n);
    if (le32(b + 4) != 2)
        return bad(c, NRM_E_ARG, "its GLB header says version %u; glTF 2.0 is version 2", (unsigned)le32(b + 4));
    if (le32(b + 8) != n)
        return bad(c, NRM_E_ARG, "its GLB header says %u bytes but the file has %zu", (unsigned)le32(b + 8), n);
    size_t at = 12;
    for (int k = 0; at < n; k++) {
        if (n - at < 8)
            return bad(c, NRM_E_ARG, "GLB chunk %d's header is cut short at byte %zu", k, at);
        size_t len = le32(b + at);
        uint32_t type = le32(b + at + 4);
        if (len > n - at - 8)
            return bad(c, NRM_E_ARG, "GLB chunk %d (at byte %zu) says %zu bytes, %zu past the end of the file", k, at,
                       len, len - (n - at - 8));
        if (k == 0 && (type != 0x4E4F534Au || len == 0))
            return bad(c, NRM_E_ARG, "GLB chunk 0 is not a JSON chunk of one byte or more");
        if (k == 1 && type != 0x004E4942u) /* tinygltf takes the second chunk as BIN, whatever it is */
            return bad(c, NRM_E_ARG, "GLB chunk 1 has type 0x%08x, not BIN (0x004e4942)", (unsigned)type);
        if (k == 1 && (len < 4 || len % 4))
            return bad(c, NRM_E_ARG, "GLB chunk 1 (BIN) has %zu bytes, not a multiple of 4 of at least 4", len);
        if (k > 1 && type == 0x004E4942u)
            return bad(c, NRM_E_ARG, "GLB chunk %d is a second BIN chunk", k);
        if (k == 0) {
            c->out->json_at = at + 8;
            c->out->json_len = len;
        } else if (k == 1) {
            c->out->bin_at = at + 8;
            c->out->bin_len = len;
        }
        at += 8 + len;
    }
    if (!c->out->json_len)
        return bad(c, NRM_E_ARG, "its GLB has no JSON chunk");
    return 1;
}

/* --- JSON: an iterative scan (nesting, tokens, each number literal integer
 * or not) before cJSON parses, since parsers recurse --- */

typedef struct scan {
    unsigned char *is_int; /* per number literal, in document order */
    size_t nnum, cap, tokens;
} scan;

static int scan_json(ctx *c, const unsigned char *p, size_t n, scan *s)
{
    int depth = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = p[i];
        if (ch == '"') {
            s->tokens++;
            for (i++; i < n && p[i] != '"'; i++)
                if (p[i] == '\\') {
                    if (i + 5 < n && p[i + 1] == 'u' && memcmp(p + i + 2, "0000", 4) == 0)
                        return bad(c, NRM_E_ARG, "its JSON has a string holding \\u0000 (at byte %zu)", i);
                    i++;
                }
        } else if (ch == '{' || ch == '[') {
            s->tokens++;
            if (++depth > GLTF_MAX_JSON_DEPTH)
                return bad(c, NRM_E_RANGE, "its JSON nests deeper than %d (at byte %zu)", GLTF_MAX_JSON_DEPTH, i);
        } else if (ch == '}' || ch == ']') {
            depth--;
        } else if (ch == '-' || (ch >= '0' && ch <= '9')) {
            int integer = 1;
            size_t j = i;
            for (; j < n && p[j] && strchr("0123456789+-.eE", p[j]); j++)
                integer &= p[j] != '.' && p[j] != 'e' && p[j] != 'E';
            if (s->nnum == s->cap) {
                size_t cap = s->cap ? 2 * s->cap : 1024;
                unsigned char *q = realloc(s->is_int, cap);
                if (!q)
                    return bad(c, NRM_E_NOMEM, "out of memory");
                s->is_int = q;
                s->cap = cap;
            }
            s->is_int[s->nnum++] = (unsigned char)integer;
            s->tokens++;
            i = j - 1;
        } else if (ch >= 'a' && ch <= 'z') {
            while (i + 1 < n && p[i + 1] >= 'a' && p[i + 1] <= 'z')
                i++;
            s->tokens++;
        }
        if (s->tokens > GLTF_MAX_JSON_TOKENS)
            return bad(c, NRM_E_RANGE, "its JSON has more than %zu values and keys (the budget; docs/input-limits.md)",
                       GLTF_MAX_JSON_TOKENS);
    }
    return 1;
}

/* cJSON keeps no literal: each number's valueint becomes 1 where its
 * literal was an integer (as tinygltf's parser reads it), else 0. */
static void mark_numbers(cJSON *v, const scan *s, size_t *k, int *ok)
{
    if (cJSON_IsNumber(v)) {
        if (*k < s->nnum) v->valueint = s->is_int[*k];
        else *ok = 0;
        (*k)++;
    }
    for (cJSON *ch = v->child; ch; ch = ch->next)
        mark_numbers(ch, s, k, ok);
}

static int by_key(const void *a, const void *b)
{
    return strcmp((*(const cJSON *const *)a)->string, (*(const cJSON *const *)b)->string);
}

/* One key per object: cJSON finds the first of two, tinygltf keeps the last. */
static int unique_keys(ctx *c, const cJSON *v, char *path, size_t plen)
{
    if (cJSON_IsObject(v)) {
        size_t k = 0;
        for (const cJSON *ch = v->child; ch; ch = ch->next)
            k++;
        const cJSON **keys = k > 1 ? malloc(k * sizeof *keys) : NULL;
        if (k > 1 && !keys)
            return bad(c, NRM_E_NOMEM, "out of memory");
        k = 0;
        for (const cJSON *ch = v->child; ch; ch = ch->next)
            if (keys) keys[k++] = ch;
        if (keys)
            qsort(keys, k, sizeof *keys, by_key);
        for (size_t i = 1; i < k; i++)
            if (strcmp(keys[i]->string, keys[i - 1]->string) == 0) {
                bad(c, NRM_E_ARG, "%s has two \"%.40s\" keys (JSON readers disagree on which counts)",
                    plen ? path : "its top-level object", keys[i]->string);
                free(keys);
                return 0;
            }
        free(keys);
    }
    int i = 0;
    for (const cJSON *ch = v->child; ch; ch = ch->next, i++) {
        size_t n = cJSON_IsObject(v) ? (size_t)snprintf(path + plen, 256 - plen, "%s%.40s", plen ? "." : "", ch->string)
                                     : (size_t)snprintf(path + plen, 256 - plen, "[%d]", i);
        if (!unique_keys(c, ch, path, plen + n < 255 ? plen + n : 255))
            return 0;
        path[plen] = '\0';
    }
    return 1;
}

/* --- the schema (glTF 2.0, 5.x): every index, count, offset and fixed-length array --- */

enum kind {
    F_INDEX,      /* an integer literal in [0, len of target) */
    F_INDICES,    /* an array of them, at least len long */
    F_INDEX_MAP,  /* an object whose every value is one */
    F_INDEX_MAPS, /* an array of such objects */
    F_WHOLE,      /* an integer literal in [lo, hi], or one of set */
    F_NUMBER,     /* a finite number in [lo, hi] */
    F_NUMBERS,    /* an array of finite numbers, len long (0: any) */
    F_ROTATION,   /* 4 finite numbers, a quaternion within 0.0077 of unit length (Khronos's validator's) */
    F_MATRIX,     /* 16 finite numbers, column-major, whose last row is 0 0 0 1 (an affine map) */
    F_VERSION,    /* a string "2.N": glTF 2's version (the asset's) */
    F_STRING,     /* a string, one of names (NULL: any) */
    F_STRINGS,    /* an array of strings */
    F_BOOL,
    F_OBJECT,     /* an object checked by sub */
    F_OBJECTS     /* an array of them, at least len long */
};

typedef struct field {
    const char *key;
    enum kind kind;
    int required;
    int target;             /* F_INDEX*: an A_ array */
    double lo, hi;          /* F_WHOLE, F_NUMBER */
    int len;                /* F_NUMBERS: the length (0: any); F_INDICES, F_OBJECTS: at least */
    const int *set;         /* F_WHOLE: the values allowed, ending in -1 (NULL: [lo, hi]) */
    const char *const *names; /* F_STRING: the strings allowed, ending in NULL */
    const struct field *sub;  /* F_OBJECT, F_OBJECTS: ends with a NULL key */
} field;

#define END {NULL, F_BOOL, 0, 0, 0, 0, 0, NULL, NULL, NULL}
#define INDEX(k, t) {k, F_INDEX, 0, t, 0, 0, 0, NULL, NULL, NULL}
#define INDEX_REQ(k, t) {k, F_INDEX, 1, t, 0, 0, 0, NULL, NULL, NULL}
#define WHOLE(k, req, lo, hi) {k, F_WHOLE, req, 0, lo, hi, 0, NULL, NULL, NULL}
#define ENUM(k, req, set) {k, F_WHOLE, req, 0, 0, 0, 0, set, NULL, NULL}
#define NUMBER(k, lo, hi) {k, F_NUMBER, 0, 0, lo, hi, 0, NULL, NULL, NULL}
#define NUMBERS(k, n) {k, F_NUMBERS, 0, 0, 0, 0, n, NULL, NULL, NULL}
#define ROTATION(k) {k, F_ROTATION, 0, 0, 0, 0, 4, NULL, NULL, NULL}
#define MATRIX(k) {k, F_MATRIX, 0, 0, 0, 0, 16, NULL, NULL, NULL}
#define STRING(k, req, names) {k, F_STRING, req, 0, 0, 0, 0, NULL, names, NULL}
#define BOOL(k) {k, F_BOOL, 0, 0, 0, 0, 0, NULL, NULL, NULL}
#define OBJECT(k, req, sub) {k, F_OBJECT, req, 0, 0, 0, 0, NULL, NULL, sub}
#define OBJECTS(k, req, min, sub) {k, F_OBJECTS, req, 0, 0, 0, min, NULL, NULL, sub}

static const int component_types[] = {5120, 5121, 5122, 5123, 5125, 5126, -1};
static const int index_component_types[] = {5121, 5123, 5125, -1};
static const int view_targets[] = {34962, 34963, -1};
static const char *const accessor_types[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4", NULL};

static const field sparse_indices_fields[] = {INDEX_REQ("bufferView", A_BUFFER_VIEWS), WHOLE("byteOffset", 0, 0, MAX_NUMBER),
                                              ENUM("componentType", 1, index_component_types), END};
static const field sparse_values_fields[] = {INDEX_REQ("bufferView", A_BUFFER_VIEWS), WHOLE("byteOffset", 0, 0, MAX_NUMBER), END};
static const field sparse_fields[] = {WHOLE("count", 1, 1, MAX_NUMBER), OBJECT("indices", 1, sparse_indices_fields),
                                      OBJECT("values", 1, sparse_values_fields), END};
static const field accessor_fields[] = {
    INDEX("bufferView", A_BUFFER_VIEWS), WHOLE("byteOffset", 0, 0, MAX_NUMBER), ENUM("componentType", 1, component_types),
    BOOL("normalized"), WHOLE("count", 1, 1, MAX_NUMBER), STRING("type", 1, accessor_types), NUMBERS("max", 0),
    NUMBERS("min", 0), OBJECT("sparse", 0, sparse_fields), END};
static const field target_fields[] = {INDEX("node", A_NODES), STRING("path", 1, NULL), END};
static const field channel_fields[] = {INDEX_REQ("sampler", A_ANIMATION_SAMPLERS), OBJECT("target", 1, target_fields), END};
static const field animation_sampler_fields[] = {INDEX_REQ("input", A_ACCESSORS), INDEX_REQ("output", A_ACCESSORS),
                                                 STRING("interpolation", 0, NULL), END};
static const field animation_fields[] = {OBJECTS("channels", 1, 1, channel_fields),
                                         OBJECTS("samplers", 1, 1, animation_sampler_fields), END};
static const field buffer_fields[] = {STRING("uri", 0, NULL), WHOLE("byteLength", 1, 1, MAX_NUMBER), END};
static const field view_fields[] = {INDEX_REQ("buffer", A_BUFFERS), WHOLE("byteOffset", 0, 0, MAX_NUMBER),
                                    WHOLE("byteLength", 1, 1, MAX_NUMBER), WHOLE("byteStride", 0, 4, 252),
                                    ENUM("target", 0, view_targets), END};
static const char *const camera_types[] = {"perspective", "orthographic", NULL};
static const field perspective_fields[] = {NUMBER("aspectRatio", 0, INFINITY), NUMBER("yfov", 0, INFINITY),
                                           NUMBER("zfar", 0, INFINITY), NUMBER("znear", 0, INFINITY), END};
static const field orthographic_fields[] = {NUMBER("xmag", -INFINITY, INFINITY), NUMBER("ymag", -INFINITY, INFINITY),
                                            NUMBER("zfar", 0, INFINITY), NUMBER("znear", 0, INFINITY), END};
static const field camera_fields[] = {STRING("type", 1, camera_types), OBJECT("perspective", 0, perspective_fields),
                                      OBJECT("orthographic", 0, orthographic_fields), END};
static const field image_fields[] = {STRING("uri", 0, NULL), INDEX("bufferView", A_BUFFER_VIEWS), STRING("mimeType", 0, NULL), END};
static const field texture_info_fields[] = {INDEX_REQ("index", A_TEXTURES), WHOLE("texCoord", 0, 0, 65535),
                                            NUMBER("scale", -INFINITY, INFINITY), NUMBER("strength", -INFINITY, INFINITY), END};
static const field pbr_fields[] = {NUMBERS("baseColorFactor", 4), OBJECT("baseColorTexture", 0, texture_info_fields),
                                   NUMBER("metallicFactor", 0, 1), NUMBER("roughnessFactor", 0, 1),
                                   OBJECT("metallicRoughnessTexture", 0, texture_info_fields), END};
static const field material_fields[] = {OBJECT("pbrMetallicRoughness", 0, pbr_fields), OBJECT("normalTexture", 0, texture_info_fields),
                                        OBJECT("occlusionTexture", 0, texture_info_fields),
                                        OBJECT("emissiveTexture", 0, texture_info_fields), NUMBERS("emissiveFactor", 3),
                                        STRING("alphaMode", 0, NULL), NUMBER("alphaCutoff", 0, INFINITY), BOOL("doubleSided"), END};
static const field primitive_fields[] = {
    {"attributes", F_INDEX_MAP, 1, A_ACCESSORS, 0, 0, 0, NULL, NULL, NULL}, INDEX("indices", A_ACCESSORS),
    INDEX("material", A_MATERIALS), WHOLE("mode", 0, 0, 6), {"targets", F_INDEX_MAPS, 0, A_ACCESSORS, 0, 0, 0, NULL, NULL, NULL},
    END};
static const field mesh_fields[] = {OBJECTS("primitives", 1, 1, primitive_fields), NUMBERS("weights", 0), END};
static const field node_light_fields[] = {INDEX_REQ("light", A_LIGHTS), END};
static const field node_extension_fields[] = {OBJECT("KHR_lights_punctual", 0, node_light_fields), END};
static const field node_fields[] = {
    INDEX("camera", A_CAMERAS), {"children", F_INDICES, 0, A_NODES, 0, 0, 0, NULL, NULL, NULL}, INDEX("skin", A_SKINS),
    INDEX("mesh", A_MESHES), MATRIX("matrix"), ROTATION("rotation"), NUMBERS("scale", 3), NUMBERS("translation", 3),
    NUMBERS("weights", 0), OBJECT("extensions", 0, node_extension_fields), END};
static const field sampler_fields[] = {WHOLE("magFilter", 0, 0, 65535), WHOLE("minFilter", 0, 0, 65535),
                                       WHOLE("wrapS", 0, 0, 65535), WHOLE("wrapT", 0, 0, 65535), END};
static const field scene_fields[] = {{"nodes", F_INDICES, 0, A_NODES, 0, 0, 0, NULL, NULL, NULL}, END};
static const field skin_fields[] = {INDEX("inverseBindMatrices", A_ACCESSORS), INDEX("skeleton", A_NODES),
                                    {"joints", F_INDICES, 1, A_NODES, 0, 0, 1, NULL, NULL, NULL}, END};
static const field texture_fields[] = {INDEX("sampler", A_SAMPLERS), INDEX("source", A_IMAGES), END};
static const char *const light_types[] = {"directional", "point", "spot", NULL};
static const field light_fields[] = {STRING("type", 1, light_types), NUMBERS("color", 3), NUMBER("intensity", -INFINITY, INFINITY),
                                     NUMBER("range", 0, INFINITY), END};
static const field lights_fields[] = {OBJECTS("lights", 0, 0, light_fields), END};
static const field root_extension_fields[] = {OBJECT("KHR_lights_punctual", 0, lights_fields), END};
static const field asset_fields[] = {{"version", F_VERSION, 0, 0, 0, 0, 0, NULL, NULL, NULL}, STRING("minVersion", 0, NULL),
                                     STRING("generator", 0, NULL), STRING("copyright", 0, NULL), END};
static const field root_fields[] = {
    OBJECT("asset", 0, asset_fields), INDEX("scene", A_SCENES), OBJECTS("accessors", 0, 0, accessor_fields),
    OBJECTS("animations", 0, 0, animation_fields), OBJECTS("buffers", 0, 0, buffer_fields),
    OBJECTS("bufferViews", 0, 0, view_fields), OBJECTS("cameras", 0, 0, camera_fields), OBJECTS("images", 0, 0, image_fields),
    OBJECTS("materials", 0, 0, material_fields), OBJECTS("meshes", 0, 0, mesh_fields), OBJECTS("nodes", 0, 0, node_fields),
    OBJECTS("samplers", 0, 0, sampler_fields), OBJECTS("scenes", 0, 0, scene_fields), OBJECTS("skins", 0, 0, skin_fields),
    OBJECTS("textures", 0, 0, texture_fields), {"extensionsUsed", F_STRINGS, 0, 0, 0, 0, 0, NULL, NULL, NULL},
    {"extensionsRequired", F_STRINGS, 0, 0, 0, 0, 0, NULL, NULL, NULL}, OBJECT("extensions", 0, root_extension_fields), END};

static const char *type_name(const cJSON *v)
{
    return cJSON_IsString(v) ? "a string" : cJSON_IsArray(v) ? "an array" : cJSON_IsObject(v) ? "an object"
           : cJSON_IsBool(v) ? "a boolean" : cJSON_IsNull(v) ? "null" : "a number";
}

static int is_integer(const cJSON *v) { return cJSON_IsNumber(v) && v->valueint == 1; }

static int not_integer(ctx *c, const cJSON *v, const char *path)
{
    if (v->valuedouble == floor(v->valuedouble)) /* tinygltf reads 1.0 or 1e2 as no integer at all */
        return bad(c, NRM_E_ARG, "%s is %.16g written with a fraction or an exponent, not as an integer", path, v->valuedouble);
    return bad(c, NRM_E_ARG, "%s is %.16g, not a whole number", path, v->valuedouble);
}

static int index_ok(ctx *c, const cJSON *v, int target, const char *path)
{
    if (!cJSON_IsNumber(v))
        return bad(c, NRM_E_ARG, "%s is %s, not an index into %s", path, type_name(v), array_names[target]);
    if (!is_integer(v))
        return not_integer(c, v, path);
    if (!(v->valuedouble >= 0 && v->valuedouble < c->len[target]))
        return bad(c, NRM_E_ARG, "%s is %.16g, out of range (%d %s)", path, v->valuedouble, c->len[target],
                   array_names[target]);
    return 1;
}

static int walk(ctx *c, const cJSON *obj, const field *fields, char *path, size_t plen);

static int check_field(ctx *c, const cJSON *v, const field *f, char *path, size_t plen)
{
    switch (f->kind) {
    case F_INDEX:
        return index_ok(c, v, f->target, path);
    case F_ROTATION:
    case F_MATRIX: { /* glTF 2.0, 3.5.2: a unit quaternion; a matrix that decomposes to T R S, so affine */
        field numbers = *f;
        numbers.kind = F_NUMBERS;
        if (!check_field(c, v, &numbers, path, plen))
            return 0;
        double e[16], q = 0;
        int n = 0;
        for (const cJSON *x = v->child; x && n < 16; x = x->next)
            e[n++] = x->valuedouble;
        if (f->kind == F_ROTATION) {
            for (int i = 0; i < 4; i++)
                q += e[i] * e[i];
            q = sqrt(q);
            return fabs(q - 1) <= 0.0077 ? 1 : bad(c, NRM_E_ARG, "%s is not a unit quaternion: its length is %.6g", path, q);
        }
        if (fabs(e[3]) <= 1e-6 && fabs(e[7]) <= 1e-6 && fabs(e[11]) <= 1e-6 && fabs(e[15] - 1) <= 1e-6)
            return 1;
        return bad(c, NRM_E_ARG, "%s is not affine: its last row is %.6g %.6g %.6g %.6g, not 0 0 0 1", path, e[3], e[7],
                   e[11], e[15]);
    }
    case F_INDICES:
    case F_INDEX_MAPS:
    case F_NUMBERS:
    case F_STRINGS:
    case F_OBJECTS: {
        if (!cJSON_IsArray(v))
            return bad(c, NRM_E_ARG, "%s is %s, not an array", path, type_name(v));
        int n = cJSON_GetArraySize(v), i = 0;
        if (f->kind == F_NUMBERS && f->len && n != f->len)
            return bad(c, NRM_E_ARG, "%s has %d elements, not %d", path, n, f->len);
        if ((f->kind == F_INDICES || f->kind == F_OBJECTS) && n < f->len)
            return bad(c, NRM_E_ARG, "%s has %d elements, fewer than %d", path, n, f->len);
        int saved = c->len[A_ANIMATION_SAMPLERS];
        for (const cJSON *e = v->child; e; e = e->next, i++) {
            size_t k = plen + (size_t)snprintf(path + plen, 256 - plen, "[%d]", i);
            k = k < 255 ? k : 255;
            int ok = 1;
            if (f->kind == F_INDICES) ok = index_ok(c, e, f->target, path);
            else if (f->kind == F_NUMBERS && !(cJSON_IsNumber(e) && isfinite(e->valuedouble)))
                ok = bad(c, NRM_E_ARG, "%s is %s, not a finite number", path, cJSON_IsNumber(e) ? "not finite" : type_name(e));
            else if (f->kind == F_STRINGS && !cJSON_IsString(e))
                ok = bad(c, NRM_E_ARG, "%s is %s, not a string", path, type_name(e));
            else if (f->kind == F_INDEX_MAPS) {
                field map = *f;
                map.kind = F_INDEX_MAP;
                ok = check_field(c, e, &map, path, k);
            } else if (f->kind == F_OBJECTS) {
                if (!cJSON_IsObject(e))
                    ok = bad(c, NRM_E_ARG, "%s is %s, not an object", path, type_name(e));
                else {
                    if (f->sub == animation_fields) { /* channels index this animation's own samplers */
                        const cJSON *s = cJSON_GetObjectItemCaseSensitive(e, "samplers");
                        c->len[A_ANIMATION_SAMPLERS] = cJSON_IsArray(s) ? cJSON_GetArraySize(s) : 0;
                    }
                    ok = walk(c, e, f->sub, path, k);
                }
            }
            path[plen] = '\0';
            if (!ok)
                return 0;
        }
        c->len[A_ANIMATION_SAMPLERS] = saved;
        return 1;
    }
    case F_INDEX_MAP:
        if (!cJSON_IsObject(v))
            return bad(c, NRM_E_ARG, "%s is %s, not an object", path, type_name(v));
        for (const cJSON *e = v->child; e; e = e->next) {
            size_t k = plen + (size_t)snprintf(path + plen, 256 - plen, ".%.40s", e->string);
            (void)k;
            int ok = index_ok(c, e, f->target, path);
            path[plen] = '\0';
            if (!ok)
                return 0;
        }
        return 1;
    case F_WHOLE:
        if (!cJSON_IsNumber(v))
            return bad(c, NRM_E_ARG, "%s is %s, not a whole number", path, type_name(v));
        if (!is_integer(v))
            return not_integer(c, v, path);
        if (f->set) {
            for (const int *s = f->set; *s >= 0; s++)
                if (v->valuedouble == *s)
                    return 1;
            return bad(c, NRM_E_ARG, "%s is %.16g, not one of glTF's values for it", path, v->valuedouble);
        }
        if (!(v->valuedouble >= f->lo && v->valuedouble <= f->hi))
            return f->hi == MAX_NUMBER ? bad(c, NRM_E_ARG, "%s is %.16g; it must be %.16g or more", path, v->valuedouble, f->lo)
                                       : bad(c, NRM_E_ARG, "%s is %.16g, out of range (%.16g to %.16g)", path,
                                             v->valuedouble, f->lo, f->hi);
        return 1;
    case F_NUMBER:
        if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble))
            return bad(c, NRM_E_ARG, "%s is %s, not a finite number", path, cJSON_IsNumber(v) ? "not finite" : type_name(v));
        if (!(v->valuedouble >= f->lo && v->valuedouble <= f->hi))
            return bad(c, NRM_E_ARG, "%s is %.16g, out of range (%g to %g)", path, v->valuedouble, f->lo, f->hi);
        return 1;
    case F_STRING:
        if (!cJSON_IsString(v))
            return bad(c, NRM_E_ARG, "%s is %s, not a string", path, type_name(v));
        if (f->names) {
            for (const char *const *s = f->names; *s; s++)
                if (strcmp(v->valuestring, *s) == 0)
                    return 1;
            return bad(c, NRM_E_ARG, "%s is \"%.40s\", not one of glTF's values for it", path, v->valuestring);
        }
        return 1;
    case F_VERSION: { /* glTF 2.0, 5.2: "<major>.<minor>"; this loader reads major 2 */
        const char *t = cJSON_IsString(v) ? v->valuestring : NULL;
        if (t && t[0] == '2' && t[1] == '.' && t[2] && strspn(t + 2, "0123456789") == strlen(t + 2))
            return 1;
        return t ? bad(c, NRM_E_ARG, "%s is \"%.40s\", not glTF 2's (2.0)", path, t)
                 : bad(c, NRM_E_ARG, "%s is %s, not a string", path, type_name(v));
    }
    case F_BOOL:
        return cJSON_IsBool(v) ? 1 : bad(c, NRM_E_ARG, "%s is %s, not true or false", path, type_name(v));
    case F_OBJECT:
        if (!cJSON_IsObject(v))
            return bad(c, NRM_E_ARG, "%s is %s, not an object", path, type_name(v));
        return walk(c, v, f->sub, path, plen);
    }
    return 1;
}

static int walk(ctx *c, const cJSON *obj, const field *fields, char *path, size_t plen)
{
    for (const field *f = fields; f->key; f++) {
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, f->key);
        size_t k = plen + (size_t)snprintf(path + plen, 256 - plen, "%s%s", plen ? "." : "", f->key);
        k = k < 255 ? k : 255;
        int ok = v ? check_field(c, v, f, path, k) : !f->required || bad(c, NRM_E_ARG, "%s is missing", path);
        path[plen] = '\0';
        if (!ok)
            return 0;
    }
    return 1;
}

/* --- buffers: sizes, uris, the path policy --- */

static const cJSON *item(const cJSON *o, const char *k) { return cJSON_GetObjectItemCaseSensitive(o, k); }
/* Element i of array a (NULL past its end). */
static const cJSON *at(const ctx *c, int a, double i) { return i >= 0 && i < c->len[a] ? c->elem[a][(int)i] : NULL; }
static double number(const cJSON *o, const char *k, double dflt)
{
    const cJSON *v = item(o, k);
    return cJSON_IsNumber(v) ? v->valuedouble : dflt;
}

void gltf_model_dir(const char *path, char *dir, size_t len)
{
    const char *slash = strrchr(path, '/');
    if (!slash) snprintf(dir, len, ".");
    else if (slash == path) snprintf(dir, len, "/");
    else snprintf(dir, len, "%.*s", (int)(slash - path), path);
}

/* tinygltf's data: URIs (IsDataURI), which are no files. */
static int is_data_uri(const char *u)
{
    static const char *const kinds[] = {"application/octet-stream", "image/jpeg", "image/png", "image/bmp", "image/gif",
                                        "text/plain", "application/gltf-buffer"};
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        size_t n = strlen(kinds[i]);
        if (strncmp(u, "data:", 5) == 0 && strncmp(u + 5, kinds[i], n) == 0 && strncmp(u + 5 + n, ";base64,", 8) == 0)
            return 1;
    }
    return 0;
}

/* A uri as tinygltf decodes it (dlib::urldecode: '+' is a space, %XY a byte, a bad digit 0). */
static size_t url_decode(const char *s, char *out, size_t cap)
{
    size_t n = 0, len = strlen(s);
    for (size_t i = 0; i < len && n + 1 < cap; i++) {
        if (s[i] == '+') out[n++] = ' ';
        else if (s[i] == '%' && len > i + 2) {
            unsigned v = 0;
            for (int k = 1; k <= 2; k++) {
                char h = s[i + k];
                v = v << 4 | (unsigned)(h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10
                                        : h >= 'A' && h <= 'F' ? h - 'A' + 10 : 0);
            }
            out[n++] = (char)v;
            i += 2;
        } else out[n++] = s[i];
    }
    out[n] = '\0';
    return n;
}

/* Whether the relative path p stays inside its directory, by its names alone. */
static int stays_inside(const char *p)
{
    int depth = 0;
    while (*p) {
        size_t n = strcspn(p, "/");
        if (n == 2 && p[0] == '.' && p[1] == '.') {
            if (--depth < 0)
                return 0;
        } else if (n && !(n == 1 && p[0] == '.')) {
            depth++;
        }
        p += n;
        p += *p == '/';
    }
    return 1;
}

static const char *file_kind(mode_t m)
{
    return S_ISDIR(m) ? "a directory" : S_ISFIFO(m) ? "a FIFO" : S_ISCHR(m) ? "a character device"
           : S_ISBLK(m) ? "a block device" : S_ISSOCK(m) ? "a socket" : "not a regular file";
}

static int buffer_file(ctx *c, int i, const char *uri, double length, const char *dir, const char *dir_real)
{
    char decoded[PATH_MAX], asked[2 * PATH_MAX + 2], real[PATH_MAX];
    const char *hint = " (--allow-outside-paths reads it)";
    size_t n = url_decode(uri, decoded, sizeof decoded);
    if (strlen(uri) >= sizeof decoded)
        return bad(c, NRM_E_ARG, "buffers[%d].uri is longer than %d bytes", i, PATH_MAX);
    if (strlen(decoded) != n)
        return bad(c, NRM_E_ARG, "buffers[%d].uri '%.80s' decodes to a NUL byte", i, uri);
    if (n == 0)
        return bad(c, NRM_E_ARG, "buffers[%d].uri is empty", i);
    if (decoded[0] == '/' && !c->policy->allow_outside_paths)
        return bad(c, NRM_E_ARG, "buffers[%d].uri '%.80s' is an absolute path, outside the model's directory%s", i, uri, hint);
    if (!stays_inside(decoded) && !c->policy->allow_outside_paths)
        return bad(c, NRM_E_ARG, "buffers[%d].uri '%.80s' leaves the model's directory%s", i, uri, hint);
    size_t dl = strlen(dir); /* tinygltf's JoinPath */
    snprintf(asked, sizeof asked, "%s%s%s", dir, dl && dir[dl - 1] != '/' ? "/" : "", decoded);
    if (!realpath(decoded[0] == '/' ? decoded : asked, real))
        return bad(c, NRM_E_ARG, "buffers[%d].uri '%.80s': %s", i, uri, strerror(errno));
    size_t rl = strlen(dir_real);
    if (!c->policy->allow_outside_paths &&
        !(strncmp(real, dir_real, rl) == 0 && (real[rl] == '/' || (rl == 1 && dir_real[0] == '/'))))
        return bad(c, NRM_E_ARG, "buffers[%d].uri '%.80s' resolves outside the model's directory (a symbolic link)%s", i,
                   uri, hint);
    struct stat st;
    if (stat(real, &st) != 0)
        return bad(c, NRM_E_ARG, "buffers[%d].uri '%.80s': %s", i, uri, strerror(errno));
    if (!S_ISREG(st.st_mode))
        return bad(c, NRM_E_ARG, "buffers[%d].uri '%.80s' is %s, not a regular file", i, uri, file_kind(st.st_mode));
    if ((double)st.st_size != length)
        return bad(c, NRM_E_ARG, "buffers[%d].byteLength is %.0f but '%.80s' has %lld bytes", i, length, uri,
                   (long long)st.st_size);
    if (c->out->nfiles == GLTF_MAX_BUFFER_FILES)
        return bad(c, NRM_E_RANGE, "it names more than %d buffer files (the budget; docs/input-limits.md)",
                   GLTF_MAX_BUFFER_FILES);
    gltf_buffer_file *f = &c->out->files[c->out->nfiles];
    f->asked = strdup(asked);
    f->real = strdup(real);
    f->bytes = (size_t)st.st_size;
    if (!f->asked || !f->real) {
        free(f->asked);
        free(f->real);
        return bad(c, NRM_E_NOMEM, "out of memory");
    }
    c->out->nfiles++;
    return 1;
}

static int check_buffers(ctx *c, const char *path, int binary)
{
    const cJSON *bufs = c->array[A_BUFFERS];
    double total = 0;
    for (const cJSON *b = bufs ? bufs->child : NULL; b; b = b->next)
        total += number(b, "byteLength", 0);
    if (total > (double)GLTF_MAX_BUFFER_BYTES)
        return bad(c, NRM_E_RANGE, "its buffers declare %.0f bytes; the budget is %zu (docs/input-limits.md)", total,
                   GLTF_MAX_BUFFER_BYTES);
    char dir[PATH_MAX], dir_real[PATH_MAX];
    gltf_model_dir(path, dir, sizeof dir);
    if (!realpath(dir, dir_real))
        return bad(c, NRM_E_ARG, "its directory '%.80s': %s", dir, strerror(errno));
    c->out->files = calloc(c->len[A_BUFFERS] < GLTF_MAX_BUFFER_FILES ? (size_t)c->len[A_BUFFERS] + 1 : GLTF_MAX_BUFFER_FILES,
                           sizeof *c->out->files);
    if (!c->out->files)
        return bad(c, NRM_E_NOMEM, "out of memory");
    int i = 0;
    for (const cJSON *b = bufs ? bufs->child : NULL; b; b = b->next, i++) {
        const cJSON *uri = item(b, "uri");
        double length = number(b, "byteLength", 0);
        if (!uri) {
            if (!binary || i > 0 || !c->out->bin_len)
                return bad(c, NRM_E_ARG, "buffers[%d] has no uri (only a GLB's first buffer is its BIN chunk)", i);
            if (length > (double)c->out->bin_len)
                return bad(c, NRM_E_ARG, "buffers[0].byteLength is %.0f but the GLB's BIN chunk has %zu bytes", length,
                           c->out->bin_len);
        } else if (!is_data_uri(uri->valuestring) && !buffer_file(c, i, uri->valuestring, length, dir, dir_real)) {
            return 0;
        }
    }
    i = 0;
    for (const cJSON *v = c->array[A_BUFFER_VIEWS] ? c->array[A_BUFFER_VIEWS]->child : NULL; v; v = v->next, i++) {
        int bi = (int)number(v, "buffer", 0);
        double end = number(v, "byteOffset", 0) + number(v, "byteLength", 0);
        double have = number(at(c, A_BUFFERS, bi), "byteLength", 0);
        if (end > have)
            return bad(c, NRM_E_ARG, "bufferViews[%d] ends at byte %.0f, past the %.0f bytes of buffers[%d]", i, end, have, bi);
    }
    return 1;
}

/* --- Draco: the project's own message, before anything about its accessors --- */

static int check_draco(ctx *c)
{
    const char *msg = "its meshes are Draco-compressed (KHR_draco_mesh_compression), which shellrender does not decode: "
                      "export it uncompressed (for example gltf-transform's 'cp' command) and try again";
    const cJSON *req = item(c->root, "extensionsRequired");
    for (const cJSON *e = cJSON_IsArray(req) ? req->child : NULL; e; e = e->next)
        if (cJSON_IsString(e) && strcmp(e->valuestring, "KHR_draco_mesh_compression") == 0)
            return bad(c, NRM_E_ARG, "%s", msg);
    for (const cJSON *m = c->array[A_MESHES] ? c->array[A_MESHES]->child : NULL; m; m = m->next) {
        const cJSON *prims = item(m, "primitives");
        for (const cJSON *p = cJSON_IsArray(prims) ? prims->child : NULL; p; p = p->next) {
            const cJSON *ext = item(p, "extensions"), *pos = item(item(p, "attributes"), "POSITION");
            if (!item(ext, "KHR_draco_mesh_compression"))
                continue;
            const cJSON *a = cJSON_IsNumber(pos) ? at(c, A_ACCESSORS, pos->valuedouble) : NULL;
            if (!a || !item(a, "bufferView")) /* no uncompressed fallback to draw */
                return bad(c, NRM_E_ARG, "%s", msg);
        }
    }
    return 1;
}

/* --- budgets: what the drawn scene expands to --- */

typedef struct totals { double nodes, prims, verts, tris; } totals;

typedef struct graph {
    ctx *c;
    totals *node, *mesh;
    char *state; /* nodes: 0 unseen, 1 on the path, 2 done; meshes: 0 unseen, 2 done */
    char *mesh_state;
} graph;

static double accessor_count(const ctx *c, const cJSON *index)
{
    return cJSON_IsNumber(index) ? number(at(c, A_ACCESSORS, index->valuedouble), "count", 0) : 0;
}

/* A mesh's primitives, the vertices the loader reads for them (POSITION, and
 * NORMAL of as many) and their triangles; one primitive alone within budget. */
static int mesh_totals(graph *g, int mi)
{
    ctx *c = g->c;
    totals t = {0, 0, 0, 0};
    const cJSON *prims = item(at(c, A_MESHES, mi), "primitives");
    int pi = 0;
    for (const cJSON *p = prims->child; p; p = p->next, pi++) {
        double mode = number(p, "mode", 4);
        t.prims++;
        if (mode < 4)
            continue; /* points and lines: skipped */
        const cJSON *attr = item(p, "attributes"), *pos = item(attr, "POSITION"), *nrm = item(attr, "NORMAL");
        double v = accessor_count(c, pos), n = item(p, "indices") ? accessor_count(c, item(p, "indices")) : v;
        double tris = mode == 4 ? floor(n / 3) : fmax(0, n - 2);
        if (v > GLTF_MAX_VERTICES)
            return bad(c, NRM_E_RANGE, "meshes[%d].primitives[%d] has %.0f vertices (accessors[%.0f].count); the budget is "
                       "%.0f (docs/input-limits.md)", mi, pi, v, pos->valuedouble, GLTF_MAX_VERTICES);
        if (tris > GLTF_MAX_TRIANGLES)
            return bad(c, NRM_E_RANGE, "meshes[%d].primitives[%d] has %.0f triangles; the budget is %.0f "
                       "(docs/input-limits.md)", mi, pi, tris, GLTF_MAX_TRIANGLES);
        if (nrm && pos && accessor_count(c, nrm) != v)
            return bad(c, NRM_E_ARG, "meshes[%d].primitives[%d] has %.0f normals for %.0f positions", mi, pi,
                       accessor_count(c, nrm), v);
        t.verts += v;
        t.tris += tris;
    }
    g->mesh[mi] = t;
    g->mesh_state[mi] = 2;
    return 1;
}

static int visit(graph *g, int n, int depth)
{
    ctx *c = g->c;
    if (g->state[n] == 2)
        return 1;
    if (g->state[n] == 1)
        return bad(c, NRM_E_ARG, "nodes[%d] is its own ancestor (a cycle)", n);
    if (depth > 64)
        return bad(c, NRM_E_RANGE, "the node tree is deeper than 64");
    g->state[n] = 1;
    const cJSON *nd = at(c, A_NODES, n), *mesh = item(nd, "mesh");
    totals t = {1, 0, 0, 0};
    if (mesh) {
        int mi = (int)mesh->valuedouble;
        if (!g->mesh_state[mi] && !mesh_totals(g, mi))
            return 0;
        t.prims = g->mesh[mi].prims;
        t.verts = g->mesh[mi].verts;
        t.tris = g->mesh[mi].tris;
    }
    const cJSON *children = item(nd, "children");
    for (const cJSON *ch = children ? children->child : NULL; ch; ch = ch->next) {
        int k = (int)ch->valuedouble;
        if (!visit(g, k, depth + 1))
            return 0;
        t.nodes += g->node[k].nodes;
        t.prims += g->node[k].prims;
        t.verts += g->node[k].verts;
        t.tris += g->node[k].tris;
    }
    g->node[n] = t;
    g->state[n] = 2;
    return 1;
}

/* The roots the loader draws: the default scene's (glTF's "scene", else
 * scene 0), or with no scenes every node that is no node's child. */
static int check_budgets(ctx *c)
{
    int nn = c->len[A_NODES], nm = c->len[A_MESHES];
    graph g = {c, calloc((size_t)nn + 1, sizeof(totals)), calloc((size_t)nm + 1, sizeof(totals)), calloc((size_t)nn + 1, 1),
               calloc((size_t)nm + 1, 1)};
    int ok = g.node && g.mesh && g.state && g.mesh_state ? 1 : bad(c, NRM_E_NOMEM, "out of memory");
    char *child = ok ? calloc((size_t)nn + 1, 1) : NULL;
    totals all = {0, 0, 0, 0};
    const cJSON *roots = NULL;
    if (ok && c->len[A_SCENES]) {
        const cJSON *s = item(c->root, "scene");
        roots = item(at(c, A_SCENES, s ? s->valuedouble : 0), "nodes");
    } else if (ok && child) {
        for (const cJSON *nd = c->array[A_NODES] ? c->array[A_NODES]->child : NULL; nd; nd = nd->next)
            for (const cJSON *ch = item(nd, "children") ? item(nd, "children")->child : NULL; ch; ch = ch->next)
                child[(int)ch->valuedouble] = 1;
    } else if (ok) {
        ok = bad(c, NRM_E_NOMEM, "out of memory");
    }
    if (ok && roots) {
        for (const cJSON *r = roots->child; r && ok; r = r->next) {
            int k = (int)r->valuedouble;
            ok = visit(&g, k, 0);
            all.nodes += g.node[k].nodes; all.prims += g.node[k].prims; all.verts += g.node[k].verts; all.tris += g.node[k].tris;
        }
    } else if (ok && !c->len[A_SCENES]) {
        for (int k = 0; k < nn && ok; k++)
            if (!child[k]) {
                ok = visit(&g, k, 0);
                all.nodes += g.node[k].nodes; all.prims += g.node[k].prims; all.verts += g.node[k].verts; all.tris += g.node[k].tris;
            }
    }
    const struct { double n, budget; const char *verb, *what, *counted; } scene_budget[] = {
        {all.prims, GLTF_MAX_PRIMITIVES, "draws", "primitives", "a shared mesh once a node"},
        {all.verts, GLTF_MAX_VERTICES, "draws", "vertices", "a shared mesh once a node"},
        {all.tris, GLTF_MAX_TRIANGLES, "draws", "triangles", "a shared mesh once a node"},
        {all.nodes, GLTF_MAX_NODE_INSTANCES, "visits", "nodes", "a shared node once a parent"}};
    for (size_t i = 0; ok && i < sizeof scene_budget / sizeof scene_budget[0]; i++)
        if (scene_budget[i].n > scene_budget[i].budget)
            ok = bad(c, NRM_E_RANGE, "its scene %s %.0f %s (%s); the budget is %.0f (docs/input-limits.md)", scene_budget[i].verb,
                     scene_budget[i].n, scene_budget[i].what, scene_budget[i].counted, scene_budget[i].budget);
    c->out->node_instances = all.nodes;
    c->out->primitives = all.prims;
    c->out->vertices = all.verts;
    c->out->triangles = all.tris;
    free(g.node); free(g.mesh); free(g.state); free(g.mesh_state); free(child);
    return ok;
}

/* --- the whole check --- */

/* The document's arrays (those that are arrays: the walk reports the rest). */
static int index_arrays(ctx *c)
{
    static const char *const keys[A_LIGHTS] = {"accessors", "animations", "buffers", "bufferViews", "cameras", "images",
                                               "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures"};
    for (int a = 0; a < A_LIGHTS; a++)
        c->array[a] = item(c->root, keys[a]);
    c->array[A_LIGHTS] = item(item(item(c->root, "extensions"), "KHR_lights_punctual"), "lights");
    for (int a = 0; a < A_ANIMATION_SAMPLERS; a++) {
        if (!cJSON_IsArray(c->array[a])) {
            c->array[a] = NULL;
            continue;
        }
        int n = cJSON_GetArraySize(c->array[a]), i = 0;
        if (!(c->elem[a] = malloc(((size_t)n + 1) * sizeof *c->elem[a])))
            return bad(c, NRM_E_NOMEM, "out of memory");
        for (const cJSON *e = c->array[a]->child; e; e = e->next)
            c->elem[a][i++] = e;
        c->len[a] = n;
    }
    return 1;
}

nrm_status gltf_check(const char *path, const unsigned char *bytes, size_t n, const gltf_policy *policy,
                      gltf_checked *out, char *err, size_t errlen)
{
    static const gltf_policy strict = {0};
    ctx c = {0};
    c.policy = policy ? policy : &strict;
    c.out = out;
    c.err = err;
    c.errlen = errlen;
    memset(out, 0, sizeof *out);
    if (err && errlen) err[0] = '\0';
    int binary = n >= 4 && memcmp(bytes, "glTF", 4) == 0;
    if (n > GLTF_MAX_FILE_BYTES) {
        bad(&c, NRM_E_RANGE, "it has %zu bytes; the budget is %zu (docs/input-limits.md)", n, GLTF_MAX_FILE_BYTES);
        return c.st;
    }
    if (n == 0) { /* nothing to scan (and bytes may be NULL) */
        bad(&c, NRM_E_ARG, "not a valid glTF file: it is empty");
        return c.st;
    }
    if (binary ? !check_glb(&c, bytes, n) : 0)
        return c.st;
    if (!binary) {
        out->json_at = 0;
        out->json_len = n;
    }
    const unsigned char *j = bytes + out->json_at;
    size_t jn = out->json_len;
    if (jn >= 3 && memcmp(j, "\xEF\xBB\xBF", 3) == 0) { /* a byte-order mark, which tinygltf skips */
        j += 3;
        jn -= 3;
    }
    scan s = {0};
    cJSON *root = NULL;
    char where[256] = "";
    if (scan_json(&c, j, jn, &s)) {
        const char *end = NULL;
        root = cJSON_ParseWithLengthOpts((const char *)j, jn, &end, 0);
        size_t k = 0;
        int ok = 1;
        if (root)
            mark_numbers(root, &s, &k, &ok);
        if (!root || !ok || k != s.nnum)
            bad(&c, NRM_E_ARG, "not a valid glTF file: its JSON does not parse (at byte %zu)",
                end ? (size_t)(end - (const char *)j) : (size_t)0);
        else if (!cJSON_IsObject(root))
            bad(&c, NRM_E_ARG, "not a valid glTF file: its JSON is not an object");
    }
    free(s.is_int);
    c.root = root;
    if (c.st == NRM_OK && unique_keys(&c, root, where, 0) && index_arrays(&c) && check_draco(&c) &&
        walk(&c, root, root_fields, where, 0) && check_buffers(&c, path, binary))
        check_budgets(&c);
    for (int a = 0; a < A_COUNT; a++)
        free(c.elem[a]);
    cJSON_Delete(root);
    if (c.st != NRM_OK)
        gltf_checked_free(out);
    return c.st;
}

void gltf_checked_free(gltf_checked *c)
{
    for (size_t i = 0; c->files && i < c->nfiles; i++) {
        free(c->files[i].asked);
        free(c->files[i].real);
    }
    free(c->files);
    c->files = NULL;
    c->nfiles = 0;
}

const gltf_buffer_file *gltf_checked_file(const gltf_checked *c, const char *asked)
{
    for (size_t i = 0; i < c->nfiles; i++)
        if (strcmp(c->files[i].asked, asked) == 0)
            return &c->files[i];
    return NULL;
}
