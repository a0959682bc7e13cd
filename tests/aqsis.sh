#!/bin/sh
# Aqsis test (suite 'aqsis'): the RSL backend's view shader, rendered by
# Aqsis through the emitted RIB, draws what the C reference renderer draws.
#
# usage: aqsis.sh TEXANIM [DATADIR]
#
# Scenes: every preset (`texanim list`) at 128x128; the camera scenes
# DATADIR/camera-*.yaml at 128x64 (non-square). 2 frames each.
#
# For each scene and mode (exact, native):
#   texanim emit --backend rsl --size S --frames 2 [--mode native] SCENE
#   aqsl every emitted .sl  (a non-zero exit or "WARNING: Unresolved
#                            function" is a failure: aqsl exits 0 on those)
#   aqsis SCENE.rib         (any "ERROR" line is a failure: aqsis exits 0
#                            on a missing shader and still writes images)
# and the float TIFFs are compared with
#   texanim render SCENE --size S --frames 2 --linear --depth 32
# (float TIFF, unclamped: catmull-rom palettes overshoot 1) by `texanim
# compare`, which reads both as stored floats.
#
# Exact mode thresholds (unclamped linear float, every frame and channel):
#   every scene                       max <= 1/255
#   plane, orthographic ("flat")      max <= 1e-5 and rms <= 1e-6
#   any other camera                  max <= 3e-5
# The differences are Aqsis's float arithmetic against the double
# reference: the texture's own float evaluation, and for the other cameras
# also the float ray (a hit point off by ~1e-7, times the texture's slope).
# Native mode (the renderer's noise): max and rms are printed, not
# asserted (but the shaders must compile and the RIB render).
#
# Exit 77 (skipped) when aqsl or aqsis is not on PATH, unless TA_REQUIRE
# contains "aqsis" (then that is a failure).
set -eu
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
data=${2:-$(dirname "$0")/data}
data=$(cd "$data" && pwd)
if ! command -v aqsl >/dev/null 2>&1 || ! command -v aqsis >/dev/null 2>&1; then
    case ${TA_REQUIRE:-} in
    *aqsis*) echo "aqsl or aqsis is not on PATH, and TA_REQUIRE asks for aqsis"; exit 1 ;;
    esac
    echo "aqsl or aqsis is not on PATH: skipped"
    exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
start=$(date +%s)
export LC_ALL=C

presets=$("$exe" list | awk '/^presets:/ { p = 1; next } p && NF { print $1 }')
[ -n "$presets" ] || { echo "texanim list shows no presets"; exit 1; }
scenes=""
for p in $presets; do scenes="$scenes preset:$p"; done
for f in "$data"/camera-*.yaml; do
    [ -e "$f" ] && scenes="$scenes data:$f"
done
# (Cameras with the eye on or inside the sphere are refused when the scene
# is loaded, texanim(5): there is no such scene to compare.)

# field KEY FILE: the value of "KEY: value" in `texanim compare` output
field() { awk -v k="$1:" '$1 == k { print $2 }' "$2"; }
# le A B: A <= B as numbers
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 <= b + 0) }'; }

row() { printf '%-30s %-6s %-8s %-15s %-15s %s\n' "$@"; }

fail=0
row scene mode camera max rms result
for s in $scenes; do
    case $s in
    preset:*) arg=${s#preset:}; size=128x128 ;;
    data:*) arg=${s#data:}; size=128x64 ;;
    esac
    name=$(basename "$arg" .yaml)
    d=$dir/$name
    mkdir "$d"
    if ! "$exe" render "$arg" --size "$size" --frames 2 --linear --depth 32 -o "$d/ref-%04d.tif" \
            --quiet > "$d/ref.log" 2>&1; then
        echo "$name: texanim render failed:"; cat "$d/ref.log"
        fail=1
        continue
    fi
    for mode in exact native; do
        m=$d/$mode
        why=""
        if ! "$exe" emit --backend rsl --mode $mode --size "$size" --frames 2 "$arg" -o "$m" \
                > "$m.log" 2>&1; then
            why="texanim emit failed"
        fi
        [ -n "$why" ] || [ -s "$m/${name}_view.sl" ] || why="no ${name}_view.sl"
        if [ -z "$why" ]; then
            for sl in "$m"/*.sl; do
                if ! (cd "$m" && aqsl "$(basename "$sl")") > "$m/aqsl.log" 2>&1; then
                    why="aqsl $(basename "$sl") failed"
                elif grep -q 'WARNING: Unresolved function' "$m/aqsl.log"; then
                    why="aqsl $(basename "$sl"): unresolved function"
                fi
                [ -z "$why" ] || break
            done
        fi
        if [ -z "$why" ]; then
            (cd "$m" && aqsis "$name.rib") > "$m/aqsis.log" 2>&1 || why="aqsis failed"
            if [ -z "$why" ] && grep -q 'ERROR' "$m/aqsis.log"; then
                why="aqsis: $(grep -m1 'ERROR' "$m/aqsis.log")"
            fi
        fi
        if [ -z "$why" ] && ! "$exe" compare "$m/$name.%04d.tif" "$d/ref-%04d.tif" \
                > "$m/cmp.txt" 2>&1; then
            why="texanim compare failed: $(cat "$m/cmp.txt")"
        fi
        [ -n "$why" ] || grep -q '^frames: 2$' "$m/cmp.txt" || why="not 2 frames"
        if [ -n "$why" ]; then
            row "$name" $mode - - - "FAIL: $why"
            for log in "$m/aqsl.log" "$m/aqsis.log" "$m.log"; do
                [ ! -s "$log" ] || sed 's/^/    /' "$log" | head -20
            done
            fail=1
            continue
        fi
        max=$(field max "$m/cmp.txt")
        rms=$(field rms "$m/cmp.txt")
        cam=$(sed -n 's/^# texanim: .* the scene.s \([a-z]*\) \([a-z]*\) camera.*/\2-\1/p' \
              "$m/$name.rib" | sed 's/orthographic/ortho/; s/perspective/persp/')
        if [ $mode = native ]; then
            result="(not asserted)"
        else
            result=pass
            if [ "$cam" = plane-ortho ]; then
                le "$rms" 1e-6 || result="FAIL (rms > 1e-6)"
                le "$max" 1e-5 || result="FAIL (max > 1e-5)"
            else
                le "$max" 3e-5 || result="FAIL (max > 3e-5)"
            fi
            le "$max" 0.00392156862745098 || result="FAIL (max > 1/255)"
            [ "$result" = pass ] || fail=1
        fi
        row "$name" $mode "$cam" "$max" "$rms" "$result"
        # Aqsis's messages, if it had any to say
        [ ! -s "$m/aqsis.log" ] || sed 's/^/    aqsis: /' "$m/aqsis.log" | head -5
    done
    rm -rf "$d"
done
# shellcheck disable=SC2086
echo "$(echo $scenes | wc -w) scenes, $(($(date +%s) - start)) s"
if [ "$fail" -ne 0 ]; then
    echo "FAILED: see above"
    exit 1
fi
echo "aqsis ok"
