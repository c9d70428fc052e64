/* m0_runtime.c - m0_runtime.h on the nRF51 (qemu -M microbit): the vector
 * table and reset (copy .data, clear .bss, main, exit), semihosting and
 * TIMER0 (nRF51 Reference Manual, TIMER chapter: base 0x40008000). */
#include <stddef.h>
#include "m0_runtime.h"

extern int main(void);
extern uint32_t _data, _edata, _data_load, _bss, _ebss, _stack_top;
void m0_reset(void);

/* The initial stack pointer and the reset handler: all the table a run needs. */
__attribute__((section(".vectors"), used)) static const uintptr_t vectors[2] = {(uintptr_t)&_stack_top, (uintptr_t)m0_reset};

/* What a freestanding compiler may call (C11 4p6). */
void *memcpy(void *restrict d, const void *restrict s, size_t n)
{
    unsigned char *o = d;
    const unsigned char *i = s;
    while (n--) *o++ = *i++;
    return d;
}

void *memset(void *d, int c, size_t n)
{
    unsigned char *o = d;
    while (n--) *o++ = (unsigned char)c;
    return d;
}

void m0_reset(void)
{
    uint32_t *src = &_data_load, *dst = &_data;
    while (dst < &_edata) *dst++ = *src++;
    for (dst = &_bss; dst < &_ebss; dst++) *dst = 0;
    m0_exit(main());
}

/* ARM semihosting: operation in r0, argument in r1, bkpt 0xab (Thumb). */
static uint32_t semihost(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void m0_write(const char *s) { semihost(0x04, s); } /* SYS_WRITE0 */

void m0_exit(int code)
{
    /* SYS_EXIT with ADP_Stopped_ApplicationExit (0x20026); a failure as ADP_Stopped_RunTimeErrorUnknown */
    semihost(0x18, (const void *)(uintptr_t)(code == 0 ? 0x20026u : 0x20023u));
    for (;;) {}
}

#define TIMER0(off) (*(volatile uint32_t *)(0x40008000u + (off)))

void m0_timer_start(void)
{
    TIMER0(0x004) = 1;         /* TASKS_STOP */
    TIMER0(0x504) = 0;         /* MODE: timer */
    TIMER0(0x508) = 3;         /* BITMODE: 32 bits */
    TIMER0(0x510) = 0;         /* PRESCALER: 16 MHz */
    TIMER0(0x00C) = 1;         /* TASKS_CLEAR */
    TIMER0(0x000) = 1;         /* TASKS_START */
}

uint32_t m0_timer_read(void)
{
    TIMER0(0x040) = 1;         /* TASKS_CAPTURE[0] */
    return TIMER0(0x540);      /* CC[0] */
}

uint32_t m0_timer_overhead(void)
{
    uint32_t a = m0_timer_read(), b = m0_timer_read();
    return b - a;
}

uint32_t m0_calibrate(void)
{
    uint32_t o = m0_timer_overhead(), t0 = m0_timer_read();
    /* 1000 iterations of subs + bne, after two setup instructions */
    __asm__ volatile(".syntax unified\n movs r2, #125\n lsls r2, r2, #3\n 1: subs r2, #1\n bne 1b\n .syntax divided" ::: "r2", "cc");
    uint32_t t1 = m0_timer_read();
    return t1 - t0 - o - 2;
}
