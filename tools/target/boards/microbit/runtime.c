/* runtime.c - target.h on qemu's micro:bit (-M microbit: an nRF51822,
 * Cortex-M0, no FPU, no divide).  Memory (qemu 7.2 include/hw/arm/nrf51.h:18-30,
 * hw/arm/nrf51_soc.c:27-30, 95-101): 256 KB flash at 0, 16 KB SRAM at
 * 0x20000000, peripherals from 0x40000000 (TIMER0 at 0x40008000).  Boot:
 * armv7m_load_kernel() puts the ELF at its addresses in flash
 * (hw/arm/microbit.c:59-60) and reset takes SP and PC from the vector table
 * at 0.  Text and exit: ../arm_semihosting.c; the counter: TIMER0
 * (counter.h, which argues its exactness). */
#include "target.h"

extern int main(void);
extern uint32_t _data, _edata, _data_load, _bss, _ebss, _stack_top;
void board_reset(void);

/* The initial stack pointer and the reset handler: all the table a run needs. */
__attribute__((section(".vectors"), used)) static const uintptr_t vectors[2] = {(uintptr_t)&_stack_top,
                                                                                (uintptr_t)board_reset};

void board_reset(void)
{
    uint32_t *src = &_data_load, *dst = &_data;
    while (dst < &_edata) *dst++ = *src++;
    for (dst = &_bss; dst < &_ebss; dst++) *dst = 0;
    tgt_stack_paint();
    tgt_exit(main());
}
