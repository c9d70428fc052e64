#!/bin/sh
# install_validator.sh [DIR] - Khronos's glTF-Validator (npm's
# gltf-validator, at the version below) into DIR/node_modules (default
# build/npm), for tools/gltf/validate_gltf.mjs; Node.js and npm first,
# from Debian (tools/install-deps.sh), where either command is missing.
# `make deps` runs it; it prints nothing when that version is there.
set -eu
version=2.0.0-dev.3.10
dir=${1:-build/npm}
grep -qs "\"version\": \"$version\"" "$dir/node_modules/gltf-validator/package.json" && exit 0
{ command -v node && command -v npm; } >/dev/null 2>&1 || sh tools/install-deps.sh nodejs npm
mkdir -p "$dir"
echo "install_validator: gltf-validator $version into $dir (npm)" >&2
npm install --prefix "$dir" --no-save --no-audit --no-fund --loglevel=error "gltf-validator@$version" >&2
