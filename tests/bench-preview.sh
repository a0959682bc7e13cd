#!/bin/sh
# The designer page's speed next to the C reference's on this machine
# (meson benchmark 'preview'): milliseconds per frame at 256x256 and
# 512x512 for a preset (flame unless $PRESET), the page in headless
# Chromium (WebGL2 on SwiftShader, the CPU) and `texanim render` (all
# cores, 8-bit PNG frames written), and their ratio, in one run.
#
# usage: bench-preview.sh TEXANIM PRESET_DIR
# Exit 77 (skipped) without the browser tool or the preview server.
set -u
T=$1
presets=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/require.sh"
. "$here/preview-lib.sh"
ta_need browser
preset=${PRESET:-flame}
frames=16
tmp=$(mktemp -d)
pid=""
cleanup() {
    [ -n "$pid" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null
    rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP
ncpu=$(nproc 2>/dev/null || echo 1)
echo "preset $preset, $frames frames; $ncpu cores; $(chromium --version 2>/dev/null | head -1)"
printf '%-9s %14s %14s %8s\n' size "page ms/frame" "C ms/frame" "page/C"
for n in 256 512; do
    sed "s/^size: .*/size: [$n, $n]/; s/^frames: .*/frames: $frames/" \
        "$presets/$preset.yaml" >"$tmp/$preset-$n.yaml"
    "$T" preview "$tmp/$preset-$n.yaml" --no-open --port 0 >"$tmp/out" 2>"$tmp/err" &
    pid=$!
    rc=0
    url=$(pv_url "$tmp/out" "$tmp/err") || rc=$?
    if [ $rc -eq 77 ]; then
        echo "skip: this texanim has no preview server"
        exit 77
    fi
    [ $rc -eq 0 ] || { echo "texanim preview printed no URL"; cat "$tmp/err"; exit 1; }
    page=$(node "$here/browser/bench_preview.mjs" "$url" $frames $frames | sed -n 's/^ms_per_frame //p')
    kill "$pid"
    wait "$pid" 2>/dev/null
    pid=""
    [ -n "$page" ] || { echo "the page gave no time"; exit 1; }
    # the C reference: the best of three renders of all frames
    best=""
    for r in 1 2 3; do
        t0=$(date +%s.%N)
        "$T" render "$tmp/$preset-$n.yaml" --quiet --force -o "$tmp/c-%04d.png" >/dev/null || exit 1
        t1=$(date +%s.%N)
        ms=$(awk -v a="$t0" -v b="$t1" -v f=$frames 'BEGIN { printf "%.3f", (b - a) * 1000 / f }')
        best=$(awk -v a="$ms" -v b="$best" 'BEGIN { print (b == "" || a < b) ? a : b }')
    done
    printf '%-9s %14s %14s %8s\n' "${n}x$n" "$page" "$best" \
        "$(awk -v a="$page" -v b="$best" 'BEGIN { printf "%.2f", a / b }')"
done
