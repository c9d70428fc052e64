/* raster_internal.h - internal: what the rasterizer's stages share. */
#ifndef NRM_RASTER_INTERNAL_H
#define NRM_RASTER_INTERNAL_H

#include <stdalign.h>
#include <stdatomic.h>
#include <stdint.h>
#include "nrm/raster.h"
#include "raster/crew/crew.h"
#include "raster/3_pass1/depth_kernels.h"
#include "raster/4_pass2/queue_kernels.h"
#include "raster/4_pass2/group_queue.h"
#include "raster/5_shade/shade_kernels.h"
#include "raster/6_output/srgb_lut.h"

#define NRM_RASTER_MAX_THREADS_ NRM_CREW_MAX_THREADS_
/* Rows a strip: tall enough that few triangles cross a strip's edge (each
 * crossing pays its planes and edge walks again), short enough that a
 * frame has strips to share out among the threads (docs/architecture.md). */
#define NRM_STRIP_ROWS_ 32
/* Up to this many threads, each sets up the whole frame itself (raster.c),
 * while their vertex stages (73 bytes a vertex of the largest mesh each)
 * take at most the tuning's setup_copies_bytes (default
 * NRM_SETUP_COPIES_BYTES_, 256 MiB: two threads on a mesh of 2.3M vertices). */
#define NRM_RASTER_SETUP_COPIES_ 8
#define NRM_SETUP_COPIES_BYTES_ ((size_t)256 << 20)
/* The SIMD path of the pixel pipeline's kernels (vertex stage, depth test,
 * queue, shading, sRGB) under tuning t: t's, where this CPU has it, else
 * nrm_simd_best(). */
static inline nrm_simd nrm_raster_simd_(const nrm_raster_tuning *t)
{
    return t->simd < NRM_SIMD_COUNT && nrm_simd_supported(t->simd) ? t->simd : nrm_simd_best();
}

/* Working memory that renders keep in their framebuffer from frame to frame,
 * so that a frame pays neither the allocator nor the kernel's first-touch
 * page faults again: grown when a scene needs more, freed with the
 * framebuffer.  (Freed every frame, a large block goes back to the kernel
 * whenever another thread's allocations, such as a GL driver's, move the
 * allocator's thresholds; the next frame then faults it in page by page.) */
typedef struct nrm_scratch_ { void *p; size_t cap; } nrm_scratch_;
/* At least n bytes of s, contents kept as realloc keeps them; NULL when out
 * of memory (s as it was). */
void *nrm_scratch_reserve_(nrm_scratch_ *s, size_t n);
/* The same, at a 64-byte boundary (a cache line, AVX-512's width), for
 * types with _Alignas(64); the offset may change when s moves. */
void *nrm_scratch_reserve64_(nrm_scratch_ *s, size_t n);
/* The frame's blocks (nrm_render, nrm_raster_setup_), and each band's. */
enum { NRM_SCR_TRIS_, NRM_SCR_OUTCODE_, NRM_SCR_WVERT_, NRM_SCR_BIN_START_, NRM_SCR_BIN_SPAN_, NRM_SCR_BINS_,
       NRM_SCR_BIN_CUR_, NRM_SCR_LIGHTS_, NRM_SCR_COUNT_ };
enum { NRM_BAND_SCR_RAW_, NRM_BAND_SCR_QUEUE_, NRM_BAND_SCR_SPANS_, NRM_BAND_SCR_OWNER_, NRM_BAND_SCR_POOL_,
       NRM_BAND_SCR_GROUPS_, NRM_BAND_SCR_COUNT_ };

/* Rows r0..r1 of fb as nrm_framebuffer_clear() leaves them. */
void nrm_framebuffer_clear_rows_(struct nrm_framebuffer *fb, int r0, int r1);

struct nrm_framebuffer {
    int w, h;
    unsigned flags;       /* NRM_FB_* */
    float *color, *normals, *depth; /* color and normals NULL when not stored */
    uint8_t *srgb;        /* NULL when not stored */
    nrm_srgb_lut_ *lut;   /* with srgb: its exact encoding table */
    nrm_scratch_ scratch[NRM_SCR_COUNT_];
    nrm_scratch_ band_scratch[NRM_RASTER_MAX_THREADS_][NRM_BAND_SCR_COUNT_];
    /* each worker's own setup, where every worker sets up the frame (raster.c) */
    nrm_scratch_ setup_scratch[NRM_RASTER_SETUP_COPIES_][NRM_SCR_COUNT_];
    struct nrm_frame_ *frame; /* what a render's bands share (raster.c); NULL until the first render */
    struct nrm_crew_ *crew; /* the bands' threads, asleep between renders (crew.h); NULL until a render has two */
};

/* A vertex after clipping and the viewport transform. */
typedef struct nrm_rvert_ {
    int64_t x, y;   /* window position in 1/256 pixel, y down: coverage */
    double fx, fy;  /* the same before the snap: the attributes' planes, as in llvmpipe */
    double z;       /* window depth in [0, 1] */
    double inv_w;   /* 1 / clip w */
    nrm_vec3 n;     /* world normal (unit at the mesh's vertices) */
    nrm_vec3 p;     /* world position */
} nrm_rvert_;

typedef struct nrm_rtri_ {
    int32_t row0, row1; /* the pixel rows it covers, nrm_tri_first_row_() and nrm_tri_last_row_(), unclipped */
    nrm_rvert_ v[3]; /* sorted top to bottom */
    double inv_area2; /* 1 / (twice the signed area of fx, fy), for the attributes' planes */
    int left_short;  /* the two short edges are on the left */
    const nrm_material *mat;
} nrm_rtri_;

/* ceil(n / d) for d > 0, any sign of n: C's quotient rounds toward zero,
 * so it is the ceiling already for n <= 0 and one below it where n > 0
 * leaves a remainder.  One division, no branch on n's sign, which is as
 * good as random from edge to edge. */
static inline int64_t nrm_ceil_div_(int64_t n, int64_t d) { return n / d + (n % d > 0); }

/* The pixel rows a triangle covers: centres at 256 r + 128 in (top, bottom].
 * A horizontal edge through pixel centres belongs to the triangle above it,
 * as in llvmpipe drawing into a GL framebuffer object, whose rows run
 * bottom-up: its top-left rule's top is our bottom. */
static inline int64_t nrm_tri_first_row_(const nrm_rtri_ *t) { return nrm_ceil_div_(t->v[0].y - 127, 256); }
static inline int64_t nrm_tri_last_row_(const nrm_rtri_ *t) { return nrm_ceil_div_(t->v[2].y - 127, 256) - 1; }

/* The setup runs in chunks of at most the tuning's setup_chunk triangles (plus a
 * clipped triangle's fan), each drawn before the next is made, so that its
 * memory is bounded whatever the scene: the vertex stage's, per vertex of
 * the largest mesh, is 73 bytes (the window vertex and its outcode), the
 * triangles' is the chunk's; where each thread sets up the frame itself
 * (raster.c), each has both, in chunks that share out the tuning's setup_chunk.
 * Chunks keep the scene's order, so images do not depend on the chunk
 * size (default NRM_SETUP_CHUNK_), which tests set smaller to show it. */
#define NRM_SETUP_CHUNK_ 65536
/* The most vertices a clipped triangle has (Mesa draw's bound: a plane
 * through a vertex may add one more), and so a bound on its fan. */
#define NRM_CLIP_MAXV_ 32
typedef struct nrm_setup_cursor_ {
    size_t mesh, tri;  /* the next triangle */
    size_t left;       /* the scene's triangles not yet set up */
    size_t max_vertices; /* of the scene's largest mesh: the vertex stage's scratch */
    size_t ready_mesh; /* the mesh whose vertices the scratch holds transformed (SIZE_MAX: none) */
    float vp[16];      /* projection x view */
    nrm_simd path;     /* the vertex stage's (1_setup/vertex_kernels.h) */
} nrm_setup_cursor_;
void nrm_raster_setup_begin_(const nrm_scene *s, int w, int h, nrm_simd path, nrm_setup_cursor_ *c);
int nrm_raster_setup_done_(const nrm_scene *s, const nrm_setup_cursor_ *c);
/* Transform, clip and snap the next chunk of at most chunk_max of s's
 * triangles for a w x h target into the scratch scr (NRM_SCR_COUNT_
 * blocks): *out (valid until the next chunk or render) and *n. */
nrm_status nrm_raster_setup_in_(const nrm_scene *s, int w, int h, nrm_scratch_ *scr, size_t chunk_max,
                                nrm_setup_cursor_ *c, nrm_rtri_ **out, size_t *n);

/* A triangle's planes, and a fused span's queue entry from them, on one
 * path (3_pass1/planes.h: nrm_planes_kernels_on_()). */
struct nrm_planes_;
typedef struct nrm_planes_kernels_ {
    void (*make)(const struct nrm_rtri_ *t, int persp, struct nrm_planes_ *pl);
    void (*span)(const struct nrm_planes_ *pl, double dx, double dy, nrm_queue_span_ *q);
} nrm_planes_kernels_;

/* Deferred shading (4_pass2/defer.c).  Pass 1 depth-tests each span and
 * marks the pixels in front as its own (owner[] holds the last span that
 * wrote each pixel's depth); pass 2 replays the batch's spans in order and
 * shades only the pixels each still owns.  The strict test (z < depth)
 * keeps the pixel's first nearest span, as drawing in order would, and a
 * pixel's colour depends on its own inputs alone: the image is the forward
 * renderer's, with every hidden pixel's shading left out. */
typedef struct nrm_span_rec_ {
    nrm_queue_span_ q;        /* M, owner, id, px0, numerators and normals: what the queue needs */
    size_t first;             /* its first pixel in front of the depth buffer */
    const nrm_material *mat;
    int normalize;            /* the queue's: nlerp's lerps, to normalize in the shading kernel */
    /* A fused span's numerators and ends wait for pass 2, which makes them
     * only if the span still owns a pixel (half of them do not): from tri's
     * planes at (dx, dy), its first pixel centre; NULL when q is complete. */
    const nrm_rtri_ *tri;
    double dx, dy;
} nrm_span_rec_;
/* A batch: at most NRM_DEFER_SPANS_ spans, and their span-stage normals in
 * a pool of NRM_DEFER_POOL_ROWS_ rows' pixels, before pass 2 runs.  A
 * band's batch also ends with its strip, whose owner[] rows the next strip
 * reuses.  A batch that fills before its strip ends shades pixels that a
 * later span may cover: 32768 spans (about 5 MB a band, touched as used)
 * hold a whole strip of the bench scenes at 4096x4096. */
#define NRM_DEFER_SPANS_ 32768
#define NRM_DEFER_POOL_ROWS_ 32
/* The batch's span limit is the tuning's defer_spans (1 .. NRM_DEFER_SPANS_),
 * and the ids a band gives a frame before it starts them again (the owner
 * array cleared) its defer_ids (at most UINT32_MAX, which means no owner). */

/* The next of a band's own strips that no band has taken, counted on from
 * chunk to chunk; aligned so that no two share a cache line. */
typedef struct nrm_strip_list_ { alignas(64) atomic_int taken; } nrm_strip_list_;

/* What one thread needs to draw its strips of rows.  Aligned to a cache
 * line, so that the counters one thread writes do not share a line with
 * what its neighbour reads (the frame's array of bands, raster.c). */
typedef struct nrm_band_ {
    alignas(64) const nrm_raster_options *opt;
    const nrm_raster_tuning *tuning; /* the frame's (never NULL) */
    /* The frame's facts for its spans' route (nrm_span_route_()): fused,
     * nlerp in f32 without a plan, where the shading kernel may normalize
     * (by fused_norm, the frame's normalizer); and whether a fused span's
     * ends are scaled (not for classical, which divides each pixel by its
     * own length). */
    int fused;
    nrm_normalizer fused_norm;
    int scale_fused_ends;
    nrm_framebuffer *fb;
    const nrm_rtri_ *tris;
    const uint32_t *bins;     /* triangle indices by strip, in scene order */
    const size_t *bin_start;  /* strip s's are bins[bin_start[s] .. bin_start[s + 1]) */
    nrm_simd path;                  /* the shading kernels' */
    nrm_queue_fn_ queue_kernel;     /* pass 2's, for path */
    nrm_planes_kernels_ planes;     /* pass 2's triangles' planes and fused spans, for path */
    nrm_depth_kernels_ depth;       /* pass 1's depth test, for path */
    nrm_group_kernels_ group_kernels; /* both passes' for groups of spans (3_pass1/group.h); NULLs: no groups */
    int strip_rows;                 /* rows a strip */
    int clear;                      /* clear each strip before drawing it (the frame's first chunk, opt->clear) */
    int index;                      /* the band's: its scratch in the framebuffer */
    /* the frame's lists: band w's own strips are w, w + workers, ...; it
     * takes from the others' when its own run out (take_strip()) */
    struct nrm_strip_list_ *lists;
    int workers;
    int chunk_no;                   /* the chunk's number: each list's count runs on from the last chunk's */
    int tried;                      /* lists it has emptied, its own first */
    nrm_shade_batch_ *queue;        /* pixels pass 2 found owned, waiting for shading */
    nrm_shade_params_ prm;          /* the eye, the scene's lights and the queue's material */
    int row;                        /* the span being drawn, for the probe */
    int64_t x0;
    int strip_top;                  /* the strip being drawn: its first row */
    uint32_t *owner;                /* strip_rows x w: the id of the span that last wrote each pixel's depth */
    nrm_span_rec_ *spans;           /* the batch: nspans spans, the last with id next_id - 1 */
    size_t nspans, span_limit;
    nrm_group_ *groups;             /* the batch's groups of spans: ngroups of group_limit, ids among the spans' */
    size_t ngroups, group_limit;
    uint32_t next_id, id_limit;     /* ids run 0 .. id_limit - 1, then start again */
    float *pool;                    /* the batch's span-stage normals: pool_used of pool_cap pixels, 3 floats each */
    size_t pool_used, pool_cap;
    size_t passed, shaded;
    size_t auto_spans[NRM_AUTO_MAX_CANDIDATES], auto_pixels[NRM_AUTO_MAX_CANDIDATES];
    nrm_status status;
} nrm_band_;

/* The band's scratch for a frame (NRM_E_NOMEM if it cannot have it), the
 * queue empty, no span owning any pixel. */
nrm_status nrm_defer_begin_(nrm_band_ *b);
/* A record for pass 1's next span of M pixels, its id owner[]'s next; with
 * pooled, q.nx, q.ny, q.nz point to room for its M normals.  Runs pass 2
 * first when the batch is full (nrm_defer_span_full_). */
nrm_span_rec_ *nrm_defer_span_full_(nrm_band_ *b, size_t M, int pooled);
static inline nrm_span_rec_ *nrm_defer_span_(nrm_band_ *b, size_t M, int pooled)
{
    if (b->nspans == b->span_limit || b->next_id == b->id_limit || (pooled && b->pool_used + M > b->pool_cap))
        return nrm_defer_span_full_(b, M, pooled);
    nrm_span_rec_ *r = &b->spans[b->nspans++];
    r->q.id = b->next_id++;
    r->q.nx = r->q.ny = r->q.nz = NULL;
    r->tri = NULL;
    if (pooled) {
        float *p = b->pool + 3 * b->pool_used;
        r->q.nx = p; r->q.ny = p + M; r->q.nz = p + 2 * M;
        b->pool_used += M;
    }
    return r;
}
/* A record for pass 1's next group of spans, its id owner[]'s next; runs
 * pass 2 first when the batch is full (nrm_defer_group_full_). */
nrm_group_ *nrm_defer_group_full_(nrm_band_ *b);
static inline nrm_group_ *nrm_defer_group_(nrm_band_ *b)
{
    if (b->ngroups == b->group_limit || b->next_id == b->id_limit)
        return nrm_defer_group_full_(b);
    nrm_group_ *g = &b->groups[b->ngroups++];
    g->id = b->next_id++;
    return g;
}
/* Pass 2 for the batch: each span's owned pixels queued, in order, then each group's; the batch empty. */
void nrm_defer_resolve_(nrm_band_ *b);
/* Shade the queue and store its colours, in the order the pixels came. */
void nrm_defer_flush_(nrm_band_ *b);

/* Draw every triangle's rows inside the band, in order (thrd_start_t; 3_pass1/band.c). */
int nrm_raster_band_(void *band);

/* N/w endpoints have lengths near 1/w: one common scale 2/(la + lb), la and
 * lb their lengths, brings them near unit length for the near-unit
 * normalizers without changing the lerp's directions (1/w stays far from the
 * float range's ends).  Every method takes its span's endpoints so scaled
 * but the fused classical (nrm_band_.fused), which divides each pixel by its
 * own length and needs no scale: skipping it saves two square roots and a
 * divide a span, a latency chain that short spans feel. */
static inline void nrm_raster_span_scale_(nrm_vec3 *ea, nrm_vec3 *eb, float la, float lb)
{
    if (la + lb > 0.0f) {
        float k = 2.0f / (la + lb);
        *ea = nrm_v3_scale(*ea, k);
        *eb = nrm_v3_scale(*eb, k);
    }
}

/* How an M-pixel span of band b gets its normals, decided here once per
 * span in pass 1: NRM_FUSE_NONE_, the span stage's (by the options' kernel
 * or the plan's pick: nrm_raster_span_normals_()), made in pass 1; else the
 * shading kernel normalizes nlerp's lerp in pass 2 (nrm_shade_fuse_()). */
static inline int nrm_span_route_(const nrm_band_ *b, size_t M)
{
    return b->fused ? nrm_shade_fuse_(b->path, b->fused_norm, M) : NRM_FUSE_NONE_;
}

/* The span stage (3_pass1/span_stage.c): the normals of an M-pixel span whose
 * endpoint normals are ea, eb (N/w under perspective), from the options'
 * kernel or the plan's pick, into x, y, z; raw holds 3M int32_t. */
nrm_status nrm_raster_span_normals_(nrm_band_ *b, nrm_vec3 ea, nrm_vec3 eb, size_t M, float *x, float *y, float *z,
                                    int32_t *raw);

#endif
