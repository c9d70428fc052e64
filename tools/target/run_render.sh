#!/bin/sh
# run_render.sh TARGET SCENE [DIR] - the integer pipeline on an emulated
# target (m0, rv32 or m4f: targets.sh).  SCENE is a scene of data/ at
# 160x128 (an ST7735's panel) or SCENE-240x240 (an ST7789's).  Runs
# build/TARGET/render-SCENE.elf (common/render.c, made by `make firmware`)
# under the board's qemu and its host twin (build/TARGET/host/render-SCENE:
# the same render.c on host_runtime.c), fails unless both print the same
# frames byte for byte, writes DIR/FORMAT-METHOD.png (default DIR
# build/TARGET/frames-SCENE) and DIR/report.txt, and prints, for every fixed
# method and format (and auto, where the scene was baked with a plan):
# instructions a frame (the vertex stage and the strips, two takes of the
# meter) and a shaded pixel, what a 48 MHz core at one instruction a cycle
# would make of it (a model), and the image error against the exact model
# (host/frame_errors.c: max and mean 8-bit levels, max degrees, pixels over
# 0.5 levels).  $TGT_FIRMWARE names another folder of firmware and twins
# than build/TARGET (the race's, build/race/TARGET: tools/bench/tgx_race.sh).
set -eu
. tools/target/targets.sh
tgt_select "${1:-}" run_render
scene=${2:?usage: run_render.sh TARGET SCENE [DIR]}
case $scene in
*-[0-9]*x[0-9]*) size=${scene##*-} name=${scene%-*} ;;
*) size=160x128 name=$scene ;;
esac
dir=${3:-build/$tgt/frames-$scene}
fw=${TGT_FIRMWARE:-build/$tgt}
elf=$fw/render-$scene.elf host=$fw/host/render-$scene
tgt_need_run run_render
mkdir -p "$dir"
tgt_run run_render "$elf" "$dir/target.txt"
"$host" >"$dir/host.txt"
grep -v '^count\|^calibrate' "$dir/target.txt" >"$dir/target.frames"
grep -v '^count\|^calibrate' "$dir/host.txt" >"$dir/host.frames"
cmp -s "$dir/target.frames" "$dir/host.frames" ||
    { echo "run_render: $tgt $scene: the target's frames differ from the host twin's" >&2; exit 1; }
build/rel/tools/strips_to_png "$dir" <"$dir/target.txt"
plan=
if grep -q '^frame auto' "$dir/target.txt"; then plan="build/$tgt/costs.txt 0.5lv"; fi
# shellcheck disable=SC2086
SHELLRENDER_DATA=${SHELLRENDER_DATA:-data} build/rel/tools/frame_errors "$name" "$size" 0.5 $plan >"$dir/errors.txt"
awk '
FNR == NR { err[$2 " " $3] = $4 " " $5 " " $6 " " $8; next }
$1 == "count" { k = $2 " " $3; fr = $4 + $5
                printf "row %s %s %d %.0f %s\n", $2, $3, fr, fr / $7, err[k] > (dir "/report.txt") }
' dir="$dir" "$dir/errors.txt" "$dir/target.txt"
rows=$(awk '$1 == "scene" { print $5; exit }' "$dir/target.txt")
echo "$tgt_title: $name at $size, the integer pipeline, strips of $rows rows"
printf "%-8s %-19s %12s %9s %9s %9s %9s %9s %8s\n" format method instr/frame instr/px "48MHz fps" "max lv" "mean lv" "max deg" "px>0.5lv"
awk '{ printf "%-8s %-19s %12d %9.0f %9.2f %9.3f %9.4f %9.4f %8d\n", $2, $3, $4, $5, 48e6 / $4, $6, $7, $8, $9 }' "$dir/report.txt"
echo "(instructions counted exactly on the emulated target; fps models a 48 MHz core at one instruction a cycle, no stalls; errors against the exact model: the same pipeline with Phong's nlerp normal normalized exactly, q16.16 classical; host twin byte-identical)"
