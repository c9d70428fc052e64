/* gltf_check.h - the loader's own layer in front of tinygltf's parse
 * (gltf_io.cpp runs it on the file's bytes before tinygltf sees them).
 *
 * tinygltf 2.7 reads 8 bytes past a GLB whose BIN chunk length counts its
 * own header, takes the last of two equal keys, reads 2^40 as int 0,
 * allocates what a file declares and reads every file a uri names.  So the
 * whole file is checked here first, and nothing is allocated for what it
 * declares until its budget is known:
 *  - GLB: version 2, the header's length the file's, every chunk inside the
 *    file, JSON first, then at most one BIN chunk;
 *  - JSON: nesting of at most GLTF_MAX_JSON_DEPTH, at most
 *    GLTF_MAX_JSON_TOKENS tokens, no "\u0000", one key per object (cJSON
 *    keeps the first of two, tinygltf the last);
 *  - every index an integer literal in range, every count, offset and
 *    length a whole number, every matrix, rotation, scale and translation
 *    of its length and finite, a rotation a unit quaternion (within 0.0077),
 *    a matrix affine (glTF 2.0, 5.x): one line naming the JSON path;
 *  - Draco-compressed meshes refused with the project's own message;
 *  - buffers: a relative uri resolves inside the model's directory (a ".."
 *    that leaves it, an absolute path or a symbolic link out of it is
 *    refused unless allow_outside_paths), a file that is not regular is
 *    refused always, and each file's size is compared with its byteLength
 *    by stat(), before anything is read;
 *  - budgets (the defines below), over what the scene the loader draws
 *    expands to, instances of shared nodes counted each time.
 * Images are never read (nothing decodes them): their uris are checked
 * as indices and strings only.  docs/input-limits.md lists every budget. */
#ifndef SHELLRENDER_GLTF_CHECK_H
#define SHELLRENDER_GLTF_CHECK_H

#include <stddef.h>
#include "nrm/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GLTF_MAX_FILE_BYTES ((size_t)256 << 20)    /* the .gltf or .glb itself */
#define GLTF_MAX_BUFFER_BYTES ((size_t)512 << 20)  /* every buffer's byteLength, added */
#define GLTF_MAX_JSON_DEPTH 64
#define GLTF_MAX_JSON_TOKENS ((size_t)1 << 21)     /* values and keys */
#define GLTF_MAX_NODE_INSTANCES 1048576.0          /* node visits, shared nodes once a parent */
#define GLTF_MAX_PRIMITIVES 65536.0                /* primitive instances: the meshes drawn */
#define GLTF_MAX_VERTICES 4194304.0                /* POSITION elements over every primitive instance */
#define GLTF_MAX_TRIANGLES 4194304.0               /* triangles over every primitive instance */

typedef struct gltf_policy {
    int allow_outside_paths; /* buffer uris may leave the model's directory (--allow-outside-paths) */
} gltf_policy;

/* An external buffer file, checked: the path as tinygltf asks for it (the
 * model's directory joined to the decoded uri), where it resolves, its size. */
typedef struct gltf_buffer_file {
    char *asked, *real;
    size_t bytes;
} gltf_buffer_file;

typedef struct gltf_checked {
    size_t json_at, json_len; /* the JSON text in the file's bytes */
    size_t bin_at, bin_len;   /* a GLB's BIN chunk payload (bin_len 0: none) */
    gltf_buffer_file *files;
    size_t nfiles;
    /* what the drawn scene expands to */
    double node_instances, primitives, vertices, triangles;
} gltf_checked;

/* Check the n bytes of the file at path (a .gltf or a .glb).  NRM_OK and
 * *out filled (gltf_checked_free() it), or on error a one-line message in
 * err (without the file's name) and NRM_E_ARG for malformed input or a
 * path refused, NRM_E_RANGE for a budget exceeded, NRM_E_NOMEM. */
nrm_status gltf_check(const char *path, const unsigned char *bytes, size_t n, const gltf_policy *policy,
                      gltf_checked *out, char *err, size_t errlen);
void gltf_checked_free(gltf_checked *c);

/* The checked file tinygltf asks for by this path, or NULL: every other
 * path (an image, its fallback to the working directory) is not read. */
const gltf_buffer_file *gltf_checked_file(const gltf_checked *c, const char *asked);

/* The directory a model's relative uris resolve in, as tinygltf is given
 * it: path up to its last '/', "/" for a file in the root, "." for none. */
void gltf_model_dir(const char *path, char *dir, size_t len);

#ifdef __cplusplus
}
#endif

#endif
