#!/bin/sh
# test_gltf_validator.sh - every scene the project ships or writes is valid
# glTF by Khronos's glTF-Validator (tools/gltf/validate_gltf.mjs, installed
# by `make deps`), and the loader refuses what the validator finds invalid:
# - data/ and tests/models/: no errors, and no warnings but those a copy of
#   a Khronos sample model carries as Khronos ships it (allowed below);
# - the procedural scenes as make_scenes writes them now: valid, and the
#   same bytes as data/'s (`make data` rewrites those);
# - tests/malformed/, the glTF fuzzer's corpus and regressions, and 1000
#   mutations of the scenes (tests/scene/mutate_gltf.mjs, seed 1): where
#   the validator finds an error, or cannot finish the file, `shellrender
#   scene` exits 65, unless every error is one the loader is lenient with
#   by design (below: it may then draw the file); where the validator finds
#   none, the file loads, or the loader refuses it by one of its own rules
#   below (exit 65; docs/input-limits.md has both lists).
set -eu
sr=${SHELLRENDER:-./shellrender}
modules=${GLTF_VALIDATOR:-build/npm}
gen=build/rel/tools/make_scenes
MUTATIONS=${MUTATIONS:-1000}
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
# valid glTF that the loader refuses by its own rules (docs/input-limits.md),
# by the message it refuses it with
loader_rule() {
    case "$1" in
    *"positions reach"*) ;;                       # positions no float camera frames
    *"has a colour, intensity, position or direction that is not finite"* | \
        *"has a material with a colour or shininess that is not finite"* | *"has a position or a normal that is not finite"* | \
        *"is placed by node transforms past float's range"*) ;; # values past float's range
    *"written with a fraction or an exponent"*) ;; # an index written 0.0, which tinygltf reads as none
    *"\\u0000"*) ;;                               # a string holding \u0000, which tinygltf's JSON truncates
    *"a perspective camera needs 1e-4 <= yfov < pi"*) ;;
    *"material extras.phong"*) ;;                 # this project's own material extras, malformed
    *"not one of glTF's values for it"*) ;;       # an enum value glTF lists none of (the validator warns)
    *"has no valid buffer view"* | *"invalid bufferView"*) ;; # an accessor without a view (zeros) where data is read
    *"not a multiple of 3"*) ;;                   # a triangle list cut short (the validator warns)
    *"has no triangles to draw"* | *"has no POSITION"*) ;; # nothing to draw (the validator warns)
    *) return 1 ;;
    esac
}

# errors the loader lets pass by design, drawing what the file holds
# (docs/input-limits.md): CODE POINTER
lenient_error() {
    case "$1 $2" in
    "ACCESSOR_VECTOR3_NON_UNIT "*) ;; # every normal is normalized as it is read
    "ACCESSOR_MIN_MISMATCH "* | "ACCESSOR_MAX_MISMATCH "* | "ACCESSOR_ELEMENT_OUT_OF_M"* | \
        "MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS "* | *" /accessors/"*/min* | *" /accessors/"*/max*) ;; # min and max are not read
    "NODE_PARENT_OVERRIDE "* | "SCENE_NON_ROOT_NODE "* | "DUPLICATE_ELEMENTS /nodes/"*/children/* | \
        "DUPLICATE_ELEMENTS /scenes/"*/nodes/*) ;; # a node reached twice is drawn each time, within the budgets
    "NODE_MATRIX_NON_TRS "*) ;; # an affine matrix that is no T R S (a shear): drawn as given; one not affine is refused
    "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT "*/attributes/POSITION | \
        "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT "*/attributes/NORMAL | "UNDECLARED_EXTENSION "*) ;; # integers read as KHR_mesh_quantization's
    "MESH_PRIMITIVE_ACCESSOR_UNALIGNED "* | "MESH_PRIMITIVE_ACCESSOR_WITHOUT_BYTESTRIDE "* | "BUFFER_VIEW_TARGET_OVERRIDE "* | \
        "BUFFER_VIEW_INVALID_BYTE_STRIDE "* | \
        "UNSATISFIED_DEPENDENCY /accessors/"*/byteOffset) ;; # bytes copied out whatever their alignment or use
    "ACCESSOR_NON_CLAMPED "*/attributes/COLOR_* | "VALUE_NOT_IN_RANGE /materials/"*/baseColorFactor/* | \
        "VALUE_NOT_IN_RANGE /extensions/KHR_lights_punctual/lights/"*/color/*) ;; # vertex colours unread, colours past 1 as given
    "TYPE_MISMATCH /"*/name) ;; # a name only labels a message
    "EMPTY_ENTITY /scenes") ;; # no scene: every root node is drawn
    "EMPTY_ENTITY /samplers" | "EMPTY_ENTITY /textures" | "EMPTY_ENTITY /images" | "EMPTY_ENTITY /animations" | \
        "EMPTY_ENTITY /skins") ;; # an empty list of what is not read
    *" /extensionsUsed"* | *" /extensionsRequired"* | "UNUSED_EXTENSION_REQUIRED "*) ;; # the declarations are not read
    "MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT "*) ;; # NORMAL against POSITION is checked ("N normals for M positions"), the rest unread
    "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT "*/attributes/COLOR_* | \
        "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT "*/attributes/TEXCOORD_*) ;; # attributes not read
    *" /cameras/"*/orthographic* | *" /cameras/"*/perspective/aspectRatio) ;; # not read: a perspective camera, the frame's aspect
    "VALUE_NOT_IN_RANGE /cameras/"*/perspective/zfar) ;; # zfar 0: none, an infinite projection
    "CAMERA_"*) ;; # a camera the scene is not drawn from is not read; the one it is, is checked (yfov, znear < zfar)
    "ACCESSOR_TOTAL_OFFSET_ALIGNMENT "* | "ACCESSOR_OFFSET_ALIGNMENT "*) ;; # checked where read ("not aligned to its 4-byte"); unread attributes are not
    "EMPTY_ENTITY /scenes/"*/nodes) ;; # a scene with nothing in it (the default one: nothing to draw, refused)
    "ACCESSOR_SPARSE_INDICES_NON_INCREASING "*) ;; # sparse values applied in order, the last one kept
    "ACCESSOR_TOO_LONG "*) ;; # checked where read (\"runs past its buffer view\"); a texture coordinate is not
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
# FILE...: the validator's verdict on each against the loader's
against_loader() {
    validate "$@" || return 0
    awk '/^[^ ].*: / { sub(/: [0-9]+ errors.*$/, ""); f = $0; next } $1 == "E" { print f "\t" $2 " " $3 }' "$work/report.txt" >"$work/errors.txt"
    while IFS= read -r line; do
        f=${line%%: *} verdict=${line#*: }
        shown=${f#"$work/inputs/"} # a copy or a mutation: by its own name
        rc=0
        "$sr" scene "$f" >/dev/null 2>"$work/err.txt" || rc=$?
        strict=$(awk -F '\t' -v f="$f" '$1 == f { print $2 }' "$work/errors.txt" | while read -r code at; do
            lenient_error "$code" "$at" || echo "$code"; done | sort -u | tr '\n' ' ')
        case "$verdict" in
        "0 errors,"*)
            if [ "$rc" = 0 ] || { [ "$rc" = 65 ] && loader_rule "$(head -1 "$work/err.txt")"; }; then ok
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
}

# the malformed files and the fuzzer's (a file without .gltf or .glb copied
# to one, as scene needs it)
mkdir -p "$work/inputs/mutations"
set --
for f in tests/malformed/*.gltf tests/malformed/*.glb tests/fuzz/corpus/gltf/* tests/fuzz/regressions/gltf/*; do
    case "$f" in
    *.gltf | *.glb) set -- "$@" "$f" ;;
    *) if [ "$(head -c 4 "$f")" = glTF ]; then e=glb; else e=gltf; fi
       cp "$f" "$work/inputs/$(basename "$f").$e"; set -- "$@" "$work/inputs/$(basename "$f").$e" ;;
    esac
done
against_loader "$@"
# mutations of the scenes with embedded buffers, a third of them as GLB, the
# same ones on every run
node tests/scene/mutate_gltf.mjs 1 "$MUTATIONS" "$work/inputs/mutations" data/cube-hard.gltf data/sphere-coarse.gltf \
    data/BoxVertexColors.gltf data/Box.glb tests/models/Cameras.gltf tests/models/SimpleSparseAccessor.gltf tests/models/BoxQuantized.gltf \
    tests/models/StripsAndFans.gltf tests/models/TriangleWithoutIndices.gltf
against_loader "$work"/inputs/mutations/*
echo "gltf validator: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
