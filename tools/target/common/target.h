/* target.h - what every firmware program (costs.c, render.c, float_costs.c)
 * needs from its board: text out, exit, and a meter for measured regions.
 * Each board's runtime (boards/<board>/) and the host twin
 * (host_runtime.c, no counter) implement it; text.c holds the text helpers.
 *
 * The meter counts instructions, exactly, on every board: each board's
 * counter.h turns its counter into instructions (the board's header says
 * why that is exact under the qemu command of its qemu.sh).  A region is
 * tgt_meter_start() ... tgt_meter_stop(); stops add to a running total,
 * and tgt_meter_take() returns the total and zeroes it.  A cycle counter
 * outside the firmware (qemu's -singlestep -d exec,nochain trace) finds the
 * entries of these three functions by name and accumulates the same
 * regions, one value a take, in order: so each is a function of its own
 * (noinline), and every measured number a program prints is the value of
 * exactly one take, printed in take order.  tgt_meter_init()'s own take
 * (the overhead, below) comes first and is not printed. */
#ifndef TGT_TARGET_H
#define TGT_TARGET_H

#include <stdint.h>

void tgt_write(const char *s);
void tgt_exit(int code);

/* Starts the board's counter, then measures one empty region (start, stop,
 * take): that take, the overhead, is what every stop takes off. */
__attribute__((noinline)) void tgt_meter_init(void);
__attribute__((noinline)) void tgt_meter_start(void);
/* Adds the instructions since tgt_meter_start(), less the overhead. */
__attribute__((noinline)) void tgt_meter_stop(void);
/* The instructions of the regions stopped since the last take; zeroes them. */
__attribute__((noinline)) uint32_t tgt_meter_take(void);
/* One take of a loop of exactly 2000 instructions: 2000 where the meter is
 * right (the runners check it; shellrender bake --costs reads the record). */
uint32_t tgt_calibrate(void);

/* The board's runtime, at reset before main: paints the free RAM below the
 * stack (stack.c). */
void tgt_stack_paint(void);
/* How deep the stack went since, in bytes below the top of RAM, and the
 * room it had (stack.c); both 0 on the host twin. */
void tgt_stack(uint32_t *peak, uint32_t *room);

/* s with t appended; returns the new end (no libc on the target). */
char *tgt_append(char *s, const char *t);
/* s with the decimal digits of v appended. */
char *tgt_append_u32(char *s, uint32_t v);
/* s with v as four lower-case hex digits appended. */
char *tgt_append_hex16(char *s, uint16_t v);
/* One record line: field i is w[i], or the number n[i] where w[i] is NULL;
 * at most 120 characters in all. */
void tgt_line(const char *const *w, const uint32_t *n, int count);

#endif
