#!/bin/sh
# compare_costs.sh [--cycles] TARGET... - the targets' costs side by side
# (make bench): for every method and format, instructions a pixel on 16-
# and 64-pixel spans and for one normalize, a column set a target, from
# build/TARGET/costs.txt (run_costs.sh --raw: on a target with an FPU, the
# float program's records too).  --cycles adds the same in cycles, a column
# set a cycle model (targets.sh: tgt_models), from costs.txt's "cycles"
# records (run_costs.sh --cycles adds them where they are missing).
set -eu
. tools/target/targets.sh
cycles=0
if [ "${1:-}" = --cycles ]; then cycles=1; shift; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for t; do
    tgt_select "$t" compare_costs
    if [ "$cycles" = 1 ] && ! grep -q '^cycles ' "build/$t/costs.txt"; then
        sh tools/target/run_costs.sh "$t" --cycles --raw >/dev/null
        grep -q '^cycles ' "build/$t/costs.txt" ||
            { echo "compare_costs: build/$t/costs.txt is not costs.elf's (make firmware-$t)" >&2; exit 70; }
    fi
    cp "build/$t/costs.txt" "$tmp/$t.txt"
    echo "$t: $tgt_title"
    models="${models:+$models+}$tgt_models"
done
# side by side: SETS (names, "+"-joined) a column set each; a record counts
# in the set its file (KIND f) or, for KIND m, its cycles record's model names
table() {
    # shellcheck disable=SC2046
    awk -v sets="$2" -v kind="$1" '
    BEGIN { nt = split(sets, tn, "+"); for (i = 1; i <= nt; i++) at[tn[i]] = i }
    FNR == 1 { fi++ }
    { ti = fi; if ($1 == "cycles") { if (kind != "m" || !($2 in at)) next; ti = at[$2]; $0 = substr($0, length($1 " " $2 " ") + 1) }
      else if (kind == "m") next }
    $1 == "span" && ($4 == 16 || $4 == 64) { k = $2 " " $3; if (!(k in seen)) { seen[k] = 1; order[n++] = k }; v[ti, k, $4] = sprintf("%.0f", $5 / $4) }
    $1 == "normalize" { k = $2 " " $3; v[ti, k, "n"] = $4 }
    END { printf "%-28s", ""; for (i = 1; i <= nt; i++) printf " | %-23s", substr(tn[i], 1, 23); printf "\n"
          printf "%-8s %-19s", "format", "method"; for (i = 1; i <= nt; i++) printf " | %7s %7s %7s", "span16", "span64", "norm"; printf "\n"
          for (j = 0; j < n; j++) { k = order[j]; split(k, f, " "); printf "%-8s %-19s", f[1], f[2]
              for (i = 1; i <= nt; i++) printf " | %7s %7s %7s", ((i, k, 16) in v) ? v[i, k, 16] : "-", ((i, k, 64) in v) ? v[i, k, 64] : "-", ((i, k, "n") in v) ? v[i, k, "n"] : "-"
              printf "\n" } }' $(for t in $3; do echo "$tmp/$t.txt"; done)
}
echo "instructions a pixel (span 16, span 64) and a call (normalize), counted exactly; - where the target has no such kernel"
table f "$(echo "$*" | tr ' ' '+')" "$*"
if [ "$cycles" = 1 ]; then
    echo "cycles a pixel (span 16, span 64) and a call (normalize), as each model prices the same instructions (docs/cycle-models.md)"
    table m "$models" "$*"
fi
