#!/bin/sh
# Render test (suite 'render'): POV-Ray renders the same images as the C
# reference renderer.
#
# usage: render.sh TEXANIM [DATADIR]
#
# For every preset (`texanim list`) at 64x64, and for the camera scenes
# DATADIR/camera-*.yaml at their own sizes (perspective and orthographic,
# plane and sphere, lit and unlit, coloured backgrounds, non-square
# frames), 4 frames are rendered by `texanim render` (ta_render_scene_rows)
# and by `texanim pov` (POV-Ray), 16-bit linear PNG, and compared:
#
#   exact mode   must agree to one 16-bit step. Both sides compute in
#                double, but POV-Ray keeps colours (colour maps, ambient,
#                diffuse, the lit sum) in single precision and the C side
#                converts to float before quantising, so a value lying
#                within ~1e-7 of a rounding midpoint may round to the
#                neighbouring code: at most 1/65535 = 1.5259e-5. The
#                images are read back as floats (code/65535 rounded to
#                float: <= 2^-25 error each, <= 2^-24 = 6e-8 on a
#                difference; 2 roundings each if the reader multiplies by
#                a reciprocal: <= 1.2e-7), so the tolerance is
#                T = 1.55e-5: one step plus 2.4e-7, less than two steps
#                (3.05e-5).
#   native mode  POV-Ray's own noise: max and RMS are printed, not asserted
#                (but the frames must render).
#
# Exit 77 (skipped) when povray is not installed, 1 when TA_REQUIRE names
# povray (tests/require.sh).
set -eu
. "$(dirname "$0")/require.sh"
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
data=${2:-$(dirname "$0")/data}
tol=1.55e-5
ta_need povray
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
start=$(date +%s)

presets=$("$exe" list | awk '/^presets:/ { p = 1; next } p && NF { print $1 }')
[ -n "$presets" ] || { echo "texanim list shows no presets"; exit 1; }
scenes=""
for p in $presets; do scenes="$scenes preset:$p"; done
for f in "$data"/camera-*.yaml; do
    [ -e "$f" ] && scenes="$scenes file:$f"
done

# field KEY FILE: the value of "KEY: value" in `texanim compare` output
field() { awk -v k="$1:" '$1 == k { print $2 }' "$2"; }

row() { printf '%-28s %-15s %-15s %-12s %-12s%s\n' "$@"; }

# one SCENE K: renders and compares one scene; its table row goes to
# $dir/row.K, failures to $dir/failed.K.
one() {
    case $1 in
    preset:*) name=${1#preset:}; arg=$name; size="--size 64x64" ;;
    file:*) arg=${1#file:}; name=$(basename "$arg" .yaml); size="" ;;
    esac
    d=$dir/$2
    mkdir "$d"
    note=""
    # shellcheck disable=SC2086
    if ! "$exe" render "$arg" --frames 4 $size --depth 16 --linear -o "$d/c-%04d.png" --quiet ||
        ! "$exe" pov "$arg" --frames 4 $size --depth 16 --linear -o "$d/pov-%04d.png" --quiet; then
        echo "$name: rendering failed" >> "$dir/failed.$2"
        return 0
    fi
    # shellcheck disable=SC2086
    if ! "$exe" pov "$arg" --mode native --frames 4 $size --depth 16 --linear \
        -o "$d/nat-%04d.png" --quiet; then
        echo "$name: native mode does not render" >> "$dir/failed.$2"
    fi
    if ! "$exe" compare "$d/c-%04d.png" "$d/pov-%04d.png" --tolerance "$tol" > "$d/exact.txt"; then
        echo "$name: the exact render differs from the C reference" >> "$dir/failed.$2"
        note="  FAILED (tolerance $tol)"
    fi
    grep -q '^frames: 4$' "$d/exact.txt" || echo "$name: not 4 frames" >> "$dir/failed.$2"
    "$exe" compare "$d/c-%04d.png" "$d/nat-%04d.png" > "$d/native.txt" 2>&1 || true
    row "$name" "$(field max "$d/exact.txt")" "$(field rms "$d/exact.txt")" \
        "$(field max "$d/native.txt")" "$(field rms "$d/native.txt")" "$note" > "$dir/row.$2"
    rm -rf "$d"
}

# Two scenes at a time: the serial parts of one (the C render, the
# comparisons, process start-up) overlap POV-Ray's frames of the other.
n=0
for s in $scenes; do
    one "$s" "$n" > "$dir/log.$n" 2>&1 &
    n=$((n + 1))
    [ $((n % 2)) -ne 0 ] || wait
done
wait

row scene "exact max" "exact rms" "native max" "native rms" ""
fail=0
k=0
while [ "$k" -lt "$n" ]; do
    cat "$dir/log.$k"
    if [ -e "$dir/row.$k" ]; then
        cat "$dir/row.$k"
    elif [ ! -e "$dir/failed.$k" ]; then
        echo "scene $k: no result" > "$dir/failed.$k"
    fi
    if [ -e "$dir/failed.$k" ]; then
        cat "$dir/failed.$k"
        fail=1
    fi
    k=$((k + 1))
done
echo "$n scenes, exact tolerance $tol, $(($(date +%s) - start)) s"
if [ "$fail" -ne 0 ]; then
    echo "FAILED: see above"
    exit 1
fi
echo "render ok"
