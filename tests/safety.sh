#!/bin/sh
# Generated-code safety and determinism through the real tool:
#  - scene files whose names hold quotes, newlines, '#', '*/' and POV-Ray
#    directives: the emitted code is the same as for a plainly named copy
#    (up to the sanitised base name), contains none of that text, and still
#    parses in POV-Ray;
#  - a povray.ini with a shell-out in the working directory is not read;
#  - frames are byte-identical for 1 and 2 threads, and code for any locale.
# Usage: safety.sh BUILD_DIR
# The POV-Ray checks need povray, the locale checks de_DE.UTF-8: without
# them the rest runs and the test exits 77 (skipped), or 1 when TA_REQUIRE
# names the missing tool (tests/require.sh).
set -eu
. "$(dirname "$0")/require.sh"
build=$(cd "$1" && pwd)
tx="$build/tools/texanim"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

"$tx" show flame > plain.yaml 2>/dev/null
i=0
for name in 'q"uote' 'new
line' 'hash#include "x"' 'end*comment' '#fopen F "passwd" read' '#declare ntime = 5;'; do
    i=$((i + 1))
    f="$dir/$name.yaml"
    cp plain.yaml "$f"
    for be in rsl pov; do
        rm -rf "o$i$be" p$be
        if "$tx" emit --backend $be --frames 2 --size 16x16 "$f" -o "o$i$be" > /dev/null 2>err.txt &&
           "$tx" emit --backend $be --frames 2 --size 16x16 plain.yaml -o "p$be" > /dev/null; then ok
        else bad "emit $be for a scene named [$name]: $(cat err.txt)"; continue; fi
        # no raw name text anywhere in the emitted files
        if grep -rqF -e 'q"uote' -e '"passwd"' -e 'end*comment' -e 'hash#include' -e '#declare ntime = 5' "o$i$be" ||
           grep -rqx 'line.*' "o$i$be"; then
            bad "text of the name [$name] reached the $be code"
        else ok; fi
        if grep -rq -e '#fopen' -e '#read' -e '#write' -e '#system' "o$i$be"; then
            bad "file directives in $be code"; else ok; fi
        # same structure: identical once the base names are mapped (with the
        # plain scene's identifier prefix: the default one comes from the
        # name, letters, digits and '_' only)
        rm -rf "o$i$be"
        "$tx" emit --backend $be --frames 2 --size 16x16 --prefix plain "$f" -o "o$i$be" > /dev/null 2>err.txt ||
            bad "emit $be --prefix plain for [$name]: $(cat err.txt)"
        a=$(ls "o$i$be" | wc -l); b=$(ls "p$be" | wc -l)
        [ "$a" -eq "$b" ] && ok || bad "$be: $a files for [$name], $b for the plain scene"
        for pf in "p$be"/*; do
            suffix=${pf#p$be/plain}
            of=$(ls "o$i$be"/*"$suffix" 2>/dev/null | head -1)
            base=$(basename "$of" "$suffix")
            if [ -n "$of" ] && sed "s/$base/plain/g" "$of" | cmp -s - "$pf"; then ok
            else bad "$be: $(basename "$pf") differs in structure for [$name]"; fi
        done
    done
    # and the POV-Ray scene still parses and renders
    if ta_want povray; then
        if "$tx" pov --frames 1 --size 8x8 --quiet --force "$f" -o "r$i-%d.png" 2>err.txt && [ -s "r$i-0.png" ]; then ok
        else bad "pov render of [$name]: $(cat err.txt)"; fi
    fi
done

# A povray.ini with a shell-out in the current directory is not read.
if ta_want povray; then
    mkdir cwd && cd cwd
    printf 'Pre_Scene_Command=touch %s/SHELLOUT\nPre_Frame_Command=touch %s/SHELLOUT\n' "$dir" "$dir" > povray.ini
    "$tx" pov flame --frames 1 --size 8x8 --quiet -o f-%d.png
    cd ..
    [ ! -e SHELLOUT ] && ok || bad "a povray.ini in the working directory ran a shell-out"
fi

# Same bytes for 1 and 2 threads, and under a comma-decimal locale.
"$tx" render planet --frames 4 --size 48x48 --threads 1 --quiet -o t1-%d.png
"$tx" render planet --frames 4 --size 48x48 --threads 2 --quiet -o t2-%d.png
for k in 0 1 2 3; do cmp -s t1-$k.png t2-$k.png && ok || bad "frame $k differs between 1 and 2 threads"; done
if ta_want locale; then
    LC_ALL=de_DE.UTF-8 "$tx" render planet --frames 4 --size 48x48 --quiet -o de-%d.png
    for k in 0 1 2 3; do cmp -s t1-$k.png de-$k.png && ok || bad "frame $k differs under de_DE.UTF-8"; done
    "$tx" emit --backend pov planet -o c-pov > /dev/null
    LC_ALL=de_DE.UTF-8 "$tx" emit --backend pov planet -o de-pov > /dev/null
    diff -r c-pov de-pov > /dev/null && ok || bad "POV-Ray code differs under de_DE.UTF-8"
fi
echo "$pass passed, $fail failed"
ta_exit "$fail"
