#!/bin/sh
# The reference algorithms exist once, as the expansion of lib/expand.c
# (and the C kernels of lib/): no backend and no tool holds a copy of the
# noise (its hash modulus 289) or of the quintic fade (t (6 t - 15) + 10).
# tools/bench/perlin_ref.c is the benchmark's baseline, Perlin's improved
# noise (a table hash, not ours): its fade is Perlin's, so it is left out.
#
# usage: tests/no-copies.sh SOURCE_ROOT
set -eu
root=$1
pattern='(^|[^0-9.])289([^0-9]|$)|6 *- *15|6\) *- *15|15\) *\+ *10'
# the pattern finds what it is for: the expansion holds both
for f in lib/expand.c; do
    n=$(grep -cE "$pattern" "$root/$f" || true)
    if [ "$n" -lt 2 ]; then
        echo "FAIL: the pattern does not find the algorithm in $f"
        exit 1
    fi
done
found=$(cd "$root" && grep -nE "$pattern" backends/*.c backends/*.h tools/*.c tools/*.h tools/*.cc \
    tools/bench/*.c tools/bench/*.h 2>/dev/null | grep -v '^tools/bench/perlin_ref\.' || true)
if [ -n "$found" ]; then
    echo "FAIL: a copy of the reference noise or fade outside lib/:"
    echo "$found"
    exit 1
fi
echo "ok: no copy of the hash modulus or the fade under backends/ or tools/"
