#!/bin/sh
# run-tests.sh DIR NAME... - run each DIR/tests/NAME, print a summary line.
# cmocka prints its own summary on stderr; we keep it visible.
dir=$1; shift
pass=0; fail=0
for t in "$@"; do
    if "$dir/tests/$t"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAILED: $dir/tests/$t" >&2; fi
done
echo "$(basename "$dir"): $pass passed, $fail failed"
[ "$fail" -eq 0 ]
