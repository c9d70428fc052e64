/* stack.c - how deep a firmware's stack went (target.h: tgt_stack_paint,
 * tgt_stack).  At reset the board's runtime paints the RAM below the stack
 * pointer, down to the end of .bss, with a pattern; the peak is how far
 * below the top of RAM the lowest word that no longer holds it lies.  Each
 * board's linker script puts the stack at the top of RAM (_stack_top),
 * growing down toward .bss (_ebss). */
#include "target.h"

#define PAINT 0x5ca1ab1eu
/* At most this much of RAM below its top is painted and read (the M4F's
 * board has 4 MiB): a deeper stack reads as the whole window. */
#define WINDOW (16u << 10)

extern uint32_t _ebss, _stack_top;

/* The bottom of the painted window: the end of .bss, or WINDOW below the top. */
static uintptr_t bottom(void)
{
    uintptr_t top = (uintptr_t)&_stack_top, low = (uintptr_t)&_ebss;
    return top - low > WINDOW ? top - WINDOW : low;
}

void tgt_stack_paint(void)
{
    uint32_t here = 0;
    uintptr_t end = ((uintptr_t)&here - 64) & ~(uintptr_t)3; /* 64 bytes below this call's own frame */
    for (volatile uint32_t *p = (volatile uint32_t *)bottom(); (uintptr_t)p < end; p++)
        *p = PAINT;
}

void tgt_stack(uint32_t *peak, uint32_t *room)
{
    uintptr_t top = (uintptr_t)&_stack_top, low = bottom();
    const volatile uint32_t *p = (const volatile uint32_t *)low;
    while ((uintptr_t)p < top && *p == PAINT)
        p++;
    *peak = (uint32_t)(top - (uintptr_t)p);
    *room = (uint32_t)(top - low);
}
