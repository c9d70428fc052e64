#!/bin/sh
# traced.sh MODEL[,KEY=VALUE...][+MODEL...] ELF [-o FILE] [--singlestep] [--profile FILE] -- QEMU_COMMAND...
# Runs QEMU_COMMAND with -d in_asm,exec,nochain -D FIFO appended (block
# mode: each translation block listed once, one Trace line a block
# entered), or with --singlestep the reference, -singlestep -d exec,nochain
# (one Trace line an instruction): qemu's log goes through a named pipe
# (never to disk) into trace_cycles (tools/target/cycles/trace_cycles.c),
# which prices each executed instruction with each MODEL and prints the
# firmware's "take K INSTRUCTIONS CYCLES..." lines here, a cycle column a
# model.  The firmware's own output (qemu's stdout and stderr) goes to FILE
# with -o, else to stderr.  --profile FILE: the counter's profile of the
# regions under the first MODEL, by function and by execution count, to
# FILE (trace_cycles --profile).  $TRACE_CYCLES names the counter (default
# build/rel/tools/trace_cycles).  Where it is built, qemu runs with
# $TRACE_PRELOAD (default build/rel/tools/trace_log_buffer.so,
# preload/log_buffer.c; empty: none) preloaded, which writes the log in
# large buffers instead of a write(2) a line: the same bytes, several
# times faster.  Exit 70 with one line if qemu fails; the
# counter's own status (64 usage, 65 an instruction without timing in a
# region, 66 unusable ELF or trace) if it fails.
set -u
usage() { echo "usage: traced.sh MODEL[,KEY=VALUE...][+MODEL...] ELF [-o FILE] [--singlestep] [--profile FILE] -- QEMU_COMMAND..." >&2; exit 64; }
[ $# -ge 4 ] || usage
model=$1 elf=$2
shift 2
out= mode=--block log=in_asm,exec,nochain step= profile=
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    case $1 in
    -o) [ $# -ge 2 ] || usage; out=$2; shift 2 ;;
    --singlestep) mode= log=exec,nochain step=-singlestep; shift ;;
    --profile) [ $# -ge 2 ] || usage; profile=$2; shift 2 ;;
    *) usage ;;
    esac
done
[ "${1:-}" = "--" ] && [ $# -ge 2 ] || usage
shift
counter=${TRACE_CYCLES:-build/rel/tools/trace_cycles}
preload=${TRACE_PRELOAD-build/rel/tools/trace_log_buffer.so}
if [ -n "$preload" ] && [ -f "$preload" ]; then
    case $preload in /*) ;; *) preload=$PWD/$preload ;; esac
else
    preload=
fi
[ -x "$counter" ] || { echo "traced.sh: no counter $counter (make build/rel/tools/trace_cycles)"; exit 70; } >&2
dir=$(mktemp -d "${TMPDIR:-/tmp}/traced.XXXXXX") || exit 70
trap 'rm -rf "$dir"' EXIT
trap 'exit 70' HUP INT TERM
mkfifo "$dir/trace" || exit 70
# shellcheck disable=SC2086
"$counter" $mode ${profile:+--profile "$profile"} "$model" "$elf" <"$dir/trace" >"$dir/takes" 2>"$dir/err" &
cpid=$!
# qemu, with the preload where there is one (for the log named $TRACED_LOG alone)
run_qemu() {
    if [ -n "$preload" ]; then
        # shellcheck disable=SC2086
        TRACED_LOG=$dir/trace LD_PRELOAD=${LD_PRELOAD:+$LD_PRELOAD:}$preload "$@" $step -d "$log" -D "$dir/trace"
    else
        # shellcheck disable=SC2086
        "$@" $step -d "$log" -D "$dir/trace"
    fi
}
if [ -n "$out" ]; then
    run_qemu "$@" >"$out" 2>&1
else
    run_qemu "$@" >&2
fi
qrc=$?
# If qemu never opened the pipe the counter still waits for a writer: open it
# (read-write, which does not block) and close it, so that it sees the end.
: 3<>"$dir/trace"
wait "$cpid"
crc=$?
if [ "$qrc" -ne 0 ]; then
    echo "traced.sh: qemu failed (exit $qrc): $*" >&2
    exit 70
fi
if [ "$crc" -ne 0 ]; then
    cat "$dir/err" >&2
    exit "$crc"
fi
cat "$dir/err" >&2
cat "$dir/takes"
