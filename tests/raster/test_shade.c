/* test_shade.c - the pixel shading kernels: every SIMD path gives the
 * portable twin's bits; the vector pow keeps its stated bound; the sRGB table
 * encodes exactly as nrm_srgb8(). */
#include <float.h>
#include <math.h>
#include <string.h>
#include "nrm/color.h"
#include "nrm/methods.h"
#include "nrm/reference.h"
#include "raster/5_shade/shade_kernels.h"
#include "raster/6_output/srgb_rgb8.h"
#include "raster/6_output/srgb_lut.h"
#include "testing.h"

/* A batch with every kind of lane: unit and unnormalized normals, zero and
 * huge vectors (out of the classical domain), pixels at the eye, lit and unlit. */
static void fill(nrm_shade_batch_ *b, uint64_t *r, int normalize)
{
    b->n = NRM_SHADE_BATCH;
    b->normalize = normalize;
    b->norm = NRM_CLASSICAL;
    for (size_t i = 0; i < NRM_SHADE_BATCH; i++) {
        b->px[i] = (uint32_t)i;
        b->nx[i] = rand_range(r, -2, 2); b->ny[i] = rand_range(r, -2, 2); b->nz[i] = rand_range(r, -2, 2);
        float w = rand_range(r, 0.1f, 3);
        b->qx[i] = rand_range(r, -3, 3) * w; b->qy[i] = rand_range(r, -3, 3) * w; b->qz[i] = rand_range(r, -3, 3) * w; b->qw[i] = w;
        switch (i % 16) {
        case 3: b->nx[i] = b->ny[i] = b->nz[i] = 0; break;            /* zero normal */
        case 7: b->nx[i] = 1e-30f; b->ny[i] = 0; b->nz[i] = 0; break; /* d underflows */
        case 9: b->nx[i] = 3e19f; b->ny[i] = 3e19f; break;            /* d overflows */
        case 12: b->qx[i] = 0; b->qy[i] = 0; b->qz[i] = 5 * w; break;  /* at the eye: V = 0 */
        case 5:
        case 13: { /* near unit length, where the near-unit normalizers take their own step */
            float k = rand_range(r, 0.9f, 1.1f);
            b->nx[i] = 0.6f * k; b->ny[i] = -0.64f * k; b->nz[i] = 0.48f * k;
            break;
        }
        default: break;
        }
    }
}

/* Every normalizer, each of which the kernels fuse (nrm_shade_fuse_()), in rounds. */
static nrm_normalizer fused_of(int round) { return (nrm_normalizer)(round % NRM_NORMALIZER_COUNT); }
#define FUSED_COUNT NRM_NORMALIZER_COUNT

static void test_every_path_matches_the_portable_twin(void **state)
{
    (void)state;
    nrm_material mt = {{0.05f, 0.05f, 0.06f}, {0.6f, 0.5f, 0.4f}, {0.5f, 0.5f, 0.5f}, 37.5f, 0};
    nrm_shade_light_ lights[2] = {{0, {0.267f, 0.535f, 0.802f}, {1, 0.9f, 0.8f}}, {1, {2, 3, 4}, {0.3f, 0.3f, 0.4f}}};
    static nrm_shade_batch_ want, got;
    uint64_t r = 7;
    for (int round = 0; round < 8 * FUSED_COUNT; round++) {
        nrm_shade_params_ prm = {{0, 0, 5}, &mt, round % 4 != 3, lights, (size_t)(1 + round % 2), 1};
        fill(&want, &r, round % 2);
        want.norm = fused_of(round / 8);
        got = want;
        nrm_shade_portable_(&prm, &want);
        for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
            if (!nrm_simd_supported((nrm_simd)p))
                continue;
            nrm_shade_batch_ b = got, own = got;
            nrm_shade_batch_on_((nrm_simd)p, &prm, &b);
            /* the path's own kernel ran (a build without its -m flags has none, and the
             * dispatcher would shade with the twin), and the dispatcher took it */
            int ran = p == NRM_SIMD_SSE2 ? nrm_shade_sse2_(&prm, &own)
                    : p == NRM_SIMD_AVX2 ? nrm_shade_avx2_(&prm, &own) : nrm_shade_avx512_(&prm, &own);
            if (!ran)
                fail_msg("%s: this build has no shade kernel for it", nrm_simd_name((nrm_simd)p));
            assert_memory_equal(&own, &b, sizeof b);
            for (size_t i = 0; i < NRM_SHADE_BATCH; i++)
                if (memcmp(&b.r[i], &want.r[i], 4) || memcmp(&b.g[i], &want.g[i], 4) || memcmp(&b.b[i], &want.b[i], 4) ||
                    memcmp(&b.nx[i], &want.nx[i], 4) || memcmp(&b.ny[i], &want.ny[i], 4) || memcmp(&b.nz[i], &want.nz[i], 4))
                    fail_msg("%s, round %d, lane %zu: %.9g %.9g %.9g, portable %.9g %.9g %.9g", nrm_simd_name((nrm_simd)p),
                             round, i, b.r[i], b.g[i], b.b[i], want.r[i], want.g[i], want.b[i]);
        }
        for (size_t i = 0; i < NRM_SHADE_BATCH; i++)
            assert_true(isfinite(want.r[i]) && isfinite(want.g[i]) && isfinite(want.b[i]));
    }
}

/* The block loop is specialized to each light count up to a few (shade_body.h's
 * shade_blocks()): on every path and at counts 1 to 6, a last light of no
 * colour leaves the colours of the lights before it bit for bit, and one
 * of some colour changes them, so each count shades with its own lights. */
static void test_every_light_count(void **state)
{
    (void)state;
    nrm_material mt = {{0.05f, 0.05f, 0.06f}, {0.6f, 0.5f, 0.4f}, {0.5f, 0.5f, 0.5f}, 37.5f, 0};
    nrm_shade_light_ lights[6] = {{0, {0.267f, 0.535f, 0.802f}, {1, 0.9f, 0.8f}}, {1, {2, 3, 4}, {0.3f, 0.3f, 0.4f}},
                                  {0, {-0.6f, 0.0f, 0.8f}, {0.2f, 0.1f, 0.3f}}, {1, {-3, 1, 2}, {0.5f, 0.2f, 0.1f}},
                                  {0, {0.0f, -0.6f, 0.8f}, {0.1f, 0.4f, 0.2f}}, {1, {1, -2, 6}, {0.2f, 0.2f, 0.2f}}};
    static nrm_shade_batch_ in, fewer, dark, lit;
    uint64_t r = 11;
    fill(&in, &r, 1);
    for (int p = NRM_SIMD_PORTABLE; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        for (size_t k = 2; k <= 6; k++) {
            nrm_shade_light_ l[6];
            memcpy(l, lights, sizeof l);
            nrm_shade_params_ prm = {{0, 0, 5}, &mt, 1, l, k - 1, 1};
            fewer = in;
            nrm_shade_batch_on_((nrm_simd)p, &prm, &fewer);
            prm.nlights = k;
            lit = in;
            nrm_shade_batch_on_((nrm_simd)p, &prm, &lit);
            l[k - 1].color[0] = l[k - 1].color[1] = l[k - 1].color[2] = 0;
            dark = in;
            nrm_shade_batch_on_((nrm_simd)p, &prm, &dark);
            int changed = 0;
            for (size_t i = 0; i < NRM_SHADE_BATCH; i++) {
                if (memcmp(&dark.r[i], &fewer.r[i], 4) || memcmp(&dark.g[i], &fewer.g[i], 4) || memcmp(&dark.b[i], &fewer.b[i], 4))
                    fail_msg("%s, %zu lights, the last dark, lane %zu: %.9g, with %zu lights %.9g", nrm_simd_name((nrm_simd)p),
                             k, i, dark.r[i], k - 1, fewer.r[i]);
                changed |= lit.r[i] != fewer.r[i];
            }
            if (!changed)
                fail_msg("%s: light %zu of %zu changed no colour", nrm_simd_name((nrm_simd)p), k, k);
        }
    }
}

/* What the normalization tests shade with: a white diffuse material lit head-on. */
static const nrm_material white = {{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 1, 0};
static const nrm_shade_light_ head_on = {0, {0, 0, 1}, {1, 1, 1}};
static const nrm_shade_params_ head_on_prm = {{0, 0, 5}, &white, 0, &head_on, 1, 1};

/* The fused normalization is nrm_normalize()'s, bit for bit, for every
 * normalizer the kernels fuse, on every path. */
static void test_fused_normalization_is_nrm_normalize(void **state)
{
    (void)state;
    static nrm_shade_batch_ b, in;
    uint64_t r = 11;
    for (int k = 0; k < FUSED_COUNT; k++)
        for (int p = NRM_SIMD_PORTABLE; p < NRM_SIMD_COUNT; p++) {
            if (!nrm_simd_supported((nrm_simd)p))
                continue;
            fill(&b, &r, 1);
            b.norm = fused_of(k);
            in = b;
            nrm_shade_batch_on_((nrm_simd)p, &head_on_prm, &b);
            for (size_t i = 0; i < NRM_SHADE_BATCH; i++) {
                nrm_vec3 n = nrm_normalize(b.norm, nrm_v3(in.nx[i], in.ny[i], in.nz[i]));
                if (memcmp(&n.x, &b.nx[i], 4) || memcmp(&n.y, &b.ny[i], 4) || memcmp(&n.z, &b.nz[i], 4))
                    fail_msg("%s on %s, lane %zu: %.9g %.9g %.9g, nrm_normalize %.9g %.9g %.9g",
                             nrm_method_name((nrm_method){NRM_SPAN_NLERP, b.norm}),
                             nrm_simd_name((nrm_simd)p), i, b.nx[i], b.ny[i], b.nz[i], n.x, n.y, n.z);
            }
        }
}

/* rsqrt's flagged lanes (NRM_PX_BLOCK_) are the path's batch normalizer's
 * bits (nrm_normalize_soa_on(), whole blocks: its estimate and one Newton
 * step), the rest the portable twin's, in one batch, on every SIMD path. */
static void test_rsqrt_block_lanes_are_the_batch_normalizer(void **state)
{
    (void)state;
    static nrm_shade_batch_ b, in;
    static float x[NRM_SHADE_BATCH], y[NRM_SHADE_BATCH], z[NRM_SHADE_BATCH];
    uint64_t r = 23;
    size_t flagged = 0;
    for (int p = NRM_SIMD_SSE2; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        fill(&b, &r, 1);
        b.norm = NRM_RSQRT;
        for (size_t i = 0; i < NRM_SHADE_BATCH; i++)
            if (i / nrm_shade_lanes_((nrm_simd)p) % 3 != 1) /* whole blocks flagged, some not, and a mixed one */
                b.px[i] |= NRM_PX_BLOCK_;
        b.px[5] ^= NRM_PX_BLOCK_;
        in = b;
        nrm_shade_batch_on_((nrm_simd)p, &head_on_prm, &b);
        memcpy(x, in.nx, sizeof x); memcpy(y, in.ny, sizeof y); memcpy(z, in.nz, sizeof z);
        assert_int_equal(nrm_normalize_soa_on((nrm_simd)p, NRM_RSQRT, x, y, z, NRM_SHADE_BATCH), NRM_OK);
        for (size_t i = 0; i < NRM_SHADE_BATCH; i++) {
            nrm_vec3 want = nrm_v3(x[i], y[i], z[i]);
            if (!(in.px[i] & NRM_PX_BLOCK_))
                want = nrm_normalize(NRM_RSQRT, nrm_v3(in.nx[i], in.ny[i], in.nz[i]));
            else
                flagged++;
            if (memcmp(&want.x, &b.nx[i], 4) || memcmp(&want.y, &b.ny[i], 4) || memcmp(&want.z, &b.nz[i], 4))
                fail_msg("rsqrt on %s, lane %zu (%s): %.9g %.9g %.9g, want %.9g %.9g %.9g", nrm_simd_name((nrm_simd)p), i,
                         in.px[i] & NRM_PX_BLOCK_ ? "block" : "portable", b.nx[i], b.ny[i], b.nz[i], want.x, want.y,
                         want.z);
        }
    }
    assert_true(flagged > 0 || !nrm_simd_supported(NRM_SIMD_SSE2));
}

/* pow within 2^-21 (1 + |t|) relative, t = s log2 x, where x^s >= 2^-126;
 * below 2^-126 absolute; on a sweep (make verify runs every float). */
static void test_pow_bound(void **state)
{
    (void)state;
    const float s[] = {0, 1, 8, 16, 32, 37.5f, 64, 128, 1024};
    uint64_t r = 3;
    for (size_t k = 0; k < sizeof s / sizeof s[0]; k++)
        for (int i = 0; i < 200000; i++) {
            float x = i < 100 ? (float)i / 99 : i < 200 ? nextafterf(1.0f, 0.0f) - (float)(i - 100) * 1e-7f
                                                        : (float)pow(nrm_rand01(&r), 1 + 20 * nrm_rand01(&r));
            double want = pow(x, s[k]), got = nrm_shade_pow_(x, s[k]);
            double t = s[k] * log2(x > 0 ? x : 1e-300);
            double bound = want >= 0x1p-126 ? ldexp(1 + fabs(t), -21) * want : 0x1p-126;
            if (!(fabs(got - want) <= bound))
                fail_msg("pow(%.9g, %g) = %.9g, exact %.9g", x, s[k], got, want);
        }
    assert_true(nrm_shade_pow_(1.0f, 64) == 1.0f);
    assert_true(nrm_shade_pow_(0.0f, 64) == 0.0f);
}

/* The table encodes every threshold, its predecessor, and random values as nrm_srgb8() does. */
static void test_srgb_table_is_exact(void **state)
{
    (void)state;
    static nrm_srgb_lut_ t;
    assert_true(nrm_srgb_lut_init_(&t));
    for (unsigned k = 1; k < 256; k++) {
        float v = t.threshold[k], p = nextafterf(v, 0.0f);
        assert_int_equal(nrm_srgb8(v), k);
        assert_int_equal(nrm_srgb8(p), k - 1);
        assert_int_equal(nrm_srgb_lut_encode_(&t, v), k);
        assert_int_equal(nrm_srgb_lut_encode_(&t, p), k - 1);
    }
    uint64_t r = 5;
    for (int i = 0; i < 1000000; i++) {
        float v = (float)(2.2 * nrm_rand01(&r) - 0.1);
        if (i % 3 == 0) v = (float)pow(nrm_rand01(&r), 8);
        assert_int_equal(nrm_srgb_lut_encode_(&t, v), nrm_srgb8(v));
    }
    assert_int_equal(nrm_srgb_lut_encode_(&t, NAN), 0);
    assert_int_equal(nrm_srgb_lut_encode_(&t, INFINITY), 255);
    assert_int_equal(nrm_srgb_lut_encode_(&t, -1.0f), 0);
}

/* Every path's batch encoder gives the table's bytes: on 2^20 bit patterns
 * spread over all of them (negatives, NaNs, infinities, subnormals, the
 * whole of [0, 1]), at every batch length's tail. */
static void test_srgb_batch_paths(void **state)
{
    (void)state;
    static nrm_srgb_lut_ t;
    static float v[1 << 20];
    static uint8_t out[(1 << 20) + 1];
    assert_true(nrm_srgb_lut_init_(&t));
    for (uint32_t i = 0; i < (1u << 20); i++) {
        uint32_t bits = i << 12 | (i * 2654435761u) >> 20; /* every 2^12th pattern, low bits stirred */
        memcpy(&v[i], &bits, sizeof bits);
    }
    /* then every level's threshold, its predecessor and its successor, where the
     * SIMD paths' estimate is nearest an integer (srgb_lut.h) */
    static float edge[3 * 255];
    static uint8_t edge_out[3 * 255];
    for (int k = 1; k < 256; k++) {
        uint32_t b;
        memcpy(&b, &t.threshold[k], sizeof b);
        for (int d = -1; d <= 1; d++) {
            uint32_t e = b + (uint32_t)d;
            memcpy(&edge[3 * (k - 1) + d + 1], &e, sizeof e);
        }
    }
    for (int p = 0; p < NRM_SIMD_COUNT; p++) {
        if (!nrm_simd_supported((nrm_simd)p))
            continue;
        nrm_srgb_encode_((nrm_simd)p, &t, edge, edge_out, 3 * 255);
        for (size_t i = 0; i < 3 * 255; i++)
            if (edge_out[i] != nrm_srgb8(edge[i]))
                fail_msg("path %d: threshold value %a gives %d, nrm_srgb8() %d", p, (double)edge[i], edge_out[i],
                         nrm_srgb8(edge[i]));
        for (size_t n = 1; n <= 34; n++) { /* every tail length, then all 2^20 */
            size_t len = n == 34 ? (size_t)1 << 20 : n, at = n == 34 ? 0 : (size_t)n * 30011;
            memset(out, 0xAB, sizeof out);
            nrm_srgb_encode_((nrm_simd)p, &t, v + at, out, len);
            for (size_t i = 0; i < len; i++)
                if (out[i] != nrm_srgb_lut_encode_(&t, v[at + i]))
                    fail_msg("path %d, n %zu: value %a gives %d, the table %d", p, len, (double)v[at + i], out[i],
                             nrm_srgb_lut_encode_(&t, v[at + i]));
            assert_int_equal(out[len], 0xAB);
        }
    }
}

/* n entries (1 to a batch) of spans of 1 to 60 pixels among `pixels`, from
 * random places, now and then right after the last: runs of consecutive
 * pixels at every offset and length, gaps, a pixel twice; flags in the
 * indices' top bits (NRM_PX_BLOCK_, NRM_PX_FMA_) unless flags is 0. */
static size_t random_entries(uint64_t *rs, uint32_t pixels, int flags, uint32_t *px)
{
    size_t n = 1 + (size_t)(rand_range(rs, 0, 1) * (NRM_SHADE_BATCH - 1)), i = 0;
    uint32_t at = (uint32_t)(rand_range(rs, 0, 1) * (float)(pixels - 1));
    while (i < n) {
        size_t len = 1 + (size_t)(rand_range(rs, 0, 1) * 59);
        if (rand_range(rs, 0, 1) < 0.7f)
            at = (uint32_t)(rand_range(rs, 0, 1) * (float)(pixels - 1));
        for (size_t k = 0; k < len && i < n; k++, i++)
            px[i] = (at++ % pixels) | (flags ? (uint32_t)(i % 4) << 30 : 0);
    }
    for (; i % 16; i++) /* past the end, the last run goes on: no kernel may store these */
        px[i] = at++ % pixels;
    return n;
}

/* Each pixel's last entry's colour (3 channels of one byte each a pixel), the others untouched. */
static void last_entries(const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint32_t *px, size_t n,
                         uint8_t *want)
{
    for (size_t e = 0; e < n; e++) {
        uint32_t at_px = px[e] & NRM_PX_INDEX_;
        want[3 * at_px] = r[e]; want[3 * at_px + 1] = g[e]; want[3 * at_px + 2] = b[e];
    }
}

enum { RGB8_PIXELS = 1024 };

/* Every path's encode and store of a batch's linear colours (AVX-512's and
 * AVX2's in registers) gives each pixel the table's levels of its last
 * entry and leaves the others untouched (random_entries()): values near
 * every level's threshold, in [0, 1], and NaN, negatives, 1 and above. */
static void test_srgb_rgb8_paths(void **state)
{
    (void)state;
    static nrm_srgb_lut_ t;
    static uint8_t want[3 * RGB8_PIXELS], got[3 * RGB8_PIXELS];
    float c[3][NRM_SHADE_BATCH];
    uint8_t level[3][NRM_SHADE_BATCH];
    uint32_t px[NRM_SHADE_BATCH];
    uint64_t rs = 11;
    assert_true(nrm_srgb_lut_init_(&t));
    const float odd[] = {NAN, -NAN, INFINITY, -INFINITY, -0.0f, 0.0f, -1.0f, 1.0f, 1.5f, 0x1p-140f, 0.0031308f};
    for (int round = 0; round < 400; round++) {
        size_t n = random_entries(&rs, RGB8_PIXELS, round % 2, px);
        for (int k = 0; k < 3; k++)
            for (size_t i = 0; i < NRM_SHADE_BATCH; i++) { /* the padding too: read, never stored */
                float u = rand_range(&rs, 0, 1), v = rand_range(&rs, 0, 1);
                uint32_t bits;
                memcpy(&bits, &t.threshold[1 + (int)(v * 254.99f)], sizeof bits);
                bits += (uint32_t)(int32_t)(rand_range(&rs, -1.5f, 1.5f));
                float near;
                memcpy(&near, &bits, sizeof near);
                c[k][i] = u < 0.4f ? near : u < 0.5f ? odd[(size_t)(v * 10.99f)] : v;
                level[k][i] = nrm_srgb_lut_encode_(&t, c[k][i]);
            }
        memset(want, 0x5A, sizeof want);
        last_entries(level[0], level[1], level[2], px, n, want);
        for (int p = 0; p < NRM_SIMD_COUNT; p++) {
            if (!nrm_simd_supported((nrm_simd)p))
                continue;
            memset(got, 0x5A, sizeof got);
            nrm_srgb_rgb8_((nrm_simd)p, &t, c[0], c[1], c[2], px, n, got);
            if (memcmp(got, want, sizeof want))
                fail_msg("%s, round %d (%zu entries): not each pixel's last entry's levels", nrm_simd_name((nrm_simd)p),
                         round, n);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_path_matches_the_portable_twin),
        cmocka_unit_test(test_every_light_count),
        cmocka_unit_test(test_fused_normalization_is_nrm_normalize),
        cmocka_unit_test(test_rsqrt_block_lanes_are_the_batch_normalizer),
        cmocka_unit_test(test_pow_bound),
        cmocka_unit_test(test_srgb_table_is_exact),
        cmocka_unit_test(test_srgb_batch_paths),
        cmocka_unit_test(test_srgb_rgb8_paths),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
