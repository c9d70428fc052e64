/* m0_costs.c - the fixed-point core's costs on a Cortex-M0 (issue 20's
 * target section of make bench): for every method with a fixed-point kernel,
 * in q2.13 and q16.16, the instructions one nrm_fx_span() of M pixels takes
 * (M = 4, 16, 64; endpoints 45 degrees apart), and one nrm_fx_normalize()
 * of a vector of length 0.92 for each normalizer.  Counted by TIMER0 under
 * qemu's -icount (m0_runtime.h), the counter's own cost taken off; one line
 * a measurement on semihosting:
 *   calibrate - - 1000 TICKS  (a loop of 2000 instructions; run_m0.sh converts by it)
 *   span FORMAT METHOD M INSTRUCTIONS
 *   normalize FORMAT METHOD INSTRUCTIONS
 * Run by tools/target/run_m0.sh. */
#include "fixed/fixed_internal.h"
#include "m0_names.h"
#include "m0_runtime.h"
#include "nrm/fixed.h"

static int32_t X[64], Y[64], Z[64];

static nrm_fx3 raw(nrm_format f, int32_t q16x, int32_t q16y, int32_t q16z) /* from 16.16 constants */
{
    int sh = 16 - nrm_format_frac_bits(f);
    nrm_fx3 v = {q16x >> sh, q16y >> sh, q16z >> sh};
    return v;
}

static void line(const char *a, const char *b, const char *c, int m, uint32_t n)
{
    char buf[96], *p = buf;
    p = m0_append(p, a);
    p = m0_append(p, " ");
    p = m0_append(p, b);
    p = m0_append(p, " ");
    p = m0_append(p, c);
    if (m >= 0) {
        p = m0_append(p, " ");
        p = m0_append_u32(p, (uint32_t)m);
    }
    p = m0_append(p, " ");
    p = m0_append_u32(p, n);
    m0_append(p, "\n");
    m0_write(buf);
}

int main(void)
{
    static const int sizes[3] = {4, 16, 64};
    m0_timer_start();
    uint32_t o = m0_timer_overhead();
    line("calibrate", "-", "-", 1000, m0_calibrate());
    for (int f = NRM_FORMAT_Q2_13; f <= NRM_FORMAT_Q16_16; f++) {
        nrm_format fmt = (nrm_format)f;
        nrm_fx3 a = raw(fmt, 0, 0, 65536), b = raw(fmt, 46341, 0, 46341), v = raw(fmt, 23170, 0, 55937);
        for (int s = 0; s < NRM_SPAN_KIND_COUNT; s++)
            for (int n = 0; n < (s == NRM_SPAN_NLERP ? NRM_NORMALIZER_COUNT : 1); n++) {
                nrm_method m = {(nrm_span_kind)s, (nrm_normalizer)n};
                if (!nrm_fx_has_kernel_(m))
                    continue;
                const char *name = s == NRM_SPAN_NLERP ? m0_norm_names[n] : m0_span_names[s];
                for (int k = 0; k < 3; k++) {
                    uint32_t t0 = m0_timer_read();
                    nrm_status st = nrm_fx_span(fmt, m, a, b, (size_t)sizes[k], X, Y, Z);
                    uint32_t t1 = m0_timer_read();
                    if (st != NRM_OK)
                        return 1;
                    line("span", nrm_format_name(fmt), name, sizes[k], t1 - t0 - o);
                }
                if (s == NRM_SPAN_NLERP) {
                    nrm_fx3 r;
                    uint32_t t0 = m0_timer_read();
                    nrm_status st = nrm_fx_normalize(fmt, m.norm, v, &r);
                    uint32_t t1 = m0_timer_read();
                    if (st != NRM_OK)
                        return 1;
                    line("normalize", nrm_format_name(fmt), name, -1, t1 - t0 - o);
                }
            }
    }
    m0_write("done\n");
    return 0;
}
