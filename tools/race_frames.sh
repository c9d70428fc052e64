#!/bin/sh
# race_frames.sh [BASE [ROUNDS]] - whole frames of this tree's rasterizer
# against BASE's (a commit; default 28b41cb, the rasterizer before the vector
# pixel pipeline), run as each build's own `shellrender compare sphere-16k
# --methods classical --threads 1 --repeat 11 --json` in alternating rounds
# (default 5) at 640x480 and 1024x1024, so that the machine's drift falls on
# both alike.  Both time the same frame: one thread, float colour and normals
# (what compare measures errors on), the clear outside the timing.  Prints
# each round's software medians and, per size, the median ratio new/old.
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
ms() { # BIN SIZE: the software classical row's median frame
    "$1" compare sphere-16k --methods classical --threads 1 --size "$2" --repeat 11 --json 2>/dev/null |
        sed -n 's/.*"rows": \[{"method": "classical", "format": "f32", "model": "nlerp", "ms": \([0-9.]*\).*/\1/p'
}
for size in 640x480 1024x1024; do
    ratios=""
    for r in $(seq "$rounds"); do
        o=$(ms "$old" "$size"); n=$(ms "$new" "$size")
        ratio=$(awk -v a="$n" -v b="$o" 'BEGIN { printf "%.3f", a / b }')
        echo "$size round $r: old $o ms, new $n ms, new/old $ratio"
        ratios="$ratios $ratio"
    done
    echo "$size: median new/old $(echo $ratios | tr ' ' '\n' | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')"
done
