/* profile.c - the measured regions' cycles by function and by execution
 * count (profile.h). */
#include "profile.h"

#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

int profile_init(struct profile *p, const struct disasm *d)
{
    p->n = d->n;
    p->runs = calloc(d->n ? d->n : 1, sizeof *p->runs);
    p->cycles = calloc(d->n ? d->n : 1, sizeof *p->cycles);
    return p->runs && p->cycles ? 0 : -1;
}

void profile_free(struct profile *p)
{
    free(p->runs);
    free(p->cycles);
}

/* A row of either table, both sorted by cycles: a function (name, and the
 * instructions it executed) or an execution count (runs, and how many
 * instructions ran that many times). */
struct row {
    const char *name;
    uint64_t executed;
    uint64_t runs, insns;
    uint64_t cycles;
};

static int by_cycles(const void *a, const void *b)
{
    const struct row *x = a, *y = b;
    return x->cycles < y->cycles ? 1 : x->cycles > y->cycles ? -1 : 0;
}

static int by_address(const void *a, const void *b)
{
    const struct symbol *x = *(const struct symbol *const *)a, *y = *(const struct symbol *const *)b;
    return x->addr < y->addr ? -1 : x->addr > y->addr;
}

static int by_runs(const void *a, const void *b)
{
    const struct row *x = a, *y = b;
    return x->runs < y->runs ? -1 : x->runs > y->runs;
}

/* The index in the sorted array s of n of the last symbol at or below
 * addr, or n where none is. */
static size_t symbol_of(const struct symbol *const *s, size_t n, uint32_t addr)
{
    size_t lo = 0, hi = n;
    while (lo < hi) { /* the first above addr */
        size_t mid = lo + (hi - lo) / 2;
        if (s[mid]->addr <= addr) lo = mid + 1;
        else hi = mid;
    }
    return lo ? lo - 1 : n;
}

void profile_write(const struct profile *p, const struct disasm *d, const char *model, int top, FILE *f)
{
    const struct symbol **sym = malloc((d->nsym ? d->nsym : 1) * sizeof *sym);
    struct row *fn = calloc(d->nsym + 1, sizeof *fn), *cls = calloc(p->n ? p->n : 1, sizeof *cls);
    if (!sym || !fn || !cls) {
        fprintf(f, "profile: out of memory\n");
        free(sym); free(fn); free(cls);
        return;
    }
    for (size_t i = 0; i < d->nsym; i++) sym[i] = &d->sym[i];
    qsort(sym, d->nsym, sizeof *sym, by_address);
    for (size_t i = 0; i <= d->nsym; i++) fn[i].name = i < d->nsym ? sym[i]->name : "(no symbol)";
    uint64_t total = 0, executed = 0;
    size_t ncls = 0;
    for (size_t i = 0; i < p->n; i++) {
        if (!p->runs[i]) continue;
        struct row *r = &fn[symbol_of(sym, d->nsym, d->insn[i].addr)]; /* fn[nsym]: no symbol */
        r->executed += p->runs[i];
        r->cycles += p->cycles[i];
        cls[ncls].runs = p->runs[i];
        cls[ncls].insns = 1;
        cls[ncls++].cycles = p->cycles[i];
        total += p->cycles[i];
        executed += p->runs[i];
    }
    qsort(cls, ncls, sizeof *cls, by_runs); /* then each run of equal counts into its first */
    size_t ng = 0;
    for (size_t i = 0; i < ncls; i++) {
        if (ng && cls[ng - 1].runs == cls[i].runs) {
            cls[ng - 1].insns++;
            cls[ng - 1].cycles += cls[i].cycles;
        } else {
            cls[ng++] = cls[i];
        }
    }
    qsort(fn, d->nsym + 1, sizeof *fn, by_cycles);
    qsort(cls, ng, sizeof *cls, by_cycles);
    double T = total ? (double)total : 1.0;
    fprintf(f, "profile: %" PRIu64 " cycles (%s), %" PRIu64 " instructions executed, in the measured regions\n", total,
            model, executed);
    fprintf(f, "by function:\n%12s %6s %12s  %s\n", "cycles", "share", "executed", "function");
    struct row rest = {0};
    int more = 0;
    for (size_t i = 0; i <= d->nsym && fn[i].cycles; i++) {
        if ((int)i < top) {
            fprintf(f, "%12" PRIu64 " %5.1f%% %12" PRIu64 "  %s\n", fn[i].cycles, 100.0 * (double)fn[i].cycles / T,
                    fn[i].executed, fn[i].name);
            continue;
        }
        rest.cycles += fn[i].cycles;
        rest.executed += fn[i].executed;
        more++;
    }
    if (more) /* the rows add up to the total */
        fprintf(f, "%12" PRIu64 " %5.1f%% %12" PRIu64 "  (%d more)\n", rest.cycles,
                100.0 * (double)rest.cycles / T, rest.executed, more);
    fprintf(f, "by execution count (the instructions that ran that many times):\n%12s %12s %12s %6s %12s\n", "runs",
            "instructions", "cycles", "share", "cycles/run");
    for (int i = 0; i < top && i < (int)ng; i++)
        fprintf(f, "%12" PRIu64 " %12" PRIu64 " %12" PRIu64 " %5.1f%% %12.1f\n", cls[i].runs, cls[i].insns,
                cls[i].cycles, 100.0 * (double)cls[i].cycles / T, (double)cls[i].cycles / (double)cls[i].runs);
    free(sym);
    free(fn);
    free(cls);
}
