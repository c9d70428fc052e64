#!/bin/sh
# run_scene.sh TARGET FILE [--size WxH] [--cycles] [--mhz=F] - any glTF scene on an
# emulated target (m0, rv32 or m4f: targets.sh), as run_render.sh runs
# data/'s: FILE baked at WxH (default 160x128) with auto's plan at 0.5
# levels from the target's table (the Makefile's TGT_PLAN), into
# build/scenes/TARGET/scene-NAME-WxH.c (NAME: FILE's base name, other
# characters than letters, digits, - and _ as _); its firmware and host twin
# built there (the Makefile's FIRMWARE_RULES); then run_render.sh's table:
# every method and format, and auto, with instructions (with --cycles,
# cycles and frames a second at the target's clocks), the host twin byte for
# byte, and each frame's error against the exact model measured on FILE;
# --mhz=F adds frames a second at your chip's clock (run_render.sh).
# The frames are PNGs in build/scenes/TARGET/frames-NAME-WxH/.
# The firmware holds at most MAX_VERTICES vertices and MAX_WIDTH columns
# (tools/target/common/render.c: 512 and 240); a larger scene is refused.
# Exit: 64 usage, 65 a scene bake refuses (its line names FILE) or that does
# not fit, 66 FILE unreadable, 69 a tool missing (make deps), 70 a build or
# run that failed.
set -eu
usage="usage: run_scene.sh TARGET FILE [--size WxH] [--cycles] [--mhz=F]"
size=160x128 cycles='' mhz=''
tgt_arg='' file=''
while [ $# -gt 0 ]; do
    case $1 in
    -h | --help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --size) [ $# -ge 2 ] || { echo "run_scene: --size needs WxH: $usage" >&2; exit 64; }
        size=$2; shift 2 ;;
    --size=*) size=${1#--size=}; shift ;;
    --cycles) cycles=--cycles; shift ;;
    --mhz=*) mhz=$1; shift ;; # checked below, before the bake
    -*) echo "run_scene: $1: unknown option: $usage" >&2; exit 64 ;;
    *) if [ -z "$tgt_arg" ]; then tgt_arg=$1; elif [ -z "$file" ]; then file=$1
       else echo "run_scene: $1: one scene at a time: $usage" >&2; exit 64; fi
       shift ;;
    esac
done
[ -n "$file" ] || { echo "run_scene: $usage" >&2; exit 64; }
. tools/target/targets.sh
tgt_select "$tgt_arg" run_scene
[ -z "$mhz" ] || tgt_check_mhz run_scene "${mhz#--mhz=}"
case $size in
[1-9]*x[1-9]*) w=${size%x*} h=${size#*x} ;;
*) w='' h='' ;;
esac
case $w$h in
'' | *[!0-9]*) echo "run_scene: --size $size: not WxH: $usage" >&2; exit 64 ;;
esac
if [ ! -f "$file" ] || [ ! -r "$file" ]; then echo "run_scene: $file: cannot open" >&2; exit 66; fi
tgt_need_build run_scene
tgt_need_run run_scene
name=$(basename "$file" | sed 's/\.gltf$//; s/\.glb$//; s/[^A-Za-z0-9_-]/_/g')
id=${name:-scene}-$size # run_render.sh reads the size from the suffix
fw=build/scenes/$tgt
mkdir -p "$fw"
make -s --no-print-directory shellrender build/rel/tools/strips_to_png build/rel/tools/frame_errors >/dev/null ||
    { echo "run_scene: cannot build shellrender and the host tools (make)" >&2; exit 70; }
rc=0
baked=$(./shellrender bake "$file" --size "$size" --costs "$tgt_table" --target "$tgt" --tolerance 0.5lv --json \
    -o "$fw/scene-$id.c") || rc=$?
[ "$rc" = 0 ] || exit "$rc" # bake's one line names the file: 64 a size out of range, 65 a scene it refuses, 66
fits=$(echo "$baked" | sed -n 's/.*"width":\([0-9]*\).*"vertices":\([0-9]*\).*/\1 \2/p')
case $fits in
*' '*) ;;
*) echo "run_scene: $file: bake printed no size and vertex count" >&2; exit 70 ;;
esac
# the firmware's own limits, read from its source
max_w=$(sed -n 's/^#define MAX_WIDTH \([0-9][0-9]*\).*/\1/p' tools/target/common/render.c)
max_v=$(sed -n 's/^#define MAX_VERTICES \([0-9][0-9]*\).*/\1/p' tools/target/common/render.c)
if [ -z "$max_w" ] || [ -z "$max_v" ]; then
    echo "run_scene: no MAX_WIDTH or MAX_VERTICES in tools/target/common/render.c" >&2
    exit 70
fi
if [ "${fits% *}" -gt "$max_w" ] || [ "${fits#* }" -gt "$max_v" ]; then
    echo "run_scene: $file: ${fits#* } vertices, ${fits% *} columns: the firmware holds at most $max_v and $max_w" >&2
    rm -f "$fw/scene-$id.c"
    exit 65
fi
elves="$fw/render-$id.elf $fw/host/render-$id"
[ -z "$tgt_libc" ] || elves="$elves $fw/render-float-$id.elf $fw/host/render-float-$id"
# shellcheck disable=SC2086
make -s --no-print-directory $elves >"$fw/build-$id.log" 2>&1 ||
    { echo "run_scene: cannot build $file's firmware for $tgt: $(tail -n 1 "$fw/build-$id.log")" >&2; exit 70; }
# shellcheck disable=SC2086 # each option empty or one word
TGT_FIRMWARE=$fw TGT_SCENE_FILE=$file sh tools/target/run_render.sh "$tgt" "$id" "$fw/frames-$id" $cycles $mhz
