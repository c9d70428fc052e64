#!/bin/sh
# check_layers.sh - the library's includes run one way (docs/architecture.md):
#  - lib/nrm/, the public headers, include only each other, and declare no
#    name ending in '_' (the internal mark) unless they #undef it again;
#  - a module includes another's internal headers only if that one is lower
#    in the order simd, normalize, span, fixed, reference, error, methods,
#    plan, fxraster, flraster, scene, raster (lib/status.c and nrm/ are below all);
#  - inside lib/raster the stages run crew, 1_setup, 2_bin, 3_pass1,
#    4_pass2, 5_shade, 6_output: a stage includes only its own and earlier
#    stages' headers, and the frame's (raster_internal.h, at the root, which
#    the frame's own files raster.c and framebuffer.c share with every stage).
# Prints "layers: N passed, M failed".
set -u
cd "$(dirname "$0")/../.."
modules="simd normalize span fixed reference error methods plan fxraster flraster scene raster"
stages="crew 1_setup 2_bin 3_pass1 4_pass2 5_shade 6_output"
rank() { # WORDLIST NAME: NAME's place in WORDLIST (1..), 0 if absent
    i=0; for w in $1; do i=$((i + 1)); [ "$w" = "$2" ] && { echo $i; return; }; done; echo 0
}
fail=0 pass=0
bad() { echo "layers: $*"; fail=$((fail + 1)); }
for f in $(git ls-files 'lib/*.c' 'lib/*.h'); do
    rel=${f#lib/}
    mod=${rel%%/*}
    [ "$mod" = "$rel" ] && mod=root
    for inc in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
        imod=${inc%%/*}
        [ "$imod" = "$inc" ] && continue # a file beside it
        if [ "$mod" = nrm ]; then
            [ "$imod" = nrm ] || bad "$f: the public header includes $inc"
            continue
        fi
        [ "$imod" = nrm ] && continue
        if [ "$mod" = raster ] && [ "$imod" = raster ]; then
            sub=$(echo "$rel" | cut -d/ -f2); isub=$(echo "$inc" | cut -d/ -f2)
            case $sub in *.c|*.h) sub=root;; esac
            case $isub in *.c|*.h) isub=root;; esac
            [ "$sub" = root ] && continue  # the frame sees every stage
            [ "$isub" = root ] && continue # every stage sees the frame's header
            rs=$(rank "$stages" "$sub"); ri=$(rank "$stages" "$isub")
            if [ "$rs" -eq 0 ] || [ "$ri" -eq 0 ]; then bad "$f: $inc: a raster folder not in the stage list"
            elif [ "$ri" -gt "$rs" ]; then bad "$f: stage $sub includes the later stage's $inc"; fi
            continue
        fi
        rm_=$(rank "$modules" "$mod"); ri=$(rank "$modules" "$imod")
        if [ "$rm_" -eq 0 ] || [ "$ri" -eq 0 ]; then bad "$f: $inc: a module not in the order"
        elif [ "$ri" -gt "$rm_" ]; then bad "$f: $mod includes the higher module's $inc"; fi
    done
done
failed=0
if [ "$fail" -eq 0 ]; then pass=1; else failed=1; fi
# public headers: no internal names left defined
n0=$fail
for h in lib/nrm/*.h; do
    # the header without its comments, macros unexpanded; a pasted prefix (NRM_##ID) is no name
    code=$(${CC:-cc} -fpreprocessed -dD -E -P -x c "$h" 2>/dev/null | sed 's/[A-Za-z0-9_]* *## *[A-Za-z0-9_]*//g')
    for name in $(printf '%s\n' "$code" | grep -oE '\b(nrm|NRM)_[A-Za-z0-9_]*_\b' | sort -u); do
        grep -qE "^[[:space:]]*#[[:space:]]*undef[[:space:]]+$name\b" "$h" || bad "$h: internal name $name in a public header"
    done
done
if [ "$fail" -eq "$n0" ]; then pass=$((pass + 1)); else failed=$((failed + 1)); fi
echo "layers: $pass passed, $failed failed"
[ "$failed" -eq 0 ]
