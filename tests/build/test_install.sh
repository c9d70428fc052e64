#!/bin/sh
# test_install.sh - `make install` into a scratch DESTDIR, then: the README's
# embedding example builds against the installed copy through pkg-config; the
# installed shellrender, run from another directory, finds its scenes under
# its own prefix (and the targets' cost tables) and prints its version; the man page is there; and
# `make uninstall` leaves nothing behind, not even an empty directory.
set -eu
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
prefix=/opt/libnormal
pass=0; fail=0
check() { # WHAT CONDITION...
    what=$1; shift
    if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "install: $what failed"; fi
}
MAKEFLAGS= make -s install DESTDIR="$dest" PREFIX="$prefix" >/dev/null
export PKG_CONFIG_SYSROOT_DIR="$dest" PKG_CONFIG_PATH="$dest$prefix/lib/pkgconfig"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror tests/build/embed_example.c $(pkg-config --cflags --libs libnormal) -o "$dest/example"
check "the embedding example" test "$("$dest/example")" = "0.600000024 0.800000012 0"
bin="$dest$prefix/bin/shellrender"
out=$(cd "$dest" && env -u SHELLRENDER_DATA "$bin" render torus --size 32x24 -o "$dest/t.png" 2>&1)
check "the installed render of a named scene ($out)" test -s "$dest/t.png"
out=$(cd "$dest" && env -u SHELLRENDER_DATA "$bin" methods --target m0 2>&1)
check "the installed methods --target m0, from its installed table ($(echo "$out" | head -1))" \
    sh -c 'printf "%s\n" "$1" | grep -q "^q2.13    newton "' sh "$out"
check "the installed --version" sh -c "'$bin' --version | grep -q '^shellrender '"
check "pkg-config's version" test "$(pkg-config --modversion libnormal)" = "$("$bin" --version | sed -n 's/^shellrender \([^ ]*\).*/\1/p')"
check "the man page" test -s "$dest$prefix/share/man/man1/shellrender.1"
rm -f "$dest/example" "$dest/t.png"
MAKEFLAGS= make -s uninstall DESTDIR="$dest" PREFIX="$prefix" >/dev/null
left=$(find "$dest" -mindepth 1 -not -path "$dest/opt" | head -5) # the prefix gone, its parent left as found
check "uninstall (left: $left)" test -z "$left"
echo "install: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
