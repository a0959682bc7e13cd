#!/bin/sh
# Extracts the example program of man/texanim.3, compiles it against the
# built library and runs it:  man-example.sh MAN3 INCLUDE_DIR BUILD_DIR
set -eu
man="$1"; inc="$2"; build="$3"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
sed -n '/^\.\\" BEGIN EXAMPLE/,/^\.\\" END EXAMPLE/p' "$man" |
    grep -v '^\.' | sed -e 's/\\e/\\/g' -e 's/\\-/-/g' > "$dir/example.c"
[ -s "$dir/example.c" ] || { echo "no example in $man"; exit 1; }
cc -std=c99 -Wall -Wextra -Werror -I"$inc" "$dir/example.c" -o "$dir/example" \
    "$build/libtexanim.a" $(pkg-config --libs libfyaml) -lm
"$dir/example" > "$dir/out.txt"
head -1 "$dir/out.txt"
grep -q '^value 0\.[0-9]* colour' "$dir/out.txt" || { echo "unexpected output"; exit 1; }
grep -q '#declare planet_pigment' "$dir/out.txt" || { echo "no POV-Ray pigment"; cat "$dir/out.txt" | head; exit 1; }
echo "man page example ok"
