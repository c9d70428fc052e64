/* m0_runtime.h - what the Cortex-M0 target programs need from the board:
 * text out and exit through semihosting (bkpt 0xab; the runner starts
 * qemu with -semihosting), and TIMER0 as an instruction counter (under
 * qemu's -icount shift=4,sleep=off the nRF51's 16 MHz TIMER0 advances one
 * tick per executed instruction, deterministically; semihosting's
 * SYS_ELAPSED follows wall time and is not used). */
#ifndef M0_RUNTIME_H
#define M0_RUNTIME_H

#include <stdint.h>

void m0_write(const char *s);
void m0_exit(int code);
/* Start TIMER0 (32-bit, prescaler 0) from zero. */
void m0_timer_start(void);
/* Its count now. */
uint32_t m0_timer_read(void);
/* s with the decimal digits of v appended (no libc on the target). */
char *m0_append_u32(char *s, uint32_t v);
char *m0_append(char *s, const char *t);

#endif
