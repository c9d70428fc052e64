/* m0_runtime.h - what the Cortex-M0 target programs need from the board:
 * text out and exit through semihosting (bkpt 0xab; the runner starts
 * qemu with -semihosting), and TIMER0 as an instruction counter (under
 * qemu's -icount shift=6,sleep=off an instruction is 64 ns of virtual time,
 * 1.024 ticks of the nRF51's 16 MHz TIMER0, deterministically; run_m0.sh
 * checks that by a calibration loop; semihosting's SYS_ELAPSED follows wall
 * time and is not used).  m0_runtime.c is the
 * board's; host_runtime.c the host twin's (stdout, no counter); m0_text.c
 * both's. */
#ifndef M0_RUNTIME_H
#define M0_RUNTIME_H

#include <stdint.h>

void m0_write(const char *s);
void m0_exit(int code);
/* Start TIMER0 (32-bit, prescaler 0) from zero. */
void m0_timer_start(void);
/* Its count now. */
uint32_t m0_timer_read(void);
/* What two reads back to back cost: taken off every measurement. */
uint32_t m0_timer_overhead(void);
/* The ticks of a loop of 2000 instructions (1000 x subs + bne), the
 * counter's cost taken off: run_m0.sh converts ticks to instructions by it. */
uint32_t m0_calibrate(void);
/* s with the decimal digits of v appended (no libc on the target). */
char *m0_append_u32(char *s, uint32_t v);
char *m0_append(char *s, const char *t);
/* One record line on semihosting: field i is w[i], or the number n[i] where
 * w[i] is NULL; at most 120 characters in all. */
void m0_line(const char *const *w, const uint32_t *n, int count);
/* s with v as four lower-case hex digits appended. */
char *m0_append_hex16(char *s, uint16_t v);

#endif
