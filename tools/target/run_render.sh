#!/bin/sh
# run_render.sh SCENE [DIR] - the integer pipeline on the emulated Cortex-M0
# (build/m0/render-SCENE.elf, made by `make firmware`): runs it under
# qemu-system-arm -M microbit -semihosting -icount shift=6,sleep=off and its
# host twin (build/host/render-SCENE, the same m0_render.c), fails unless
# both print the same frames byte for byte, writes DIR/FORMAT-METHOD.png
# (default DIR build/m0/frames-SCENE) and DIR/report.txt, and prints, for
# every fixed method and format (and auto, where the scene was baked with a
# plan): instructions a frame and a shaded pixel, what a 48 MHz Cortex-M0
# at one instruction a cycle would make of it (a model), and the image
# error against the exact model (fixed_errors: max and mean 8-bit levels,
# max degrees, pixels over 0.5 levels).  Ticks become instructions by the
# firmware's calibration loop (see run_m0.sh).
set -eu
scene=$1
dir=${2:-build/m0/frames-$scene}
elf=build/m0/render-$scene.elf host=build/host/render-$scene
command -v qemu-system-arm >/dev/null 2>&1 || { echo "run_render: qemu-system-arm is missing (make deps)" >&2; exit 69; }
mkdir -p "$dir"
. tools/target/m0_qemu.sh
m0_qemu "$elf" >"$dir/target.txt" 2>&1 ||
    { echo "run_render: the firmware failed under qemu: $(tail -3 "$dir/target.txt")" >&2; exit 70; }
grep -q '^done$' "$dir/target.txt" || { echo "run_render: the firmware did not finish: $(tail -3 "$dir/target.txt")" >&2; exit 70; }
"$host" >"$dir/host.txt"
grep -v '^count\|^calibrate' "$dir/target.txt" >"$dir/target.frames"
grep -v '^count\|^calibrate' "$dir/host.txt" >"$dir/host.frames"
cmp -s "$dir/target.frames" "$dir/host.frames" ||
    { echo "run_render: $scene: the target's frames differ from the host twin's" >&2; exit 1; }
build/rel/tools/m0_frames "$dir" <"$dir/target.txt"
plan=
if grep -q '^frame auto' "$dir/target.txt"; then plan="build/m0/costs.txt 0.5lv"; fi
# shellcheck disable=SC2086
SHELLRENDER_DATA=${SHELLRENDER_DATA:-data} build/rel/tools/fixed_errors "$scene" 160x128 0.5 $plan >"$dir/errors.txt"
awk -v scene="$scene" '
FNR == NR { err[$2 " " $3] = $4 " " $5 " " $6 " " $8; next }
$1 == "calibrate" { per = 2000 / $5; if (per < 0.99 / 1.024 || per > 1.01 / 1.024) { print "run_render: calibration gave " $5 " ticks" > "/dev/stderr"; exit 1 } }
$1 == "count" { k = $2 " " $3; fr = $4 * per; px = fr / $7
                printf "row %s %s %.0f %.0f %s\n", $2, $3, fr, px, err[k] > (dir "/report.txt") }
' dir="$dir" "$dir/errors.txt" "$dir/target.txt"
echo "Cortex-M0 (qemu -M microbit, -icount shift=6): $scene at 160x128, the integer pipeline, strips of 4 rows"
printf "%-8s %-19s %12s %9s %9s %9s %9s %9s %8s\n" format method instr/frame instr/px "48MHz fps" "max lv" "mean lv" "max deg" "px>0.5lv"
awk '{ printf "%-8s %-19s %12.0f %9.0f %9.2f %9.3f %9.4f %9.4f %8d\n", $2, $3, $4, $5, 48e6 / $4, $6, $7, $8, $9 }' "$dir/report.txt"
echo "(instructions counted on the emulated target; fps models a 48 MHz core at one instruction a cycle, no stalls; errors against the exact model: the same pipeline with Phong's nlerp normal normalized exactly, q16.16 classical; host twin byte-identical)"
