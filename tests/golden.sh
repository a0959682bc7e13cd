#!/bin/sh
# Golden files: the emitted code of every preset, stored in tests/golden/ so
# that any change in the output shows up in review as a diff of those files.
#
# usage: tests/golden.sh TEXANIM GOLDEN_DIR [--update]
#
# For every preset of `TEXANIM list` this runs, in a temporary directory,
#   TEXANIM emit --backend rsl PRESET -o PRESET/rsl --frames 4 --size 64x64
#   TEXANIM emit --backend pov PRESET -o PRESET/pov --frames 4 --size 64x64
#   TEXANIM emit --backend glsl PRESET -o PRESET/glsl --frames 4 --size 64x64
#   TEXANIM emit --backend osl PRESET -o PRESET/osl --frames 4 --size 64x64
# and compares the result with GOLDEN_DIR:
#   GOLDEN_DIR/PRESET/rsl/PRESET.sl PRESET_displace.sl PRESET_view.sl PRESET.rib
#   GOLDEN_DIR/PRESET/pov/PRESET.inc PRESET-0000.pov PRESET-0001.pov
#   GOLDEN_DIR/PRESET/glsl/PRESET.frag PRESET_snippet.glsl PRESET_shadertoy.glsl
#   GOLDEN_DIR/PRESET/osl/PRESET.osl PRESET_displace.osl PRESET.h
# Each kind is also checked on its own: POV-Ray evaluates every preset's
# include, folded and unfolded, against the C reference (tests/test_pov.c),
# Aqsis renders every preset's RSL against it (tests/aqsis.sh), and
# glslangValidator compiles every GLSL output (tests/glsl.sh) and llvmpipe
# renders it (tests/gl/test_glsl.c), and oslc and testshade run the OSL
# (tests/osl.sh, where OSL is installed); the IR
# dump is no golden kind (the expansion and its evaluation are checked by
# tests/test_expand.c instead).
# Only the first two of the four POV-Ray frame scenes are stored (to keep the
# golden files small; the frames differ only in their folded time); the
# other two must still be written. Any difference, missing or extra file, or
# missing or extra preset fails the test with a short diff.
#
# REGENERATING (after a change in output that is meant): either
#   tests/golden.sh build/tools/texanim tests/golden --update
# or set the environment switch TA_UPDATE_GOLDEN=1, e.g.
#   TA_UPDATE_GOLDEN=1 meson test -C build golden
# This rewrites GOLDEN_DIR/PRESET/ for every preset and removes the
# directories of presets that no longer exist; then review and commit the
# diff of tests/golden/ together with the change that caused it.
set -eu

usage() { echo "usage: $0 TEXANIM GOLDEN_DIR [--update]" >&2; exit 2; }
[ $# -ge 2 ] && [ $# -le 3 ] || usage
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
golden=$2
update=${TA_UPDATE_GOLDEN:-0}
if [ $# -eq 3 ]; then
    [ "$3" = --update ] || usage
    update=1
fi
case $update in 0|'') update=0 ;; *) update=1 ;; esac
[ -x "$exe" ] || { echo "golden: $1 is not an executable" >&2; exit 2; }
if [ $update = 0 ] && [ ! -d "$golden" ]; then
    echo "golden: no directory $golden (create it with --update)" >&2; exit 1
fi

frames=4
size=64x64
stored_frames='0000 0001'
unstored_frames='0002 0003'
max_files=4     # differing files shown in full ...
max_lines=20    # ... with at most this many diff lines each

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
export LC_ALL=C

presets=$("$exe" list | sed -n '/^presets:/,$p' | sed 1d | awk '{print $1}')
[ -n "$presets" ] || { echo "golden: '$1 list' shows no presets" >&2; exit 1; }

# Regenerate everything into $tmp/new, one background job per preset.
emit_preset() {
    for b in rsl pov glsl osl; do
        if ! "$exe" emit --backend $b "$1" -o "$tmp/new/$1/$b" --frames $frames --size $size \
                > "$tmp/log.$1.$b" 2>&1; then
            { echo "golden: emit --backend $b $1 failed:"; cat "$tmp/log.$1.$b"; } > "$tmp/fail.$1"
            return
        fi
    done
    for f in $stored_frames $unstored_frames; do
        [ -s "$tmp/new/$1/pov/$1-$f.pov" ] || { echo "golden: $1: no POV frame $f" > "$tmp/fail.$1"; return; }
    done
    for f in $unstored_frames; do rm -f "$tmp/new/$1/pov/$1-$f.pov"; done
}
for p in $presets; do emit_preset "$p" & done
wait
for p in $presets; do
    [ ! -e "$tmp/fail.$p" ] || { cat "$tmp/fail.$p" >&2; exit 1; }
done

if [ $update = 1 ]; then
    mkdir -p "$golden"
    for d in "$golden"/*/; do
        [ -d "$d" ] || continue
        d=${d%/}; name=${d##*/}
        case " $(echo $presets) " in
            *" $name "*) ;;
            *) rm -rf "$d"; echo "golden: removed $golden/$name (no such preset)" ;;
        esac
    done
    for p in $presets; do
        rm -rf "$golden/$p.new"
        cp -R "$tmp/new/$p" "$golden/$p.new"
        rm -rf "$golden/$p"
        mv "$golden/$p.new" "$golden/$p"
    done
    echo "golden: updated $(echo $presets | wc -w) presets in $golden"
    exit 0
fi

# Compare: the stored tree holds only preset directories (plus loose files
# such as README.md, which are ignored).
: > "$tmp/bad"
for p in $presets; do
    [ -d "$golden/$p" ] || { echo "only in output: $p/ (new preset)" >> "$tmp/bad"; continue; }
    (cd "$tmp/new/$p" && find . -type f) | sort > "$tmp/a"
    (cd "$golden/$p" && find . -type f) | sort > "$tmp/b"
    comm -13 "$tmp/a" "$tmp/b" | sed "s|^\./|only in $golden: $p/|" >> "$tmp/bad"
    comm -23 "$tmp/a" "$tmp/b" | sed "s|^\./|only in output: $p/|" >> "$tmp/bad"
    for f in $(comm -12 "$tmp/a" "$tmp/b"); do
        f=${f#./}
        cmp -s "$tmp/new/$p/$f" "$golden/$p/$f" || echo "differs: $p/$f" >> "$tmp/bad"
    done
done
for d in "$golden"/*/; do
    [ -d "$d" ] || continue
    d=${d%/}; name=${d##*/}
    [ -d "$tmp/new/$name" ] || echo "only in $golden: $name/ (no such preset)" >> "$tmp/bad"
done

if [ ! -s "$tmp/bad" ]; then
    echo "golden: $(echo $presets | wc -w) presets match $golden"
    exit 0
fi

n=$(wc -l < "$tmp/bad")
echo "golden: $n difference(s) from $golden:"
sed 's/^/  /' "$tmp/bad"
shown=0
grep '^differs: ' "$tmp/bad" | sed 's/^differs: //' | while read -r f; do
    shown=$((shown + 1))
    [ $shown -le $max_files ] || break
    echo
    diff -u -L "stored/$f" -L "output/$f" "$golden/$f" "$tmp/new/$f" > "$tmp/d" || :
    head -n $max_lines "$tmp/d"
    total=$(wc -l < "$tmp/d")
    [ "$total" -le $max_lines ] || echo "... ($((total - max_lines)) more diff lines)"
done
echo
echo "If the change is meant, regenerate and commit the golden files:"
echo "  tests/golden.sh build/tools/texanim tests/golden --update"
echo "  (or TA_UPDATE_GOLDEN=1 meson test -C build golden)"
exit 1
