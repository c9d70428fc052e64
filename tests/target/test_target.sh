#!/bin/sh
# test_target.sh TARGET - the costs and the integer pipeline on an emulated
# target (m0, rv32 or m4f; make check runs it for every target whose tools
# are installed, after `make firmware-TARGET`).
# The costs program runs to its end with its meter exact (the
# 2000-instruction loop reads 2000; on the M4F the float program too), and
# the committed table data/targets/TARGET.costs is its output (run_costs.sh
# --raw --cycles: instructions and every model's cycles, traced in seconds).  For
# sphere-coarse, cube-hard and mixed-curvature at 160x128, and
# mixed-curvature at 240x240: the firmware's frames, every method and
# format, are the host twin's byte for byte (run_render.sh), its stack
# stays short of .bss (and its deepest is printed), and its
# classical q2.13 frame is render --pipeline integer's PNG byte for byte
# (on the M4F also the float firmware's taylor frame render --pipeline fpu's).
# On mixed-curvature, --method auto at 0.5 levels, planned from this
# target's table in its cycles (the Makefile's TGT_PLAN): every pixel within 0.5 levels of the exact model (and
# on five more scenes, drawn by the host build; and at 0.25, 2 and 8 levels
# on three; the plan as it picks a span's kernel and as bake settles it).
# Its frame's instructions over those of the cheapest single
# method that meets the budget at every pixel are printed, not enforced;
# where make bench-targets measured cycles, the same in each model's cycles.
# profile.sh --cycles's report of sphere-coarse adds up, and has the frame's
# per-span instructions.  run_scene.sh runs a scene from outside data/ the
# same way, and refuses what its firmware cannot hold.
set -u
. tools/target/targets.sh
tgt_select "${1:-}" test_target
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "$tgt_label: $*"; fail=$((fail + 1)); }
mkdir -p "build/$tgt"
if (sh tools/target/run_costs.sh "$tgt" >"build/$tgt/costs.table" 2>"build/$tgt/costs.err"); then ok; else bad "costs: $(cat "build/$tgt/costs.err")"; fi
if (sh tools/target/run_costs.sh "$tgt" --raw --cycles >"build/$tgt/costs.measured" 2>"build/$tgt/costs.err") &&
    cmp -s "build/$tgt/costs.measured" "$tgt_table"; then ok
else bad "$tgt_table is not this firmware's costs (make target-costs): $(cat "build/$tgt/costs.err")"; fi
for scene in sphere-coarse cube-hard mixed-curvature mixed-curvature-240x240; do
    dir=build/$tgt/frames-$scene size=160x128 name=$scene
    case $scene in *-240x240) size=240x240 name=${scene%-240x240} ;; esac
    if (sh tools/target/run_render.sh "$tgt" "$scene" "$dir" >"$dir.table" 2>"$dir.err"); then ok; else bad "$scene: $(cat "$dir.err")"; continue; fi
    ./shellrender render "$name" --pipeline integer --size "$size" -o "$dir/render.png" >/dev/null &&
        cmp -s "$dir/render.png" "$dir/q2.13-classical.png" && ok || bad "$scene: render --pipeline integer --size $size differs from the firmware"
    if [ -f "$dir/f32-taylor.png" ]; then # the float firmware (a board with an FPU)
        ./shellrender render "$name" --pipeline fpu --method taylor --size "$size" -o "$dir/render-fpu.png" >/dev/null &&
            cmp -s "$dir/render-fpu.png" "$dir/f32-taylor.png" && ok || bad "$scene: render --pipeline fpu --size $size differs from the firmware"
    fi
done
# the stack's peak (render.c's stack records, which run_render.sh holds below their room): a record a firmware,
# each over 1 KB, not all the same (the scenes' kernels go to different depths), and the deepest printed
deep=$(cat build/"$tgt"/frames-sphere-coarse/target.txt build/"$tgt"/frames-cube-hard/target.txt \
    build/"$tgt"/frames-mixed-curvature/target.txt build/"$tgt"/frames-mixed-curvature-240x240/target.txt 2>/dev/null |
    awk '$1 == "stack" { n++; if ($4 < 1024) low = 1; if (n > 1 && $4 != p0) varied = 1; if (n == 1) p0 = $4
                         if ($4 > p) { p = $4; r = $5 } }
         END { if (n >= 4 && !low && varied) print p, r }')
if [ -n "$deep" ]; then ok; echo "$tgt_label: the frames' stack reached ${deep% *} of its ${deep#* } bytes"
else bad "a stack record missing, under 1 KB, or all of them the same: the stack's paint sees nothing"; fi
# profile.sh --cycles on sphere-coarse's q2.13 newton-2 frame: its functions' cycles add up to its total, and some
# instructions ran once a span (the count line's spans); a bad option is exit 64
if [ -x build/rel/tools/trace_cycles ]; then
    p=build/$tgt/profile-sphere-coarse.txt
    if sh tools/target/profile.sh "$tgt" sphere-coarse q2.13 newton-2 --cycles >"$p" 2>"$p.err" &&
        awk '$1 == "count" { spans = $6 } /^profile:/ { total = $2 } /^by function:/ { f = 1; next }
             /^by execution/ { f = 0; e = 1; next } f && $1 ~ /^[0-9]+$/ { sum += $1 } e && $1 == spans { per_span = 1 }
             END { exit !(total > 0 && sum == total && per_span) }' "$p"; then ok
    else bad "profile.sh --cycles: no total, functions that miss it or no instructions run once a span: $(tail -n 3 "$p" "$p.err")"; fi
fi
if sh tools/target/profile.sh "$tgt" sphere-coarse q2.13 newton-2 --nope >/dev/null 2>&1; then bad "profile.sh took a bad option"
else [ $? -eq 64 ] && ok || bad "profile.sh: a bad option is not exit 64"; fi
r=build/$tgt/frames-mixed-curvature/report.txt
if [ -f "$r" ]; then
    verdict=$(awk '
        $2 == "auto" { auto = $4; over = $9; worst = $6 }
        $2 != "auto" && $2 != "f32" && $9 > 0 { seen_over = 1 }
        $2 != "auto" && $2 != "f32" && $9 == 0 && (best == "" || $4 < best) { best = $4; name = $2 " " $3 }
        END { if (auto == "") print "no auto frame";
              else if (over != 0 || worst > 0.5) print "auto: " over " pixels over 0.5 levels (worst " worst ")";
              else if (!seen_over) print "no method shows an error over 0.5 levels: the measure sees nothing";
              else if (best == "") print "ok, and no single method meets 0.5 levels everywhere";
              else printf "ok %.3f of %s\n", auto / best, name }' "$r")
    case $verdict in ok*) ok; echo "$tgt_label: auto on mixed-curvature, 0.5 lv everywhere, ${verdict#ok } instructions";; *) bad "$verdict";; esac
    # and in cycles, where run_render.sh --cycles (make bench-targets) measured this firmware
    c=build/$tgt/frames-mixed-curvature/cycles.txt
    if [ -f "$c" ] && [ "$c" -nt "build/$tgt/render-mixed-curvature.elf" ]; then
        tgt_auto_ratio "$r" "$c" | awk -v l="$tgt_label" '$1 != "instructions" { printf "%s: auto on mixed-curvature, 0.5 lv everywhere, %s of %s %s %s cycles\n", l, $2, $3, $4, $1 }'
    fi
fi
# auto's budget on more scenes, from the same plan (frame_errors draws with the host build, byte for byte the
# target's): the plan as it picks a span's kernel (its bounds) and as bake settles it
for scene in sphere-coarse cube-hard torus sphere-fine big-triangles; do
    SHELLRENDER_DATA=${SHELLRENDER_DATA:-data} build/rel/tools/frame_errors "$scene" 160x128 0.5 "$tgt_table" 0.5lv "$tgt" >"build/$tgt/errors.txt"
    for kind in plan auto; do
        line=$(grep "^error $kind" "build/$tgt/errors.txt")
        set -- $line
        if [ "${8:-x}" = 0 ] && awk -v w="${4:-9}" 'BEGIN { exit !(w <= 0.5) }'; then ok; else bad "$scene: $kind over 0.5 levels: $line"; fi
    done
done
# other budgets: the plan's bounds must hold at each (a bound that went wrong once let a
# kernel 54 levels off into big-triangles' plan)
for tol in 0.25 2 8; do
    for scene in big-triangles mixed-curvature sphere-coarse; do
        SHELLRENDER_DATA=${SHELLRENDER_DATA:-data} build/rel/tools/frame_errors "$scene" 160x128 "$tol" "$tgt_table" "${tol}lv" "$tgt" >"build/$tgt/errors.txt"
        for kind in plan auto; do
            line=$(grep "^error $kind" "build/$tgt/errors.txt")
            set -- $line
            if [ "${8:-x}" = 0 ] && awk -v w="${4:-99}" -v t="$tol" 'BEGIN { exit !(w <= t) }'; then ok; else bad "$scene: $kind over $tol levels: $line"; fi
        done
    done
done
# run_scene.sh on a scene from outside data/ (Khronos's Box.glb, copied under a name with a space and a dot):
# its firmware's frames are its twin's (run_render.sh), the classical q2.13 frame is render --pipeline
# integer's, auto is within 0.5 levels; a scene over the firmware's 512 vertices is exit 65 naming it and
# leaving no baked scene, an unreadable one 66, a bad --size 64
u=build/$tgt/user-scene
rm -rf "$u" build/scenes/"$tgt"/*my_box_v2* build/scenes/"$tgt"/host/*my_box_v2* && mkdir -p "$u" && cp tests/models/Box.glb "$u/my box.v2.glb"
f=build/scenes/$tgt/frames-my_box_v2-240x240
if sh tools/target/run_scene.sh "$tgt" "$u/my box.v2.glb" --size 240x240 >"$u/table.txt" 2>"$u/err.txt"; then ok
else bad "run_scene.sh on Box.glb: $(tail -n 2 "$u/err.txt")"; fi
./shellrender render "$u/my box.v2.glb" --pipeline integer --size 240x240 -o "$u/render.png" >/dev/null 2>&1 &&
    cmp -s "$u/render.png" "$f/q2.13-classical.png" && ok || bad "run_scene.sh: its q2.13 classical frame is not render --pipeline integer's"
awk '$1 == "auto" { n++; if ($NF == 0 && $(NF - 3) <= 0.5) good++ } END { exit !(n == 1 && good == 1) }' "$u/table.txt" && ok ||
    bad "run_scene.sh: no auto row within 0.5 levels: $(grep '^auto' "$u/table.txt")"
sh tools/target/run_scene.sh "$tgt" data/sphere-16k.gltf >/dev/null 2>"$u/err.txt"
[ $? -eq 65 ] && grep -q 'sphere-16k.gltf: .* vertices' "$u/err.txt" && [ ! -e build/scenes/"$tgt"/scene-sphere-16k-160x128.c ] && ok ||
    bad "run_scene.sh: a scene over 512 vertices is not exit 65 naming it, or left its bake: $(cat "$u/err.txt")"
sh tools/target/run_scene.sh "$tgt" "$u/none.gltf" >/dev/null 2>&1; [ $? -eq 66 ] && ok || bad "run_scene.sh: a missing file is not exit 66"
sh tools/target/run_scene.sh "$tgt" "$u/my box.v2.glb" --size 12 >/dev/null 2>&1; [ $? -eq 64 ] && ok || bad "run_scene.sh: --size 12 is not exit 64"
sh tools/target/run_scene.sh "$tgt" "$u/my box.v2.glb" --mhz=0 >/dev/null 2>&1; [ $? -eq 64 ] && ok || bad "run_scene.sh: --mhz=0 is not exit 64"
# --mhz=F: the frames a second at F MHz, F / 48 of the 48 MHz column's
fps() { sh tools/target/run_render.sh "$tgt" sphere-coarse "build/$tgt/frames-sphere-coarse" "$@" | awk '$1 == "q2.13" && $2 == "classical" { print $5 }'; }
a=$(fps) b=$(fps --mhz=96)
awk -v a="$a" -v b="$b" 'BEGIN { exit !(a > 0 && b > 1.99 * a && b < 2.01 * a) }' && ok || bad "run_render.sh --mhz=96: $b fps where 48 MHz makes $a"
echo "$tgt_label: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
