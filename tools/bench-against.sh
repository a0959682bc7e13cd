#!/bin/sh
# bench-against.sh REV [BUILD]: ta_eval of every preset, this build against
# revision REV, in the same run.
#
# Builds REV in a temporary git worktree (meson, release; only the shared
# library), compiles tools/bench/evalcmp.c of this tree against REV's build
# and against BUILD (default: build/ of this tree, which must be built), and
# runs the two drivers alternately, ROUNDS rounds each (default 11; the
# order swaps every round so that a drift in the machine's load meets both
# alike). Each run times one 512x512 frame of every preset through ta_eval
# (ntime 0.5, one thread, thread CPU time, after an untimed frame). Prints,
# per preset, the median seconds of each, the speed-up REV / BUILD (ratio of
# medians) and whether the two frames are the same bytes, then the geometric
# mean of the speed-ups. The temporary worktree and build are removed at the
# end. Figures are ratios within one run; nothing is asserted.
#
# Environment: ROUNDS (default 11), SIZE (default 512), REV_BUILD (an
# existing build of REV to use instead of building one), TARGET (the
# speed-up each preset should reach, default 2; reported, not enforced),
# CC (default cc).
#
# Example: tools/bench-against.sh f93a900
set -eu

usage() {
    echo "usage: tools/bench-against.sh REV [BUILD]" >&2
    exit 2
}
[ $# -ge 1 ] && [ $# -le 2 ] || usage
rev=$1
# This tree: the one the script is in (the driver's source, the git
# repository REV is looked up in).
top=$(cd "$(dirname "$0")/.." && pwd)
git -C "$top" rev-parse --git-dir >/dev/null 2>&1 ||
    { echo "bench-against: $top is not a git checkout" >&2; exit 1; }
build=${2:-$top/build}
rounds=${ROUNDS:-11}
size=${SIZE:-512}
target=${TARGET:-2}
cc=${CC:-cc}
[ -f "$build/build.ninja" ] || { echo "bench-against: $build is not a meson build" >&2; exit 1; }
build=$(cd "$build" && pwd)
git -C "$top" rev-parse --verify -q "$rev^{commit}" >/dev/null ||
    { echo "bench-against: no revision '$rev'" >&2; exit 1; }
revname=$(git -C "$top" rev-parse --short "$rev^{commit}")

tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench-against.XXXXXX")
worktree=
cleanup() {
    if [ -n "$worktree" ]; then
        git -C "$top" worktree remove --force "$worktree" 2>/dev/null || true
    fi
    rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

if [ -n "${REV_BUILD:-}" ]; then
    revbuild=$(cd "$REV_BUILD" && pwd)
    revsrc=$(sed -n 's/.*"source": *"\([^"]*\)".*/\1/p' "$revbuild/meson-info/meson-info.json")
else
    worktree=$tmp/src
    revsrc=$worktree
    revbuild=$tmp/build
    echo "bench-against: building $revname in $worktree" >&2
    git -C "$top" worktree add -q --detach "$worktree" "$revname"
    meson setup --buildtype=release "$revbuild" "$worktree" >"$tmp/setup.log" 2>&1 ||
        { cat "$tmp/setup.log" >&2; exit 1; }
    # Only the library: the driver needs nothing else. Some Meson versions
    # do not take the target form; then everything is built.
    meson compile -C "$revbuild" texanim:shared_library >"$tmp/build.log" 2>&1 ||
        ninja -C "$revbuild" >"$tmp/build.log" 2>&1 || { tail -20 "$tmp/build.log" >&2; exit 1; }
fi
cursrc=$(sed -n 's/.*"source": *"\([^"]*\)".*/\1/p' "$build/meson-info/meson-info.json")

# The driver, from this tree, against each build's own headers and library.
for side in rev cur; do
    if [ $side = rev ]; then s=$revsrc; b=$revbuild; else s=$cursrc; b=$build; fi
    # a library built with sanitizers needs their runtime in the driver too
    san=$(grep -o '"name": "b_sanitize", "value": "[^"]*"' "$b/meson-info/intro-buildoptions.json" \
          2>/dev/null | sed 's/.*"value": "//; s/"$//')
    sanflag=
    [ -n "$san" ] && [ "$san" != none ] && sanflag="-fsanitize=$san"
    $cc -std=c99 -O2 $sanflag -I"$s/include" -I"$b/include" -o "$tmp/evalcmp-$side" \
        "$top/tools/bench/evalcmp.c" -L"$b" -ltexanim -Wl,-rpath,"$b" -lm
done

echo "bench-against: $rounds rounds of $revname and $(git -C "$cursrc" rev-parse --short HEAD)" \
     "(build $build), ${size}x$size, load average $(cut -d' ' -f1 /proc/loadavg 2>/dev/null)" >&2
i=1
while [ $i -le "$rounds" ]; do
    if [ $((i % 2)) = 1 ]; then order="rev cur"; else order="cur rev"; fi
    for side in $order; do
        "$tmp/evalcmp-$side" "$size" >>"$tmp/$side.txt"
    done
    i=$((i + 1))
done

median() { # the median of the numbers on stdin
    sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2];
                                        else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

printf '%-12s %12s %12s %9s %6s  %s\n' preset "$revname s" "this s" speed-up ">=${target}x" \
       "same frame"
lsum=0
n=0
for p in $(awk '{ print $1 }' "$tmp/cur.txt" | sort -u); do
    mr=$(awk -v p="$p" '$1 == p { print $2 }' "$tmp/rev.txt" | median)
    mc=$(awk -v p="$p" '$1 == p { print $2 }' "$tmp/cur.txt" | median)
    [ -n "$mr" ] || { printf '%-12s %12s (not in %s)\n' "$p" - "$revname"; continue; }
    hr=$(awk -v p="$p" '$1 == p { print $3; exit }' "$tmp/rev.txt")
    hc=$(awk -v p="$p" '$1 == p { print $3; exit }' "$tmp/cur.txt")
    if [ "$hr" = "$hc" ]; then same=yes; else same=no; fi
    awk -v p="$p" -v a="$mr" -v b="$mc" -v t="$target" -v s="$same" 'BEGIN {
        r = a / b; printf "%-12s %12.4f %12.4f %8.2fx %6s  %s\n", p, a, b, r,
                          (r >= t ? "holds" : "MISSED"), s }'
    lsum=$(awk -v l="$lsum" -v a="$mr" -v b="$mc" 'BEGIN { printf "%.17g", l + log(a / b) }')
    n=$((n + 1))
done
[ $n -gt 0 ] && awk -v l="$lsum" -v n=$n 'BEGIN {
    printf "geometric mean speed-up: %.2fx over %d presets\n", exp(l / n), n }'
