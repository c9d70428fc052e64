/* stack_paint.h - how deep a firmware's stack went, for the boards'
 * runtimes (boards/<board>/runtime.c: tgt_stack): at reset the RAM below
 * the stack pointer, down to the end of .bss, is painted with a pattern;
 * the peak is how far below the top of RAM the lowest word that no longer
 * holds it lies.  Each board's linker script puts the stack at the top of
 * RAM (_stack_top), growing down toward .bss (_ebss). */
#ifndef TGT_STACK_PAINT_H
#define TGT_STACK_PAINT_H

#include <stdint.h>

#define TGT_STACK_PAINT 0x5ca1ab1eu
/* At most this much of RAM below its top is painted and read (the M4F's
 * board has 4 MiB): a deeper stack reads as the whole window. */
#define TGT_STACK_WINDOW (16u << 10)

extern uint32_t _ebss, _stack_top;

/* The bottom of the painted window: the end of .bss, or WINDOW below the top. */
static inline uintptr_t tgt_stack_bottom_(void)
{
    uintptr_t top = (uintptr_t)&_stack_top, low = (uintptr_t)&_ebss;
    return top - low > TGT_STACK_WINDOW ? top - TGT_STACK_WINDOW : low;
}

/* From reset, before main: the window up to 64 bytes below this call's own frame. */
static inline void tgt_stack_paint_(void)
{
    uint32_t here = 0;
    uintptr_t end = ((uintptr_t)&here - 64) & ~(uintptr_t)3;
    for (volatile uint32_t *p = (volatile uint32_t *)tgt_stack_bottom_(); (uintptr_t)p < end; p++)
        *p = TGT_STACK_PAINT;
}

/* The stack's peak, in bytes below the top of RAM, and the window's size. */
static inline void tgt_stack_peak_(uint32_t *peak, uint32_t *room)
{
    uintptr_t top = (uintptr_t)&_stack_top, low = tgt_stack_bottom_();
    const volatile uint32_t *p = (const volatile uint32_t *)low;
    while ((uintptr_t)p < top && *p == TGT_STACK_PAINT)
        p++;
    *peak = (uint32_t)(top - (uintptr_t)p);
    *room = (uint32_t)(top - low);
}

#endif
