# m0_qemu.sh - sourced by the target's runners: m0_qemu ELF [QEMU OPTIONS...]
# runs ELF on qemu's micro:bit as they all do (-semihosting for the output,
# -icount shift=6,sleep=off so that TIMER0 counts instructions: run_m0.sh
# explains the conversion), on stdout and stderr, killed after 10 minutes.
m0_qemu() {
    elf=$1
    shift
    timeout 600 qemu-system-arm -M microbit -nographic -semihosting -icount shift=6,sleep=off -kernel "$elf" "$@"
}
