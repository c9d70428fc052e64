#!/bin/sh
# run_costs.sh TARGET [--raw] [--cycles] - the fixed-point core's costs on an
# emulated target (m0, rv32 or m4f: targets.sh): runs build/TARGET/costs.elf
# (common/costs.c, built by `make firmware`) under the board's qemu
# (boards/BOARD/qemu.sh) and prints, for every fixed method and format,
# instructions a pixel on spans of 4, 16 and 64 pixels and for one
# normalize, with what a 48 MHz core at one instruction a cycle would make
# of the 16-pixel figure (a model, not a measurement).  On a target with an
# FPU (m4f) the float methods follow in the same columns, format f32
# (build/m4f/float_costs.elf, common/float_costs.c).  Every figure is a
# take of the board's meter, in instructions (common/target.h); the run
# fails unless the meter reads 2000 for the firmware's 2000-instruction
# loop.  --raw prints the programs' lines as they came, costs.elf's then
# float_costs.elf's (what bake --costs reads; data/targets/TARGET.costs is
# --raw --cycles, make target-costs).
# --cycles runs the same firmware traced instead (targets.sh: tgt_trace,
# seconds), and adds each of the target's cycle models (tgt_models) in the
# same columns, in cycles; the 48 MHz column goes.  Its --raw output is the
# instruction records followed by the "cycles MODEL RECORD" ones
# (docs/targets.md), and it adds those to build/TARGET/costs.txt where that
# file's instruction records are this run's (keeping its time stamp, so
# that nothing baked from it is rebuilt).
set -eu
. tools/target/targets.sh
tgt_select "${1:-}" run_costs
shift
raw=0 cycles=0
for a; do
    case $a in
    --raw) raw=1 ;;
    --cycles) cycles=1 ;;
    *) echo "run_costs: unknown option '$a' (--raw, --cycles)" >&2; exit 64 ;;
    esac
done
tgt_need_run run_costs
out=$(mktemp)
trap 'rm -f "$out" "$out".*' EXIT
if [ "$cycles" = 1 ]; then run=tgt_trace; else run=tgt_run; fi
: >"$out.cycles" && : >"$out.float.cycles"
$run run_costs "build/$tgt/costs.elf" "$out"
if [ -f "build/$tgt/float_costs.elf" ]; then $run run_costs "build/$tgt/float_costs.elf" "$out.float"; else : >"$out.float"; fi
if [ "$cycles" = 1 ]; then
    costs=build/$tgt/costs.txt
    cat "$out" "$out.float" >"$out.ins"
    if [ -f "$costs" ] && grep -v '^cycles ' "$costs" | cmp -s - "$out.ins"; then
        cat "$out.ins" "$out.cycles" "$out.float.cycles" >"$out.costs" && touch -r "$costs" "$out.costs" && mv "$out.costs" "$costs"
    fi
fi
if [ "$raw" = 1 ]; then cat "$out" "$out.float" "$out.cycles" "$out.float.cycles"; exit 0; fi
if [ "$cycles" = 1 ]; then
    echo "$tgt_title: instructions, counted exactly (the 2000-instruction loop read 2000), and cycles as modelled (docs/cycle-models.md)"
else
    echo "$tgt_title: instructions, counted exactly (the 2000-instruction loop read 2000)"
fi
cat "$out" "$out.float" "$out.cycles" "$out.float.cycles" | awk -v models="$([ "$cycles" = 1 ] && echo "$tgt_models")" '
BEGIN { nm = split(models, mn, "+"); w = nm ? 8 : 10; fs = " %" w "s"; fn = " %" w ".0f"
        printf "%-8s %-19s" fs fs fs fs, "format", "method", "span 4", "span 16", "span 64", nm ? "norm" : "normalize"
        if (!nm) printf " %12s", "48 MHz px/s"
        for (j = 1; j <= nm; j++) printf " | %-35s", mn[j] " cycles"
        printf "\n" }
$1 == "cycles" { c = $2; $0 = substr($0, length($1 " " $2 " ") + 1) } $1 != "cycles" && c == "" { c = "i" }
$1 == "span" { key = $2 " " $3; if (!(key in seen)) { seen[key] = 1; order[n++] = key }; v[c, key, $4] = $5 / $4 }
$1 == "normalize" { v[c, $2 " " $3, "n"] = $4 }
$1 == "rsqrt" { rs[c, $2] = $2 == "difference" ? $5 : $5 / $4 }
{ c = "" }
function col(c, k, m) { return ((c, k, m) in v) ? sprintf(fn, v[c, k, m]) : sprintf(fs, "-") }
END { for (i = 0; i < n; i++) { k = order[i]; split(k, f, " ")
          printf "%-8s %-19s%s%s%s%s", f[1], f[2], col("i", k, 4), col("i", k, 16), col("i", k, 64), col("i", k, "n")
          if (!nm) printf " %12.0f", 48e6 / v["i", k, 16]
          for (j = 1; j <= nm; j++) printf " |%s%s%s%s", col(mn[j], k, 4), col(mn[j], k, 16), col(mn[j], k, 64), col(mn[j], k, "n")
          printf "\n" }
      printf "the exact normalizer'"'"'s 2^61/sqrt(d): digit-by-digit + divide %.0f instructions, table + 2 Newton steps %.0f (differ by up to %d of 2^31)\n", rs["i", "digits+divide"], rs["i", "table+2newton"], rs["i", "difference"]
      for (j = 1; j <= nm; j++) printf "  in %s cycles: %.0f and %.0f\n", mn[j], rs[mn[j], "digits+divide"], rs[mn[j], "table+2newton"] }'
if [ "$cycles" = 1 ]; then
    echo "(instructions, then each model's cycles ($tgt_models), a pixel on spans of 4, 16 and 64 and for one normalize, a call included; cycles model the core at zero wait states, docs/cycle-models.md)"
else
    echo "(instructions a pixel; the px/s column is 48e6 / the 16-pixel figure: a model of a 48 MHz core at one instruction a cycle, no memory stalls)"
fi
