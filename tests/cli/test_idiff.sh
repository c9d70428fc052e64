#!/bin/sh
# test_idiff.sh - shellrender diff against OpenImageIO's idiff (Debian's
# openimageio-tools) on the pairs of tests/cli/make_diff_pairs: for every
# pair type (8-bit RGB, RGBA and gray PNG, 16-bit RGB and RGBA PNG, a 1-level pair, images
# of different sizes and channel counts, float EXR with values above 1) and
# every threshold set below, `diff -v` must print what `idiff -v` prints,
# line for line, and exit as it exits; -q too.  The differences left
# (docs/diff.md: -o's image, usage errors) are not compared.  Skipped (and said) where idiff is not
# installed: make deps installs it only with IDIFF=1 (it brings 134 packages), as CI runs it.
set -eu
sr=${SHELLRENDER:-./shellrender}
case "$sr" in /*) ;; *) sr=$(pwd)/$sr ;; esac
if ! command -v idiff >/dev/null 2>&1; then echo "idiff cross-check: skipped (no idiff: make deps IDIFF=1)"; exit 0; fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
build/rel/tests/cli/make_diff_pairs "$dir"
pass=0; fail=0
same() { # A B OPTIONS...: idiff's and our output and exit code, compared
    a=$1; b=$2; shift 2
    rc_i=0; rc_s=0
    (cd "$dir" && idiff "$@" "$a" "$b") >"$dir/i.txt" 2>"$dir/i.err" || rc_i=$?
    (cd "$dir" && "$sr" diff "$@" "$a" "$b") >"$dir/s.txt" 2>"$dir/s.all" || rc_s=$?
    grep -v '^shellrender diff: ' "$dir/s.all" >"$dir/s.err" || true # our notes aside: idiff has none
    echo "stderr:" >>"$dir/i.txt"; cat "$dir/i.err" >>"$dir/i.txt"
    echo "stderr:" >>"$dir/s.txt"; cat "$dir/s.err" >>"$dir/s.txt"
    if cmp -s "$dir/i.txt" "$dir/s.txt" && [ "$rc_i" = "$rc_s" ]; then pass=$((pass + 1)); else
        fail=$((fail + 1))
        echo "idiff cross-check: diff $* $a $b: exit idiff $rc_i, ours $rc_s"
        diff "$dir/i.txt" "$dir/s.txt" | head -12 | sed 's/^/    /'
    fi
}
for pair in "rgb8-a.png rgb8-b.png" "rgba8-a.png rgba8-b.png" "rgb16-a.png rgb16-b.png" "rgba16-a.png rgba16-b.png" "gray8-a.png gray8-b.png" \
            "level-a.png level-b.png" "hdr-a.exr hdr-b.exr"; do
    set -- $pair
    for th in "" "-warn .003 -fail .01" "-warn 0.0001 -fail 0.03" "-warn 0.003 -fail 0.2 -failpercent 5" \
              "-fail 0.01 -failpercent 70 -warnpercent 50" "-fail 0.2 -allowfailures 17 -failpercent 5 -hardwarn 0.1" \
              "-fail 0.01 -failpercent 99 -hardfail 0.2" "-fail 0 -failrelative 0.1 -warnrelative 0.05 -failpercent 50"; do
        # shellcheck disable=SC2086
        same "$1" "$2" -v $th
    done
    same "$1" "$2"
    same "$1" "$2" -q
done
for pair in "rgb8-a.png small-a.png" "small-a.png rgb8-a.png" "rgb8-a.png rgba8-a.png" "rgb8-a.png gray8-a.png"; do
    set -- $pair
    same "$1" "$2"
    same "$1" "$2" -v -warn .003 -fail .01
    same "$1" "$2" -q -v -fail 0.5
done
same rgb8-a.png rgb8-a.png
same hdr-a.exr hdr-a.exr -v
echo "idiff cross-check: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
