#!/bin/sh
# test_install.sh - `make install` into a scratch DESTDIR, then build the
# README's embedding example against the installed copy through pkg-config.
set -eu
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
prefix=/opt/libnormal
MAKEFLAGS= make -s install DESTDIR="$dest" PREFIX="$prefix" >/dev/null
export PKG_CONFIG_SYSROOT_DIR="$dest" PKG_CONFIG_PATH="$dest$prefix/lib/pkgconfig"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror tests/embed_example.c $(pkg-config --cflags --libs libnormal) -o "$dest/example"
got=$("$dest/example")
want="0.600000024 0.800000012 0"
if [ "$got" = "$want" ]; then echo "install: 1 passed, 0 failed"; else
    echo "install: example printed '$got', expected '$want'"; echo "install: 0 passed, 1 failed"; exit 1; fi
