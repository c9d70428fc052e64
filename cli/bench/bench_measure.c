/* bench_measure.c - one measurement of `shellrender bench`: the time of a
 * row on spans of M pixels, or its worst errors against the exact models
 * (nrm/reference.h) and in shading levels. */
#include <math.h>
#include <stdlib.h>
#include "bench/bench.h"
#include "cli.h"
#include "nrm/kernel.h"
#include "nrm/fixed_convert.h"
#include "nrm/reference.h"
#include "nrm/simd.h"
#include "timing.h"

const int bench_shininess[BENCH_SHININESS_COUNT] = {8, 32, 128};

#define PAIRS 64     /* timed spans cycle through these, so that no branch predictor learns one */
#define ERR_PAIRS 8  /* spans measured for errors */
#define LIGHTS 8     /* light directions per span, 0 to 60 deg from its midpoint normal */
#define TIMED_PIXELS 20000

struct bench_pairs {
    nrm_vec3 a[PAIRS], b[PAIRS];
    nrm_fx3 qa[NRM_FORMAT_COUNT][PAIRS], qb[NRM_FORMAT_COUNT][PAIRS];
    nrm_dvec3 light[ERR_PAIRS][LIGHTS];
};

struct bench_scratch {
    float *f;
    int32_t *i;
};

static nrm_dvec3 dunit(nrm_dvec3 v)
{
    double l = nrm_dlen(v);
    return (nrm_dvec3){v.x / l, v.y / l, v.z / l};
}

bench_pairs *bench_pairs_make(double psi_deg)
{
    bench_pairs *p = malloc(sizeof *p);
    if (!p)
        return NULL;
    uint64_t rng = 30; /* the same pairs for every row */
    for (int i = 0; i < PAIRS; i++) {
        nrm_ref_pair(psi_deg * M_PI / 180, &rng, &p->a[i], &p->b[i]);
        for (int f = 1; f < NRM_FORMAT_COUNT; f++) {
            p->qa[f][i] = nrm_fx_from_vec3((nrm_format)f, p->a[i]);
            p->qb[f][i] = nrm_fx_from_vec3((nrm_format)f, p->b[i]);
        }
    }
    for (int i = 0; i < ERR_PAIRS; i++) {
        nrm_dvec3 mid = nrm_ref_pixel(NRM_MODEL_SLERP, p->a[i], p->b[i], 1, 3);
        for (int k = 0; k < LIGHTS; k++) {
            /* mid cos(theta) + w sin(theta), w a random unit vector orthogonal to mid */
            nrm_dvec3 r = {nrm_rand01(&rng) - 0.5, nrm_rand01(&rng) - 0.5, nrm_rand01(&rng) - 0.5};
            double d = r.x * mid.x + r.y * mid.y + r.z * mid.z;
            nrm_dvec3 w = dunit((nrm_dvec3){r.x - d * mid.x, r.y - d * mid.y, r.z - d * mid.z});
            double th = (M_PI / 3) * k / (LIGHTS - 1);
            p->light[i][k] = (nrm_dvec3){mid.x * cos(th) + w.x * sin(th), mid.y * cos(th) + w.y * sin(th),
                                         mid.z * cos(th) + w.z * sin(th)};
        }
    }
    return p;
}

void bench_pairs_free(bench_pairs *p) { free(p); }

bench_scratch *bench_scratch_make(size_t max_m)
{
    bench_scratch *s = malloc(sizeof *s);
    if (!s)
        return NULL;
    s->f = malloc(6 * max_m * sizeof *s->f);
    s->i = malloc(6 * max_m * sizeof *s->i);
    if (!s->f || !s->i) {
        bench_scratch_free(s);
        return NULL;
    }
    return s;
}

void bench_scratch_free(bench_scratch *s)
{
    if (s) {
        free(s->f);
        free(s->i);
    }
    free(s);
}

/* The baselines' lerp, (1-t)a + t b, then a batch normalizer. */
static void lerp_then_normalize(nrm_simd path, nrm_normalizer n, nrm_vec3 a, nrm_vec3 b, size_t M, float *x,
                                float *y, float *z)
{
    float h = 1.0f / (float)(M - 1);
    for (size_t i = 0; i < M; i++) {
        float t = i + 1 == M ? 1.0f : (float)i * h, u = 1.0f - t;
        x[i] = u * a.x + t * b.x; y[i] = u * a.y + t * b.y; z[i] = u * a.z + t * b.z;
    }
    nrm_normalize_soa_on(path, n, x, y, z, M);
}

static void run(const bench_row *r, size_t i, size_t M, const bench_pairs *p, bench_scratch *s)
{
    float *x = s->f, *y = x + M, *z = y + M;
    switch (r->kind) {
    case BENCH_SCALAR: lerp_then_normalize(NRM_SIMD_PORTABLE, NRM_CLASSICAL, p->a[i], p->b[i], M, x, y, z); break;
    case BENCH_SIMD_EXACT: lerp_then_normalize(nrm_simd_best(), NRM_CLASSICAL, p->a[i], p->b[i], M, x, y, z); break;
    case BENCH_SIMD_RSQRT: lerp_then_normalize(nrm_simd_best(), NRM_RSQRT, p->a[i], p->b[i], M, x, y, z); break;
    case BENCH_METHOD:
    case BENCH_KIND_COUNT:
        if (r->k.format == NRM_FORMAT_F32)
            nrm_span(r->k.method, p->a[i], p->b[i], M, x, y, z);
        else
            nrm_fx_span(r->k.format, r->k.method, p->qa[r->k.format][i], p->qb[r->k.format][i], M, s->i, s->i + M, s->i + 2 * M);
    }
}


double bench_time(const bench_row *r, size_t M, const bench_pairs *p, bench_scratch *s)
{
    size_t reps = 1 + TIMED_PIXELS / M;
    double t0 = cli_now_ns();
    for (size_t k = 0; k < reps; k++)
        run(r, k % PAIRS, M, p, s);
    return (cli_now_ns() - t0) / (double)(reps * M);
}

static double dot(nrm_dvec3 u, nrm_dvec3 v) { return u.x * v.x + u.y * v.y + u.z * v.z; }

/* c^s for s = 8, 32, 128 by squaring. */
static void powers(double c, double out[BENCH_SHININESS_COUNT])
{
    double c8 = c * c;
    c8 *= c8;
    c8 *= c8;
    double c32 = c8 * c8;
    c32 *= c32;
    double c128 = c32 * c32;
    c128 *= c128;
    out[0] = c8; out[1] = c32; out[2] = c128;
}

void bench_errors(const bench_row *r, size_t M, const bench_pairs *p, bench_scratch *s, bench_cell *c)
{
    float *x = s->f, *y = x + M, *z = y + M;
    c->length = c->angle_nlerp = c->angle_slerp = c->diffuse_lv = 0;
    for (int k = 0; k < BENCH_SHININESS_COUNT; k++)
        c->specular_lv[k] = 0;
    for (size_t i = 0; i < ERR_PAIRS; i++) {
        if (r->kind == BENCH_METHOD)
            nrm_span_any(r->k, p->a[i], p->b[i], M, x, y, z, s->i);
        else
            run(r, i, M, p, s);
        /* the exact models from the endpoints as the format holds them */
        nrm_vec3 a = nrm_fx_round_vec3(r->k.format, p->a[i]), b = nrm_fx_round_vec3(r->k.format, p->b[i]);
        for (size_t j = 0; j < M; j++) {
            nrm_dvec3 n = {x[j], y[j], z[j]};
            nrm_dvec3 e = nrm_ref_pixel(NRM_MODEL_NLERP, a, b, j, M), sl = nrm_ref_pixel(NRM_MODEL_SLERP, a, b, j, M);
            c->length = fmax(c->length, fabs(nrm_dlen(n) - 1));
            c->angle_nlerp = fmax(c->angle_nlerp, nrm_dangle(n, e) * 180 / M_PI);
            c->angle_slerp = fmax(c->angle_slerp, nrm_dangle(n, sl) * 180 / M_PI);
            for (int k = 0; k < LIGHTS; k++) {
                /* each term clamped to [0, 1], as a frame's 8-bit colour is */
                double cn = fmin(1, fmax(0, dot(n, p->light[i][k]))), ce = fmin(1, fmax(0, dot(e, p->light[i][k])));
                double pn[BENCH_SHININESS_COUNT], pe[BENCH_SHININESS_COUNT];
                c->diffuse_lv = fmax(c->diffuse_lv, 255 * fabs(cn - ce));
                powers(cn, pn);
                powers(ce, pe);
                for (int q = 0; q < BENCH_SHININESS_COUNT; q++)
                    c->specular_lv[q] = fmax(c->specular_lv[q], 255 * fabs(pn[q] - pe[q]));
            }
        }
    }
}
