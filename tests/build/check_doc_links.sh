#!/bin/sh
# check_doc_links.sh [FILE...] - the links and paths of README.md and
# docs/*.md (or of FILE...) lead somewhere:
#  - every relative link, [text](target) or ![alt](target), names a file or
#    folder that exists, relative to the page; a #fragment names a heading
#    of its page (GitHub's anchors: lower case, punctuation dropped, spaces
#    to hyphens, -1, -2 ... for repeats);
#  - every repository path the text names, a word beginning lib/, cli/,
#    glref/, tests/, tools/, docs/, data/, man/ or .ci/ (nrm/X.h is
#    lib/nrm/X.h), exists; a '*' in it is a glob, {a,b} a choice of two, and
#    an upper-case part (TARGET, BOARD, SCENE) stands for any name when the
#    literal path does not exist.  build/ paths are made, not kept: skipped.
# Prints "doc links: N passed, M failed", one line per failure before it.
set -u
cd "$(dirname "$0")/../.."
[ $# -gt 0 ] || set -- README.md docs/*.md
pass=0 fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# slugs FILE: the anchors of FILE's headings, one a line (outside code fences)
slugs() {
    awk '
    /^[ \t]*```/ { fence = !fence; next }
    fence { next }
    /^#+ / {
        h = $0; sub(/^#+ +/, "", h); sub(/ +#*$/, "", h)
        h = tolower(h)
        gsub(/`/, "", h)
        s = ""
        for (i = 1; i <= length(h); i++) {
            ch = substr(h, i, 1)
            if (ch ~ /[a-z0-9_-]/) s = s ch
            else if (ch == " ") s = s "-"
            else if (ch ~ /[^ -~]/) s = s ch   # non-ASCII letters stay
        }
        n = seen[s]++
        print (n ? s "-" n : s)
    }' "$1"
}

# exists PATH: the path, a glob, a {a,b} choice, or with its upper-case
# parts as placeholders
exists() {
    p=$1
    case $p in
    *\{*,*\}*)
        pre=${p%%\{*}; rest=${p#*\{}; alts=${rest%%\}*}; post=${rest#*\}}
        old_ifs=$IFS; IFS=,
        for a in $alts; do IFS=$old_ifs; exists "$pre$a$post" || return 1; done
        IFS=$old_ifs; return 0 ;;
    esac
    [ -e "$p" ] && return 0
    for g in $p; do [ -e "$g" ] && return 0; done
    q=$(printf '%s\n' "$p" | sed -E 's/(^|[/._-])[A-Z][A-Z0-9_]+/\1*/g')
    [ "$q" != "$p" ] || return 1
    for g in $q; do [ -e "$g" ] && return 0; done
    return 1
}

ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "doc links: $1"; }

for f in "$@"; do
    [ -f "$f" ] || { bad "$f: no such page"; continue; }
    dir=$(dirname "$f")
    # links, outside code fences: one "target" a line
    awk '
    /^[ \t]*```/ { fence = !fence; next }
    fence { next }
    {
        s = $0
        gsub(/`[^`]*`/, "", s)
        while (match(s, /\]\([^) ]*\)/)) {
            print substr(s, RSTART + 2, RLENGTH - 3)
            s = substr(s, RSTART + RLENGTH)
        }
    }' "$f" | sort -u >"$tmp/links"
    while IFS= read -r l; do
        case $l in
        http://*|https://*|mailto:*|"") continue ;;
        esac
        target=${l%%#*}
        frag=
        case $l in *#*) frag=${l#*#} ;; esac
        if [ -z "$target" ]; then page=$f; else page=$dir/$target; fi
        if [ -n "$target" ] && [ ! -e "$page" ]; then bad "$f: link ($l): $page does not exist"; continue; fi
        if [ -n "$frag" ]; then
            if [ -f "$page" ] && slugs "$page" | grep -qxF "$frag"; then ok; else bad "$f: link ($l): no heading #$frag in $page"; fi
        else
            ok
        fi
    done <"$tmp/links"
    # repository paths, anywhere in the page
    { grep -oE '(^|[^A-Za-z0-9_./$-])(lib|cli|glref|tests|tools|docs|data|man|\.ci)/([A-Za-z0-9_.*/+-]|\{[A-Za-z0-9_.,-]*\})*' "$f"
      grep -oE '(^|[^A-Za-z0-9_./$-])nrm/[A-Za-z0-9_]+\.h' "$f" | sed -E 's|nrm/|lib/nrm/|'
    } | sed -E 's/^[^A-Za-z.]//; s/[.,:;]+$//' | sort -u >"$tmp/paths"
    while IFS= read -r p; do
        if exists "$p"; then ok; else bad "$f: $p does not exist"; fi
    done <"$tmp/paths"
done
echo "doc links: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
