#!/bin/sh
# docs_samples.sh --write|--check|--bench FILE... - the sample outputs in
# README.md and docs/*.md, from the commands kept beside them.
#
# A sample is a marker line and the fenced block right after it:
#
#     <!-- sample: ./shellrender methods --csv -->
#     ```text
#     $ ./shellrender methods --csv
#     ...its output (stdout and stderr)...
#     ```
#
# COMMAND may be several, separated by " ;; ": each is shown on a "$ " line
# of its own, followed by its output, and they run in turn, so that a later
# one reads the files an earlier one wrote.
# Each command runs with sh from the repository root (./shellrender is the
# release build), without a terminal, so that no progress shows.
#   --write  rewrites every sample block in place (a temporary file beside
#            each FILE, then renamed over it): `make docs`;
#   --check  regenerates them into a temporary copy and fails, naming the
#            file and the command, where a block differs: `make check`;
#   --bench  rewrites the timing blocks, marked <!-- bench: COMMAND -->, each
#            stamped with the date and the machine (uname -m, CPU model):
#            `make docs-bench` and `make bench`.  --write and --check leave
#            them alone: timings differ from run to run.
set -eu
mode=${1:-}
case "$mode" in --write|--check|--bench) shift ;; *) echo "usage: docs_samples.sh --write|--check|--bench FILE..." >&2; exit 64 ;; esac
root=$(cd "$(dirname "$0")/../.." && pwd)
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -1)
stamp="# measured $(date -u +%Y-%m-%d) on $(uname -m), ${cpu:-unknown CPU}"
tmpdir=$(mktemp -d)
trap 'rm -rf "$tmpdir"' EXIT
pass=0; fail=0

# regen FILE OUT KIND: FILE with every KIND (sample or bench) block rerun, to
# OUT; the commands of the blocks, one a line, to OUT.cmds.
regen() {
    awk -v kind="$3" -v root="$root" -v stamp="$stamp" -v cmds="$1.cmds" -v out="$1.out" '
    function run(cmd,    line, pipe) {
        pipe = "cd \"" root "\" && (" cmd ") 2>&1 </dev/null"
        while ((pipe | getline line) > 0)
            print (line == "" ? "" : ind line) >out
        close(pipe)
    }
    BEGIN { state = 0 }
    {
        if (state == 0) {
            print >out
            if (match($0, "^[ \t]*<!-- (sample|bench): .* -->[ \t]*$")) {
                ind = $0; sub(/<.*/, "", ind)
                k = $0; sub(/^[ \t]*<!-- /, "", k); sub(/:.*/, "", k)
                c = $0; sub(/^[ \t]*<!-- (sample|bench): /, "", c); sub(/ -->[ \t]*$/, "", c)
                state = 1; mine = k == kind; mline = NR
            }
        } else if (state == 1) {
            if (substr($0, 1, length(ind) + 3) != ind "```") {
                printf "%s:%d: the marker is not followed by a fenced block\n", FILENAME, mline >"/dev/stderr"
                exit 2
            }
            print >out
            if (mine) {
                print c >cmds
                n = split(c, part, / ;; /)
                for (i = 1; i <= n; i++) {
                    print ind "$ " part[i] >out
                    if (kind == "bench" && i == 1) print ind stamp >out
                    run(part[i])
                }
            }
            state = 2
        } else {
            if ($0 ~ /^[ \t]*```[ \t]*$/) { print >out; state = 0 }
            else if (!mine) print >out
        }
    }
    END {
        if (state != 0) { printf "%s:%d: the block after the marker is not closed\n", FILENAME, mline >"/dev/stderr"; exit 2 }
    }' "$1"
    mv "$1.out" "$2"
}

for f in "$@"; do
    [ -f "$f" ] || continue
    work="$tmpdir/$(basename "$f")"
    cp "$f" "$work"
    : >"$work.cmds"
    case "$mode" in
    --bench) regen "$work" "$work.new" bench ;;
    *) regen "$work" "$work.new" sample ;;
    esac
    n=$(wc -l <"$work.cmds")
    case "$mode" in
    --check)
        if cmp -s "$f" "$work.new"; then
            pass=$((pass + n))
        else
            # name each drifted command: rerun them one by one against the file's blocks
            bad=0
            while IFS= read -r c; do
                first=${c%% ;; *}
                # the command through the environment: awk -v would turn its \n into a newline
                block() { C=$first awk '{ l = $0; sub(/^[ \t]*/, "", l) } l == "$ " ENVIRON["C"] { on = 1; next } on && l ~ /^```/ { exit } on' "$1"; }
                if [ -z "$(C=$first awk '{ sub(/^[ \t]*/, "") } $0 == "$ " ENVIRON["C"]' "$f")" ]; then
                    bad=$((bad + 1)); echo "doc samples: $f: no block shows \`$c\` (make docs)"; continue
                fi
                want=$(block "$f"); got=$(block "$work.new")
                if [ "$want" != "$got" ]; then
                    bad=$((bad + 1))
                    echo "doc samples: $f: the output of \`$c\` has drifted (make docs rewrites it):"
                    printf '%s\n' "$want" >"$tmpdir/want"; printf '%s\n' "$got" >"$tmpdir/got"
                    diff "$tmpdir/want" "$tmpdir/got" | head -10 | sed 's/^/    /'
                fi
            done <"$work.cmds"
            [ "$bad" -eq 0 ] && bad=1 && echo "doc samples: $f differs from its regenerated samples (make docs)"
            fail=$((fail + bad)); pass=$((pass + n - bad))
        fi ;;
    *)
        if ! cmp -s "$f" "$work.new"; then
            cp "$work.new" "$f.tmp$$" && mv "$f.tmp$$" "$f"
            echo "docs: $f: $n block$( [ "$n" = 1 ] || echo s) rewritten"
        fi ;;
    esac
done
if [ "$mode" = --check ]; then
    echo "doc samples: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
fi
