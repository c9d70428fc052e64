# qemu.sh - sourced by targets.sh: how tgt_qemu ELF [QEMU OPTIONS...] runs ELF
# on qemu's sifive_e: -semihosting for text and exit (on stderr), -icount
# shift=0,sleep=off so that minstret counts instructions (counter.h), the
# same on every run; killed after 10 minutes.
tgt_qemu_tool=qemu-system-riscv32
tgt_qemu_args="-M sifive_e -nographic -semihosting -icount shift=0,sleep=off"
tgt_title="RV32IMAC (qemu -M sifive_e, -icount shift=0)"
