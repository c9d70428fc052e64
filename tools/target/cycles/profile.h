/* profile.h - where the measured regions' cycles go (trace_cycles
 * --profile): each instruction's executions and cycles under one model,
 * reported by function (the ELF's symbol at or below its address) and by
 * execution count.  Instructions that ran the same number of times are most
 * often one loop's body or one path through it: on a frame, the count that
 * matches the frame's spans is its per-span work, the count that matches
 * its pixels its per-pixel work. */
#ifndef CYCLES_PROFILE_H
#define CYCLES_PROFILE_H

#include <stdint.h>
#include <stdio.h>

#include "disasm.h"

struct profile {
    uint64_t *runs, *cycles; /* by instruction, the disassembly's index */
    size_t n;
};

/* Room for d's instructions, all zero; -1 when out of memory. */
int profile_init(struct profile *p, const struct disasm *d);
void profile_free(struct profile *p);

/* Instruction in of d (in its array) ran once, for c cycles. */
static inline void profile_add(struct profile *p, const struct disasm *d, const struct insn *in, long c)
{
    size_t i = (size_t)(in - d->insn);
    p->runs[i]++;
    p->cycles[i] += (uint64_t)c;
}

/* The report on f: the top `top` functions by cycles, then the top `top`
 * execution counts by cycles, for the model named `model`. */
void profile_write(const struct profile *p, const struct disasm *d, const char *model, int top, FILE *f);

#endif
