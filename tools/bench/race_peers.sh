#!/bin/sh
# race_peers.sh [--tinygl DIR] [--portablegl DIR] [--rounds N] [--size LIST] [SCENE...]
# - our frame against the software renderers people reach for on a PC (issue
# 38): TinyGL's Gouraud frame (github:C-Chads/tinygl: DIR holds its include/
# and src/) and PortableGL's per-pixel Phong (github:rswinkle/PortableGL: DIR
# holds portablegl.h), each built here from the given source, none of it kept
# in this tree.  Each harness (tools/bench/race_tinygl.c, race_portablegl.c)
# draws the same mesh, camera, light and material as our frame, in one
# process, interleaved round by round, one thread each, back faces culled;
# ours is nrm_render's classical frame into sRGB8 and depth, its clear
# included.  SCENEs default to sphere-16k and big-triangles, sizes to
# 640x480,1024x1024, rounds to 21; medians.  Both run pinned to one CPU
# (RACE_CPU, default the last; taskset), as race_frames.sh.  The peers are
# built as their own makefiles build them, for this CPU (-O3 -march=native;
# TinyGL without OpenMP: one thread).  TINYGL_COMMIT and PORTABLEGL_COMMIT
# name the commits where DIR is not a git checkout.  `make race-peers
# TINYGL=DIR PORTABLEGL=DIR` builds our side first.  Exit 69, with one line,
# when a DIR lacks its files; 64 for a bad option.
set -eu
tinygl="" pgl="" rounds=21 sizes="640x480,1024x1024" scenes=""
usage="usage: race_peers.sh [--tinygl DIR] [--portablegl DIR] [--rounds N] [--size LIST] [SCENE...]"
while [ $# -gt 0 ]; do
    case "$1" in
    --tinygl|--portablegl|--rounds|--size)
        [ $# -ge 2 ] || { echo "race_peers: $1 needs a value: $usage" >&2; exit 64; }
        case "$1" in --tinygl) tinygl=$2 ;; --portablegl) pgl=$2 ;; --rounds) rounds=$2 ;; --size) sizes=$2 ;; esac
        shift 2 ;;
    -*) echo "race_peers: $1: $usage" >&2; exit 64 ;;
    *) scenes="$scenes $1"; shift ;;
    esac
done
scenes=${scenes:-sphere-16k big-triangles}
[ -n "$tinygl$pgl" ] || { echo "race_peers: give --tinygl DIR, --portablegl DIR or both: $usage" >&2; exit 64; }
if [ -n "$tinygl" ] && ! { [ -f "$tinygl/include/GL/gl.h" ] && [ -f "$tinygl/src/ztriangle.c" ]; }; then
    echo "race_peers: $tinygl: not TinyGL's source (include/GL/gl.h, src/ztriangle.c)" >&2
    exit 69
fi
if [ -n "$pgl" ] && [ ! -f "$pgl/portablegl.h" ]; then
    echo "race_peers: $pgl: not PortableGL's source (portablegl.h)" >&2
    exit 69
fi
[ -f lib/libnormal.a ] && [ -f build/rel/libcli.a ] || { echo "race_peers: build our side first (make race-peers)" >&2; exit 69; }
cc=${CC:-cc}
libs=${LINK_LIBS:--Wl,--as-needed -ltinygltf -lstdc++ -lpng -lOpenEXRCore -lcjson -lm}
ours="-std=c11 -D_DEFAULT_SOURCE -O2 -Wall -Wextra -Wpedantic -Werror -Ilib -Icli -Itools" # the peers' headers as -isystem: their warnings are not ours
out=build/peers
mkdir -p "$out/tinygl"
commit() { # DIR VAR: DIR's own checkout's commit, else $VAR, else "unknown"
    { [ -e "$1/.git" ] && git -C "$1" rev-parse --short=12 HEAD 2>/dev/null; } || eval "echo \${$2:-unknown}"
}
if [ -n "$tinygl" ]; then
    for f in "$tinygl"/src/*.c; do # its src/Makefile's objects, its config.mk's flags less -fopenmp
        $cc -O3 -std=c99 -DNDEBUG -march=native -Wno-unused-function -w -I"$tinygl/include" -c "$f" -o "$out/tinygl/$(basename "$f" .c).o"
    done
    # shellcheck disable=SC2086
    $cc $ours -isystem "$tinygl/include" tools/bench/race_tinygl.c tools/bench/race_peer.c "$out"/tinygl/*.o build/rel/libcli.a lib/libnormal.a $libs -o "$out/race_tinygl"
fi
if [ -n "$pgl" ]; then
    # shellcheck disable=SC2086
    $cc $ours -O3 -march=native -isystem "$pgl" tools/bench/race_portablegl.c tools/bench/race_peer.c build/rel/libcli.a lib/libnormal.a $libs -o "$out/race_portablegl"
fi
pin=""
if command -v taskset >/dev/null 2>&1; then
    pin="taskset -c ${RACE_CPU:-$(($(nproc) - 1))}"
fi
export SHELLRENDER_DATA=${SHELLRENDER_DATA:-data}
[ -z "$tinygl" ] || echo "# TinyGL $(commit "$tinygl" TINYGL_COMMIT) (C-Chads/tinygl), Gouraud per vertex"
[ -z "$pgl" ] || echo "# $(sed -n 's/^\(PortableGL [0-9.]*\).*/\1/p' "$pgl/portablegl.h" | head -1) $(commit "$pgl" PORTABLEGL_COMMIT) (rswinkle/PortableGL), Phong per pixel"
for s in $scenes; do
    for z in $(echo "$sizes" | tr ',' ' '); do
        # shellcheck disable=SC2086
        [ -z "$tinygl" ] || $pin "$out/race_tinygl" "$s" "$z" "$rounds"
        # shellcheck disable=SC2086
        [ -z "$pgl" ] || $pin "$out/race_portablegl" "$s" "$z" "$rounds"
    done
done
