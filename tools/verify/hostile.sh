#!/bin/sh
# hostile.sh - every hostile-input case of tests/cli/test_hostile.c, the
# large ones too, over the release build and the sanitized one (each built
# first): one line a run (seconds, peak MB, exit code, the error), for
# reading, not a pass or a fail (make check runs the cases with limits).
set -eu
cd "$(dirname "$0")/../.."
make -s --no-print-directory shellrender build/san/shellrender build/rel/tests/cli/test_hostile >/dev/null
for sr in ./shellrender build/san/shellrender; do
    echo "== $sr"
    LSAN_OPTIONS=suppressions=tests/lsan.supp SHELLRENDER=$sr build/rel/tests/cli/test_hostile --sweep
done
