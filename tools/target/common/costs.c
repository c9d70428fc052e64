/* costs.c - the fixed-point core's costs on a target (make bench's target
 * tables; shellrender bake --costs plans --method auto from them): for every
 * method with a fixed-point kernel, in q2.13 and q16.16, the instructions
 * one nrm_fx_span() of M pixels takes (M = 4, 16, 64; endpoints 45 degrees
 * apart), one nrm_fx_normalize() of a vector of length 0.92 for each
 * normalizer, the integer pipeline's normals and shading of the same spans
 * (nrm_fxr_span_shade_: every pixel in front, lit, with a highlight), the
 * pick of a span's kernel from a plan of bake's size (nrm_fxr_plan_pick_),
 * and the exact normalizer's core two ways (rsqrt_race below).
 * Each number is one take of the board's meter (target.h), in the order
 * printed; one line a record:
 *   calibrate - - 1000 INSTRUCTIONS   (a loop of 2000 instructions: 2000)
 *   span FORMAT METHOD M INSTRUCTIONS
 *   normalize FORMAT METHOD INSTRUCTIONS
 *   shade FORMAT METHOD M INSTRUCTIONS
 *   pick - - 1 INSTRUCTIONS           (one span of 16 pixels)
 *   rsqrt WAY - 8 INSTRUCTIONS        (8 inputs; "difference", not a take: the largest gap between the ways, of 2^31)
 * Run by tools/target/run_costs.sh. */
#include "fixed/fixed_internal.h"
#include "fxraster/fxraster_span.h"
#include "target.h"
#include "nrm/fixed.h"

static int32_t X[64], Y[64], Z[64];
static uint16_t depth[64], color[64], pow_table[NRM_FXR_POW_N + 1];

/* One light along the spans' middle, H the same, a grey material: every
 * pixel of the spans below lit with a highlight (the most work a pixel). */
static void shader_for(nrm_fxr_shader_ *sh)
{
    for (uint32_t i = 0; i <= NRM_FXR_POW_N; i++)
        pow_table[i] = (uint16_t)(i * 63); /* any ascending table: the lookup's work is the same */
    sh->n = 1;
    sh->pow = pow_table;
    for (int k = 0; k < 3; k++) {
        sh->ambient[k] = (1024u << 11) + 1024; /* Q27, its half */
        sh->light[0].kd[k] = 2048;
        sh->light[0].ks[k] = 1024;
    }
    const int32_t mid[3] = {3135, 0, 7568}; /* 22.5 deg from z, Q13 */
    for (int k = 0; k < 3; k++)
        sh->light[0].l[k] = sh->light[0].h[k] = mid[k];
}

/* The shading of a span of M pixels from a to b by method m in format f. */
static uint32_t shade_take(const nrm_fxr_shader_ *sh, nrm_format f, nrm_method m, nrm_fx3 a, nrm_fx3 b, int32_t M)
{
    for (int32_t i = 0; i < M; i++)
        depth[i] = 0xffff;
    nrm_fxr_zdda_ z = {0, 0};
    nrm_fxr_span_ px = {X, Y, Z, 16 - nrm_format_frac_bits(f), 0, depth, color, NULL, NULL, {0, 0, 0, 0, 0, 0, 0}};
    uint32_t shaded = 0;
    tgt_meter_start();
    nrm_status st = nrm_fxr_span_shade_(sh, f, &m, &a, &b, &px, &z, M, &shaded);
    tgt_meter_stop();
    return st == NRM_OK && shaded == (uint32_t)M ? tgt_meter_take() : 0;
}

/* A plan of bake's dimensions (cli/fixed/target_plan.h): 20 angle bins, 9
 * lengths, 7 highlights; its cells are not read by the pick. */
#define PICK_CELLS (7 * 3 * 21 * 9)
static const nrm_fxr_kernel pick_cells[PICK_CELLS];
static uint32_t pick_take(const nrm_fxr_shader_ *sh)
{
    static uint32_t d_upper[20];
    static uint16_t h_upper[6];
    for (uint32_t i = 0; i < 20; i++)
        d_upper[i] = (i + 1) * 26843545u; /* ascending, to 0.5 (Q30) */
    for (uint32_t i = 0; i < 6; i++)
        h_upper[i] = (uint16_t)(16384 + 2048 * i);
    const nrm_fxr_plan p = {20, 9, 7, d_upper, h_upper, pick_cells};
    const int32_t na[3] = {0, 0, 1 << 28}, nb[3] = {189812531, 0, 189812531}; /* Q28, 45 deg apart */
    uint32_t sqa, sqb, s = nrm_fxr_pair_scale_(na, nb, &sqa, &sqb);
    int halves = nrm_fxr_plan_halves_(&p);
    tgt_meter_start();
    volatile nrm_fxr_kernel k = nrm_fxr_plan_pick_(&p, sh, na, nb, sqa, sqb, s, 16, halves);
    tgt_meter_stop();
    (void)k;
    return tgt_meter_take();
}

static nrm_fx3 raw(nrm_format f, int32_t q16x, int32_t q16y, int32_t q16z) /* from 16.16 constants */
{
    int sh = 16 - nrm_format_frac_bits(f);
    nrm_fx3 v = {q16x >> sh, q16y >> sh, q16z >> sh};
    return v;
}

/* "a b c [m] n": the record lines of the header comment (m < 0: none). */
static void line(const char *a, const char *b, const char *c, int m, uint32_t n)
{
    const char *w[5] = {a, b, c, NULL, NULL};
    uint32_t v[5] = {0, 0, 0, (uint32_t)m, n};
    if (m < 0) { v[3] = n; tgt_line(w, v, 4); }
    else tgt_line(w, v, 5);
}

/* The exact normalizer's core on this target, two ways (issue 20: choose the
 * rsqrt by counted instructions): R = 2^61 / sqrt(d) for d in [2^60, 2^62).
 * (a) what nrm_fx_unit_() did until issue 20: a digit-by-digit square root,
 * then a 64-bit divide (both in software here); (b) a 48-entry table of
 * 1/sqrt seeds and two Newton steps y(3 - x y^2)/2 in 32x32->64 multiplies.
 * (b) won; the core now uses it with a 192-entry table, within 2^-29.6
 * (nrm_fx_rsqrt_q31_), which this race does not time. */
static uint32_t rsqrt_digits(uint64_t d)
{
    uint64_t l = nrm_fx_isqrt64_(d);
    return (uint32_t)((((uint64_t)1 << 61) + l / 2) / l);
}

static const uint32_t rsqrt_seed[48] = {
    2114695713, 2053387115, 1997119227, 1945237133, 1897199172, 1852552937, 1810917218, 1771968208, 1735428857, 1701060526,
    1668656406, 1638036256, 1609042172, 1581535151, 1555392273, 1530504391, 1506774204, 1484114654, 1462447584, 1441702596,
    1421816090, 1402730445, 1384393311, 1366757007, 1349778000, 1333416450, 1317635818, 1302402522, 1287685637, 1273456629,
    1259689126, 1246358707, 1233442724, 1220920139, 1208771378, 1196978204, 1185523604, 1174391680, 1163567563, 1153037323,
    1142787899, 1132807028, 1123083182, 1113605518, 1104363818, 1095348453, 1086550331, 1077960865};

static uint32_t rsqrt_table_newton(uint64_t d)
{
    uint32_t x = (uint32_t)(d >> 30), y = rsqrt_seed[(x >> 26) - 16]; /* x: Q30 in [1, 4); y: Q31 */
    for (int k = 0; k < 2; k++) {
        uint32_t y2 = (uint32_t)(((uint64_t)y * y) >> 31), xy2 = (uint32_t)(((uint64_t)x * y2) >> 31);
        y = (uint32_t)(((uint64_t)y * ((3u << 30) - xy2)) >> 31);
    }
    return y;
}

static void rsqrt_race(void)
{
    static const uint64_t ds[8] = {(uint64_t)1 << 60, 0x1234567890abcdefULL, 0x1fffffffffffffffULL, 0x2000000000000000ULL,
                                   0x2aaaaaaaaaaaaaaaULL, 0x3333333333333333ULL, 0x3c0ffee000000000ULL, 0x3fffffffffffffffULL};
    static volatile uint32_t a[8], b[8];
    for (int i = 0; i < 8; i++) {
        tgt_meter_start();
        a[i] = rsqrt_digits(ds[i]);
        tgt_meter_stop();
    }
    line("rsqrt", "digits+divide", "-", 8, tgt_meter_take());
    for (int i = 0; i < 8; i++) {
        tgt_meter_start();
        b[i] = rsqrt_table_newton(ds[i]);
        tgt_meter_stop();
    }
    line("rsqrt", "table+2newton", "-", 8, tgt_meter_take());
    uint32_t worst = 0;
    for (int i = 0; i < 8; i++) {
        uint32_t e = a[i] > b[i] ? a[i] - b[i] : b[i] - a[i];
        worst = e > worst ? e : worst;
    }
    line("rsqrt", "difference", "-", 8, worst);
}

int main(void)
{
    static const int sizes[3] = {4, 16, 64};
    nrm_fxr_shader_ sh;
    shader_for(&sh);
    tgt_meter_init();
    line("calibrate", "-", "-", 1000, tgt_calibrate());
    for (int f = NRM_FORMAT_Q2_13; f <= NRM_FORMAT_Q16_16; f++) {
        nrm_format fmt = (nrm_format)f;
        nrm_fx3 a = raw(fmt, 0, 0, 65536), b = raw(fmt, 46341, 0, 46341), v = raw(fmt, 23170, 0, 55937);
        for (int s = 0; s < NRM_SPAN_KIND_COUNT; s++)
            for (int n = 0; n < (s == NRM_SPAN_NLERP ? NRM_NORMALIZER_COUNT : 1); n++) {
                nrm_method m = {(nrm_span_kind)s, (nrm_normalizer)n};
                if (!nrm_fx_has_kernel_(m))
                    continue;
                const char *name = nrm_method_name(m);
                for (int k = 0; k < 3; k++) {
                    tgt_meter_start();
                    nrm_status st = nrm_fx_span(fmt, m, a, b, (size_t)sizes[k], X, Y, Z);
                    tgt_meter_stop();
                    uint32_t count = tgt_meter_take();
                    if (st != NRM_OK)
                        return 1;
                    line("span", nrm_format_name(fmt), name, sizes[k], count);
                }
                for (int k = 0; k < 3; k++) {
                    uint32_t count = shade_take(&sh, fmt, m, a, b, sizes[k]);
                    if (!count)
                        return 1;
                    line("shade", nrm_format_name(fmt), name, sizes[k], count);
                }
                if (s == NRM_SPAN_NLERP) {
                    nrm_fx3 r;
                    tgt_meter_start();
                    nrm_status st = nrm_fx_normalize(fmt, m.norm, v, &r);
                    tgt_meter_stop();
                    uint32_t count = tgt_meter_take();
                    if (st != NRM_OK)
                        return 1;
                    line("normalize", nrm_format_name(fmt), name, -1, count);
                }
            }
    }
    line("pick", "-", "-", 1, pick_take(&sh));
    rsqrt_race();
    tgt_write("done\n");
    return 0;
}
