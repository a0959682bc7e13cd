#!/bin/sh
# The texanim command-line tool through its real executable: every
# subcommand's success and failure paths, exit statuses (0 ok, 1 failure,
# 2 usage, 130 interrupted), the key part of each message on standard error,
# and that a failed run leaves no file behind (no partial output, no
# temporary file).  Images are read back with iinfo (openimageio-tools) and
# `texanim compare`.
#
# usage: tests/cli.sh BUILD_DIR [SOURCE_DIR]
#   BUILD_DIR   the Meson build directory (BUILD_DIR/tools/texanim is run)
#   SOURCE_DIR  the source tree (default: this script's parent directory);
#               version.h, the man pages and tests/data/ are read from it
#
# Every case runs in a temporary directory that is removed on exit.  The
# cases run as a few groups in parallel (the executable takes about half a
# second to start, OpenImageIO's libraries being many); each group prints
# "ok: ..." or "FAIL: ..." per check, and the last line is
# "N passed, M failed".  The exit status is 0 only when nothing failed and
# nothing was skipped: checks that need iinfo (openimageio-tools), povray or
# the de_DE.UTF-8 locale print "skip: ..." when the tool is missing, and
# the test then exits 77 (skipped), or fails when TA_REQUIRE names the
# tool (tests/require.sh).
# TA_CLI_GROUPS (e.g. "render compare") runs only some of the groups:
# info help emit render render2 compare pov interrupt locale.
#
# The stored reference tests/data/flame-frame3-64.png was made with
#   texanim render flame --frames 8 --size 64x64 --range 3:3 --depth 16 \
#       --linear -o tests/data/flame-frame%d-64.png
# and must be regenerated (reviewing the change) when the renderer's output
# is meant to change.
set -eu
. "$(dirname "$0")/require.sh"

[ $# -ge 1 ] && [ $# -le 2 ] || { echo "usage: $0 BUILD_DIR [SOURCE_DIR]" >&2; exit 2; }
build=$(cd "$1" && pwd)
src=$(cd "${2:-$(dirname "$0")/..}" && pwd)
T=$build/tools/texanim
[ -x "$T" ] || { echo "$0: no executable $T" >&2; exit 1; }
ref=$src/tests/data/flame-frame3-64.png

tmp=$(mktemp -d "${TMPDIR:-/tmp}/texanim-cli-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM HUP

have_iinfo=0
ta_have oiio && have_iinfo=1
have_povray=0
ta_have povray && have_povray=1
have_locale=0
ta_have locale && have_locale=1

# ---- helpers (run inside a group's subshell, in its own directory) -------

npass=0
nfail=0

ok() {
    npass=$((npass + 1))
    echo "ok: $1"
}

bad() {
    nfail=$((nfail + 1))
    echo "FAIL: $1"
    if [ "${2:-}" = show ] && [ -s err ]; then
        sed -e 's/^/    stderr: /' err | head -n 8
    fi
}

# skip TOOL DESC: the checks DESC need TOOL (a name of tests/require.sh),
# which is missing; a failure when TA_REQUIRE names TOOL.
skip() {
    if ta_required "$1"; then
        bad "$2: $1 is missing and TA_REQUIRE names it"
    else
        echo "skip: $2 ($1 is missing)"
        echo "$1" >>"$tmp/skipped"
    fi
}

# expect DESC RC CMD...: runs CMD with stdout in ./out and stderr in ./err
# and checks its exit status.
expect() {
    _desc=$1 _want=$2
    shift 2
    _rc=0
    "$@" >out 2>err || _rc=$?
    if [ "$_rc" -eq "$_want" ]; then
        ok "$_desc (exit $_rc)"
    else
        bad "$_desc: exit $_rc, expected $_want" show
    fi
}

# that DESC CMD...: CMD succeeds.
that() {
    _desc=$1
    shift
    if "$@"; then ok "$_desc"; else bad "$_desc" show; fi
}

err_has() { grep -F -q -e "$1" err; }
out_has() { grep -F -q -e "$1" out; }

# The names of DIR's entries, sorted, on one line ('-' when none).
entries() {
    _l=$(ls -A "$1" 2>/dev/null | LC_ALL=C sort | tr '\n' ' ' | sed 's/ $//')
    echo "${_l:--}"
}

# is DIR "NAME NAME ..." (or "-"): DIR holds exactly these entries.
is() {
    _got=$(entries "$1")
    [ "$_got" = "$2" ] || { echo "    $1 holds: $_got" >&2; return 1; }
}

# Nothing in DIR (recursively) named .* or *.tmp*.
no_temps() {
    _t=$(find "$1" \( -name '.*' -o -name '*.tmp*' \) ! -name . ! -name .. -print)
    [ -z "$_t" ] || { echo "    temporary files: $_t" >&2; return 1; }
}

# iinfo starts as slowly as texanim, so images are described in one batch:
# describe FILE... writes `iinfo -a -v FILE...` into ./info.
describe() {
    iinfo -a -v "$@" >info 2>&1 || :
}

# FILE's section of ./info.
section() {
    awk -v f="$1" '$1 == f { on = 1; print; next } /^[^ ]/ { on = 0 } on' info
}

# img_is FILE "WxH TYPE FORMAT": from ./info.
img_is() {
    _i=$(section "$1" | head -n 1 |
        sed -n 's/^.* : *\([0-9][0-9]*\) x *\([0-9][0-9]*\), [0-9] channel, \([a-z0-9]*\) \([a-z]*\).*/\1x\2 \3 \4/p')
    [ "$_i" = "$2" ] || { echo "    $1: '$_i', expected '$2'" >&2; return 1; }
}

# The number of subimages (GIF frames) of FILE, from ./info.
subimages() {
    _s=$(section "$1")
    if [ -z "$_s" ]; then
        echo 0
    elif echo "$_s" | grep -q '^ *[0-9][0-9]* subimages:'; then
        echo "$_s" | sed -n 's/^ *\([0-9][0-9]*\) subimages:.*/\1/p' | head -n 1
    else
        echo 1
    fi
}

# meta FILE STRING: FILE's section of ./info holds STRING.
meta() {
    section "$1" | grep -F -q -e "$2"
}

# Every FILE decodes completely (iinfo --hash reads all the pixels).
readable() {
    _n=$#
    _h=$(iinfo --hash "$@" 2>&1) || return 1
    _good=$(printf '%s\n' "$_h" | grep -c 'SHA-1: [0-9A-F]\{40\}' || :)
    [ "$_good" -eq "$_n" ] || { printf '%s\n' "$_h" | grep -i error | head -n 3 >&2; return 1; }
}

same_files() { cmp -s "$1" "$2"; }

# The number of existing files among the arguments (an unmatched glob counts 0).
count() {
    _c=0
    for _f in "$@"; do [ -e "$_f" ] && _c=$((_c + 1)); done
    echo "$_c"
}

eq() { [ "$1" = "$2" ] || { echo "    got '$1', expected '$2'" >&2; return 1; }; }

# A small scene file with a YAML syntax error on line 4, and one with an
# unknown key.
write_scenes() {
    printf 'texanim: 1\nframes: 4\nbase:\n  - noise: {scale: [1, 2}\n' >syntax.yaml
    printf 'texanim: 1\nframes: 4\nbase:\n  - noise: {scal: 2}\n' >unknown.yaml
    printf 'texanim: 1\nfrmes: 4\nbase:\n  - noise: {}\n' >unknown-top.yaml
}

# ---- groups ---------------------------------------------------------------

g_info() {
    # --version: the version of include/texanim/version.h
    v=$(for p in MAJOR MINOR PATCH; do
            sed -n "s/^#define TA_VERSION_$p  *\([0-9][0-9]*\).*/\1/p" "$src/include/texanim/version.h"
        done | tr '\n' . | sed 's/\.$//')
    expect "--version" 0 "$T" --version
    that "--version prints $v from version.h" grep -q "^texanim $v " out
    expect "no command" 2 "$T"
    that "no command: usage on stderr" err_has "usage: texanim COMMAND"
    expect "unknown command" 2 "$T" frobnicate
    that "unknown command: message" err_has "unknown command 'frobnicate'"

    # list: every effect of texanim(5) and the 10 presets
    expect "list" 0 "$T" list
    sed -n '/^effects:/,/^presets:/p' out >effects.txt
    sed -n '/^presets:/,$p' out >presets.txt
    effects=$(sed -n '/BEGIN EFFECTS/,/END EFFECTS/s/^\.B \([a-z_0-9]*\)$/\1/p' "$src/man/texanim.5")
    missing=
    n=0
    for e in $effects; do
        n=$((n + 1))
        grep -q "^  $e  *[a-z]" effects.txt || missing="$missing $e"
    done
    that "list shows the $n effects of texanim(5)" eq "${missing:-none}" none
    that "list: $n effect lines" eq "$(grep -c '^  ' effects.txt)" "$n"
    missing=
    np=0
    for f in "$src"/effects/presets/*.yaml; do
        p=$(basename "$f" .yaml)
        np=$((np + 1))
        grep -q "^  $p  *[a-zA-Z]" presets.txt || missing="$missing $p"
    done
    that "list shows every preset, with its summary" eq "${missing:-none}" none
    that "10 presets, 10 preset lines" eq "$np $(grep -c '^  ' presets.txt)" "10 10"
    # each summary one complete sentence: every preset line ends with '.'
    that "list: every preset summary ends a sentence" eq \
        "$(grep '^  ' presets.txt | grep -cv '\.$')" 0
    expect "list with an argument" 2 "$T" list extra

    # show
    expect "show an effect" 0 "$T" show cycloid
    that "show cycloid: kind and parameters" sh -c 'grep -q "^cycloid (motion): " out && grep -q "^  periods  *float  *default 3" out'
    expect "show a preset" 0 "$T" show apple
    that "show apple: its scene file" sh -c 'head -n 1 out | grep -q "^# apple:" && grep -q "^texanim: 1" out'
    cp out apple.yaml
    expect "show an unknown name" 1 "$T" show nosuch
    that "show nosuch: message" err_has "no effect or preset named 'nosuch'"
    expect "show without a name" 2 "$T" show
    expect "show flame (a preset and an effect)" 0 "$T" show flame
    that "show flame: the preset, a note about the effect on stderr" \
        sh -c 'head -n 1 out | grep -q "^# flame:" && grep -q "also an effect" err'
    expect "show --effect flame" 0 "$T" show --effect flame
    that "show --effect flame: the effect's parameters" grep -q "^flame (base): " out
    expect "show --preset cycloid (not a preset)" 1 "$T" show --preset cycloid
    that "show --preset cycloid: message" err_has "no preset named 'cycloid'"

    # check
    write_scenes
    expect "check a scene file" 0 "$T" check apple.yaml
    that "check: the ok line" out_has "apple.yaml: ok ("
    expect "check a preset" 0 "$T" check planet
    that "check planet: the ok line" out_has "planet: ok ("
    expect "check a YAML syntax error" 1 "$T" check syntax.yaml
    that "syntax error: file:line:col: message" grep -q '^syntax\.yaml:4:[0-9][0-9]*: .' err
    expect "check an unknown key" 1 "$T" check unknown.yaml
    that "unknown key: file:line:col and the suggestion" \
        grep -q "^unknown\.yaml:4:[0-9]*: unknown key 'scal'.*did you mean 'scale'" err
    expect "check an unknown top-level key" 1 "$T" check unknown-top.yaml
    that "unknown top-level key: the suggestion" grep -q "^unknown-top\.yaml:2:1: .*did you mean 'frames'" err
    expect "check a missing file" 1 "$T" check missing.yaml
    that "missing file: named in the message" err_has "missing.yaml"
    expect "check an unknown preset" 1 "$T" check nosuch
    that "unknown preset: message" err_has "neither a scene file nor a preset"
    expect "check without a scene" 2 "$T" check
}

g_help() {
    for c in list show check emit render pov compare bench demo preview; do
        expect "$c --help" 0 "$T" $c --help
        that "$c --help: a usage line on stdout" out_has "usage:"
    done
    expect "bench --only octaves --quick" 0 "$T" bench --quick --only octaves
    that "bench --only octaves: that study alone" sh -c 'grep -q "== octaves" out && ! grep -q "== main" out && ! grep -q "== targets" out'
    expect "bench --only with a bad study" 2 "$T" bench --only nosuch
    that "bench --only nosuch: message" err_has "--only takes noise, main, octaves, pov, rsl or glsl"
    # preview's argument errors, before any server starts
    expect "preview --port 70000" 2 "$T" preview --port 70000 --no-open
    that "preview --port: message" err_has "--port takes 0..65535"
    expect "preview with two scenes" 2 "$T" preview flame lava --no-open
    expect "preview of an unknown preset" 1 "$T" preview nosuch --no-open
    that "preview nosuch: message" err_has "neither a scene file nor a preset"
    expect "preview --save into a missing directory" 1 "$T" preview flame --no-open --save /nonexistent/dir/x.yaml
    that "preview --save: message" err_has "its directory does not exist"
}

g_emit() {
    # every backend, with 3 frames of 32x32
    expect "emit rsl" 0 "$T" emit --backend rsl --frames 3 --size 32x32 flame -o rsl
    that "rsl: the surface, displacement, view and RIB files" is rsl "flame.rib flame.sl flame_displace.sl flame_view.sl"
    that "rsl: a surface shader with ntime" sh -c 'grep -q "^surface " rsl/flame.sl && grep -q ntime rsl/flame.sl'
    that "rsl: a displacement shader" grep -q "^displacement " rsl/flame_displace.sl
    that "rsl: the view shader, named by the RIB" sh -c 'grep -q "^surface flame_view(" rsl/flame_view.sl && grep -q "Surface \"flame_view\"" rsl/flame.rib'
    that "rsl: one RIB frame block per frame" eq "$(grep -c FrameBegin rsl/flame.rib)" 3
    that "rsl: exact mode by default" grep -q "exact mode" rsl/flame.sl
    expect "emit rsl --snippet" 0 "$T" emit --backend rsl --snippet flame -o rsls
    that "rsl --snippet: only NAME_snippet.sl" is rsls "flame_snippet.sl"
    expect "emit rsl --mode native" 0 "$T" emit --backend rsl --mode native --frames 3 --size 32x32 flame -o rsln
    that "rsl native: the renderer's noise" sh -c 'grep -q "native mode" rsln/flame.sl && ! cmp -s rsl/flame.sl rsln/flame.sl'

    expect "emit pov" 0 "$T" emit --backend pov --frames 3 --size 32x32 flame -o pov
    that "pov: one scene per frame and the include" is pov "flame-0000.pov flame-0001.pov flame-0002.pov flame.inc"
    that "pov: POV-Ray scenes of 32x32" sh -c 'grep -q global_settings pov/flame-0002.pov && grep -q "+W32 +H32" pov/flame-0000.pov'
    that "pov: the frames differ (time folded in)" sh -c '! cmp -s pov/flame-0000.pov pov/flame-0002.pov'
    # the outputs made on several threads, reusing the first frame's plans,
    # equal those made one after another (and every preset's, exact and
    # native, with 2 and 7 threads against 1)
    expect "emit pov --threads 1 (12 frames)" 0 "$T" emit --backend pov --frames 12 --threads 1 planet -o povt1
    expect "emit pov --threads 3 (12 frames)" 0 "$T" emit --backend pov --frames 12 --threads 3 planet -o povt3
    that "pov: --threads 3 gives the bytes of --threads 1" diff -r povt1 povt3
    that "pov: every preset, 1, 2 and 7 threads, exact and native" sh -c '
        for p in $("$1" list | sed -n "/^presets:/,\$p" | awk "NR > 1 && /^  [a-z]/ {print \$1}"); do
            for m in exact native; do
                for n in 1 2 7; do
                    "$1" emit --backend pov --mode $m --frames 5 --size 16x16 --threads $n "$p" \
                        -o "pt/$p-$m-$n" >/dev/null 2>&1 || exit 1
                done
                diff -r "pt/$p-$m-1" "pt/$p-$m-2" >/dev/null && diff -r "pt/$p-$m-1" "pt/$p-$m-7" >/dev/null || exit 1
            done
        done' sh "$T"
    expect "emit --threads 0" 2 "$T" emit --backend pov --threads 0 flame -o x1
    that "--threads 0: the message" grep -q "threads takes a whole number in 1..256" err
    expect "emit pov --clock" 0 "$T" emit --backend pov --clock --frames 3 --size 32x32 flame -o povc
    that "pov --clock: NAME.pov and NAME.ini" is povc "flame.ini flame.pov"
    that "pov --clock: the scene reads clock" grep -q clock povc/flame.pov
    that "pov --clock: the INI's frames" sh -c 'grep -q "^Final_Frame=2" povc/flame.ini && grep -q "^Input_File_Name=flame.pov" povc/flame.ini'
    expect "emit pov --snippet" 0 "$T" emit --backend pov --snippet flame -o povs
    that "pov --snippet: only the include" is povs "flame.inc"
    expect "emit pov --prefix fire" 0 "$T" emit --backend pov --prefix fire --frames 2 flame -o povp
    that "--prefix: identifiers fire_*, none ta_*" sh -c 'grep -q "fire_" povp/flame.inc && ! grep -q "ta_" povp/flame.inc'
    expect "emit ir" 0 "$T" emit --backend ir flame -o ir
    that "ir: only NAME.ir" is ir "flame.ir"
    that "ir: the IR" grep -q "^# texanim IR: [0-9]* nodes" ir/flame.ir
    "$T" show planet >my-scene.yaml
    expect "emit ir of a scene file into new nested directories" 0 "$T" emit --backend ir my-scene.yaml -o irf/a/b
    that "files are named after the scene file's stem" is irf/a/b "my-scene.ir"

    # usage errors: 2, nothing written, no directory made
    expect "bad backend" 2 "$T" emit --backend vrml flame -o x1
    that "bad backend: message" err_has "--backend takes one of"
    expect "--clock with rsl" 2 "$T" emit --backend rsl --clock flame -o x1
    that "--clock with rsl: message" err_has "the rsl backend has no clock outputs"
    expect "--native-splines with ir" 2 "$T" emit --backend ir --native-splines flame -o x1
    that "--native-splines with ir: message" err_has "--native-splines is not an option of the ir backend"
    expect "--lit with pov" 2 "$T" emit --backend pov --lit flame -o x1
    that "--lit with pov: message" err_has "--lit is not an option of the pov backend"
    expect "--backend unknown" 2 "$T" emit --backend vrml flame -o x1
    that "--backend unknown: the registry's names" err_has "--backend takes one of: ir, rsl, pov, glsl, osl"
    expect "emit pov --native-splines" 0 "$T" emit --backend pov --native-splines --frames 2 --size 32x32 flame -o povn
    that "pov --native-splines: the colour map is POV-Ray's cubic_spline" grep -q "cubic_spline" povn/flame.inc
    that "pov without --native-splines: no cubic_spline" sh -c '! grep -q "cubic_spline" pov/flame.inc'
    that "usage errors make no directory" test ! -e x1

    # --expose SECTION.N.KEY[=NAME]: a parameter of the emitted code in every backend
    expect "emit glsl --expose" 0 "$T" emit --backend glsl --expose base.1.scale --expose base.1.amplitude=amp flame -o exg
    that "--expose: a GLSL uniform named EFFECT_KEY" grep -q "uniform highp float flame_flame_scale;" exg/flame.frag
    that "--expose: named by =NAME, a trailing _ without a _ of its own" grep -q "uniform highp float flame_amp_;" exg/flame.frag
    that "--expose: listed in the header" grep -q "flame_flame_scale = " exg/flame_snippet.glsl
    that "--expose: a #define in the Shadertoy form" grep -q "#define flame_flame_scale " exg/flame_shadertoy.glsl
    expect "emit pov --expose" 0 "$T" emit --backend pov --expose base.1.scale flame -o exp
    that "--expose: an overridable #declare" grep -q "#ifndef (flame_flame_scale) #declare flame_flame_scale = " exp/flame.inc
    expect "emit osl --expose" 0 "$T" emit --backend osl --expose base.1.scale flame -o exo
    that "--expose: an OSL parameter with metadata" grep -q "float min = " exo/flame.osl
    expect "--expose without an index" 1 "$T" emit --backend glsl --expose base.scale flame -o x3
    that "--expose without an index: message" err_has "--expose takes SECTION.N.KEY[=NAME]"
    expect "--expose past the section" 1 "$T" emit --backend glsl --expose base.7.scale flame -o x3
    that "--expose past the section: message" err_has "numbered from 1"
    expect "--expose an unknown key" 1 "$T" emit --backend glsl --expose base.1.nope flame -o x3
    that "--expose an unknown key: message" err_has "--expose base.1.nope"
    that "--expose errors write nothing" test ! -e x3

    # bad prefix: failure 1, a message, nothing written
    expect "bad prefix (a digit first)" 1 "$T" emit --backend rsl --prefix 9lives flame -o x2
    that "bad prefix: message" err_has "identifier prefix must be a letter"
    expect "prefix that is a reserved word" 1 "$T" emit --backend pov --prefix sin flame -o x2
    that "reserved prefix: message" err_has "reserved word"
    that "a bad prefix writes nothing" test ! -e x2

    # existing files: refused without --force, unchanged; replaced with it
    expect "emit rsl (2 frames)" 0 "$T" emit --backend rsl --frames 2 flame -o ex
    echo 'old shader' >ex/flame_displace.sl
    rm ex/flame.rib
    sums=$(cksum ex/flame.sl ex/flame_displace.sl)
    expect "existing files without --force" 1 "$T" emit --backend rsl --frames 2 flame -o ex
    that "existing files: message" err_has "exists (use --force to overwrite)"
    that "existing files: unchanged" eq "$(cksum ex/flame.sl ex/flame_displace.sl)" "$sums"
    that "existing files: no other file written" is ex "flame.sl flame_displace.sl flame_view.sl"
    expect "existing files with --force" 0 "$T" emit --backend rsl --frames 2 --force flame -o ex
    that "--force: replaced" sh -c 'grep -q "^displacement " ex/flame_displace.sl && test -s ex/flame.rib'
    that "--force: as a fresh run" cmp -s ex/flame_displace.sl rsl/flame_displace.sl
    # --force leaves a file that already holds the bytes alone (its inode and
    # time: make does not remake what reads it), rewrites one that differs,
    # and replaces a symbolic link with the file
    "$T" emit --backend pov --frames 3 --size 16x16 flame -o same >/dev/null 2>&1
    touch -d '2001-01-01 00:00:00' same/flame-0000.pov same/flame-0001.pov
    echo changed >same/flame-0002.pov
    cp same/flame.inc same-inc && rm same/flame.inc && ln -s ../same-inc same/flame.inc
    inode0=$(ls -i same/flame-0000.pov | awk '{print $1}')
    expect "emit --force over the same files" 0 "$T" emit --backend pov --frames 3 --size 16x16 --force flame -o same
    that "--force: an unchanged file keeps its inode" eq "$(ls -i same/flame-0000.pov | awk '{print $1}')" "$inode0"
    that "--force: an unchanged file keeps its time" sh -c '[ "$(date -r same/flame-0001.pov +%Y)" = 2001 ]'
    that "--force: a changed file is written" sh -c '! grep -q "^changed" same/flame-0002.pov && grep -q global_settings same/flame-0002.pov'
    that "--force: a link is replaced by the file" sh -c '[ ! -L same/flame.inc ] && cmp -s same/flame.inc same-inc'
    # an output that cannot be written: nothing is left half done
    mkdir -p blocked/flame.rib
    expect "an output path that is a directory (--force)" 1 "$T" emit --backend rsl --force flame -o blocked
    that "blocked output: message" err_has "is a directory"
    that "blocked output: no other file written" is blocked "flame.rib"
    that "no temporary files left by emit" no_temps .
}

g_render() {
    # the default preset (flame) without SCENE; the frame count
    expect "render without SCENE, --frames 3" 0 "$T" render --frames 3 --size 24x16 -o def-%04d.png
    that "--frames 3: exactly 3 frames, named by the pattern" is . "def-0000.png def-0001.png def-0002.png err out"
    that "progress lines on a non-terminal" err_has "frame 3/3"
    expect "render flame, --quiet" 0 "$T" render flame --frames 3 --size 24x16 --quiet -o fl-%04d.png
    that "--quiet: no progress" test ! -s err
    that "without SCENE it renders flame" sh -c 'for i in 0 1 2; do cmp -s def-000$i.png fl-000$i.png || exit 1; done'

    # --range: only those frames, the full run's names and bytes
    mkdir full part rng
    expect "a full run of 6 frames" 0 "$T" render flame --frames 6 --size 32x24 --quiet -o full/f-%04d.png
    that "--frames 6: 6 frames" eq "$(count full/f-*.png)" 6
    expect "--range 2:4" 0 "$T" render flame --frames 6 --size 32x24 --range 2:4 --quiet -o part/f-%04d.png
    that "--range 2:4: only frames 2, 3 and 4" is part "f-0002.png f-0003.png f-0004.png"
    that "--range: the same bytes as the full run" \
        sh -c 'for i in 2 3 4; do cmp -s full/f-000$i.png part/f-000$i.png || exit 1; done'
    expect "--range past the last frame" 2 "$T" render flame --frames 6 --range 4:6 -o rng/f-%d.png
    that "--range outside: message" err_has "lies outside the 6 frames"
    expect "--range B < A" 2 "$T" render flame --frames 6 --range 4:2 -o rng/f-%d.png
    that "bad ranges write nothing" is rng "-"

    # depth, encoding and formats (a grey scene: values in [0,1])
    mkdir fmt
    printf 'texanim: 1\nframes: 2\nsize: [32, 16]\nbase:\n  - noise: {scale: 4}\ncolor:\n  palette:\n    colors: [[0, 0, 0], [1, 1, 1]]\n    interp: linear\n' >grey.yaml
    expect "--depth 16 --linear" 0 "$T" render grey.yaml --depth 16 --linear --quiet -o fmt/l-%d.png
    expect "--depth 16 --srgb" 0 "$T" render grey.yaml --depth 16 --srgb --quiet -o fmt/s-%d.png
    expect ".exr (float by default)" 0 "$T" render grey.yaml --quiet -o fmt/e-%d.exr
    expect ".exr --depth 16 (half)" 0 "$T" render grey.yaml --depth 16 --quiet -o fmt/h-%d.exr
    expect ".tif (16-bit by default)" 0 "$T" render grey.yaml --quiet -o fmt/t-%d.tif
    expect ".tiff --depth 32 (float)" 0 "$T" render grey.yaml --depth 32 --quiet -o fmt/t-%d.tiff
    expect "16-bit TIFF = 16-bit linear PNG" 0 "$T" compare --tolerance 0 fmt/t-%d.tif fmt/l-%d.png
    # the same input, the same bytes: TIFF and OpenEXR carry no time of writing
    sleep 1.1
    expect ".tif and .exr again, a second later" 0 "$T" render grey.yaml --quiet -o fmt/t2-%d.tif
    "$T" render grey.yaml --quiet -o fmt/e2-%d.exr 2>/dev/null
    that "TIFF bytes the same a second later" cmp -s fmt/t-1.tif fmt/t2-1.tif
    that "OpenEXR bytes the same a second later" cmp -s fmt/e-1.exr fmt/e2-1.exr
    expect "float EXR = 16-bit PNG within half a step" 0 "$T" compare --tolerance 0.0000077 fmt/e-%d.exr fmt/l-%d.png
    expect "half EXR = 16-bit PNG within half precision" 0 "$T" compare --tolerance 0.00025 fmt/h-%d.exr fmt/l-%d.png
    expect "--depth 32 with PNG" 2 "$T" render --depth 32 --frames 2 -o fmt/x-%d.png
    that "--depth 32 with PNG: message" err_has "does not fit PNG"
    expect "--depth 8 with EXR" 2 "$T" render --depth 8 --frames 2 -o fmt/x-%d.exr
    expect "--depth 12" 2 "$T" render --depth 12 --frames 2 -o fmt/x-%d.png
    that "bad depths write nothing" sh -c '! ls fmt | grep -q "^x-"'

    # bad patterns and usage: 2, nothing written
    mkdir pat
    expect "pattern without a conversion" 2 "$T" render --frames 2 -o pat/f.png
    that "bad pattern: message" err_has "one integer conversion"
    expect "pattern with two conversions" 2 "$T" render --frames 2 -o pat/f-%d-%d.png
    expect "pattern with %s" 2 "$T" render --frames 2 -o pat/f-%s.png
    expect "unknown image extension" 2 "$T" render --frames 2 -o pat/f-%d.jpg
    that "bad extension: message" err_has "must end in .png, .exr, .tif or .tiff"
    expect "nothing to write" 2 "$T" render --frames 2
    expect "--mode (for pov only)" 2 "$T" render --mode native --frames 2 -o pat/f-%d.png
    that "--mode: message" err_has "--mode is for texanim pov"
    that "usage errors write nothing" is pat "-"

    that "no temporary files left by render" no_temps .
    if [ $have_iinfo = 0 ]; then
        skip oiio "image read-back"
        return 0
    fi
    describe fl-0000.png fmt/l-1.png fmt/s-1.png fmt/e-1.exr fmt/h-1.exr fmt/t-1.tif fmt/t-1.tiff
    that "8-bit PNG by default, of the asked size" img_is fl-0000.png "24x16 uint8 png"
    that "--depth 16: a 16-bit PNG" img_is fmt/l-1.png "32x16 uint16 png"
    that "--linear: tagged linear" meta fmt/l-1.png 'ColorSpace: "linear"'
    that "--srgb: tagged sRGB" meta fmt/s-1.png 'ColorSpace: "sRGB"'
    that ".exr: float OpenEXR" img_is fmt/e-1.exr "32x16 float openexr"
    that ".exr --depth 16: half OpenEXR" img_is fmt/h-1.exr "32x16 half openexr"
    that ".tif: 16-bit TIFF" img_is fmt/t-1.tif "32x16 uint16 tiff"
    that ".tiff --depth 32: float TIFF" img_is fmt/t-1.tiff "32x16 float tiff"
}

g_render2() {
    # failures: 1, nothing written
    mkdir nof
    expect "a missing output directory" 1 "$T" render --frames 2 --size 16x16 -o nodir/f-%d.png
    that "missing directory: message" err_has "does not exist"
    expect "--gif into a missing directory" 1 "$T" render --frames 2 --size 16x16 -o nof/f-%d.png --gif nodir/a.gif
    that "missing directories: no frame written" is nof "-"
    that "no directory made" test ! -e nodir

    # existing frames: refused without --force, replaced with it
    mkdir ex
    expect "render 3 frames" 0 "$T" render --frames 3 --size 16x16 --quiet -o ex/f-%d.png
    rm ex/f-0.png ex/f-2.png
    echo 'not a frame' >ex/f-1.png
    expect "an existing frame without --force" 1 "$T" render --frames 3 --size 16x16 -o ex/f-%d.png
    that "existing frame: message" err_has "ex/f-1.png exists (use --force to overwrite)"
    that "existing frame: unchanged, no other frame written" \
        sh -c 'test "$(cat ex/f-1.png)" = "not a frame" && test ! -e ex/f-0.png && test ! -e ex/f-2.png'
    expect "an existing frame with --force" 0 "$T" render --frames 3 --size 16x16 --force --quiet -o ex/f-%d.png
    that "--force: every frame written" is ex "f-0.png f-1.png f-2.png"
    : >ex/a.gif
    expect "an existing GIF without --force" 1 "$T" render --frames 3 --size 16x16 --gif ex/a.gif
    that "existing GIF: kept" test ! -s ex/a.gif

    # GIF and contact sheet
    mkdir gs
    expect "--gif and --sheet" 0 "$T" render --frames 5 --size 20x12 --quiet --gif gs/a.gif --sheet gs/s.png -o gs/f-%d.png
    expect "--sheet-cols 3, --fps 25" 0 "$T" render --frames 5 --size 20x12 --quiet --fps 25 --sheet-cols 3 --gif gs/b.gif --sheet gs/s3.png
    expect "--range 1:3 with a GIF and a sheet" 0 "$T" render --frames 5 --size 20x12 --range 1:3 --quiet --gif gs/r.gif --sheet gs/r.png
    that "only the frames, GIFs and sheets asked for" is gs "a.gif b.gif f-0.png f-1.png f-2.png f-3.png f-4.png r.gif r.png s.png s3.png"
    that "no temporary files left by render" no_temps .

    # read back
    if [ $have_iinfo = 0 ]; then
        skip oiio "image read-back"
        return 0
    fi
    describe ex/f-1.png gs/a.gif gs/b.gif gs/r.gif gs/s.png gs/s3.png gs/r.png
    that "--force: the frame replaced by a PNG" img_is ex/f-1.png "16x16 uint8 png"
    that "GIF: 5 frames" eq "$(subimages gs/a.gif)" 5
    that "GIF: 20x12" sh -c 'grep "^gs/a.gif " info | head -n 1 | grep -q ": *20 x *12, "'
    that "GIF --fps 25" meta gs/b.gif "FramesPerSecond: 100/4 (25)"
    that "GIF of --range 1:3: 3 frames" eq "$(subimages gs/r.gif)" 3
    # sheet: cols*W + (cols+1)*2 by rows*H + (rows+1)*2 (2-pixel gaps), with
    # min(frames, 4) columns by default
    that "sheet, 4 columns, 2 rows: 4*20+5*2 x 2*12+3*2" img_is gs/s.png "90x30 uint8 png"
    that "sheet, 3 columns, 2 rows: 3*20+4*2 x 2*12+3*2" img_is gs/s3.png "68x30 uint8 png"
    that "sheet of 3 frames: 3*20+4*2 x 12+2*2" img_is gs/r.png "68x16 uint8 png"
}

g_compare() {
    expect "render 4 frames of 16x16" 0 "$T" render flame --frames 4 --size 16x16 --quiet -o a-%d.png
    expect "render 16x8" 0 "$T" render flame --frames 4 --size 16x8 --range 0:0 --quiet -o s-%d.png
    expect "compare identical images" 0 "$T" compare a-1.png a-1.png
    that "identical: max 0" sh -c 'grep -q "^max: 0$" out && grep -q "^psnr: inf" out'
    expect "compare different images" 0 "$T" compare a-0.png a-1.png
    max=$(sed -n 's/^max: //p' out)
    that "different: max > 0 ($max)" awk "BEGIN { exit !(${max:-0} > 0) }"
    below=$(awk "BEGIN { print ${max:-0} / 2 }")
    above=$(awk "BEGIN { print ${max:-0} * 2 }")
    expect "different, --tolerance below the max" 1 "$T" compare --tolerance "$below" a-0.png a-1.png
    that "tolerance: message" err_has "exceeds the tolerance"
    expect "different, --tolerance above the max" 0 "$T" compare --tolerance "$above" a-0.png a-1.png
    expect "size mismatch" 1 "$T" compare a-0.png s-0.png
    that "size mismatch: message" err_has "is 16x16 but s-0.png is 16x8"
    expect "frame patterns" 0 "$T" compare a-%d.png a-%d.png
    that "patterns: 4 frames" out_has "frames: 4"
    expect "a missing image" 1 "$T" compare a-0.png nosuch.png
    expect "one image and one pattern" 2 "$T" compare a-%d.png a-0.png
    mkdir d
    expect "--diff" 0 "$T" compare --diff d/diff.png a-0.png a-1.png
    expect "--diff over an existing file" 1 "$T" compare --diff d/diff.png a-0.png a-1.png
    that "--diff exists: message" err_has "exists (use --force to overwrite)"
    expect "--diff --force --scale 1" 0 "$T" compare --diff d/diff.png --force --scale 1 a-0.png a-1.png
    expect "--diff into a missing directory" 1 "$T" compare --diff nodir/diff.png a-0.png a-1.png
    that "--diff: only the diff image, no temporaries" is d "diff.png"

    # the stored reference frame (16-bit linear) within one step
    if [ -f "$ref" ]; then
        mkdir fr
        expect "render the reference frame" 0 "$T" render flame --frames 8 --size 64x64 --range 3:3 --depth 16 --linear --quiet -o fr/flame-frame%d-64.png
        that "--range 3:3: only that frame" is fr "flame-frame3-64.png"
        # measured: identical (the stored frame is the C reference's own)
        expect "frame 3 identical to tests/data/flame-frame3-64.png" 0 "$T" compare --tolerance 0 "$ref" fr/flame-frame3-64.png
    else
        bad "no reference image $ref"
    fi
    if [ $have_iinfo = 1 ]; then
        describe d/diff.png fr/flame-frame3-64.png
        that "--diff: an image of the inputs' size" img_is d/diff.png "16x16 uint8 png"
        that "the reference frame: 64x64 16-bit" img_is fr/flame-frame3-64.png "64x64 uint16 png"
    else
        skip oiio "compare: image read-back"
    fi
}

g_pov() {
    if [ $have_povray = 0 ]; then
        skip povray "pov"
        return 0
    fi
    mkdir ptmp
    expect "pov flame, 2 frames of 32x32, 16-bit" 0 env TMPDIR="$PWD/ptmp" "$T" pov flame --frames 2 --size 32x32 --depth 16 --quiet -o p-%d.png
    that "pov: the 2 frames" is . "err out p-0.png p-1.png ptmp"
    that "pov: its private directory removed" is ptmp "-"
    expect "render the same frames" 0 "$T" render flame --frames 2 --size 32x32 --depth 16 --quiet -o r-%d.png
    # one 16-bit step as in render.sh (POV-Ray's colours are single precision;
    # measured identical for these two frames)
    expect "POV-Ray's frames = the C reference's" 0 "$T" compare --tolerance 1.55e-5 p-%d.png r-%d.png
    expect "pov without SCENE" 2 "$T" pov --frames 2 -o q-%d.png
    that "pov without SCENE: message" err_has "a scene file or preset name is required"
    that "no temporary files left by pov" no_temps .
    if [ $have_iinfo = 1 ]; then
        describe p-0.png p-1.png
        that "pov: frame 0 a 16-bit PNG of 32x32" img_is p-0.png "32x32 uint16 png"
        that "pov: frame 1 a 16-bit PNG of 32x32" img_is p-1.png "32x32 uint16 png"
    else
        skip oiio "pov: image read-back"
    fi
}

g_interrupt() {
    mkdir run
    "$T" render flame --frames 400 --size 256x256 -o run/f-%04d.png >out 2>err &
    pid=$!
    # wait for the rendering to start (the executable takes a while to
    # load), then let it run about half a second
    i=0
    while [ $i -lt 300 ] && [ "$(count run/f-*.png)" -eq 0 ] && kill -0 $pid 2>/dev/null; do
        sleep 0.1
        i=$((i + 1))
    done
    sleep 0.5
    kill -INT $pid 2>/dev/null || :
    rc=0
    wait $pid || rc=$?
    that "SIGINT: exit status 130" eq "$rc" 130
    that "SIGINT: the interrupt is reported" err_has "interrupted after"
    n=$(count run/f-*.png)
    that "SIGINT: stopped early ($n of 400 frames)" test "$n" -gt 0 -a "$n" -lt 400
    that "SIGINT: no temporary files" no_temps run
    if [ $have_iinfo = 0 ]; then
        skip oiio "SIGINT: frames read back"
    elif [ "$n" -gt 0 ]; then
        that "SIGINT: every frame left is a complete PNG" readable run/f-*.png
    fi
}

g_locale() {
    if [ $have_locale = 0 ]; then
        skip locale "locale"
        return 0
    fi
    mkdir de c
    "$T" show --preset flame >scene.yaml
    expect "render a scene file in de_DE.UTF-8, --fps 12.5" 0 env LC_ALL=de_DE.UTF-8 "$T" render scene.yaml --frames 3 --size 32x32 --fps 12.5 --quiet --gif de/a.gif -o de/f-%d.png
    expect "render it in C" 0 env LC_ALL=C "$T" render scene.yaml --frames 3 --size 32x32 --fps 12.5 --quiet --gif c/a.gif -o c/f-%d.png
    that "de_DE: the same frames and GIF, byte for byte" \
        sh -c 'for f in f-0.png f-1.png f-2.png a.gif; do cmp -s de/$f c/$f || exit 1; done'
    expect "emit pov in de_DE" 0 env LC_ALL=de_DE.UTF-8 "$T" emit --backend pov --frames 2 scene.yaml -o de/pov
    expect "emit pov in C" 0 env LC_ALL=C "$T" emit --backend pov --frames 2 scene.yaml -o c/pov
    that "de_DE: the same POV-Ray code" diff -r de/pov c/pov
    expect "compare --tolerance 0.5 in de_DE" 0 env LC_ALL=de_DE.UTF-8 "$T" compare --tolerance 0.5 de/f-0.png c/f-0.png
    if [ $have_iinfo = 1 ]; then
        describe de/a.gif
        that "de_DE: --fps 12.5 read as 12.5" meta de/a.gif "FramesPerSecond: 100/8 (12.5)"
    else
        skip oiio "locale: GIF read back"
    fi
}

# ---- run the groups in parallel, then report --------------------------------

# TA_CLI_GROUPS="render compare" runs only those groups.
groups=${TA_CLI_GROUPS:-"info help emit render render2 compare pov interrupt locale"}
for g in $groups; do
    mkdir "$tmp/$g"
    (
        cd "$tmp/$g"
        t0=$(date +%s)
        g_$g >"$tmp/$g.log" 2>&1
        echo "$npass $nfail $(($(date +%s) - t0))" >"$tmp/$g.res"
    ) &
done
wait

total_pass=0
total_fail=0
for g in $groups; do
    if [ -f "$tmp/$g.res" ]; then
        read -r p f secs <"$tmp/$g.res"
        echo "== $g ($secs s)"
        cat "$tmp/$g.log"
    else
        echo "== $g"
        cat "$tmp/$g.log"
        echo "FAIL: group $g stopped early (an unexpected command failed)"
        p=0 f=1
    fi
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
done
echo "$total_pass passed, $total_fail failed"
[ ! -s "$tmp/skipped" ] || ta_skipped=" $(sort -u "$tmp/skipped" | tr '\n' ' ' | sed 's/ $//')"
ta_exit "$total_fail"
