#!/bin/sh
# profile.sh TARGET SCENE FORMAT METHOD [--cycles] - where one frame of the
# integer pipeline (FORMAT f32 on the m4f: the float pipeline's) spends its
# instructions on an emulated target (m0, rv32 or m4f; SCENE as
# run_render.sh takes it): builds common/render.c for that kernel alone
# (targets.sh: tgt_one_frame; FORMAT auto: the plan's frame), runs it twice
# under the board's qemu (-d in_asm for each translated block's length,
# -d exec,nochain for every block executed), and prints the functions by
# instructions, the top 20.  Inlined code counts to its caller; libgcc's
# helpers (64-bit multiplies and divides, software double) show by name.
# With --cycles, one traced run instead (targets.sh: tgt_trace), priced by
# the target's first cycle model: the functions by cycles, then the
# instructions grouped by how many times each ran (a loop body's count is
# the frame's spans, or its pixels: render.c's count line has both), the
# top 20 of each, its trace read through a pipe.  Needs `make firmware`
# first (--cycles: and build/rel/tools/trace_cycles); without --cycles,
# about 1 GB of /tmp for the logs.
set -eu
. tools/target/targets.sh
tgt_select "${1:-}" profile
usage="usage: profile.sh TARGET SCENE FORMAT METHOD [--cycles]"
[ $# -ge 4 ] && [ $# -le 5 ] || { echo "profile: $usage" >&2; exit 64; }
scene=$2 format=$3 method=$4
case ${5:-} in
'' | --cycles) ;;
*) echo "profile: $5: $usage" >&2; exit 64 ;;
esac
tgt_need_build profile
tgt_need_run profile
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tgt_one_frame profile "$scene" "$format" "$method" "$tmp/p.elf"
if [ "${5:-}" = --cycles ]; then
    TGT_PROFILE=$tmp/profile.txt tgt_trace profile "$tmp/p.elf" "$tmp/out.txt"
    grep '^count' "$tmp/out.txt"
    cat "$tmp/profile.txt"
    exit 0
fi
tgt_qemu "$tmp/p.elf" -d in_asm -D "$tmp/in_asm.log" >/dev/null 2>&1
tgt_qemu "$tmp/p.elf" -d exec,nochain -D "$tmp/exec.log" >"$tmp/out.txt" 2>&1
grep '^count' "$tmp/out.txt"
awk -v inasm="$tmp/in_asm.log" '
BEGIN { while ((getline l < inasm) > 0) {
            if (l ~ /^IN:/) { if (pc != "") size[pc] = n; pc = ""; n = 0 }
            else if (l ~ /^0x/) { if (pc == "") pc = substr(l, 3, 8); n++ } }
        if (pc != "") size[pc] = n }
/^Trace/ { split($4, f, "/"); s = size[f[2]]; by[$5] += s; total += s }
END { for (k in by) printf "%10d %5.1f%% %s\n", by[k], 100 * by[k] / total, k | "sort -rn | head -20"; close("sort -rn | head -20")
      printf "%10d total instructions\n", total }' "$tmp/exec.log"
