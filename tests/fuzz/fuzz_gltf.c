/* fuzz_gltf.c - libFuzzer harness: any bytes as a .gltf or .glb file, through
 * tinygltf, our accessor checks and scene building, mesh normals, and a tiny
 * frame of the rasterizer.  Built by `make fuzz`; replayed by `make check`.
 *
 * Its mutator knows the GLB layout (a 12-byte header, then chunks of an
 * 8-byte header): one input in three gets a structural change instead of
 * libFuzzer's byte-level ones: a version, the total length, a chunk's length
 * off by 1, 4 or 8 or anything, a chunk's type, a chunk appended or cut,
 * the BIN chunk and its buffer's byteLength grown together, or a .gltf
 * wrapped as a GLB: byte flips alone did not make, in 10 minutes, the BIN
 * chunk length that counts its own header with a buffer to match. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "fuzz_file.h"
#include "io/gltf_io.h"
#include "nrm/mesh_normals.h"
#include "nrm/raster.h"

/* libFuzzer's own mutator: weak, for the replay build (tests/fuzz/replay.c), which has none and mutates nothing. */
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size) __attribute__((weak));

static uint32_t rd32(const uint8_t *p) { return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }
static void wr32(uint8_t *p, uint32_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); p[2] = (uint8_t)(v >> 16); p[3] = (uint8_t)(v >> 24); }

/* A small deterministic generator from libFuzzer's seed. */
static uint32_t next(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* A length nudged: by +-1, +-4 or +-8 (a chunk header counted or not), to a power of two, or random. */
static uint32_t nudge(uint32_t v, uint32_t *s)
{
    static const int32_t d[] = {1, -1, 4, -4, 8, -8, 12, -12};
    uint32_t r = next(s) % 10;
    return r < 8 ? v + (uint32_t)d[r] : r == 8 ? (uint32_t)1 << (next(s) % 32) : next(s);
}

/* The offsets of up to 8 chunk headers in a GLB of size bytes, as laid out (lengths as written). */
static size_t chunks(const uint8_t *d, size_t size, size_t at[8])
{
    size_t n = 0;
    for (size_t o = 12; o + 8 <= size && n < 8; o += 8 + (size_t)rd32(d + o)) {
        at[n++] = o;
        if (rd32(d + o) > size)
            break;
    }
    return n;
}

/* The BIN chunk's length and the first buffer's byteLength (in the JSON)
 * grown by the same few bytes, the data kept: a writer that counted the
 * chunk's own header writes both so, and tinygltf 2.7 then copied the
 * buffer from past the file.  The JSON is rewritten in place (its chunk
 * re-padded); 0 where the layout or the JSON is not as expected. */
static size_t grow_bin_and_buffer(uint8_t *d, size_t size, size_t max, uint32_t *s)
{
    size_t at[8], n = chunks(d, size, at);
    if (n < 2 || at[1] != 20 + (size_t)rd32(d + 12) || at[1] > size)
        return 0;
    const char *j = (const char *)d + 20, *end = (const char *)d + at[1];
    const char *b = NULL, *k = NULL;
    for (const char *p = j; p + 9 < end && !b; p++)
        if (memcmp(p, "\"buffers\"", 9) == 0) b = p;
    for (const char *p = b; p && p + 12 < end && !k; p++)
        if (memcmp(p, "\"byteLength\"", 12) == 0) k = p + 12;
    if (!k)
        return 0;
    while (k < end && (*k == ' ' || *k == ':')) k++;
    const char *e = k;
    while (e < end && *e >= '0' && *e <= '9') e++;
    if (e == k)
        return 0;
    static const uint32_t grow[] = {8, 4, 12, 16};
    uint32_t g = grow[next(s) % 4], len = rd32(d + at[1]) + g;
    char num[16];
    int nl = snprintf(num, sizeof num, "%u", (unsigned)len);
    size_t head = (size_t)(k - j), tail = (size_t)(end - e), json = head + (size_t)nl + tail;
    size_t pad = (4 - json % 4) % 4, rest = size - at[1], total = 20 + json + pad + rest;
    if (total > max)
        return 0;
    uint8_t *tmp = malloc(total);
    if (!tmp)
        return 0;
    memcpy(tmp, d, 20);
    memcpy(tmp + 20, j, head);
    memcpy(tmp + 20 + head, num, (size_t)nl);
    memcpy(tmp + 20 + head + nl, e, tail);
    memset(tmp + 20 + json, ' ', pad);
    memcpy(tmp + 20 + json + pad, d + at[1], rest);
    wr32(tmp + 8, (uint32_t)total);
    wr32(tmp + 12, (uint32_t)(json + pad));
    wr32(tmp + 20 + json + pad, len);
    memcpy(d, tmp, total);
    free(tmp);
    return total;
}

static size_t glb_mutate(uint8_t *d, size_t size, size_t max, uint32_t *s)
{
    if (size < 4 || memcmp(d, "glTF", 4) != 0) { /* a .gltf: wrapped as a GLB's JSON chunk */
        size_t pad = (4 - size % 4) % 4, total = 20 + size + pad;
        if (total > max)
            return 0;
        memmove(d + 20, d, size);
        memset(d + 20 + size, ' ', pad);
        memcpy(d, "glTF", 4);
        wr32(d + 4, 2);
        wr32(d + 8, (uint32_t)total);
        wr32(d + 12, (uint32_t)(size + pad));
        memcpy(d + 16, "JSON", 4);
        return total;
    }
    if (size < 12)
        return 0;
    size_t at[8], n = chunks(d, size, at);
    switch (next(s) % 8) {
    case 7: return grow_bin_and_buffer(d, size, max, s);
    case 0: wr32(d + 4, next(s) % 4); break; /* version 0 to 3 */
    case 1: wr32(d + 8, next(s) % 2 ? (uint32_t)size : nudge((uint32_t)size, s)); break;
    case 2: /* a chunk's length */
        if (!n) return 0;
        { size_t k = at[next(s) % n]; wr32(d + k, nudge(rd32(d + k), s)); }
        break;
    case 3: { /* a chunk's type */
        static const char *const types[] = {"JSON", "BIN\0", "XYZW", "\0\0\0\0"};
        if (!n) return 0;
        memcpy(d + at[next(s) % n] + 4, types[next(s) % 4], 4);
        break;
    }
    case 4: { /* a chunk appended, its length right or nudged */
        uint32_t len = 4 * (next(s) % 16);
        if (size + 8 + len > max) return 0;
        wr32(d + size, next(s) % 2 ? len : nudge(len, s));
        memcpy(d + size + 4, next(s) % 2 ? "BIN\0" : "XYZW", 4);
        memset(d + size + 8, 0, len);
        size += 8 + len;
        wr32(d + 8, (uint32_t)size);
        break;
    }
    case 5: /* cut at a chunk boundary or inside a header */
        if (!n) return 0;
        size = at[next(s) % n] + next(s) % 9;
        wr32(d + 8, (uint32_t)size);
        break;
    default: /* the BIN chunk's length counting its own header, the total kept */
        if (n < 2) return 0;
        wr32(d + at[1], rd32(d + at[1]) + 8);
        break;
    }
    return size;
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
    uint32_t s = seed | 1;
    if (next(&s) % 3 == 0) {
        size_t n = glb_mutate(data, size, max_size, &s);
        if (n)
            return n;
    }
    return LLVMFuzzerMutate ? LLVMFuzzerMutate(data, size, max_size) : size;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    if (!fuzz_file("gltf", "gltf", data, size, path))
        return 0;
    nrm_scene *s;
    gltf_report rep;
    char err[256];
    if (gltf_load(path, &s, &rep, err, sizeof err) == NRM_OK) {
        if (s->mesh_count)
            nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_ANGLE, 0.5);
        if (!s->has_camera)
            nrm_scene_frame_camera(s);
        if (!s->light_count)
            nrm_scene_add_default_light(s);
        nrm_framebuffer *fb = nrm_framebuffer_create(8, 8);
        nrm_raster_options o = {.kernel = {{NRM_SPAN_ANGULAR_STABLE, NRM_CLASSICAL}, NRM_FORMAT_F32}, .perspective = 1, .threads = 1, .plan = NULL};
        if (fb && s->has_camera)
            nrm_render(s, &o, fb, NULL);
        nrm_framebuffer_destroy(fb);
        nrm_scene_destroy(s);
    }
    unlink(path);
    return 0;
}
