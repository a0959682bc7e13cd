#!/bin/sh
# texanim preview in headless Chromium (suite 'browser'; tests/browser/preview.mjs):
# one server per preset (`texanim preview PRESET --no-open --port 0`); the
# page loads with no console error; the float framebuffer it draws at
# frames 0, N/2 and N-1 equals `texanim render --linear --depth 32` of the
# same frames within 1/255 per channel, and the 8-bit canvas the 8-bit
# sRGB PNG within one step; a slider moves the canvas, a bad scene shows
# the loader's message, requests without the token or with a foreign Host
# get 403. The largest differences are printed per preset.
#
# usage: preview.sh TEXANIM [SCREENSHOT.png]
#
# Exit 77 (skipped) without the browser tool, unless TA_REQUIRE contains
# browser; 77 too when this texanim has no preview server (built without
# libmicrohttpd).
set -u
T=$1
shot=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/require.sh"
ta_need browser
[ -n "${CHROMIUM:-}" ] || CHROMIUM=$(command -v chromium)
export CHROMIUM
tmp=$(mktemp -d)
pids=""
cleanup() {
    for p in $pids; do kill "$p" 2>/dev/null; done
    for p in $pids; do wait "$p" 2>/dev/null; done
    rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

presets=$("$T" list | sed -n '/^presets:/,$p' | sed '1d' | awk '{print $1}')
: >"$tmp/servers.txt"
for p in $presets; do
    "$T" preview "$p" --no-open --port 0 >"$tmp/$p.out" 2>"$tmp/$p.err" &
    pids="$pids $!"
done
for p in $presets; do
    url=""
    n=0
    while [ $n -lt 100 ]; do
        url=$(grep -m1 '^http://127\.0\.0\.1:[0-9]*/?token=[0-9a-f]\{32\}$' "$tmp/$p.out" 2>/dev/null)
        [ -n "$url" ] && break
        if grep -q 'built without the preview server' "$tmp/$p.err" 2>/dev/null; then
            echo "skip: this texanim has no preview server"
            exit 77
        fi
        sleep 0.1
        n=$((n + 1))
    done
    if [ -z "$url" ]; then
        echo "FAIL: texanim preview $p printed no URL"
        cat "$tmp/$p.err"
        exit 1
    fi
    echo "$p $url" >>"$tmp/servers.txt"
done

failed=0
node "$here/browser/preview.mjs" "$tmp" $shot || failed=1

# the page's pixels against the C reference at the same frames
tol_lin=0.0039215687 # 1/255
tol_8=0.0039215687   # one 8-bit step
for p in $presets; do
    [ -f "$tmp/$p.frames" ] || { echo "FAIL: $p: the page drew nothing"; failed=1; continue; }
    worst_lin=0
    worst_8=0
    while read -r i ntime; do
        f=$(printf %04d "$i")
        if ! "$T" render "$p" --linear --depth 32 --range "$i:$i" --quiet \
            -o "$tmp/$p-ref-%04d.exr" >/dev/null ||
            ! "$T" render "$p" --range "$i:$i" --quiet -o "$tmp/$p-ref8-%04d.png" >/dev/null; then
            echo "FAIL: $p: texanim render frame $i"
            failed=1
            continue
        fi
        m=$("$T" compare "$tmp/$p-web-$f.pfm" "$tmp/$p-ref-$f.exr" | sed -n 's/^max: //p')
        m8=$("$T" compare "$tmp/$p-web8-$f.ppm" "$tmp/$p-ref8-$f.png" | sed -n 's/^max: //p')
        if [ -z "$m" ] || [ -z "$m8" ]; then
            echo "FAIL: $p frame $i: texanim compare gave no figure"
            failed=1
            continue
        fi
        if awk -v a="$m" -v t="$tol_lin" 'BEGIN { exit !(a > t) }'; then
            echo "FAIL: $p frame $i (ntime $ntime): linear max difference $m > 1/255"
            failed=1
        fi
        if awk -v a="$m8" -v t="$tol_8" 'BEGIN { exit !(a > t + 1e-7) }'; then
            echo "FAIL: $p frame $i (ntime $ntime): 8-bit max difference $m8 > one step"
            failed=1
        fi
        worst_lin=$(awk -v a="$m" -v b="$worst_lin" 'BEGIN { print (a > b ? a : b) }')
        worst_8=$(awk -v a="$m8" -v b="$worst_8" 'BEGIN { print (a > b ? a : b) }')
        echo "  $p frame $i: ntime $ntime, linear max $m, 8-bit max $m8"
    done <"$tmp/$p.frames"
    echo "$p: linear max $worst_lin, 8-bit max $worst_8 (limits 1/255, one step)"
done
[ $failed -eq 0 ] && echo "preview: every preset as the C reference draws it"
exit $failed
