/* trace.h - the instructions qemu executed, in order, from its exec log, in
 * one of two modes (trace.c):
 *   singlestep: `-singlestep -d exec,nochain`, one Trace line an instruction
 *               started, minus the ones qemu says it undid (the reference);
 *   block:      `-d in_asm,exec,nochain`, each translation block's
 *               instructions from its IN: listing, replayed at every Trace
 *               line of that block. */
#ifndef CYCLES_TRACE_H
#define CYCLES_TRACE_H

#include <stdint.h>
#include <stdio.h>

#include "disasm.h"

#define TRACE_NO_PC UINT64_MAX

enum trace_mode { TRACE_SINGLESTEP, TRACE_BLOCK };

/* A translation block: its identity on a Trace line, and its instructions. */
struct trace_tb {
    uint64_t cs_base, pc;
    uint32_t flags, cflags;
    uint32_t first, n; /* into the trace's pools */
};

struct trace {
    FILE *in;
    int fd, fifo, skip; /* skip: dropping the rest of an overlong line */
    char *buf;
    size_t len, pos, cap;
    int eof;
    enum trace_mode mode;
    struct disasm *d;
    /* singlestep: a Trace line read, not yet confirmed by the next one */
    int pending;
    uint32_t pending_pc;
    /* block: the translations, a hash of their identities, the listing being
     * read, the block last entered (its state), and the instructions to hand out */
    struct trace_tb *tb;
    size_t ntb, captb;
    uint32_t *hash; /* index + 1 into tb; 0 empty */
    size_t hashcap;
    struct trace_op {
        uint32_t addr;
        const struct insn *in; /* looked up in d */
    } *pool;                   /* each block's instructions, one after another */
    size_t npool, cappool;
    uint32_t *listing;               /* the IN: block being read */
    size_t nlisting, caplisting;
    int in_listing, have_listing;
    long entered;                    /* index into tb, -1 none */
    int entered_state;               /* 1 ran (so far), 2 rewound by cpu_io_recompile */
    size_t out_i, out_end;           /* handing out pool[out_i, out_end) */
    uint64_t out_next;               /* the pc after the last one handed out */
    char err[160];
    /* counts, for --stats */
    uint64_t lines, undone, rewound, translations, retranslations;
};

/* d: the ELF's disassembly, which block mode looks the listed addresses up in */
int trace_open(struct trace *t, FILE *in, enum trace_mode mode, struct disasm *d);
void trace_close(struct trace *t);

/* The next executed instruction: *pc, *in its disassembly (NULL where the ELF
 * has none), and *next the pc of the instruction that followed it
 * (TRACE_NO_PC at the end of the log).  1 while there is one, 0 at the end,
 * -1 if the log cannot be used (the reason in t->err). */
int trace_next(struct trace *t, uint32_t *pc, uint64_t *next, const struct insn **in);

#endif
