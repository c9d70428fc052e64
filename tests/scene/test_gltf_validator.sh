#!/bin/sh
# test_gltf_validator.sh - every scene the project ships or writes is valid
# glTF by Khronos's glTF-Validator (tools/gltf/validate_gltf.mjs, installed
# by `make deps`), and the loader refuses what the validator finds invalid:
# - data/ and tests/models/: no errors, and no warnings but those a copy of
#   a Khronos sample model carries as Khronos ships it (allowed below);
# - the procedural scenes as make_scenes writes them now: valid, and the
#   same bytes as data/'s (`make data` rewrites those);
# - tests/malformed/ and the glTF fuzzer's corpus and regressions: where
#   the validator finds an error, or cannot finish the file, `shellrender
#   scene` exits 65, unless every error is one the loader is lenient with
#   by design (below: it may then draw the file); where the validator finds
#   none, the file loads, or it is one of the loader's own limits below, and
#   is refused all the same (docs/input-limits.md has both lists).
set -eu
sr=${SHELLRENDER:-./shellrender}
modules=${GLTF_VALIDATOR:-build/npm}
gen=build/rel/tools/make_scenes
[ -x "$gen" ] || { echo "gltf validator: build $gen first (make $gen)"; echo "gltf validator: 0 passed, 1 failed"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "gltf validator: $*"; }

# warnings a file may carry: FILE CODE, as Khronos's sample models have them
allowed_warning() {
    case "$1 $2" in
    "data/RiggedSimple.gltf NODE_SKINNED_MESH_NON_ROOT") return 0 ;; # its skinned mesh under a rotated root
    esac
    return 1
}
# valid glTF that the loader refuses by its own limits (docs/input-limits.md)
loader_limit() {
    case "$(basename "$1")" in
    huge-positions.gltf) ;;        # positions of 3.4e38: no float camera frames them
    light-intensity-1e300.gltf) ;; # a light's colour past float's range
    mesh-1.0.gltf) ;;              # an index written 1.0, which tinygltf reads as no mesh
    nul-in-key.gltf) ;;            # a key holding \u0000, which tinygltf's JSON truncates
    yfov-10-rad.gltf | yfov-1e-30-rad.gltf) ;; # a perspective yfov outside (1e-4, pi)
    *) return 1 ;;
    esac
}

# errors the loader lets pass, drawing what the file holds
lenient_error() { # CODE POINTER
    case "$1" in
    ACCESSOR_VECTOR3_NON_UNIT) ;; # a NORMAL not of unit length: every normal is normalized as it is read
    ACCESSOR_MIN_MISMATCH | ACCESSOR_MAX_MISMATCH | ACCESSOR_ELEMENT_OUT_OF_MIN_BOUND | ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND) ;; # bounds come from the data
    NODE_PARENT_OVERRIDE) ;; # a node under two parents: drawn under each, within the instance budgets
    DUPLICATE_ELEMENTS) case "$2" in /nodes/*/children/* | /scenes/*/nodes/*) ;; *) return 1 ;; esac ;; # a child listed twice: the same
    *) return 1 ;;
    esac
}

# FILE...: the validator's report, in $work/report.txt
validate() {
    node tools/gltf/validate_gltf.mjs "$modules" "$@" >"$work/report.txt" || {
        bad "the validator did not run (exit $?; make deps installs it)"; return 1; }
}
# the files of $work/report.txt that are valid: no error, no warning but an allowed one
check_valid() {
    awk '/^[^ ].*: / { sub(/:[^:]*$/, ""); f = $0; next } { print f, $1, $2 }' "$work/report.txt" >"$work/issues.txt"
    while IFS= read -r line; do
        f=${line%%: *}
        case "${line#*: }" in
        "not validated: "*) bad "$f: the validator could not finish it: ${line#*: not validated: }"; continue ;;
        esac
        problems=""
        while read -r file sev code; do
            [ "$file" = "$f" ] || continue
            if [ "$sev" = W ] && allowed_warning "$f" "$code"; then continue; fi
            problems="$problems $sev:$code"
        done <"$work/issues.txt"
        if [ -z "$problems" ]; then ok; else bad "$f:$problems"; grep -A200 "^$f: " "$work/report.txt" | sed -n '2,/^[^ ]/p' | grep '^ ' | head -5; fi
    done <<EOF2
$(grep -a '^[^ ]' "$work/report.txt")
EOF2
}

# shipped scenes and test models
validate data/*.gltf data/*.glb tests/models/*.gltf tests/models/*.glb && check_valid
# the procedural scenes as written now
mkdir -p "$work/scenes"
"$gen" "$work/scenes" >/dev/null
for f in "$work"/scenes/*.gltf; do
    if cmp -s "$f" "data/$(basename "$f")"; then ok; else bad "data/$(basename "$f") is not what make_scenes writes now (make data)"; fi
done
validate "$work"/scenes/*.gltf && check_valid
# the malformed files and the fuzzer's: the validator's verdict against the
# loader's (a file without .gltf or .glb copied to one, as scene needs it)
mkdir -p "$work/inputs"
set --
for f in tests/malformed/*.gltf tests/malformed/*.glb tests/fuzz/corpus/gltf/* tests/fuzz/regressions/gltf/*; do
    case "$f" in
    *.gltf | *.glb) set -- "$@" "$f" ;;
    *) if [ "$(head -c 4 "$f")" = glTF ]; then e=glb; else e=gltf; fi
       cp "$f" "$work/inputs/$(basename "$f").$e"; set -- "$@" "$work/inputs/$(basename "$f").$e" ;;
    esac
done
if validate "$@"; then
    awk '/^[^ ].*: / { sub(/: [0-9]+ errors.*$/, ""); f = $0; next } $1 == "E" { print f "\t" $2 " " $3 }' "$work/report.txt" >"$work/errors.txt"
    while IFS= read -r line; do
        f=${line%%: *} verdict=${line#*: }
        shown=${f#"$work/inputs/"} # a copy: by the fuzzer's name
        rc=0
        "$sr" scene "$f" >/dev/null 2>"$work/err.txt" || rc=$?
        strict=$(awk -F '\t' -v f="$f" '$1 == f { print $2 }' "$work/errors.txt" | while read -r code at; do
            lenient_error "$code" "$at" || echo "$code"; done | sort -u | tr '\n' ' ')
        case "$verdict" in
        "0 errors,"*)
            if loader_limit "$f"; then
                if [ "$rc" = 65 ]; then ok; else bad "$shown: valid, one of the loader's limits, but scene exited $rc, not 65"; fi
            elif [ "$rc" = 0 ]; then ok
            else bad "$shown: valid glTF, refused (exit $rc): $(head -1 "$work/err.txt")"; fi ;;
        *" errors,"*)
            if [ "$rc" = 65 ] || { [ -z "$strict" ] && [ "$rc" = 0 ]; }; then ok
            else bad "$shown: invalid (${strict:-only errors the loader is lenient with}), but scene exited $rc"; fi ;;
        *)
            if [ "$rc" = 65 ]; then ok; else bad "$shown: $verdict, but scene exited $rc, not 65"; fi ;;
        esac
    done <<EOF2
$(grep -a '^[^ ]' "$work/report.txt")
EOF2
fi
echo "gltf validator: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
