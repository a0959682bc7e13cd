#!/bin/sh
# Runs the main job of the README's first command in a temporary directory
# and checks what it printed: every frame, finite statistics, and frames
# that differ from one another (the texture is animated).
set -eu
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$exe" demo --frames 6 --size 64x64 -o out --force > log.txt
cat log.txt
n=$(grep -c '^ *[0-9]' log.txt)
[ "$n" -eq 6 ] || { echo "expected 6 frame lines, got $n"; exit 1; }
if grep -qi 'nan\|inf' log.txt; then echo "non-finite statistics"; exit 1; fi
distinct=$(grep '^ *[0-9]' log.txt | awk '{print $3}' | sort -u | wc -l)
[ "$distinct" -ge 2 ] || { echo "frames do not change over time"; exit 1; }
echo "mainjob ok"
