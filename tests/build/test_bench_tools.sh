#!/bin/sh
# test_bench_tools.sh - the benchmark tools of tools/bench/ that make check
# does not otherwise run: each refuses bad input with one line on stderr and
# its documented exit (64 a bad option, 69 a peer's source that is not
# there; pixel_floor the CLI's codes), and pixel_floor runs a small frame to
# the end (a smoke test: its timings pass or fail nothing).
set -u
floor=build/rel/tools/pixel_floor
export SHELLRENDER_DATA=data
pass=0; fail=0
out=$(mktemp)
trap 'rm -f "$out"' EXIT
expect() { # WANT_RC COMMAND...: the exit, and exactly one line on stderr
    want=$1; shift
    "$@" >/dev/null 2>"$out"; rc=$?
    if [ "$rc" -eq "$want" ] && [ "$(wc -l <"$out")" -eq 1 ]; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1)); echo "bench tools: $*: exit $rc (want $want), stderr: $(cat "$out")"
    fi
}
expect 64 sh tools/bench/race_peers.sh
expect 64 sh tools/bench/race_peers.sh --tinygl
expect 64 sh tools/bench/race_peers.sh --bogus
expect 69 sh tools/bench/race_peers.sh --tinygl /nonexistent
expect 69 sh tools/bench/race_peers.sh --portablegl /nonexistent
expect 64 "$floor" --rounds 0
expect 64 "$floor" --size 8x8
expect 64 "$floor" --bogus
expect 66 "$floor" no-such-scene
# the smoke: a header of three lines, then one row whose colours check out
if "$floor" --rounds 1 --size 64x48 sphere-coarse >"$out" 2>&1 && [ "$(wc -l <"$out")" -eq 4 ] &&
    tail -1 "$out" | grep -q '^sphere-coarse .* equal [0-9.]*%.*, max [01]$'; then
    pass=$((pass + 1))
else
    fail=$((fail + 1)); echo "bench tools: pixel_floor's smoke run: $(cat "$out")"
fi
echo "bench tools: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
