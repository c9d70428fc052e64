/* runtime.c - target.h on qemu's sifive_e (-M sifive_e: a FE310, RV32IMAC,
 * machine mode, no MMU).  Memory (qemu 7.2 hw/riscv/sifive_e.c:51-71): mask
 * ROM at 0x1000, XIP flash 0x20000000 + 512 MiB (a ROM region, :265-269),
 * 16 KiB DTIM RAM at 0x80000000 (:93-95), UART0 at 0x10013000.  Boot: the
 * hart resets at 0x1004 (:184), whose two words jump to 0x20400000
 * (:97-114), so board_reset must be there (sifive_e.ld); -kernel puts the
 * ELF's segments at their addresses as ROM blobs and the ELF's entry point
 * is not used (:116-118).  Text and exit by RISC-V semihosting; the
 * counter is minstret (counter.h).  Any trap prints its cause and exits 70. */
#include "target.h"

extern int main(void);
extern uint32_t _data, _edata, _data_load, _bss, _ebss;
void board_start(void);
void board_trap(void);

/* At 0x20400000: gp and sp, the trap vector, then C.  gp is set without
 * relaxation (relaxing it would make it gp-relative to itself). */
__asm__(".section .text.reset,\"ax\",@progbits\n"
        ".globl board_reset\n"
        "board_reset:\n"
        ".option push\n.option norelax\n"
        "  la gp, __global_pointer$\n"
        ".option pop\n"
        "  la sp, _stack_top\n"
        "  la t0, board_trap_entry\n"
        "  csrw mtvec, t0\n"
        "  j board_start\n"
        ".balign 4\n"          /* mtvec's direct mode wants 4-byte alignment */
        "board_trap_entry:\n"
        "  la sp, _stack_top\n"
        "  j board_trap\n"
        ".text\n");

void board_start(void)
{
    uint32_t *src = &_data_load, *dst = &_data;
    while (dst < &_edata) *dst++ = *src++;
    for (dst = &_bss; dst < &_ebss; dst++) *dst = 0;
    tgt_stack_paint();
    tgt_exit(main());
}

/* RISC-V semihosting: a0 = operation, a1 = argument, and the three
 * uncompressed instructions slli x0,x0,0x1f; ebreak; srai x0,x0,7 in one
 * page (target/riscv/insn_trans/trans_privileged.c.inc:28-66): a function
 * of its own, 16-byte aligned, no compressed forms, no relaxation. */
uint32_t board_semihost(uint32_t op, const void *arg);
__asm__(".section .text.board_semihost,\"ax\",@progbits\n"
        ".balign 16\n"
        ".globl board_semihost\n"
        "board_semihost:\n"
        ".option push\n.option norvc\n.option norelax\n"
        "  slli x0, x0, 0x1f\n"
        "  ebreak\n"
        "  srai x0, x0, 7\n"
        "  ret\n"
        ".option pop\n"
        ".text\n");

void tgt_write(const char *s) { board_semihost(0x04, s); } /* SYS_WRITE0 */

void tgt_exit(int code)
{
    /* SYS_EXIT_EXTENDED (0x20), {ADP_Stopped_ApplicationExit, code}: qemu
     * exits with code.  RV32's SYS_EXIT (0x18) cannot carry one
     * (target/riscv/common-semi-target.h:28-31, semihosting/arm-compat-semi.c:725-753). */
    static uint32_t block[2];
    block[0] = 0x20026u;
    block[1] = (uint32_t)code;
    board_semihost(0x20, block);
    for (;;) {}
}

void board_trap(void)
{
    uint32_t cause, epc;
    __asm__ volatile("csrr %0, mcause\n csrr %1, mepc" : "=r"(cause), "=r"(epc));
    char b[64], *p = tgt_append(b, "trap mcause ");
    p = tgt_append_u32(p, cause);
    p = tgt_append(p, " mepc 0x");
    p = tgt_append_hex16(p, (uint16_t)(epc >> 16));
    p = tgt_append_hex16(p, (uint16_t)epc);
    tgt_append(p, "\n");
    tgt_write(b);
    tgt_exit(70);
}
