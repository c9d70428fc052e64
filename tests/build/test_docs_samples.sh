#!/bin/sh
# test_docs_samples.sh - tools/gen/docs_samples.sh on a page of its own:
# --check fails on a drifted sample, naming the file and the command, and
# passes on a fresh one; --write rewrites the drifted block in place and no
# other; timing blocks are --bench's alone, stamped with the date and the
# machine; a command list (" ;; ") runs in turn, each command shown with its
# output; a marker without its block is an error naming the line.
set -eu
tool=tools/gen/docs_samples.sh
dir=$(mktemp -d build/docs-test.XXXXXX)
trap 'rm -rf "$dir"' EXIT
pass=0; fail=0
check() { # WHAT CONDITION...
    what=$1; shift
    if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "doc sample tool: $what failed"; fi
}
page=$dir/page.md
cat >"$page" <<'MD'
# A page

<!-- sample: echo one; echo two -->
```text
$ echo one; echo two
one
three
```

Some text.

  <!-- sample: printf 'x\n' -->
  ```
  stale
  ```

<!-- bench: echo timed -->
```text
untouched
```
MD
cp "$page" "$dir/before.md"
out=$(sh "$tool" --check "$page" 2>&1) && rc=0 || rc=$?
check "--check on drift exits 1" test "$rc" = 1
check "--check names the file and the command ($out)" sh -c 'printf "%s" "$1" | grep -q "$2: the output of \`echo one; echo two\` has drifted"' _ "$out" "$page"
check "--check leaves the page alone" cmp -s "$page" "$dir/before.md"
sh "$tool" --write "$page" >/dev/null
check "--write rewrites the first block" grep -qx 'two' "$page"
check "--write keeps the indentation" grep -qx '  x' "$page"
check "--write leaves the timing block" grep -qx 'untouched' "$page"
check "--write keeps the text" grep -qx 'Some text.' "$page"
check "--check passes once written" sh "$tool" --check "$page" >/dev/null
sh "$tool" --bench "$page" >/dev/null
check "--bench stamps its block" grep -q "^# measured [0-9-]* on $(uname -m), " "$page"
check "--bench writes it" grep -qx 'timed' "$page"
check "--check ignores timing blocks" sh "$tool" --check "$page" >/dev/null
cat >"$dir/escape.md" <<'MD'
<!-- sample: printf 'y\n' -->
```text
$ printf 'y\n'
z
```
MD
out=$(sh "$tool" --check "$dir/escape.md" 2>&1) || :
check "--check finds a command with a backslash escape in its block ($out)" sh -c 'printf "%s" "$1" | grep -q "has drifted"' _ "$out"
cat >"$dir/multi.md" <<'MD'
<!-- sample: echo a >"$TMPF" ;; cat "$TMPF" -->
```text
```
MD
TMPF=$dir/multi.txt sh "$tool" --write "$dir/multi.md" >/dev/null
check "a command list shows each command and its output in turn" sh -c \
    'printf "%s\n" "<!-- sample: echo a >\"\$TMPF\" ;; cat \"\$TMPF\" -->" "\`\`\`text" "\$ echo a >\"\$TMPF\"" "\$ cat \"\$TMPF\"" a "\`\`\`" | cmp -s - "$1"' _ "$dir/multi.md"
check "--check passes on a command list" sh -c 'TMPF=$1 sh "$2" --check "$3" >/dev/null' _ "$dir/multi.txt" "$tool" "$dir/multi.md"
printf '<!-- sample: echo x -->\nno block\n' >"$dir/bad.md"
out=$(sh "$tool" --check "$dir/bad.md" 2>&1) && rc=0 || rc=$?
check "a marker without a block is an error ($out)" sh -c '[ "$1" != 0 ] && printf "%s" "$2" | grep -q "bad.md:1:"' _ "$rc" "$out"
echo "doc sample tool: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
