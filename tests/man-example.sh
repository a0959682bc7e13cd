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
grep -q '#macro planet_pigment(' "$dir/out.txt" || { echo "no POV-Ray pigment"; cat "$dir/out.txt" | head; exit 1; }
# The example sets a palette: the colour is not the default grey ramp.
awk '/^value/ { exit !($4 != $5 || $5 != $6) }' "$dir/out.txt" ||
    { echo "the example's colour is grey (r = g = b): no palette"; exit 1; }
# When ta_scene_create fails (here made to fail by the linker's --wrap), the
# example prints that code's text, not an error record no call has filled.
cat > "$dir/fail.c" <<'EOF2'
#include <texanim/texanim.h>
int __wrap_ta_scene_create(ta_scene **out, const struct ta_scene_params *p);
int __wrap_ta_scene_create(ta_scene **out, const struct ta_scene_params *p)
{
    (void)p;
    *out = NULL;
    return TA_ERR_NOMEM;
}
EOF2
cc -std=c99 -Wall -Wextra -Werror -I"$inc" "$dir/example.c" "$dir/fail.c" -o "$dir/example-fail" \
    -Wl,--wrap=ta_scene_create "$build/libtexanim.a" $(pkg-config --libs libfyaml) -lm
run=""
command -v valgrind > /dev/null 2>&1 && run="valgrind -q --error-exitcode=9"
st=0
$run "$dir/example-fail" > /dev/null 2> "$dir/err.txt" || st=$?
if [ "$st" -ne 1 ] || [ "$(tail -1 "$dir/err.txt")" != "texanim: out of memory" ]; then
    echo "the example's ta_scene_create failure: exit $st, want 1 and 'texanim: out of memory':"
    cat "$dir/err.txt"
    exit 1
fi
echo "man page example ok"
