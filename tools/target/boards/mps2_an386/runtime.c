/* runtime.c - target.h on qemu's mps2-an386 (-M mps2-an386: an MPS2 board
 * with the AN386 image, Cortex-M4 with FPv4-SP: single-precision VFP, no
 * double; qemu 7.2 hw/arm/mps2.c:480-491, target/arm/cpu_tcg.c:695-697).
 * Memory (mps2.c:193-213): ZBT SSRAM1 at 0 (4 MiB, RAM: code goes there),
 * SSRAM2&3 at 0x20000000 (4 MiB), PSRAM at 0x21000000; CMSDK timers and
 * UARTs from 0x40000000 (:269-303, 354-368).  Boot: armv7m_load_kernel()
 * puts the ELF at its addresses (:452-453) and reset takes SP and PC from
 * the vector table at 0.  The reset enables the FPU first (CPACR, ARMv7-M
 * ARM B3.2.20).  Text and exit: ../arm_semihosting.c; the counter: CMSDK
 * TIMER0 (counter.h).  A fault prints "fault" and exits 70. */
#include "target.h"

extern int main(void);
extern uint32_t _data, _edata, _data_load, _bss, _ebss, _stack_top;
void board_reset(void);
void board_start(void);
void board_fault(void);

/* 0: initial SP, 1: reset, 2-6 and 11-14: NMI and the faults (HardFault
 * included, where a disabled FPU's UsageFault escalates). */
#define F (uintptr_t)board_fault
__attribute__((section(".vectors"), used)) static const uintptr_t vectors[16] = {
    (uintptr_t)&_stack_top, (uintptr_t)board_reset, F, F, F, F, F, 0, 0, 0, 0, F, F, 0, F, F};
#undef F

/* No FP instruction may run before CPACR grants CP10 and CP11 full access:
 * naked, so that the compiler puts nothing (a vpush) ahead of the enable. */
__attribute__((naked)) void board_reset(void)
{
    __asm__ volatile(".syntax unified\n"
                     " ldr r0, =0xE000ED88\n"   /* CPACR */
                     " ldr r1, [r0]\n"
                     " orr r1, r1, #(0xF << 20)\n"
                     " str r1, [r0]\n"
                     " dsb\n"
                     " isb\n"
                     " b board_start\n"
                     " .ltorg\n"
                     ".syntax divided");
}

void board_start(void)
{
    uint32_t *src = &_data_load, *dst = &_data;
    while (dst < &_edata) *dst++ = *src++;
    for (dst = &_bss; dst < &_ebss; dst++) *dst = 0;
    tgt_stack_paint();
    tgt_exit(main());
}

void board_fault(void)
{
    tgt_write("fault\n");
    tgt_exit(70);
}
