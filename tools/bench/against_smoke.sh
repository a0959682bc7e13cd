#!/bin/sh
# against_smoke.sh SCRIPT BUILD: the plumbing of tools/bench-against.sh
# (test 'bench-against smoke'): BUILD against itself (REV_BUILD, so nothing
# is built), one round at 16x16. Every preset must get a row whose frames
# are the same bytes (one build, the same input) and the geometric-mean
# line must follow; the times are not looked at. Skips (77) outside a git
# checkout or without a C compiler.
set -u
script=$1
build=$2
top=$(cd "$(dirname "$script")/.." && pwd)
git -C "$top" rev-parse --git-dir >/dev/null 2>&1 || { echo "not a git checkout: skip"; exit 77; }
command -v "${CC:-cc}" >/dev/null 2>&1 || { echo "no C compiler: skip"; exit 77; }
out=$(ROUNDS=1 SIZE=16 REV_BUILD="$build" sh "$script" HEAD "$build" 2>&1) ||
    { echo "$out"; echo "FAIL: bench-against.sh exited with an error"; exit 1; }
echo "$out"
rows=$(echo "$out" | awk '$NF == "yes" || $NF == "no"' | wc -l)
same=$(echo "$out" | awk '$NF == "yes"' | wc -l)
want=$("$build/tools/texanim-evalcmp" 1 | wc -l)
[ "$want" -gt 0 ] || { echo "FAIL: texanim-evalcmp lists no preset"; exit 1; }
[ "$rows" -eq "$want" ] || { echo "FAIL: $rows preset rows, expected $want"; exit 1; }
[ "$same" -eq "$want" ] || { echo "FAIL: a build against itself gave different frames"; exit 1; }
echo "$out" | grep -q '^geometric mean speed-up: [0-9.]*x over '"$want"' presets$' ||
    { echo "FAIL: no geometric-mean line"; exit 1; }
echo "ok: $want presets"
