/* trace.c - qemu 7.2's exec log (Debian's 7.2.22; accel/tcg/cpu-exec.c,
 * translate-all.c, translator.c):
 *     Trace 0: 0x7f71d0000380 [00800408/0000001c/00000110/ff000201] work
 * is logged as a translation block (TB) is entered (log_cpu_exec, from
 * cpu_tb_exec and from helper_lookup_tb_ptr), and `nochain` (CF_NO_GOTO_TB)
 * makes every block go through one of the two.  The brackets hold cs_base,
 * pc, flags and cflags: what qemu looks a block up by (tb_lookup).  Two
 * lines undo the Trace line before them:
 *     Stopped execution of TB chain before 0x... [0000001c] work
 *     cpu_io_recompile: rewound execution of TB to 0000001c
 * The first (cpu_tb_exec) comes when the block exited at its start
 * (TB_EXIT_REQUESTED: the icount budget, an exit request) and ran nothing.
 * The second comes when an I/O access under -icount, not at the end of its
 * block, restarts it: cpu_restore_state_from_tb keeps the instructions
 * before the access as executed (icount_decr gets back only the rest), and
 * the access runs again as the first instruction of a block of its own
 * (cflags_next_tb, CF_LAST_IO): so the rewound block ran exactly its
 * instructions before the next Trace line's pc.  (The message's own pc is
 * that instruction's on ARM, TARGET_TB_PCREL, and the block's start on
 * RISC-V: it is not read.)  An undone block's pc is still the architectural
 * next pc of the instruction before it.
 *
 * singlestep (-singlestep: cflags' count, CF_COUNT_MASK, is 1): a block is
 * one instruction, at the Trace line's pc; either undoing line cancels it.
 * block (-d in_asm too): as a block is translated, translator_loop lists it,
 *     ----------------
 *     IN: work
 *     0x0000001c:  2764       movs     r7, #0x64
 *     0x0000001e:  3001       adds     r0, #1
 * (RISC-V adds a "Priv:" line after IN:), up to a blank line, and the next Trace line is that block's first entry (tb_gen_code, then
 * cpu_loop_exec_tb), whose brackets name it from then on; a new listing for
 * the same brackets (a retranslation) replaces it.  A block ends at a
 * branch, so within it each instruction is followed by the next listed, and
 * the last by the next Trace line's pc.  Other lines are ignored. */
#include "trace.h"

#include <fcntl.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* Linux's fcntl to resize a pipe (fcntl(2)); glibc names it only under _GNU_SOURCE */
#if defined(__linux__) && !defined(F_SETPIPE_SZ)
#define F_SETPIPE_SZ 1031
#endif

enum { CHUNK = 1 << 20, SHORT_READ = 64 << 10 };

int trace_open(struct trace *t, FILE *in, enum trace_mode mode, struct disasm *d)
{
    memset(t, 0, sizeof *t);
    t->in = in;
    t->mode = mode;
    t->d = d;
    t->entered = -1;
    t->fd = fileno(in);
    t->cap = 2 * CHUNK;
    t->buf = malloc(t->cap);
    /* qemu flushes its log after every line, so a reader that waits in read()
     * is woken once an instruction.  From a pipe, read in batches instead: a
     * larger pipe, and a millisecond's pause after a short read lets it fill. */
    struct stat st;
    if (fstat(t->fd, &st) == 0 && S_ISFIFO(st.st_mode)) {
        t->fifo = 1;
#ifdef F_SETPIPE_SZ
        fcntl(t->fd, F_SETPIPE_SZ, CHUNK);
#endif
    }
    return t->buf ? 0 : -1;
}

void trace_close(struct trace *t)
{
    free(t->buf);
    free(t->tb);
    free(t->hash);
    free(t->pool);
    free(t->listing);
    memset(t, 0, sizeof *t);
}

/* The next line as [*s, *e) without its newline; 0 at the end of input.  A
 * line longer than a chunk is cut (only its start is ever read). */
static int next_line(struct trace *t, const char **s, const char **e)
{
    for (;;) {
        char *nl = memchr(t->buf + t->pos, '\n', t->len - t->pos);
        if (nl) {
            *s = t->buf + t->pos;
            *e = nl;
            t->pos = (size_t)(nl - t->buf) + 1;
            return 1;
        }
        if (t->eof) {
            if (t->pos == t->len) return 0;
            *s = t->buf + t->pos;
            *e = t->buf + t->len;
            t->pos = t->len;
            return 1;
        }
        if (t->pos) {
            memmove(t->buf, t->buf + t->pos, t->len - t->pos);
            t->len -= t->pos;
            t->pos = 0;
        }
        if (t->len > t->cap - CHUNK) { /* an overlong line: keep its start, drop the rest */
            t->buf[CHUNK - 1] = '\n';
            t->len = CHUNK;
            t->skip = 1;
            continue;
        }
        ssize_t got = read(t->fd, t->buf + t->len, t->cap - t->len);
        if (got <= 0) {
            t->eof = 1;
            continue;
        }
        if (t->skip) { /* the rest of an overlong line */
            char *from = t->buf + t->len, *nl = memchr(from, '\n', (size_t)got);
            if (!nl) continue;
            got = from + got - (nl + 1);
            memmove(from, nl + 1, (size_t)got);
            t->skip = 0;
        }
        t->len += (size_t)got;
        if (t->fifo && got < SHORT_READ) {
            struct timespec ms = {0, 1000000};
            nanosleep(&ms, NULL);
        }
    }
}

static int hexval(int c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* A hex number at *p, up to 16 digits; 0 if there is none. */
static int hex(const char **p, const char *e, uint64_t *v)
{
    uint64_t x = 0;
    int n = 0, h;
    for (; *p < e && n < 16 && (h = hexval(**p)) >= 0; (*p)++, n++) x = x << 4 | (unsigned)h;
    *v = x;
    return n > 0;
}

/* A Trace line's brackets: [cs_base/pc/flags/cflags] */
static int trace_key(const char *s, const char *e, struct trace_tb *k)
{
    const char *p = memchr(s, '[', (size_t)(e - s));
    uint64_t v[4];
    if (!p) return 0;
    p++;
    for (int i = 0; i < 4; i++) {
        if (!hex(&p, e, &v[i]) || p >= e || *p != (i < 3 ? '/' : ']')) return 0;
        p++;
    }
    k->cs_base = v[0];
    k->pc = v[1];
    k->flags = (uint32_t)v[2];
    k->cflags = (uint32_t)v[3];
    return 1;
}

static int starts(const char *s, const char *e, const char *prefix)
{
    size_t n = strlen(prefix);
    return (size_t)(e - s) >= n && memcmp(s, prefix, n) == 0;
}

enum { CF_COUNT_MASK = 0x1ff }; /* qemu's include/exec/exec-all.h */

static int singlestep_next(struct trace *t, uint32_t *pc, uint64_t *next, const struct insn **in)
{
    const char *s, *e;
    while (next_line(t, &s, &e)) {
        if (starts(s, e, "Trace ")) {
            struct trace_tb k;
            if (!trace_key(s, e, &k)) continue;
            if ((k.cflags & CF_COUNT_MASK) != 1) {
                snprintf(t->err, sizeof t->err, "a Trace line of a block of more than one instruction: "
                                                "the log needs -singlestep (or block mode: -d in_asm,exec,nochain)");
                return -1;
            }
            t->lines++;
            int had = t->pending;
            uint32_t prev = t->pending_pc;
            t->pending = 1;
            t->pending_pc = (uint32_t)k.pc;
            if (had) {
                *pc = prev;
                *next = k.pc;
                *in = disasm_at(t->d, prev);
                return 1;
            }
        } else if (starts(s, e, "Stopped execution of TB chain")) {
            if (t->pending) t->undone++;
            t->pending = 0;
        } else if (starts(s, e, "cpu_io_recompile: rewound")) {
            if (t->pending) t->rewound++;
            t->pending = 0;
        }
    }
    if (t->pending) {
        t->pending = 0;
        *pc = t->pending_pc;
        *next = TRACE_NO_PC;
        *in = disasm_at(t->d, *pc);
        return 1;
    }
    return 0;
}

static uint64_t key_hash(const struct trace_tb *k)
{
    uint64_t h = k->pc * 0x9e3779b97f4a7c15u;
    h ^= (k->flags | (uint64_t)k->cflags << 32) * 0xc2b2ae3d27d4eb4fu;
    h ^= k->cs_base * 0x165667b19e3779f9u;
    return h ^ h >> 29;
}

static int same_key(const struct trace_tb *a, const struct trace_tb *b)
{
    return a->pc == b->pc && a->flags == b->flags && a->cflags == b->cflags && a->cs_base == b->cs_base;
}

/* The slot of key k in the hash: where it is, or the empty slot it would go in. */
static size_t slot(const struct trace *t, const struct trace_tb *k)
{
    size_t m = t->hashcap - 1, i = (size_t)key_hash(k) & m;
    while (t->hash[i] && !same_key(&t->tb[t->hash[i] - 1], k)) i = (i + 1) & m;
    return i;
}

/* Room for need elements in the array p of capacity cap, doubling; aborts out of memory. */
#define GROW(p, cap, need)                                                     \
    do {                                                                       \
        if ((need) > (cap)) {                                                  \
            size_t c_ = (cap) ? (cap) : 64;                                    \
            while (c_ < (need)) c_ *= 2;                                       \
            void *q_ = realloc((p), c_ * sizeof *(p));                         \
            if (!q_) abort();                                                  \
            (p) = q_;                                                          \
            (cap) = c_;                                                        \
        }                                                                      \
    } while (0)

/* The listing just read becomes the block named k (replacing an older one). */
static long bind_listing(struct trace *t, const struct trace_tb *k)
{
    if (t->ntb + 1 > t->hashcap / 2) { /* rehash at half full */
        size_t cap = t->hashcap ? t->hashcap * 2 : 4096;
        uint32_t *h = calloc(cap, sizeof *h);
        if (!h) abort();
        free(t->hash);
        t->hash = h;
        t->hashcap = cap;
        for (size_t i = 0; i < t->ntb; i++) t->hash[slot(t, &t->tb[i])] = (uint32_t)i + 1;
    }
    GROW(t->pool, t->cappool, t->npool + t->nlisting);
    struct trace_tb b = *k;
    b.first = (uint32_t)t->npool;
    b.n = (uint32_t)t->nlisting;
    for (size_t i = 0; i < t->nlisting; i++) {
        t->pool[t->npool + i].addr = t->listing[i];
        t->pool[t->npool + i].in = disasm_at(t->d, t->listing[i]);
    }
    t->npool += t->nlisting;
    size_t at = slot(t, k);
    t->translations++;
    if (t->hash[at]) { /* a retranslation: the new listing replaces the old */
        t->retranslations++;
        t->tb[t->hash[at] - 1] = b;
        return (long)t->hash[at] - 1;
    }
    GROW(t->tb, t->captb, t->ntb + 1);
    t->tb[t->ntb] = b;
    t->hash[at] = (uint32_t)++t->ntb;
    return (long)t->ntb - 1;
}

/* Hands out the block entered last: all of it (the last followed by pc
 * next), or, if rewound, its instructions before next. */
static int leave_block(struct trace *t, uint64_t next)
{
    if (t->entered < 0) return 0;
    const struct trace_tb *b = &t->tb[t->entered];
    uint32_t end = b->n;
    if (t->entered_state == 2) {
        for (end = 0; end < b->n && t->pool[b->first + end].addr != next; end++) {}
        if (end == b->n) {
            snprintf(t->err, sizeof t->err,
                     "cpu_io_recompile rewound the block at 0x%08" PRIx64 ", and the next is not within it (0x%08" PRIx64 ")",
                     b->pc, next);
            return -1;
        }
    }
    t->entered = -1;
    t->out_i = b->first;
    t->out_end = (size_t)b->first + end;
    t->out_next = next;
    return 0;
}

static int block_next(struct trace *t, uint32_t *pc, uint64_t *next, const struct insn **in)
{
    for (;;) {
        if (t->out_i < t->out_end) {
            size_t i = t->out_i++;
            *pc = t->pool[i].addr;
            *in = t->pool[i].in;
            *next = t->out_i < t->out_end ? t->pool[i + 1].addr : t->out_next;
            return 1;
        }
        const char *s, *e;
        if (!next_line(t, &s, &e)) {
            if (!t->translations && t->lines) {
                snprintf(t->err, sizeof t->err, "Trace lines but no IN: listings: block mode needs -d in_asm,exec,nochain");
                return -1;
            }
            if (t->entered >= 0 && t->entered_state == 1) {
                if (leave_block(t, TRACE_NO_PC)) return -1;
                continue;
            }
            return 0;
        }
        if (t->in_listing) { /* up to the blank line that ends it; RISC-V adds a "Priv:" line */
            uint64_t a;
            const char *p = s + 2;
            if (starts(s, e, "0x") && hex(&p, e, &a) && p < e && *p == ':') {
                GROW(t->listing, t->caplisting, t->nlisting + 1);
                t->listing[t->nlisting++] = (uint32_t)a;
                continue;
            }
            if (s < e && !starts(s, e, "Trace ")) continue;
            t->in_listing = 0;
        }
        if (starts(s, e, "Trace ")) {
            struct trace_tb k;
            if (!trace_key(s, e, &k)) continue;
            t->lines++;
            /* the block before is done (and handed out first: a listing may replace it) */
            if (t->entered >= 0 && leave_block(t, k.pc)) return -1;
            long b;
            if (t->have_listing) {
                if (t->nlisting == 0 || t->listing[0] != k.pc) {
                    snprintf(t->err, sizeof t->err, "the block entered at 0x%08" PRIx64 " is not the one just listed", k.pc);
                    return -1;
                }
                b = bind_listing(t, &k);
                t->have_listing = 0;
            } else {
                size_t at = t->hashcap ? slot(t, &k) : 0;
                if (!t->hashcap || !t->hash[at]) {
                    snprintf(t->err, sizeof t->err,
                             "the block at 0x%08" PRIx64 " was entered but never listed: the log needs -d in_asm,exec,nochain", k.pc);
                    return -1;
                }
                b = (long)t->hash[at] - 1;
            }
            t->entered = b;
            t->entered_state = 1;
        } else if (starts(s, e, "IN:")) {
            t->in_listing = t->have_listing = 1;
            t->nlisting = 0;
        } else if (starts(s, e, "Stopped execution of TB chain")) {
            if (t->entered >= 0) t->undone++;
            t->entered = -1;
        } else if (starts(s, e, "cpu_io_recompile: rewound")) {
            if (t->entered >= 0) {
                t->rewound++;
                t->entered_state = 2;
            }
        }
    }
}

int trace_next(struct trace *t, uint32_t *pc, uint64_t *next, const struct insn **in)
{
    return t->mode == TRACE_BLOCK ? block_next(t, pc, next, in) : singlestep_next(t, pc, next, in);
}
