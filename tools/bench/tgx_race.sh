#!/bin/sh
# tgx_race.sh TGX_SRC [SCENE] - our per-pixel Phong pipelines against
# vindar/tgx's per-vertex (Gouraud) renderer on the same emulated chips
# (m4f: the mps2-an386's Cortex-M4F; m0: the micro:bit's Cortex-M0, 16 KB),
# the same scene (default torus-1k), at 160x128 and 240x240 RGB565 with a
# 16-bit z-buffer, counted by the same meter (common/meter.c: instructions,
# exact) and the same cycle counter (tools/target/cycles/trace_cycles, models
# cortex-m4f and cortex-m0) between the same meter calls.  TGX_SRC is a tgx
# source tree (its src/ and library.properties); none of it is kept here.
#   ours   the firmware of common/render.c on the scene baked with auto's
#          plan (build/race/TARGET/), through run_render.sh (frames equal to
#          the host twin's, and their errors): the cheapest method with no
#          pixel over 0.5 levels, and auto at 0.5 levels; on the M4F also
#          the float pipeline's (render.c -DTGT_FLOAT_FRAMES, format f32)
#          normalizers with no pixel over 0.5 levels, each;
#   tgx    tools/bench/tgx_race.cpp at -O3 -funroll-loops (as our raster
#          cores are built), -O2 and -Os, drawTriangles ("tri",
#          the like-for-like) and drawMesh on Mesh3D chains ("mesh3d"); the
#          M4F draws the whole frame, the M0 strips of the most rows that
#          leave the 4 KB of stack our linker scripts ask of every firmware.
# Cycles come from tools/target/cycles/traced.sh (qemu's block trace, -d
# in_asm,exec,nochain): the trace's instruction count must equal the
# meter's, or the run fails.  Prints the table; the frames are PNGs
# in build/race/TARGET/.  $RACE_JOBS traces at once (default 2).  Exit 69,
# with one line, when TGX_SRC or a tool is missing.
set -eu
arch_m4f="-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb" board_m4f=mps2_an386 model_m4f=cortex-m4f
arch_m0="-mcpu=cortex-m0 -mthumb" board_m0=microbit model_m0=cortex-m0,muls=1
qemu_m4f="qemu-system-arm -M mps2-an386 -nographic -semihosting -icount shift=8,sleep=off"
qemu_m0="qemu-system-arm -M microbit -nographic -semihosting -icount shift=6,sleep=off"
eval_t() { eval "arch=\$arch_$1 board=\$board_$1 model=\$model_$1 qemu=\$qemu_$1"; }
out=build/race
if [ "${1:-}" = --table ]; then # --table: the last run's table again
    [ -f "$out/about.txt" ] || { echo "tgx_race: no run in $out" >&2; exit 66; }
    exec sh "$0" --print-table
fi
if [ "${1:-}" = --trace ]; then # --trace TARGET ELF: ELF.takes, the take lines of its run under the core's model
    eval_t "$2"
    # shellcheck disable=SC2086
    sh tools/target/cycles/traced.sh "$model" "$3" -o "$3.trace-out" -- timeout 3600 $qemu -kernel "$3" >"$3.takes" 2>"$3.err" ||
        { echo "tgx_race: $3: the traced run failed: $(tail -1 "$3.err")" >&2; exit 70; }
    exit 0
fi
if [ "${1:-}" = --print-table ]; then
    read -r version commit scene tgx <"$out/about.txt"
    echo "The race against tgx $version (github:vindar/tgx, commit $commit), scene $scene; build/race/"
    printf '%-4s %-8s %-16s %-27s %12s %12s %8s %8s\n' chip size renderer shading instr/frame cycles/frame "ours/tgx" "(cyc)"
    while read -r t z who what _ elf; do
        # the frame: ours, the two takes after calibrate (vertices, strips); tgx's, its one take; and
        # the meter's count from the same ELF's run (ours: vertices + strips; tgx: 0 + the frame)
        instr=$(cat "$elf.trace-out" "${elf%/*}/target.txt" 2>/dev/null | awk '$1 == "count" { print $4 + $5; exit }')
        [ -n "$instr" ] || { echo "tgx_race: $elf: no frame counted" >&2; exit 70; }
        # shellcheck disable=SC2046
        set -- $(awk '$1 == "take" && $2 >= 2 { i += $3; c += $4 } END { print i + 0, c + 0 }' "$elf.takes" 2>/dev/null)
        if [ "${1:-0}" = 0 ]; then set -- "$instr" -; fi # no trace: --table on a run cut short
        [ "$1" = "$instr" ] || { echo "tgx_race: $elf: the trace counted $1 instructions, the meter $instr" >&2; exit 70; }
        echo "$t $z $who $what $instr $2"
    done <"$out/rows.txt" >"$out/cycles.txt"
    awk '
    { t[NR] = $1; z[NR] = $2; who[NR] = $3; what[NR] = $4; ins[NR] = $5; cyc[NR] = $6
      if ($3 ~ /^tgx/ && $6 != "-" && (best[$1 " " $2] == "" || $6 < bestc[$1 " " $2])) { best[$1 " " $2] = NR; bestc[$1 " " $2] = $6 } }
    END { for (i = 1; i <= NR; i++) {
            b = best[t[i] " " z[i]]
            if (who[i] == "ours") { sh = "Phong/px " what[i]; r = b ? sprintf("%8.2f %8.2f", ins[i] / ins[b], cyc[i] / cyc[b]) : "" }
            else { sh = "Gouraud, " what[i]; r = (i == b ? "    best" : "") }
            printf "%-4s %-8s %-16s %-27s %12d %12s %s\n", (t[i] == "m4f" ? "M4F" : "M0"), z[i], who[i], sh, ins[i], cyc[i], r } }' "$out/cycles.txt"
    echo "(instructions: the meter, exact; cycles: trace_cycles cortex-m4f (M4F) and cortex-m0, MULS 1 (M0), on the same frames; ours/tgx: against tgx's build with the fewest cycles on that chip and size; tgx from $tgx)"
    exit 0
fi
tgx=${1:-}
scene=${2:-torus-1k}
jobs=${RACE_JOBS:-2}
die() { code=$1; shift; echo "tgx_race: $*" >&2; exit "$code"; }
[ -n "$tgx" ] && [ -f "$tgx/src/tgx.h" ] || die 69 "no tgx source at '$tgx' (the path to a copy of github:vindar/tgx, its src/tgx.h)"
for t in arm-none-eabi-gcc arm-none-eabi-g++ qemu-system-arm cc make; do
    command -v "$t" >/dev/null 2>&1 || die 69 "$t is missing (make deps)"
done
[ -f /usr/lib/picolibc/arm-none-eabi/picolibc.specs ] || die 69 "picolibc-arm-none-eabi is missing (make deps)"
printf '#include <type_traits>\n' | arm-none-eabi-g++ -x c++ -fsyntax-only - 2>/dev/null ||
    die 69 "libstdc++-arm-none-eabi-newlib is missing (tgx includes <type_traits>: make deps)"
[ -f "data/$scene.gltf" ] || die 64 "no scene data/$scene.gltf"
tgx=$(cd "$tgx" && pwd)
version=$(sed -n 's/^version=//p' "$tgx/library.properties" 2>/dev/null)
commit=$(git -C "$tgx" rev-parse HEAD 2>/dev/null || echo "${TGX_COMMIT:-unknown}")
sizes="160x128 240x240"
targets="m4f m0"
mkdir -p "$out"
echo "${version:-unknown} $commit $scene $tgx" >"$out/about.txt"

# --- our side: firmware, frames, errors ---
need=""
for t in $targets; do for z in $sizes; do
    s=$scene; [ "$z" = 160x128 ] || s=$scene-$z
    need="$need $out/$t/render-$s.elf $out/$t/host/render-$s"
    [ "$t" != m4f ] || need="$need $out/$t/render-float-$s.elf $out/$t/host/render-float-$s"
done; done
# shellcheck disable=SC2086
make -s --no-print-directory build/rel/tools/tgx_scene build/rel/tools/trace_cycles build/rel/tools/trace_log_buffer.so \
    build/rel/tools/strips_to_png build/rel/tools/frame_errors $need >/dev/null
SHELLRENDER_DATA=data build/rel/tools/tgx_scene "$scene" "$out/$scene.h" >/dev/null

jobfile=$out/jobs.txt
: >"$jobfile"
rows=$out/rows.txt
: >"$rows"
. tools/target/targets.sh
for t in $targets; do
    for z in $sizes; do
        s=$scene; [ "$z" = 160x128 ] || s=$scene-$z
        dir=$out/$t/frames-$s
        TGT_FIRMWARE=$out/$t sh tools/target/run_render.sh "$t" "$s" "$dir" >"$dir.table"
        # the cheapest integer method with no pixel over 0.5 levels, auto, and on the M4F the
        # float pipeline's (its firmware: render.c -DTGT_FLOAT_FRAMES)
        best=$(awk '$2 != "auto" && $2 != "f32" && $9 == 0 && (b == "" || $4 < n) { b = $2 " " $3; n = $4 } END { print b }' "$dir/report.txt")
        [ -n "$best" ] || die 70 "$t $s: no method keeps every pixel within 0.5 levels"
        # every float normalizer within the budget: their order in cycles is not their order in
        # instructions (VSQRT and VDIV take 14 cycles each), and the trace below counts both
        fl_all=
        [ ! -f "$out/$t/render-float-$s.elf" ] ||
            fl_all=$(awk '$2 == "f32" && $9 == 0 { printf "%s%s-%s", sep, $2, $3; sep = " " }' "$dir/report.txt")
        for k in "$best" "auto auto" $fl_all; do
            case $k in f32-*) k="f32 ${k#f32-}" ;; esac
            set -- $k
            f=$1 m=$2
            elf=$out/$t/one-$s-$f-$m.elf
            (tgt_select "$t" tgx_race && tgt_one_frame tgx_race "$s" "$f" "$m" "$elf" "$out/$t") || exit 70
            instr=$(awk -v f="$f" -v m="$m" '$2 == f && $3 == m { print $4 }' "$dir/report.txt")
            printf '%s %s ours %s-%s %s %s\n' "$t" "$z" "$f" "$m" "$instr" "$elf" >>"$rows"
            echo "$t $elf" >>"$jobfile"
        done
    done
done

# --- tgx's side ---
cxx_common="-std=gnu++17 --specs=picolibc.specs -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit
 -fno-math-errno -ffunction-sections -fdata-sections -Wall -Wextra -Wpedantic -Werror -include stdlib.h
 -isystem $tgx/src -Itools/target/common -DRACE_HEADER=\"$PWD/$out/$scene.h\""
for t in $targets; do
    eval_t "$t"
    rt="build/$t/tools/target/common/meter.o build/$t/tools/target/common/text.o build/$t/tools/target/common/freestanding.o build/$t/tools/target/common/stack.o
        build/$t/tools/target/boards/$board/runtime.o build/$t/tools/target/boards/arm_semihosting.o"
    for z in $sizes; do
        w=${z%x*} h=${z#*x}
        for opt in -O3 -O2 -Os; do for path in tri mesh3d; do
            copt=$opt; [ "$opt" != -O3 ] || copt="-O3 -funroll-loops" # as our raster cores (Makefile: TGT_OPT)
            m3=0; [ "$path" = tri ] || m3=1
            name=tgx-$z$opt-$path
            dir=$out/$t/$name
            mkdir -p "$dir"
            elf=$dir/tgx.elf
            if [ "$t" = m4f ]; then tiles=$h; else tiles="16 15 14 13 12 11 10 9 8"; fi
            built=
            for th in $tiles; do
                # shellcheck disable=SC2086
                arm-none-eabi-g++ $arch $copt $cxx_common -DFB_W="$w" -DFB_H="$h" -DTILE_H="$th" -DRACE_MESH3D=$m3 \
                    -c tools/bench/tgx_race.cpp -o "$dir/tgx_race.o"
                # shellcheck disable=SC2086
                if arm-none-eabi-g++ $arch --specs=picolibc.specs -nostdlib -Wl,--gc-sections \
                    -T "tools/target/boards/$board/$board.ld" -o "$elf" "$dir/tgx_race.o" $rt -lm -lc -lgcc 2>"$dir/link.txt"; then
                    built=$th
                    break
                fi
            done
            [ -n "$built" ] || die 70 "$t $z: tgx's harness fits no strip: $(tail -1 "$dir/link.txt")"
            # shellcheck disable=SC2086
            timeout 600 $qemu -kernel "$elf" >"$dir/target.txt" 2>&1 || die 70 "$t $name failed under qemu: $(tail -2 "$dir/target.txt")"
            grep -q '^done$' "$dir/target.txt" && grep -q '^calibrate - - 1000 2000$' "$dir/target.txt" ||
                die 70 "$t $name: no frame, or the meter read wrong: $(tail -2 "$dir/target.txt")"
            build/rel/tools/strips_to_png "$dir" <"$dir/target.txt"
            instr=$(awk '$1 == "count" { print $5 }' "$dir/target.txt")
            how=frame; [ "$built" = "$h" ] || how=${w}x$built-strips
            printf '%s %s tgx%s-%s %s %s %s\n' "$t" "$z" "$opt" "$path" "$how" "$instr" "$elf" >>"$rows"
            echo "$t $elf" >>"$jobfile"
        done; done
    done
done

# --- cycles: every frame's ELF under its core's model, $jobs at a time ---
xargs -P "$jobs" -L 1 sh "$0" --trace <"$jobfile" || die 70 "a cycle trace failed"

# --- the table ---
exec sh "$0" --print-table
