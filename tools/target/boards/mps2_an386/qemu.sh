# qemu.sh - sourced by targets.sh: how tgt_qemu ELF [QEMU OPTIONS...] runs ELF
# on qemu's mps2-an386: -semihosting for text and exit (on stderr), -icount
# shift=8,sleep=off so that an instruction is 256 ns of virtual time, the
# same on every run (counter.h turns TIMER0's ticks into instructions);
# killed after 10 minutes.  tgt_qemu_args: the options, for a traced run
# (targets.sh: tgt_trace).
tgt_qemu_tool=qemu-system-arm
tgt_qemu_args="-M mps2-an386 -nographic -semihosting -icount shift=8,sleep=off"
tgt_title="Cortex-M4F (qemu -M mps2-an386, -icount shift=8)"
