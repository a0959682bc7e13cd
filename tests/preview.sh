#!/bin/sh
# texanim preview in headless Chromium (suite 'browser'; tests/browser/preview.mjs):
# one server per preset (`texanim preview PRESET --no-open --port 0`); the
# page loads with no console error; the float framebuffer it draws at
# frames 0, N/2 and N-1 equals `texanim render --linear --depth 32` of the
# same frames within 1/255 per channel, and the 8-bit canvas the 8-bit
# sRGB PNG within one step; a slider moves the canvas, a bad scene shows
# the loader's message, requests without the token or with a foreign Host
# get 403. The largest differences are printed per preset. One more server
# edits a scene file with comments: a slider move reaches the scene the
# server holds (in place, no shader compiled again), a bad value shows the
# loader's message at the field and changes nothing, save writes the file
# with only that value changed (comments kept), `texanim check` passes and
# `texanim emit --backend ir` of it equals that of the scene edited by
# hand; an edit of the file on disk reaches the page within a second, or
# makes the page ask when it has unsaved changes.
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
. "$here/preview-lib.sh"
ta_need browser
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
    rc=0
    url=$(pv_url "$tmp/$p.out" "$tmp/$p.err") || rc=$?
    if [ $rc -eq 77 ]; then
        echo "skip: this texanim has no preview server"
        exit 77
    fi
    if [ $rc -ne 0 ]; then
        echo "FAIL: texanim preview $p printed no URL"
        cat "$tmp/$p.err"
        exit 1
    fi
    echo "$p $url" >>"$tmp/servers.txt"
done

# the scene file the page edits (in a directory of its own: the server
# watches the directory)
mkdir "$tmp/edit"
cat >"$tmp/edit/scene.yaml" <<'EOF'
# a scene with comments (tests/preview.sh): the page edits it
texanim: 1
frames: 4
size: [64, 64]   # small

base:
  # the only term
  - fbm: {scale: 3, octaves: 4, gain: 0.5}  # gain moves
color:
  palette: {colors: [[0, 0, 0.2], [1, 0.8, 0.3]]}
# the end
EOF
cp "$tmp/edit/scene.yaml" "$tmp/original.yaml"
mkdir "$tmp/tmpdir"
TMPDIR="$tmp/tmpdir" "$T" preview "$tmp/edit/scene.yaml" --no-open --port 0 \
    >"$tmp/file.out" 2>"$tmp/file.err" &
file_pid=$!
pids="$pids $file_pid"
n=0
while [ $n -lt 100 ] && ! grep -q '^http://' "$tmp/file.out" 2>/dev/null; do
    sleep 0.1
    n=$((n + 1))
done
if ! grep -m1 '^http://' "$tmp/file.out" >"$tmp/file.txt"; then
    echo "FAIL: texanim preview of a file printed no URL"
    cat "$tmp/file.err"
    exit 1
fi

failed=0
node "$here/browser/preview.mjs" "$tmp" $shot || failed=1

# the render folder goes with the server
if [ -z "$(ls -A "$tmp/tmpdir")" ]; then
    echo "FAIL: the file's server made no private render folder in \$TMPDIR"
    failed=1
fi
kill "$file_pid"
wait "$file_pid" 2>/dev/null
if [ -n "$(ls -A "$tmp/tmpdir")" ]; then
    echo "FAIL: the render folder is left after the server stopped: $(ls -A "$tmp/tmpdir")"
    failed=1
else
    echo "ok: the private render folder is removed when the server stops"
fi

# what the page saved: the file with gain 0.625 and nothing else changed
sed 's/gain: 0.5}/gain: 0.625}/' "$tmp/original.yaml" >"$tmp/want.yaml"
if [ -f "$tmp/saved.yaml" ]; then
    if cmp -s "$tmp/saved.yaml" "$tmp/want.yaml"; then
        echo "ok: the saved file is the original with gain: 0.625, comments and layout kept"
    else
        echo "FAIL: the saved file differs from the original with gain: 0.625:"
        diff "$tmp/want.yaml" "$tmp/saved.yaml"
        failed=1
    fi
    if "$T" check "$tmp/saved.yaml" >/dev/null; then
        echo "ok: texanim check passes on the saved file"
    else
        echo "FAIL: texanim check of the saved file"
        failed=1
    fi
    mkdir "$tmp/ir-saved" "$tmp/ir-want"
    if "$T" emit --backend ir "$tmp/saved.yaml" -o "$tmp/ir-saved" >/dev/null &&
        "$T" emit --backend ir "$tmp/want.yaml" -o "$tmp/ir-want" >/dev/null &&
        cmp -s "$tmp/ir-saved/saved.ir" "$tmp/ir-want/want.ir"; then
        echo "ok: the saved file's program (emit --backend ir) is the edited scene's"
    else
        echo "FAIL: the saved file's program differs from the edited scene's"
        failed=1
    fi
else
    echo "FAIL: the page saved nothing"
    failed=1
fi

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
