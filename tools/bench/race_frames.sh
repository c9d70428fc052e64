#!/bin/sh
# race_frames.sh [BASE [ROUNDS]] - whole frames of this tree's rasterizer
# against BASE's (a commit; default 28b41cb, the rasterizer before the vector
# pixel pipeline), in alternating rounds (default 5) at 640x480 and
# 1024x1024, so that the machine's drift falls on both alike.  Both time the
# same frame: sphere-16k, classical, one thread, float colour and normals,
# the clear outside the timing, the median of 11: by `bench --frames
# --buffers float`, or where BASE has no `bench --frames`, as its own
# `compare --json` timed it (before commit 8b57d1b, compare timed that
# frame).  Prints each round's medians and, per size, the median ratio
# new/old.
# Both run on the same core (RACE_CPU, default the last; taskset), since the
# cores of a shared machine need not run at one speed: on the 2-core VM the
# README's figures come from, one ran a frame in 0.75 of the other's time.
# Needs a built ./shellrender; builds BASE in a temporary worktree.
set -eu
base=${1:-28b41cb}
rounds=${2:-5}
new=./shellrender
[ -x "$new" ] || { echo "race_frames: build ./shellrender first (make)" >&2; exit 1; }
dir=$(mktemp -d)
trap 'git worktree remove --force "$dir" >/dev/null 2>&1; rm -rf "$dir"' EXIT
git worktree add --detach "$dir" "$base" >/dev/null 2>&1
make -C "$dir" -s -j2 shellrender >/dev/null
old="$dir/shellrender"
pin=""
if command -v taskset >/dev/null 2>&1; then
    pin="taskset -c ${RACE_CPU:-$(($(nproc) - 1))}"
fi
frames_ms() { # PROGRAM SIZE: its `bench --frames` classical row
    $pin "$1" bench --frames sphere-16k --size "$2" --threads 1 --rounds 11 --buffers float 2>/dev/null |
        awk '$4 == "classical" { print $5 }'
}
old_ms() { # SIZE: BASE's software classical row, by `bench --frames` where BASE has it
    if "$old" bench --frames --help >/dev/null 2>&1; then
        frames_ms "$old" "$1"
        return
    fi
    $pin "$old" compare sphere-16k --methods classical --threads 1 --size "$1" --repeat 11 --json 2>/dev/null |
        sed -n 's/.*"rows": *\[{[^}]*"ms": *\([0-9.e+-]*\).*/\1/p'
}
new_ms() { frames_ms "$new" "$1"; } # SIZE: this tree's classical row
for size in 640x480 1024x1024; do
    ratios=""
    for r in $(seq "$rounds"); do
        o=$(old_ms "$size"); n=$(new_ms "$size")
        ratio=$(awk -v a="$n" -v b="$o" 'BEGIN { printf "%.3f", a / b }')
        echo "$size round $r: old $o ms, new $n ms, new/old $ratio"
        ratios="$ratios $ratio"
    done
    echo "$size: median new/old $(echo $ratios | tr ' ' '\n' | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')"
done
