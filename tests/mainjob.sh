#!/bin/sh
# Runs the main job of the README's first command (texanim demo) in a
# temporary directory and checks what it made: the frames, the animated
# GIF, the contact sheet, and the RSL and POV-Ray code; then that a second
# run refuses to overwrite without --force and replaces its outputs with it.
# The GIF's frames and the sheet are read back with iinfo: without it the
# rest runs and the test exits 77 (skipped), or 1 with TA_REQUIRE=oiio
# (tests/require.sh).
set -eu
. "$(dirname "$0")/require.sh"
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$exe" demo --frames 6 --size 64x64 -o out --force
for i in 0 1 2 3 4 5; do
    [ -s out/flame-000$i.png ] || { echo "missing frame $i"; exit 1; }
done
[ ! -e out/flame-0006.png ] || { echo "too many frames"; exit 1; }
[ -s out/flame.gif ] || { echo "missing GIF"; exit 1; }
[ -s out/flame-sheet.png ] || { echo "missing contact sheet"; exit 1; }
if ta_want oiio; then
    iinfo -a out/flame.gif | grep -q "6 subimages" || { iinfo -a out/flame.gif | head; echo "GIF has not 6 frames"; exit 1; }
    iinfo out/flame-sheet.png | grep -qi "png" || { echo "sheet is not a PNG"; exit 1; }
fi
grep -q '^surface ' out/rsl/flame.sl || { echo "no surface shader"; exit 1; }
grep -q 'FrameBegin' out/rsl/flame.rib || { echo "no RIB frames"; exit 1; }
[ -s out/rsl/flame_displace.sl ] || { echo "no displacement shader"; exit 1; }
for i in 0 1 2 3 4 5; do
    grep -q 'global_settings' out/pov/flame-000$i.pov || { echo "missing POV frame $i"; exit 1; }
done
[ -s out/pov/flame.inc ] || { echo "missing POV include"; exit 1; }
# no half-written or temporary files
if find out -name '.*tmp*' -o -name '*.tmp*' | grep -q .; then echo "temporary files left"; exit 1; fi
# a second run does not overwrite without --force, and does with it
if "$exe" demo --frames 6 --size 64x64 -o out 2>err.txt; then echo "overwrote without --force"; exit 1; fi
grep -q "exists" err.txt || { cat err.txt; exit 1; }
"$exe" demo --frames 6 --size 64x64 -o out --force > /dev/null
[ -n "$ta_skipped$ta_missing_required" ] || echo "mainjob ok"
ta_exit 0
