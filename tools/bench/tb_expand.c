/* tb_expand.c - qemu's block trace as its instruction trace, for the cycle
 * counter (tools/target/cycles/trace_cycles) on runs too long to single-step.
 * Reads qemu 7.2's log of -d in_asm,exec,nochain on stdin and writes one
 * "Trace 0: 0 [0/PC/0/0]" line a executed instruction, the lines that
 * `-singlestep -d exec,nochain` gives and trace_cycles reads (trace.c).
 *   IN: ... then "0xPC:  ..." lines   a block as translated, its pcs in order;
 *   Trace N: 0xHOST [CS/PC/FL/CF]      a block starts: HOST names it (the
 *                                      line right after its translation binds
 *                                      it: nochain runs a new block at once);
 *   Stopped execution of TB chain      the block before did not run;
 *   cpu_io_recompile: rewound          the block before stopped at an I/O
 *                                      access: it ran up to the next block's pc.
 * A block is written when the next line says how much of it ran.  Without
 * -singlestep every block runs whole otherwise: no interrupts are enabled in
 * the firmware these count.  Exit 66 for a block never translated. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct block { uint32_t first, count; } block;

static uint32_t *pcs;
static size_t npcs, cap_pcs;
static block *blocks;
static size_t nblocks, cap_blocks;
static uint64_t *keys;
static uint32_t *vals, mask;
static size_t nkeys;

static int grow(void **p, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return 1;
    size_t c = *cap ? *cap : 4096;
    while (c < need) c *= 2;
    void *q = realloc(*p, c * size);
    if (!q)
        return 0;
    *p = q;
    *cap = c;
    return 1;
}

static uint32_t slot(uint64_t k)
{
    uint32_t i = (uint32_t)((k * 0x9E3779B97F4A7C15ull) >> 40) & mask;
    while (keys[i] && keys[i] != k)
        i = (i + 1) & mask;
    return i;
}

static int bind(uint64_t k, uint32_t b)
{
    if (2 * (nkeys + 1) > (size_t)mask + 1) { /* rehash at half full */
        uint64_t *ok = keys;
        uint32_t *ov = vals, om = mask;
        mask = mask ? 2 * mask + 1 : 65535;
        keys = calloc((size_t)mask + 1, sizeof *keys);
        vals = calloc((size_t)mask + 1, sizeof *vals);
        if (!keys || !vals)
            return 0;
        for (uint32_t i = 0; ok && i <= om; i++)
            if (ok[i]) { uint32_t j = slot(ok[i]); keys[j] = ok[i]; vals[j] = ov[i]; }
        free(ok);
        free(ov);
    }
    uint32_t i = slot(k);
    if (!keys[i]) { keys[i] = k; nkeys++; }
    vals[i] = b;
    return 1;
}

static char obuf[1 << 16];
static size_t olen;

static void emit(uint32_t pc)
{
    static const char hex[] = "0123456789abcdef";
    if (olen + 48 > sizeof obuf) { fwrite(obuf, 1, olen, stdout); olen = 0; }
    memcpy(obuf + olen, "Trace 0: 0 [0/", 14);
    olen += 14;
    for (int s = 28; s >= 0; s -= 4) obuf[olen++] = hex[(pc >> s) & 15];
    memcpy(obuf + olen, "/0/0]\n", 6);
    olen += 6;
}

/* The pending block's pcs, all of them, or those before stop (its rewound part). */
static void flush(const block *b, int partial, uint32_t stop)
{
    for (uint32_t i = 0; i < b->count; i++) {
        uint32_t pc = pcs[b->first + i];
        if (partial && pc == stop)
            return;
        emit(pc);
    }
}

static uint64_t hexnum(const char *s, const char **end)
{
    uint64_t v = 0;
    for (;; s++) {
        int c = *s, h = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
        if (h < 0) break;
        v = v << 4 | (unsigned)h;
    }
    *end = s;
    return v;
}

int main(void)
{
    static char line[4096];
    int collecting = 0, fresh = 0, pending = 0, partial = 0;
    block cur = {0, 0}, pend = {0, 0};
    while (fgets(line, sizeof line, stdin)) {
        const char *e;
        if (strncmp(line, "IN:", 3) == 0) {
            collecting = 1;
            cur.first = (uint32_t)npcs;
            cur.count = 0;
        } else if (collecting && line[0] == '0' && line[1] == 'x') {
            uint64_t pc = hexnum(line + 2, &e);
            if (*e != ':')
                continue;
            if (!grow((void **)&pcs, &cap_pcs, npcs + 1, sizeof *pcs))
                return 70;
            pcs[npcs++] = (uint32_t)pc;
            cur.count++;
            fresh = 1;
        } else if (strncmp(line, "Trace ", 6) == 0) {
            const char *h = strstr(line, ": 0x"), *br = strchr(line, '[');
            if (!h || !br)
                continue;
            uint64_t host = hexnum(h + 4, &e);
            const char *sl = strchr(br, '/');
            if (!sl)
                continue;
            uint32_t pc = (uint32_t)hexnum(sl + 1, &e);
            if (collecting && fresh) { /* the block just translated */
                if (!grow((void **)&blocks, &cap_blocks, nblocks + 1, sizeof *blocks) || !bind(host, (uint32_t)nblocks))
                    return 70;
                blocks[nblocks++] = cur;
            }
            collecting = fresh = 0;
            uint32_t i = mask ? slot(host) : 0;
            if (!mask || !keys[i]) {
                fprintf(stderr, "tb_expand: block %#llx at %08x was never translated (log it with -d in_asm)\n",
                        (unsigned long long)host, pc);
                return 66;
            }
            if (pending)
                flush(&pend, partial, pc);
            pend = blocks[vals[i]];
            pending = 1;
            partial = 0;
        } else if (strncmp(line, "Stopped execution of TB chain", 29) == 0) {
            pending = 0;
        } else if (strncmp(line, "cpu_io_recompile: rewound", 25) == 0) {
            partial = 1;
        }
    }
    if (pending)
        flush(&pend, 0, 0);
    fwrite(obuf, 1, olen, stdout);
    return ferror(stdout) ? 70 : 0;
}
