#!/bin/sh
# run_render.sh TARGET SCENE [DIR] [--cycles] [--mhz=F] - the integer pipeline on an
# emulated target (m0, rv32 or m4f: targets.sh).  SCENE is a scene of data/
# at 160x128 (an ST7735's panel) or SCENE-240x240 (an ST7789's).  Runs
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
# 0.5 levels).  On a board with an FPU (the M4F), the float pipeline's
# firmware (build/TARGET/render-float-SCENE.elf, nrm/float_raster.h) runs
# too, its twin checked the same way: its frames are the rows of format f32,
# one a float normalizer, against the same exact model.
# --cycles runs the firmware traced instead (targets.sh: tgt_trace, minutes)
# and writes DIR/cycles.txt ("cycles MODEL count ..." records): the table
# gains each of the target's cycle models, cycles a frame and a pixel, and
# frames a second at the clocks of tgt_clocks in place of the 48 MHz
# column (a model: below); then which kernels reach issue 35's frame rates
# there, and, where the scene has an auto frame, auto's frame over the
# cheapest single kernel's that keeps every pixel within 0.5 levels, in
# instructions and in each model's cycles.  --mhz=F adds the frames a
# second at a clock of F MHz, your chip's: in place of the 48 MHz column,
# and with --cycles a column on the target's first model and the fastest
# kernel within 0.5 levels there (the same model: zero wait states).
# $TGT_FIRMWARE names another
# folder of firmware and twins than build/TARGET (the race's, build/race/TARGET:
# tools/bench/tgx_race.sh); $TGT_SCENE_FILE the scene file the errors are
# measured on, where SCENE is not data/'s (run_scene.sh).
set -eu
. tools/target/targets.sh
cycles=0 mhz=''
for a; do
    shift
    case $a in
    --cycles) cycles=1 ;;
    --mhz=*) mhz=${a#--mhz=}; tgt_check_mhz run_render "$mhz" ;;
    *) set -- "$@" "$a" ;;
    esac
done
tgt_select "${1:-}" run_render
scene=${2:?usage: run_render.sh TARGET SCENE [DIR] [--cycles] [--mhz=F]}
[ -z "$mhz" ] || tgt_clocks="${tgt_clocks:+$tgt_clocks }${mhz}MHz:$mhz:1:0" # FPS 0: no frame rate asked of it
case $scene in
*-[0-9]*x[0-9]*) size=${scene##*-} name=${scene%-*} ;;
*) size=160x128 name=$scene ;;
esac
dir=${3:-build/$tgt/frames-$scene}
fw=${TGT_FIRMWARE:-build/$tgt}
elf=$fw/render-$scene.elf host=$fw/host/render-$scene
tgt_need_run run_render
mkdir -p "$dir"
if [ "$cycles" = 1 ]; then
    tgt_trace run_render "$elf" "$dir/target.txt"
    mv "$dir/target.txt.cycles" "$dir/cycles.txt"
    rm -f "$dir/target.txt.takes" "$dir/target.txt.err"
else
    tgt_run run_render "$elf" "$dir/target.txt"
fi
"$host" >"$dir/host.txt"
# the float pipeline's firmware, on a board with an FPU (render.c -DTGT_FLOAT_FRAMES): its
# frames (format f32) join the table, after the integer ones, checked against its own twin
felf=$fw/render-float-$scene.elf
if [ -f "$felf" ]; then
    if [ "$cycles" = 1 ]; then
        tgt_trace run_render "$felf" "$dir/float.txt"
        cat "$dir/float.txt.cycles" >>"$dir/cycles.txt"
        rm -f "$dir/float.txt.cycles" "$dir/float.txt.takes" "$dir/float.txt.err"
    else
        tgt_run run_render "$felf" "$dir/float.txt"
    fi
    "$fw/host/render-float-$scene" >"$dir/float-host.txt"
    grep -v '^scene\|^calibrate\|^done' "$dir/float.txt" >>"$dir/target.txt"
    grep -v '^scene\|^calibrate\|^done' "$dir/float-host.txt" >>"$dir/host.txt"
fi
# each firmware's stack (render.c's "stack - - PEAK ROOM" record, common/stack.c): within its room, short of .bss
awk -v t="$tgt" -v s="$scene" '$1 == "stack" { n++; if ($4 >= $5) { printf "run_render: %s %s: the stack reached all %d of its %d bytes\n", t, s, $4, $5 > "/dev/stderr"; bad = 1 } }
    END { if (n == 0) { printf "run_render: %s %s: no stack record\n", t, s > "/dev/stderr"; bad = 1 } exit bad }' "$dir/target.txt" || exit 1
grep -v '^count\|^calibrate\|^stack' "$dir/target.txt" >"$dir/target.frames"
grep -v '^count\|^calibrate\|^stack' "$dir/host.txt" >"$dir/host.frames"
cmp -s "$dir/target.frames" "$dir/host.frames" ||
    { echo "run_render: $tgt $scene: the target's frames differ from the host twin's" >&2; exit 1; }
build/rel/tools/strips_to_png "$dir" <"$dir/target.txt"
plan=
if grep -q '^frame auto' "$dir/target.txt"; then plan="$tgt_table 0.5lv $tgt"; fi # the firmware's plan (Makefile: TGT_PLAN)
# shellcheck disable=SC2086
SHELLRENDER_DATA=${SHELLRENDER_DATA:-data} build/rel/tools/frame_errors "${TGT_SCENE_FILE:-$name}" "$size" 0.5 $plan >"$dir/errors.txt"
awk '
FNR == NR { err[$2 " " $3] = $4 " " $5 " " $6 " " $8; next }
$1 == "count" { k = $2 " " $3; fr = $4 + $5
                printf "row %s %s %d %.0f %s\n", $2, $3, fr, fr / $7, err[k] > (dir "/report.txt") }
' dir="$dir" "$dir/errors.txt" "$dir/target.txt"
rows=$(awk '$1 == "scene" { print $5; exit }' "$dir/target.txt")
also= frows=
if [ -f "$felf" ]; then
    frows=$(awk -v h="${size#*x}" '$1 == "scene" { print ($5 < h ? $5 : h); exit }' "$dir/float.txt")
    also=", and the float pipeline (f32), strips of $frows rows"
fi
echo "$tgt_title: $name at $size, the integer pipeline, strips of $rows rows$also"
if [ "$cycles" = 0 ]; then
clock=${mhz:-48}
printf "%-8s %-19s %12s %9s %9s %9s %9s %9s %8s\n" format method instr/frame instr/px "${clock}MHz fps" "max lv" "mean lv" "max deg" "px>0.5lv"
awk -v c="$clock" '{ printf "%-8s %-19s %12d %9.0f %9.2f %9.3f %9.4f %9.4f %8d\n", $2, $3, $4, $5, c * 1e6 / $4, $6, $7, $8, $9 }' "$dir/report.txt"
echo "(instructions counted exactly on the emulated target; fps models a $clock MHz core at one instruction a cycle, no stalls; errors against the exact model: the same pipeline with Phong's nlerp normal normalized exactly, q16.16 classical; host twin byte-identical)"
exit 0
fi
# the table with cycles: a column pair a model (cycles a frame, a shaded pixel), and
# frames a second for each clock of tgt_clocks on its model
awk -v models="$tgt_models" -v clocks="$tgt_clocks" '
BEGIN { nm = split(models, mn, "+"); nc = split(clocks, cl, " ")
        for (i = 1; i <= nc; i++) { split(cl[i], f, ":"); cname[i] = f[1]; mhz[i] = f[2]; cmod[i] = f[3]; cfps[i] = f[4] }
        printf "%-8s %-19s %12s %8s", "format", "method", "instr/frame", "instr/px"
        for (j = 1; j <= nm; j++) { split(mn[j], s, ","); printf " %12s %8s", s[1], "cyc/px"
            for (i = 1; i <= nc; i++) if (cmod[i] == j) printf " %9s", cname[i] " fps" }
        printf " %8s %8s %8s %8s\n", "max lv", "mean lv", "max deg", "px>0.5lv" }
FNR == NR { if ($1 == "cycles" && $3 == "count") { cyc[$2, $4 " " $5] = $6 + $7; px[$4 " " $5] = $9 } next }
{ k = $2 " " $3; printf "%-8s %-19s %12d %8.0f", $2, $3, $4, $5
  for (j = 1; j <= nm; j++) { c = cyc[mn[j], k]; printf " %12d %8.0f", c, c / px[k]
      for (i = 1; i <= nc; i++) if (cmod[i] == j) printf " %9.2f", mhz[i] * 1e6 / c }
  printf " %8.3f %8.4f %8.4f %8d\n", $6, $7, $8, $9
  for (i = 1; i <= nc; i++) if ($2 != "auto") { r = mhz[i] * 1e6 / cyc[mn[cmod[i]], k]
      if (cfps[i] > 0 && r >= cfps[i]) reach[i] = reach[i] sprintf(" %s %s (%.1f fps, max %.2f lv),", $2, $3, r, $6)
      if ($9 == 0 && r > bestf[i]) { bestf[i] = r; best[i] = k } } }
END { for (i = 1; i <= nc; i++) { r = reach[i]; sub(/,$/, "", r)
          if (cfps[i] == 0) # --mhz: no frame rate asked of it
              printf "at %s MHz (%s): the fastest kernel within 0.5 lv everywhere: %s, %.1f fps\n", mhz[i], mn[cmod[i]], best[i], bestf[i]
          else printf "%d fps on the %s model (%s MHz, %s):%s; the fastest kernel within 0.5 lv everywhere: %s, %.1f fps\n",
                      cfps[i], cname[i], mhz[i], mn[cmod[i]], r == "" ? " none" : r, best[i], bestf[i] } }
' "$dir/cycles.txt" "$dir/report.txt"
if grep -q '^row auto' "$dir/report.txt"; then
    tgt_auto_ratio "$dir/report.txt" "$dir/cycles.txt" | awk '{ printf "auto, 0.5 lv everywhere: %s of %s %s, in %s\n", $2, $3, $4, $1 }'
fi
echo "(instructions counted exactly on the emulated target; cycles from the executed instructions by each model (docs/cycle-models.md): zero wait states, no stalls but the model's; a frame is the vertex stage and the strips as this firmware draws them, $rows rows at a time${frows:+ (the float pipeline: $frows)}, without sending them to a panel; fps is the clock over the cycles a frame; errors against the exact model: the same pipeline with Phong's nlerp normal normalized exactly, q16.16 classical; host twin byte-identical)"
