#!/bin/sh
# compare_modes.sh TARGET ELF... - block mode against the singlestep
# reference (traced.sh): each ELF runs traced both ways under TARGET's qemu
# command (boards/BOARD/qemu.sh, with its -icount) and priced by TARGET's
# models (targets.sh: tgt_models); every take, instructions and each model's
# cycles, must be the same.  Prints a line an ELF, with the CPU seconds
# (user + system, qemu and the counter) each way; exit 1 if any take
# differs.  Set TRACE_PRELOAD= to trace without the log buffer.
set -u
. tools/target/targets.sh
tgt_select "${1:-}" compare_modes
shift
[ $# -ge 1 ] || { echo "usage: compare_modes.sh TARGET ELF..." >&2; exit 64; }
tgt_need_run compare_modes
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the children's CPU seconds so far: the second line of `times`, which must run in this shell
cpu() { awk 'NR == 2 { s = 0; for (i = 1; i <= 2; i++) { split($i, t, "m"); s += t[1] * 60 + t[2] } print s }' "$tmp/times"; }
bad=0
for elf; do
    for mode in block singlestep; do
        flag=
        [ "$mode" = singlestep ] && flag=--singlestep
        times >"$tmp/times"
        c0=$(cpu)
        # shellcheck disable=SC2086
        if ! sh tools/target/cycles/traced.sh "$tgt_models" "$elf" -o "$tmp/$mode.out" $flag -- \
            timeout "${TGT_TRACE_TIMEOUT:-7200}" $tgt_qemu_tool $tgt_qemu_args -kernel "$elf" >"$tmp/$mode.takes" 2>"$tmp/$mode.err"; then
            echo "compare_modes: $elf: $mode: $(tail -n 1 "$tmp/$mode.err")"
            bad=1
            continue 2
        fi
        times >"$tmp/times"
        c1=$(cpu)
        eval "cpu_$mode=\$(echo \"\$c0 \$c1\" | awk '{ printf \"%.1f\", \$2 - \$1 }')"
    done
    n=$(grep -c '^take' "$tmp/block.takes")
    # shellcheck disable=SC2154
    if cmp -s "$tmp/block.takes" "$tmp/singlestep.takes" && [ "$n" -gt 1 ]; then
        echo "$elf: $n takes, instructions and cycles ($tgt_models) equal; CPU s: block $cpu_block, singlestep $cpu_singlestep"
    else
        echo "$elf: block mode and singlestep differ:"
        diff "$tmp/block.takes" "$tmp/singlestep.takes" | head -n 5
        bad=1
    fi
done
exit "$bad"
