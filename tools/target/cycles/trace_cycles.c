/* trace_cycles - cycles of the measured regions of a bare-metal firmware, from
 * the instructions qemu executed.
 *
 *   qemu-system-... -d in_asm,exec,nochain -D FIFO ... &
 *   trace_cycles --block MODEL[,KEY=VALUE...][+MODEL...] ELF < FIFO
 *   (or qemu's -singlestep -d exec,nochain without --block: the reference)
 *
 * Each executed instruction (trace.h: either log) is looked up in the ELF's
 * disassembly and priced by each model (model.h) in turn; a branch's outcome
 * is the pc that came next.  Why a log and not a TCG plugin: Debian's qemu
 * 7.2 ships neither plugins nor qemu-plugin.h, and the exec log needs nothing
 * but the Debian packages.
 *
 * The firmware marks regions by calling tgt_meter_start, tgt_meter_stop and
 * tgt_meter_take (noinline).  At the entry of tgt_meter_start the running
 * instruction and cycle totals are noted; at tgt_meter_stop the difference
 * since is added to an accumulator; at tgt_meter_take "take K INSTRUCTIONS
 * CYCLES..." (one cycle count a model, in the order named) is printed and
 * the accumulator zeroed.  With --profile FILE, the regions' cycles under the
 * first model go to FILE by function and by execution count (profile.h).
 * Take 0 is the firmware's empty start/stop, the
 * meter's own cost: it is printed as it is (a pair's worth), and every later
 * take has that much per pair taken off, so that an empty region reads 0, as
 * the firmware does with its own counter.
 *
 * Exit status: 0; 64 for a usage error; 65 if an instruction a model has no
 * timing for ran inside a region; 66 if the ELF or the trace is unusable. */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "disasm.h"
#include "model.h"
#include "profile.h"
#include "trace.h"

static const struct model_kind *const kinds[] = {&model_cortex_m0, &model_cortex_m0plus, &model_cortex_m4f,
                                                 &model_sifive_e31};

static void usage(void)
{
    fprintf(stderr, "usage: trace_cycles [--block] [--stats] [--profile FILE] [--KEY VALUE]... MODEL[,KEY=VALUE...][+MODEL...] ELF < qemu-exec-log\n"
                    "       trace_cycles --coverage MODEL ELF   (the ELF's mnemonics the model has no timing for)\n"
                    "models:");
    for (size_t i = 0; i < sizeof kinds / sizeof *kinds; i++) fprintf(stderr, " %s (%s)", kinds[i]->name, kinds[i]->options);
    fprintf(stderr, "\n");
    exit(64);
}

/* --coverage: every instruction of the ELF through the model, as if it fell
 * through; the mnemonics it has no row for, with their counts (data words,
 * ".word" and the like, are left out). */
static int coverage(const struct model_kind *k, void *m, const struct disasm *d)
{
    struct {
        char mnem[24];
        long n;
    } seen[256];
    int nseen = 0;
    long unknown = 0;
    for (size_t i = 0; i < d->n; i++) {
        const struct insn *in = &d->insn[i];
        if (in->mnem[0] == '.' || k->step(m, in, (uint64_t)in->addr + in->size) >= 0) continue;
        unknown++;
        int j = 0;
        while (j < nseen && strcmp(seen[j].mnem, in->mnem) != 0) j++;
        if (j == nseen && nseen < 256) {
            memcpy(seen[j].mnem, in->mnem, sizeof seen[j].mnem);
            seen[j].n = 0;
            nseen++;
        }
        if (j < nseen) seen[j].n++;
    }
    for (int j = 0; j < nseen; j++) printf("%s %ld\n", seen[j].mnem, seen[j].n);
    printf("%s: %ld of %zu instructions without timing\n", k->name, unknown, d->n);
    return 0;
}

static int set_option(const struct model_kind *k, void *m, const char *key, const char *val)
{
    char err[160], *end;
    errno = 0;
    long v = strtol(val, &end, 0);
    if (!*val || *end || errno) {
        fprintf(stderr, "trace_cycles: option %s=%s: not a number\n", key, val);
        return -1;
    }
    if (k->option(m, key, v, err, sizeof err)) {
        fprintf(stderr, "trace_cycles: %s: %s\n", k->name, err);
        return -1;
    }
    return 0;
}

enum { MAX_MODELS = 8 };

/* Index 0 counts instructions, 1.. each model's cycles. */
struct meter {
    int n;                          /* 1 + the models */
    int64_t start[1 + MAX_MODELS];  /* totals at the last tgt_meter_start */
    int open;
    int64_t acc[1 + MAX_MODELS], pairs; /* since the last take */
    int64_t over[1 + MAX_MODELS];       /* take 0, a pair's worth */
    int takes;
};

static void take(struct meter *t)
{
    printf("take %d", t->takes);
    for (int j = 0; j < t->n; j++) {
        if (t->takes == 0) {
            if (t->pairs > 0) {
                t->over[j] = t->acc[j] / t->pairs;
                if (t->acc[j] % t->pairs)
                    fprintf(stderr, "trace_cycles: take 0's %" PRId64 " pairs differ; their mean is used\n", t->pairs);
            }
            printf(" %" PRId64, t->over[j]);
        } else {
            printf(" %" PRId64, t->acc[j] - t->pairs * t->over[j]);
        }
        t->acc[j] = 0;
    }
    printf("\n");
    fflush(stdout);
    t->takes++;
    t->pairs = 0;
}

/* One model of a "+"-joined list: NAME[,KEY=VALUE...], created and set. */
static int model_from_spec(const char *spec, size_t len, struct disasm *d, const struct model_kind **kind, void **model)
{
    char name[64];
    size_t nl = strcspn(spec, ",+");
    if (nl > len) nl = len;
    if (nl >= sizeof name) usage();
    memcpy(name, spec, nl);
    name[nl] = 0;
    const struct model_kind *k = NULL;
    for (size_t i = 0; i < sizeof kinds / sizeof *kinds; i++)
        if (strcmp(kinds[i]->name, name) == 0) k = kinds[i];
    if (!k) {
        fprintf(stderr, "trace_cycles: no model %s\n", name);
        usage();
    }
    if (d->isa != k->isa) {
        fprintf(stderr, "trace_cycles: %s is for %s code, and this ELF is not\n", k->name, k->isa == ISA_ARM ? "ARM" : "RISC-V");
        return 66;
    }
    void *m = k->create(k, d);
    if (!m) abort();
    for (const char *o = spec + nl, *stop = spec + len; o < stop && *o == ',';) { /* ",key=value" */
        char key[32], val[32];
        const char *eq = memchr(o + 1, '=', (size_t)(stop - o - 1)), *end = memchr(o + 1, ',', (size_t)(stop - o - 1));
        if (!end) end = stop;
        if (!eq || eq > end || (size_t)(eq - o - 1) >= sizeof key || (size_t)(end - eq - 1) >= sizeof val) usage();
        memcpy(key, o + 1, (size_t)(eq - o - 1));
        key[eq - o - 1] = 0;
        memcpy(val, eq + 1, (size_t)(end - eq - 1));
        val[end - eq - 1] = 0;
        if (set_option(k, m, key, val)) return 64;
        o = end;
    }
    *kind = k;
    *model = m;
    return 0;
}

int main(int argc, char **argv)
{
    const char *spec = NULL, *elf = NULL, *profile_to = NULL;
    const char *keys[16], *vals[16];
    int nopt = 0, stats = 0, cover = 0;
    enum trace_mode mode = TRACE_SINGLESTEP;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--stats") == 0) stats = 1;
        else if (strcmp(argv[i], "--coverage") == 0) cover = 1;
        else if (strcmp(argv[i], "--block") == 0) mode = TRACE_BLOCK;
        else if (strcmp(argv[i], "--profile") == 0 && i + 1 < argc) profile_to = argv[++i];
        else if (strncmp(argv[i], "--", 2) == 0 && argv[i][2] && i + 1 < argc && nopt < 16) {
            keys[nopt] = argv[i] + 2;
            vals[nopt++] = argv[++i];
        } else if (!spec) spec = argv[i];
        else if (!elf) elf = argv[i];
        else usage();
    }
    if (!spec || !elf) usage();

    struct disasm d;
    char err[256];
    if (disasm_load(&d, elf, err, sizeof err)) {
        fprintf(stderr, "trace_cycles: %s\n", err);
        return 66;
    }
    const struct model_kind *k[MAX_MODELS];
    void *m[MAX_MODELS];
    int nm = 0;
    for (const char *p = spec;; nm++) {
        size_t len = strcspn(p, "+");
        if (nm == MAX_MODELS || len == 0) usage();
        int rc = model_from_spec(p, len, &d, &k[nm], &m[nm]);
        if (rc) return rc;
        for (int i = 0; i < nopt; i++) /* --KEY VALUE: for every model */
            if (set_option(k[nm], m[nm], keys[i], vals[i])) return 64;
        if (!p[len]) {
            nm++;
            break;
        }
        p += len + 1;
    }
    if (cover) {
        for (int j = 0; j < nm; j++) coverage(k[j], m[j], &d);
        for (int j = 0; j < nm; j++) k[j]->destroy(m[j]);
        disasm_free(&d);
        return 0;
    }
    int64_t a_start = disasm_symbol(&d, "tgt_meter_start"), a_stop = disasm_symbol(&d, "tgt_meter_stop"),
            a_take = disasm_symbol(&d, "tgt_meter_take");
    if (a_start < 0 || a_stop < 0 || a_take < 0) {
        fprintf(stderr, "trace_cycles: %s lacks tgt_meter_start, tgt_meter_stop or tgt_meter_take\n", elf);
        return 66;
    }

    struct profile prof = {0};
    FILE *pf = NULL;
    if (profile_to && (!(pf = fopen(profile_to, "w")) || profile_init(&prof, &d))) {
        fprintf(stderr, "trace_cycles: %s: %s\n", profile_to, pf ? "out of memory" : strerror(errno));
        return 66;
    }
    struct trace t;
    if (trace_open(&t, stdin, mode, &d)) abort();
    struct meter mt = {0};
    mt.n = 1 + nm;
    int64_t total[1 + MAX_MODELS] = {0}, unknown_out = 0, unknown_in = 0;
    uint32_t pc;
    uint64_t next;
    const struct insn *in, *bad = NULL;
    uint32_t bad_pc = 0;
    int r;
    while ((r = trace_next(&t, &pc, &next, &in)) > 0) {
        if (pc == a_start) {
            memcpy(mt.start, total, sizeof total);
            mt.open = 1;
        } else if (pc == a_stop && mt.open) {
            for (int j = 0; j < mt.n; j++) mt.acc[j] += total[j] - mt.start[j];
            mt.pairs++;
            mt.open = 0;
        } else if (pc == a_take) {
            take(&mt);
        }
        total[0]++;
        uint64_t nx = next == TRACE_NO_PC ? MODEL_NO_NEXT : next;
        int unknown = 0;
        for (int j = 0; j < nm; j++) {
            long c = k[j]->step(m[j], in, nx);
            if (c < 0) c = 1, unknown = 1;
            total[1 + j] += c;
            if (j == 0 && pf && mt.open && in)
                profile_add(&prof, &d, in, c);
        }
        if (unknown && mt.open) {
            if (!unknown_in++) bad = in, bad_pc = pc;
        } else if (unknown) {
            unknown_out++;
        }
    }
    int rc = 0;
    if (r < 0) {
        fprintf(stderr, "trace_cycles: the trace is unusable: %s\n", t.err);
        rc = 66;
    } else if (t.lines == 0) {
        fprintf(stderr, "trace_cycles: no Trace lines (qemu needs -d in_asm,exec,nochain with --block, else -singlestep -d exec,nochain)\n");
        rc = 66;
    }
    if (unknown_in) {
        fprintf(stderr, "trace_cycles: no timing for `%s %s` at 0x%08" PRIx32 " (%" PRId64 " such in regions)\n",
                bad ? bad->mnem : "?", bad ? bad->ops : "", bad_pc, unknown_in);
        rc = 65;
    }
    if (stats) {
        fprintf(stderr, "trace_cycles: %" PRId64 " instructions", total[0]);
        for (int j = 0; j < nm; j++) fprintf(stderr, ", %" PRId64 " cycles (%s)", total[1 + j], k[j]->name);
        fprintf(stderr, "; %" PRIu64 " Trace lines (%" PRIu64 " stopped, %" PRIu64 " rewound)", t.lines, t.undone, t.rewound);
        if (mode == TRACE_BLOCK)
            fprintf(stderr, ", %" PRIu64 " translations (%" PRIu64 " again)", t.translations, t.retranslations);
        fprintf(stderr, ", %" PRId64 " outside regions without timing\n", unknown_out);
    }
    if (pf) {
        profile_write(&prof, &d, k[0]->name, 20, pf);
        if (fclose(pf) != 0 && !rc) {
            fprintf(stderr, "trace_cycles: %s: %s\n", profile_to, strerror(errno));
            rc = 66;
        }
        profile_free(&prof);
    }
    trace_close(&t);
    for (int j = 0; j < nm; j++) k[j]->destroy(m[j]);
    disasm_free(&d);
    return rc;
}
