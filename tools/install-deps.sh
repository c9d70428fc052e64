#!/bin/sh
# install-deps.sh PKG... - install the Debian packages of the list that are
# missing, with apt-get (as root, or through sudo).  Prints nothing when all
# are present.
missing=""
for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
command -v apt-get >/dev/null 2>&1 || { echo "install-deps: missing packages:$missing (and no apt-get)" >&2; exit 1; }
if [ "$(id -u)" = 0 ]; then sudo=""; elif command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "install-deps: missing packages:$missing; run as root or install them" >&2; exit 1
fi
echo "install-deps: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq && $sudo apt-get install -y -qq --no-install-recommends $missing >&2
