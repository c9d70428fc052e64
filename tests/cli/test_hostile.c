/* test_hostile.c - hostile inputs, one class a case (issue 37): each is made
 * here (the small ones are also in tests/malformed/), run through
 * $SHELLRENDER's render, ref and bake, or diff for images (default ./shellrender) with a time
 * limit, and must either draw within 1.5 GB and 60 s or be refused with
 * the documented exit code and one line that names the input and what is
 * wrong; the peak RSS is measured by wait4().
 *
 * `test_hostile --write DIR` only writes the inputs; `test_hostile --sweep`
 * runs every case, the large ones too, and prints one line a run (seconds,
 * peak MB, exit code, the error) without failing: tools/verify/hostile.sh
 * runs it over the release and sanitized builds.  Under make check, cases
 * marked heavy are left to the sweep when $SHELLRENDER is a sanitized build. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <png.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "testing.h"

static const char *dir = "build/hostile";
static int sweep;

/* --- writing the inputs --- */

static void put(const char *name, const void *data, size_t n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, n, f) != n || fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(2);
    }
}

static void put_text(const char *name, const char *text) { put(name, text, strlen(text)); }

/* A sparse file of n bytes (all zeros, no blocks on disk). */
static void put_sparse(const char *name, off_t n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ftruncate(fd, n) != 0 || close(fd) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(2);
    }
}

static void le32(unsigned char *p, uint32_t v) { p[0] = (unsigned char)v; p[1] = (unsigned char)(v >> 8); p[2] = (unsigned char)(v >> 16); p[3] = (unsigned char)(v >> 24); }

/* One triangle, positions then three u16 indices and padding: 44 bytes. */
static void triangle_bin(unsigned char out[44])
{
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t idx[4] = {0, 1, 2, 0};
    memcpy(out, pos, 36);
    memcpy(out + 36, idx, 8);
}

#define TRI_JSON_HEAD "{\"asset\":{\"version\":\"2.0\"},"
#define TRI_VIEWS "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":6}],"
#define TRI_ACCESSORS "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]}," \
                      "{\"bufferView\":1,\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"}],"
#define TRI_MESH "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],"
/* the triangle's 44 bytes, base64 */
#define TRI_URI "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="

/* A GLB of the triangle: JSON chunk, then a BIN chunk whose length field is
 * bin_len_delta off, and the buffer's byteLength with it (as a writer that
 * counted the chunk's header would write both). */
static void put_glb(const char *name, int bin_len_delta, uint32_t version, const char *bin_type)
{
    char json[1024];
    int n = snprintf(json, sizeof json, TRI_JSON_HEAD "\"buffers\":[{\"byteLength\":%d}]," TRI_VIEWS TRI_ACCESSORS TRI_MESH
                                        "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]}",
                     bin_len_delta > 0 && bin_len_delta < 64 ? 44 + bin_len_delta : 44);
    while (n % 4) json[n++] = ' ';
    unsigned char glb[2048];
    size_t total = 12 + 8 + (size_t)n + 8 + 44;
    memcpy(glb, "glTF", 4);
    le32(glb + 4, version);
    le32(glb + 8, (uint32_t)total);
    le32(glb + 12, (uint32_t)n);
    memcpy(glb + 16, "JSON", 4);
    memcpy(glb + 20, json, (size_t)n);
    le32(glb + 20 + n, (uint32_t)(44 + bin_len_delta));
    memcpy(glb + 24 + n, bin_type, 4);
    triangle_bin(glb + 28 + n);
    put(name, glb, total);
}

/* A triangle .gltf with the given middle (accessors, meshes, nodes, scenes, ...). */
static void put_tri(const char *name, const char *middle)
{
    char json[4096];
    snprintf(json, sizeof json, TRI_JSON_HEAD "\"buffers\":[{\"byteLength\":44,\"uri\":\"" TRI_URI "\"}]," TRI_VIEWS "%s}", middle);
    put_text(name, json);
}

/* A triangle .gltf whose buffer is the file uri names (byteLength 44). */
static void put_tri_uri(const char *name, const char *uri, const char *length)
{
    char json[4096];
    snprintf(json, sizeof json, TRI_JSON_HEAD "\"buffers\":[{\"byteLength\":%s,\"uri\":\"%s\"}]," TRI_VIEWS TRI_ACCESSORS TRI_MESH
             "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]}", length, uri);
    put_text(name, json);
}

/* A sparse POSITION accessor without a buffer view (all zeros but three
 * vertices), count elements, drawn as mode with the triangle's 3 indices
 * (or none). */
static void put_sparse_positions(const char *name, const char *count, int mode, int indexed)
{
    char json[4096];
    snprintf(json, sizeof json,
             TRI_JSON_HEAD "\"buffers\":[{\"byteLength\":44,\"uri\":\"" TRI_URI "\"}]," TRI_VIEWS
             "\"accessors\":[{\"componentType\":5126,\"count\":%s,\"type\":\"VEC3\",\"sparse\":{\"count\":3,"
             "\"indices\":{\"bufferView\":1,\"componentType\":5123},\"values\":{\"bufferView\":0}}},"
             "{\"bufferView\":1,\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"}],"
             "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}%s,\"mode\":%d}]}],"
             "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]}",
             count, indexed ? ",\"indices\":1" : "", mode);
    put_text(name, json);
}

/* A DAG: a mesh of prims one-triangle primitives under levels of nodes with fan children each. */
static void put_dag(const char *name, int prims, int levels, int fan)
{
    size_t cap = 64 + (size_t)prims * 64 + (size_t)levels * ((size_t)fan * 8 + 32) + 4096;
    char *j = malloc(cap);
    size_t n = (size_t)snprintf(j, cap, TRI_JSON_HEAD "\"buffers\":[{\"byteLength\":44,\"uri\":\"" TRI_URI "\"}]," TRI_VIEWS
                                TRI_ACCESSORS "\"meshes\":[{\"primitives\":[");
    for (int p = 0; p < prims; p++)
        n += (size_t)snprintf(j + n, cap - n, "%s{\"attributes\":{\"POSITION\":0},\"indices\":1}", p ? "," : "");
    n += (size_t)snprintf(j + n, cap - n, "]}],\"nodes\":[");
    for (int l = 0; l < levels; l++) {
        n += (size_t)snprintf(j + n, cap - n, "%s{\"children\":[", l ? "," : "");
        for (int k = 0; k < fan; k++)
            n += (size_t)snprintf(j + n, cap - n, "%s%d", k ? "," : "", l + 1);
        n += (size_t)snprintf(j + n, cap - n, "]}");
    }
    n += (size_t)snprintf(j + n, cap - n, "%s{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]}", levels ? "," : "");
    put(name, j, n);
    free(j);
}

/* One mesh of prims primitives, each the triangle. */
static void put_many_primitives(const char *name, int prims)
{
    put_dag(name, prims, 0, 0);
}

/* A strip over a u8 index buffer of zeros in an external file: count indices, every triangle degenerate. */
static void put_zero_strip(const char *name, const char *bin, long count)
{
    char json[2048];
    snprintf(json, sizeof json,
             TRI_JSON_HEAD "\"buffers\":[{\"byteLength\":44,\"uri\":\"" TRI_URI "\"},{\"byteLength\":%ld,\"uri\":\"%s\"}],"
             "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":1,\"byteLength\":%ld}],"
             "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]},"
             "{\"bufferView\":1,\"componentType\":5121,\"count\":%ld,\"type\":\"SCALAR\"}],"
             "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"mode\":5}]}],"
             "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]}",
             count, bin, count, count);
    put_text(name, json);
    put_sparse(bin, count);
}

/* A square RGBA PNG of side n and depth 8 or 16, all zeros, written a row at
 * a time; only its header and `rows` rows when rows < n (a cut-short file). */
static void put_png_rgba(const char *name, int n, int depth, int rows)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (!f || !png || !info || setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(2);
    }
    png_init_io(png, f);
    png_set_compression_level(png, 9);
    png_set_IHDR(png, info, (png_uint_32)n, (png_uint_32)n, depth, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    size_t len = (size_t)n * (size_t)depth / 2;
    unsigned char *row = calloc(len, 1);
    uint32_t noise = 1;
    for (size_t i = 0; rows < n && i < len; i++) /* a cut-short file's rows do not compress: its IDATs are written */
        row[i] = (unsigned char)((noise = noise * 1664525u + 1013904223u) >> 24);
    for (int y = 0; y < n && y < rows; y++)
        png_write_row(png, row);
    if (rows >= n)
        png_write_end(png, NULL);
    else
        png_write_flush(png); /* the rows so far, then the file ends inside its IDAT */
    free(row);
    fclose(f);
    png_destroy_write_struct(&png, &info);
}

static void write_inputs(int heavy)
{
    mkdir("build", 0755);
    mkdir(dir, 0755);
    char sub[512];
    snprintf(sub, sizeof sub, "%s/models", dir);
    mkdir(sub, 0755);
    /* 1: the GLB whose BIN chunk length counts its own 8-byte header, and its kin */
    put_glb("glb-bin-length-counts-header.glb", 8, 2, "BIN");
    put_glb("glb-bin-length-short.glb", -4, 2, "BIN");
    put_glb("glb-bin-length-huge.glb", 0x7fffff00, 2, "BIN");
    put_glb("glb-bin-type-wrong.glb", 0, 2, "XYZ");
    put_glb("glb-version-3.glb", 0, 3, "BIN");
    put_glb("glb-good.glb", 0, 2, "BIN");
    /* 2: silent acceptance */
    put_tri("mesh-2e40.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":1099511627776}],\"scenes\":[{\"nodes\":[0]}]");
    put_tri("scene-nodes-2e40.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0,1099511627776]}]");
    put_tri("scene-minus-5.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}],\"scene\":-5");
    put_tri("mesh-1.0.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":0.0}],\"scenes\":[{\"nodes\":[0]}]");
    put_tri("duplicate-nodes-matrix-3.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}],"
                                             "\"nodes\":[{\"mesh\":0,\"matrix\":[1,0,0]}]");
    put_tri("duplicate-accessors-byte-offset-half.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}],"
            "\"accessors\":[{\"bufferView\":0,\"byteOffset\":0.5,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"},"
            "{\"bufferView\":1,\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"}]");
    put_tri("duplicate-key-in-node.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":0,\"mesh\":1}],\"scenes\":[{\"nodes\":[0]}]");
    put_tri("nul-in-key.gltf", TRI_ACCESSORS TRI_MESH "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}],\"nodes\\u0000\":[]");
    put_tri("yfov-1e-30.gltf", TRI_ACCESSORS TRI_MESH "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":1e-30,"
            "\"znear\":0.1,\"zfar\":100}}],\"nodes\":[{\"mesh\":0},{\"camera\":0,\"translation\":[0.3,0.3,3]}],\"scenes\":[{\"nodes\":[0,1]}]");
    /* 3: memory in proportion to what is drawn */
    put_sparse_positions("sparse-no-view-50M.gltf", "50331648", 4, 1);
    put_sparse_positions("sparse-no-view-16M.gltf", "16777216", 4, 1);
    put_sparse_positions("sparse-no-view-4M.gltf", "4194304", 4, 1);
    put_dag("dag-65536-instances-256-primitives.gltf", 256, 4, 16);
    put_dag("dag-4096-instances-16-primitives.gltf", 16, 3, 16);
    put_dag("overdraw-65536.gltf", 64, 2, 32);
    put_many_primitives("primitives-65537.gltf", 65537);
    put_zero_strip("strip-16M-zero-indices.gltf", "zeros-16M.bin", 16777218);
    put_zero_strip("strip-4M-zero-indices.gltf", "zeros-4M.bin", 4194306);
    put_tri_uri("external-2GiB-mismatch.gltf", "big-2GiB.bin", "100");
    put_tri_uri("external-2GiB.gltf", "big-2GiB.bin", "2147483648");
    put_sparse("big-2GiB.bin", (off_t)1 << 31);
    put_tri("image-1.5GB.gltf", TRI_ACCESSORS "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"material\":0}]}],"
            "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}],\"textures\":[{\"source\":0}],"
            "\"images\":[{\"uri\":\"big-1.5GB.png\"},{\"uri\":\"fifo.png\"}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]");
    put_sparse("big-1.5GB.png", (off_t)3 << 29);
    /* 4: the path policy */
    put_tri_uri("buffer-uri-etc-passwd.gltf", "../../../../../../../etc/passwd", "44");
    put_tri_uri("buffer-uri-absolute.gltf", "/etc/passwd", "44");
    put_tri_uri("buffer-uri-symlink-out.gltf", "passwd-link.bin", "44");
    put_tri_uri("buffer-uri-fifo.gltf", "fifo.bin", "44");
    put_tri_uri("buffer-uri-directory.gltf", "models", "44");
    put_tri_uri("buffer-uri-dev-zero.gltf", "/dev/zero", "44");
    put_tri_uri("buffer-uri-percent-00.gltf", "tri.bin%00.png", "44");
    put_tri_uri("models/buffer-uri-up-one.gltf", "../tri.bin", "44");
    put_tri_uri("models/buffer-uri-inside.gltf", "sub/../tri.bin", "44");
    unsigned char tri[44];
    triangle_bin(tri);
    put("tri.bin", tri, 44);
    snprintf(sub, sizeof sub, "%s/models/sub", dir);
    mkdir(sub, 0755);
    put("models/tri.bin", tri, 44);
    char path[512];
    snprintf(path, sizeof path, "%s/passwd-link.bin", dir);
    unlink(path);
    if (symlink("/etc/passwd", path) != 0) perror(path);
    snprintf(path, sizeof path, "%s/fifo.bin", dir);
    unlink(path);
    if (mkfifo(path, 0644) != 0) perror(path);
    snprintf(path, sizeof path, "%s/fifo.png", dir);
    unlink(path);
    if (mkfifo(path, 0644) != 0) perror(path);
    /* 5: Draco */
    put_tri("draco-required.gltf",
            "\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],\"extensionsRequired\":[\"KHR_draco_mesh_compression\"],"
            "\"accessors\":[{\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"},{\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"}],"
            "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"extensions\":{\"KHR_draco_mesh_compression\":"
            "{\"bufferView\":0,\"attributes\":{\"POSITION\":0}}}}]}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]");
    if (heavy) {
        put_many_primitives("primitives-65536.gltf", 65536);
        put_many_primitives("primitives-1M.gltf", 1000000);
        put_sparse_positions("strip-16M-flat.gltf", "16777218", 5, 0);
        put_sparse_positions("strip-4M-flat.gltf", "4194304", 5, 0);
        put_sparse_positions("triangles-4M-flat.gltf", "4194303", 4, 0);
        put_png_rgba("rgba16-16384.png", 16384, 16, 16384);
    }
    /* diff reads rows: two 8192x8192 RGBA8 images (1 GiB each as float) compared within 1.5 GB */
    put_png_rgba("rgba8-8192.png", 8192, 8, 8192);
    put_png_rgba("rgba8-8192-copy.png", 8192, 8, 8192);
    put_png_rgba("rgba8-16384-cut.png", 16384, 8, 3);
    put_png_rgba("header-100000.png", 100000, 8, 1); /* its header and a row */
}

/* --- running shellrender --- */

typedef struct run_result {
    int code;      /* exit code, or 128 + signal */
    double seconds;
    double peak_mb;
    int timed_out;
    char err[2048];
} run_result;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static const char *binary(void) { return getenv("SHELLRENDER") ? getenv("SHELLRENDER") : "./shellrender"; }
static int sanitized(void) { return strstr(binary(), "san") != NULL; }

/* Run shellrender with args (split at spaces) under limit_s seconds. */
static run_result run(const char *args, double limit_s)
{
    run_result r = {0};
    char buf[2048], *argv[64];
    int argc = 0;
    snprintf(buf, sizeof buf, "%s", args);
    argv[argc++] = (char *)binary();
    for (char *p = strtok(buf, " "); p && argc < 63; p = strtok(NULL, " "))
        argv[argc++] = p;
    argv[argc] = NULL;
    char errpath[512];
    snprintf(errpath, sizeof errpath, "%s/stderr.txt", dir);
    double t0 = now_s();
    pid_t pid = fork();
    if (pid == 0) {
        int devnull = open("/dev/null", O_RDWR), e = open(errpath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(devnull, 0);
        dup2(devnull, 1);
        dup2(e, 2);
        setpgid(0, 0);
        if (!sanitized()) { /* 4 GB of address space: a runaway fails instead of taking the machine */
            struct rlimit as = {(rlim_t)4 << 30, (rlim_t)4 << 30};
            setrlimit(RLIMIT_AS, &as);
        }
        setenv("ASAN_OPTIONS", "hard_rss_limit_mb=4096:detect_leaks=0", 0);
        execv(argv[0], argv);
        _exit(127);
    }
    int status = 0;
    struct rusage ru;
    for (;;) {
        pid_t w = wait4(pid, &status, WNOHANG, &ru);
        if (w == pid)
            break;
        if (now_s() - t0 > limit_s && !r.timed_out) {
            r.timed_out = 1;
            kill(-pid, SIGKILL);
            kill(pid, SIGKILL);
        }
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
    }
    r.seconds = now_s() - t0;
    r.peak_mb = (double)ru.ru_maxrss / 1024.0;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    FILE *f = fopen(errpath, "r");
    size_t n = f ? fread(r.err, 1, sizeof r.err - 1, f) : 0;
    r.err[n] = '\0';
    if (f) fclose(f);
    return r;
}

/* A case: a command line ("%s" the directory), the exit code and the text
 * its one line must hold (NULL: exit 0 with no error). */
typedef struct hostile_case {
    const char *cls, *args;
    int code;
    const char *needle;
    int heavy; /* left to the sweep under a sanitized build */
} hostile_case;

#define R(f) "render " f " -o %s/out.png --size 320x240"
#define REF(f) "ref " f " -o %s/out.png --size 320x240"
#define BAKE(f) "bake " f " -o %s/out.c"
#define ALL3(cls, f, code, needle, heavy) {cls, R(f), code, needle, heavy}, {cls, REF(f), code, needle, heavy}, {cls, BAKE(f), code, needle, heavy}
/* drawn by render and ref; too large for the integer pipeline's 65535 vertices */
#define DRAWN(cls, f, heavy) {cls, R(f), 0, NULL, heavy}, {cls, REF(f), 0, NULL, heavy}, \
    {cls, BAKE(f), 65, "does not fit the integer pipeline", heavy}

static const hostile_case cases[] = {
    ALL3("glb-bin-length", "%s/glb-bin-length-counts-header.glb", 65, "GLB chunk 1 (at byte", 0),
    ALL3("glb-bin-length", "%s/glb-bin-length-short.glb", 65, "GLB chunk 2's header is cut short", 0),
    ALL3("glb-bin-length", "%s/glb-bin-length-huge.glb", 65, "past the end of the file", 0),
    {"glb-bin-type", R("%s/glb-bin-type-wrong.glb"), 65, "not BIN", 0},
    {"glb-version", R("%s/glb-version-3.glb"), 65, "version 3", 0},
    ALL3("glb-good", "%s/glb-good.glb", 0, NULL, 0),
    ALL3("index-range", "%s/mesh-2e40.gltf", 65, "nodes[0].mesh is 1099511627776, out of range (1 meshes)", 0),
    {"index-range", R("%s/scene-nodes-2e40.gltf"), 65, "scenes[0].nodes[1] is 1099511627776, out of range", 0},
    {"index-range", R("%s/scene-minus-5.gltf"), 65, "scene is -5, out of range", 0},
    {"index-integer", R("%s/mesh-1.0.gltf"), 65, "nodes[0].mesh is 0 written with a fraction", 0},
    {"duplicate-key", R("%s/duplicate-nodes-matrix-3.gltf"), 65, "its top-level object has two \"nodes\" keys", 0},
    {"duplicate-key", R("%s/duplicate-accessors-byte-offset-half.gltf"), 65, "has two \"accessors\" keys", 0},
    {"duplicate-key", R("%s/duplicate-key-in-node.gltf"), 65, "nodes[0] has two \"mesh\" keys", 0},
    {"duplicate-key", R("%s/nul-in-key.gltf"), 65, "\\u0000", 0},
    ALL3("degenerate-camera", "%s/yfov-1e-30.gltf", 65, "has yfov 1e-30 rad; a perspective camera needs 1e-4 <= yfov < pi", 0),
    ALL3("sparse-count", "%s/sparse-no-view-50M.gltf", 65, "has 50331648 vertices (accessors[0].count); the budget is 4194304", 0),
    ALL3("sparse-count", "%s/sparse-no-view-16M.gltf", 65, "has 16777216 vertices (accessors[0].count); the budget is 4194304", 0),
    ALL3("sparse-count", "%s/sparse-no-view-4M.gltf", 0, NULL, 1),
    ALL3("dag-primitives", "%s/dag-65536-instances-256-primitives.gltf", 65, "draws 16777216 primitives", 0),
    DRAWN("dag-primitives", "%s/dag-4096-instances-16-primitives.gltf", 1),
    ALL3("primitives", "%s/primitives-65537.gltf", 65, "draws 65537 primitives", 0),
    {"overdraw", "render %s/overdraw-65536.gltf -o %s/out.png --size 640x480", 65, "bounding boxes cover", 0},
    {"overdraw", "ref %s/overdraw-65536.gltf -o %s/out.png --size 640x480", 65, "bounding boxes cover", 0},
    {"overdraw", R("%s/overdraw-65536.gltf"), 0, NULL, 1},
    {"overdraw", REF("%s/overdraw-65536.gltf"), 0, NULL, 1},
    ALL3("degenerate-strip", "%s/strip-16M-zero-indices.gltf", 65, "has 16777216 triangles; the budget is 4194304", 0),
    ALL3("degenerate-strip", "%s/strip-4M-zero-indices.gltf", 65, "no triangles to draw", 1),
    ALL3("external-size", "%s/external-2GiB-mismatch.gltf", 65, "buffers[0].byteLength is 100 but 'big-2GiB.bin' has 2147483648 bytes", 0),
    ALL3("external-size", "%s/external-2GiB.gltf", 65, "its buffers declare 2147483648 bytes; the budget is", 0),
    ALL3("images", "%s/image-1.5GB.gltf", 0, NULL, 0),
    ALL3("path", "%s/buffer-uri-etc-passwd.gltf", 65, "buffers[0].uri '../../../../../../../etc/passwd' leaves the model's directory", 0),
    {"path", R("%s/buffer-uri-absolute.gltf"), 65, "'/etc/passwd' is an absolute path", 0},
    {"path", R("%s/buffer-uri-symlink-out.gltf"), 65, "resolves outside the model's directory", 0},
    {"path", R("%s/buffer-uri-fifo.gltf"), 65, "'fifo.bin' is a FIFO, not a regular file", 0},
    {"path", R("%s/buffer-uri-fifo.gltf --allow-outside-paths"), 65, "'fifo.bin' is a FIFO, not a regular file", 0},
    {"path", R("%s/buffer-uri-directory.gltf"), 65, "'models' is a directory, not a regular file", 0},
    {"path", R("%s/buffer-uri-dev-zero.gltf --allow-outside-paths"), 65, "'/dev/zero' is a character device", 0},
    {"path", R("%s/buffer-uri-percent-00.gltf"), 65, "decodes to a NUL byte", 0},
    {"path", R("%s/models/buffer-uri-up-one.gltf"), 65, "'../tri.bin' leaves the model's directory", 0},
    {"path", R("%s/models/buffer-uri-up-one.gltf --allow-outside-paths"), 0, NULL, 0},
    {"path", R("%s/buffer-uri-absolute.gltf --allow-outside-paths"), 65, "buffers[0].byteLength is 44 but '/etc/passwd' has", 0},
    {"path", R("%s/models/buffer-uri-inside.gltf"), 0, NULL, 0},
    ALL3("draco", "%s/draco-required.gltf", 65, "Draco-compressed (KHR_draco_mesh_compression)", 0),
    {"diff-rows", "diff %s/rgba8-8192.png %s/rgba8-8192-copy.png", 0, NULL, 0},
    {"diff-cut", "diff %s/rgba8-16384-cut.png %s/rgba8-8192.png", 4, "not a readable PNG", 0},
    {"diff-header", "diff %s/header-100000.png %s/rgba8-8192.png", 4, "100000x100000 is larger than 16384 a side", 0},
    {"diff-output", "diff %s/rgba8-8192.png %s/rgba8-8192-copy.png -o %s/out.png", 73, "cover 8192x8192, past the 33554432 pixels -o writes", 0},
};

/* The sweep's large cases: at and past the budgets. */
static const hostile_case heavy_cases[] = {
    DRAWN("primitives", "%s/primitives-65536.gltf", 1),
    ALL3("primitives", "%s/primitives-1M.gltf", 65, "more than 2097152 values and keys", 1),
    ALL3("strip-16M", "%s/strip-16M-flat.gltf", 65, "has 16777218 vertices", 1),
    DRAWN("strip-4M", "%s/strip-4M-flat.gltf", 1),
    DRAWN("triangles-4M", "%s/triangles-4M-flat.gltf", 1),
    {"diff-16384", "diff %s/rgba16-16384.png %s/rgba16-16384.png", 0, NULL, 1},
};

static void format_args(const char *fmt, char *out, size_t n)
{
    /* every %s is the directory */
    size_t at = 0;
    for (const char *p = fmt; *p && at + 1 < n; p++) {
        if (p[0] == '%' && p[1] == 's') {
            at += (size_t)snprintf(out + at, n - at, "%s", dir);
            p++;
        } else {
            out[at++] = *p;
        }
    }
    out[at < n ? at : n - 1] = '\0';
}

static int check_case(const hostile_case *c, int report)
{
    char args[1024], input[512] = "";
    format_args(c->args, args, sizeof args);
    sscanf(args, "%*s %511s", input); /* the input: the operand after the command */
    double limit = 60 * (sanitized() ? 4 : 1);
    run_result r = run(args, limit + 5);
    size_t len = strlen(r.err);
    while (len && r.err[len - 1] == '\n')
        r.err[--len] = '\0';
    char *last = strrchr(r.err, '\n'); /* the error is the last line (notes may come before it) */
    last = last ? last + 1 : r.err;
    int ok = !r.timed_out && r.code == c->code && (sanitized() || r.peak_mb <= 1536) && r.seconds <= limit &&
             !strstr(r.err, "Sanitizer") && !strstr(r.err, "runtime error");
    if (c->code) /* one line, naming the input, saying what is wrong */
        ok = ok && strstr(last, input) && (!c->needle || strstr(last, c->needle));
    if (report || !ok)
        printf("%-16s %6.1f s %7.0f MB  exit %3d%s  %s  [%.300s]\n", c->cls, r.seconds, r.peak_mb, r.code,
               r.timed_out ? " TIMEOUT" : "", args, last);
    return ok;
}

static void test_hostile_inputs(void **state)
{
    (void)state;
    write_inputs(0);
    int failed = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        if (cases[i].heavy && sanitized())
            continue;
        failed += !check_case(&cases[i], 0);
    }
    if (failed)
        fail_msg("%d hostile runs were not refused as expected, or ran over 60 s or 1.5 GB", failed);
}

/* --size ' 10x10' (one argument with a space): strtol would skip the space. */
static void test_size_with_space(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s render --size ' 10x10' -o %s/out.png 2>/dev/null", binary(), dir);
    int st = system(cmd);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 64);
    snprintf(cmd, sizeof cmd, "%s render --size '10x 10' -o %s/out.png 2>/dev/null", binary(), dir);
    st = system(cmd);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 64);
    snprintf(cmd, sizeof cmd, "%s render --size '+10x10' -o %s/out.png 2>/dev/null", binary(), dir);
    st = system(cmd);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 64);
}

/* --- a failed command writes nothing but its one line --- */

/* A command line for sh ($S the binary, run in build/hostile/cli), the exit
 * code, the text its one stderr line must hold (code 0: no error, and
 * absent is not checked), and a file that must not exist afterwards. */
typedef struct cli_case {
    const char *cmd;
    int code;
    const char *needle, *absent;
} cli_case;

#define LONG_NAME "nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn" \
                  "nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn" \
                  "nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn"
#define BENCH_SHORT "bench --pixels 64 --angles 30 --rounds 1 --method nlerp"
#define FRAMES_SHORT "bench --frames --size 8x8 --rounds 1 --method nlerp"

static const cli_case cli_cases[] = {
    /* 1: a later output's failure leaves no earlier one behind */
    {"$S render --size 8x8 -o o.png --json=/proc/r.json", 73, "/proc/r.json", "o.png"},
    {"$S render --size 8x8 -o o.png --normals-out " LONG_NAME ".exr", 64, "nnnn", "o.png"},
    {"$S bake -o o.c --json=/proc/r.json", 73, "/proc/r.json", "o.c"},
    {"$S diff -o h.png --json=/proc/r.json A.png B.png", 73, "/proc/r.json", "h.png"},
    {"$S render --size 8x8 -o o.png --json >/dev/full", 73, "stdout: write error", "o.png"},
    /* 2: an empty FILE */
    {"$S render --size 8x8 -o o.png --json=", 64, "'--json'", "o.png"},
    {"$S methods --csv=", 64, "'--csv'", NULL},
    {"$S table --json=", 64, "'--json'", NULL},
    {"$S compare --json=", 64, "'--json'", NULL},
    {"$S scene --json=", 64, "'--json'", NULL},
    {"$S " BENCH_SHORT " --csv=", 64, "'--csv'", NULL},
    {"$S render --size 8x8 -o \"\"", 64, "'--output'", NULL},
    /* 3: stdout's write errors */
    {"$S normalize 1,2,3 >/dev/full", 73, "stdout: write error", NULL},
    {"$S methods >/dev/full", 73, "stdout: write error", NULL},
    {"$S table --pixels 64 --angles 45 --pairs 1 >/dev/full", 73, "stdout: write error", NULL},
    {"$S scene --list >/dev/full", 73, "stdout: write error", NULL},
    {"$S span --method nlerp --from 1,0,0 --to 0,1,0 --pixels 4 >/dev/full", 73, "stdout: write error", NULL},
    /* 4: one path as two outputs, or an output over an input */
    {"$S render --size 8x8 -o a.png --json=a.png", 64, "a.png", "a.png"},
    {"$S render --size 8x8 -o same.exr --normals-out ./same.exr", 64, "same.exr", "same.exr"},
    {"$S " BENCH_SHORT " --json=o.json --csv=o.json", 64, "o.json", "o.json"},
    {"$S bake -o o.c --json=o.c", 64, "o.c", "o.c"},
    {"$S diff -o A.png A.png B.png; rc=$?; cmp -s A.png A0.png || exit 99; exit $rc", 64, "A.png", NULL},
    /* 5: outputs checked before the work */
    {"$S diff -o nodir/h.png A.png B.png", 73, "nodir/h.png", NULL},
    {"$S table --pixels 64 --angles 45 --pairs 1 --json=/proc/x.json", 73, "/proc/x.json", NULL},
    /* 6: an image that is a FIFO */
    {"timeout 20 $S diff A.png fifo.png", 66, "fifo.png", NULL},
    /* 7: every scene before any timing */
    {"$S " FRAMES_SHORT " sphere-coarse nonexist.gltf", 66, "nonexist.gltf", NULL},
    /* 8: whole numbers */
    {"$S " FRAMES_SHORT " --threads 1.5 sphere-coarse", 64, "'1.5'", NULL},
    {"$S " FRAMES_SHORT " --threads 0x10 sphere-coarse", 64, "'0x10'", NULL},
    {"$S table --pixels 64.5 --angles 45 --pairs 1", 64, "'64.5'", NULL},
    /* 9: no note before an error */
    {"$S render far.gltf --size 8x8 -o o.png", 65, "far.gltf", "o.png"},
    /* 10: conflicting or incomplete options */
    {"$S render --pipeline integer --format f32 -o o.png", 64, "f32", "o.png"},
    {"$S methods --target m0,", 64, "'m0,'", NULL},
    {"$S methods --target m0,m0", 64, "'m0,m0'", NULL},
    {"$S normalize 1,2,3 --method", 64, "option '--method' needs a value", NULL},
    {"$S render --pipeline integer --threads 4 -o o.png", 64, "one thread", "o.png"},
    {"$S normalize --simd portable --format q2.13 0.6,0.8,0", 64, "--simd", NULL},
    /* 11: what an input or a name is, said right */
    {"$S render --pipeline integer --method auto --costs . -o o.png", 66, "'.': not a regular file", "o.png"},
    {"$S bake sphere-coarse -o o.txt", 64, "o.txt: the baked source's name must end in .c", "o.txt"},
    {"$S scene \"\"", 64, "bad scene name ''", NULL},
    /* and on success, every output in place */
    {"$S render --size 8x8 -o ok.png --json=ok.json >/dev/null && test -s ok.png && test -s ok.json", 0, NULL, NULL},
};

static void read_text(const char *path, char *buf, size_t n)
{
    FILE *f = fopen(path, "r");
    size_t k = f ? fread(buf, 1, n - 1, f) : 0;
    buf[k] = '\0';
    if (f) fclose(f);
}

static void test_failures_write_nothing(void **state)
{
    (void)state;
    char sub[512], bin[4096], data[4096], cmd[16384];
    snprintf(sub, sizeof sub, "%s/cli", dir);
    mkdir("build", 0755);
    mkdir(dir, 0755);
    mkdir(sub, 0755);
    assert_non_null(realpath(binary(), bin));
    assert_non_null(realpath(getenv("SHELLRENDER_DATA") ? getenv("SHELLRENDER_DATA") : "data", data));
    const char *env = "cd '%s' && S='%s' SHELLRENDER_DATA='%s' sh -c '%s' >out.txt 2>err.txt";
    /* the inputs: two small images, a FIFO, a scene too far to frame (positions at 3e38, no camera) */
    snprintf(cmd, sizeof cmd, env, sub, bin, data,
             "rm -f ./*; $S render --size 8x8 -o A.png && cp A.png A0.png && $S render --size 8x8 --method nlerp -o B.png"
             " && mkfifo fifo.png");
    assert_int_equal(system(cmd), 0);
    static const float far[9] = {0, 0, 0, 3e38f, 0, 0, 0, 3e38f, 0};
    unsigned char bin44[44];
    triangle_bin(bin44);
    memcpy(bin44, far, sizeof far);
    snprintf(cmd, sizeof cmd, "%s/cli/far.bin", dir);
    FILE *f = fopen(cmd, "wb");
    assert_non_null(f);
    fwrite(bin44, 1, sizeof bin44, f);
    fclose(f);
    put_tri_uri("cli/far.gltf", "far.bin", "44");
    int failed = 0;
    for (size_t i = 0; i < sizeof cli_cases / sizeof cli_cases[0]; i++) {
        const cli_case *c = &cli_cases[i];
        snprintf(cmd, sizeof cmd, env, sub, bin, data, c->cmd);
        int st = system(cmd), code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        char err[4096], out[4096], path[1024];
        snprintf(path, sizeof path, "%s/err.txt", sub);
        read_text(path, err, sizeof err);
        snprintf(path, sizeof path, "%s/out.txt", sub);
        read_text(path, out, sizeof out);
        size_t len = strlen(err);
        int one_line = len > 0 && err[len - 1] == '\n' && strchr(err, '\n') == err + len - 1;
        int ok = code == c->code;
        if (c->code)
            ok = ok && one_line && strstr(err, c->needle) && !*out;
        if (c->absent) {
            snprintf(path, sizeof path, "%s/%s", sub, c->absent);
            ok = ok && access(path, F_OK) != 0;
        }
        if (!ok) {
            printf("exit %d (not %d): %s\n  stderr: [%.400s]\n  stdout: [%.200s]\n", code, c->code, c->cmd, err, out);
            failed++;
        }
        snprintf(cmd, sizeof cmd, "cd '%s' && rm -f o.png o.c h.png a.png same.exr o.json ok.png ok.json", sub);
        if (system(cmd) != 0)
            failed++;
    }
    if (failed)
        fail_msg("%d failed commands wrote more than their one line, or exited otherwise", failed);
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--write") == 0) {
        dir = argv[2];
        write_inputs(1);
        return 0;
    }
    if (argc >= 2 && strcmp(argv[1], "--sweep") == 0) {
        sweep = 1;
        write_inputs(1);
        int failed = 0, n = 0;
        for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++, n++)
            failed += !check_case(&cases[i], 1);
        for (size_t i = 0; i < sizeof heavy_cases / sizeof heavy_cases[0]; i++, n++)
            failed += !check_case(&heavy_cases[i], 1);
        printf("hostile sweep: %d passed, %d failed\n", n - failed, failed);
        return failed != 0;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hostile_inputs),
        cmocka_unit_test(test_size_with_space),
        cmocka_unit_test(test_failures_write_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
