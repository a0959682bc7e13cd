#!/bin/sh
# A missing tool is a skip, and a failure when TA_REQUIRE names it: the
# tests that need povray, iinfo (oiio), groff, chromium (browser) or the
# de_DE.UTF-8 locale run
# with them hidden, and must exit 77 (Meson's skip), then 1 with TA_REQUIRE
# naming the tool, with a message naming it; an unknown name in TA_REQUIRE
# fails too, and the tool-free group of test_pov still runs and passes.
# test_glrun and glrun run with the EGL driver hidden (tests/gl).
#
# usage: tests/missing-tools.sh BUILD_DIR [SOURCE_DIR]
#
# The tools are hidden by a PATH of one directory holding a symbolic link to
# every other program on PATH, and the locale by LOCPATH (when it is set,
# glibc reads no locale archive; where the locale is a directory in the
# default path instead, that check cannot run and the test exits 77).
# Prints "ok: ..." or "FAIL: ..." per check and "N passed, M failed".
set -eu
[ $# -ge 1 ] && [ $# -le 2 ] || { echo "usage: $0 BUILD_DIR [SOURCE_DIR]" >&2; exit 2; }
build=$(cd "$1" && pwd)
src=$(cd "${2:-$(dirname "$0")/..}" && pwd)
. "$src/tests/require.sh"
unset TA_REQUIRE TA_CLI_GROUPS

tmp=$(mktemp -d "${TMPDIR:-/tmp}/texanim-tools-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM HUP

# PATH without povray, iinfo, groff and chromium: the first of each name wins, as on PATH.
mkdir "$tmp/bin" "$tmp/locales"
(
    IFS=:
    for d in $PATH; do
        [ -d "$d" ] || continue
        for f in "$d"/*; do
            n=${f##*/}
            case $n in povray|iinfo|groff|chromium) continue ;; esac
            [ -x "$f" ] && [ ! -e "$tmp/bin/$n" ] && ln -s "$f" "$tmp/bin/$n"
        done
    done
) 2>/dev/null || :
bare=$tmp/bin

pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok: $1"; }
bad() {
    fail=$((fail + 1))
    echo "FAIL: $1"
    sed -e 's/^/    output: /' "$tmp/out" | tail -n 5
}

# run DESC WANT_STATUS WORD CMD...: CMD (output in $tmp/out) exits with
# WANT_STATUS and its output holds WORD.
run() {
    _desc=$1 _want=$2 _word=$3
    shift 3
    _rc=0
    "$@" >"$tmp/out" 2>&1 </dev/null || _rc=$?
    if [ "$_rc" -ne "$_want" ]; then
        bad "$_desc: exit $_rc, expected $_want"
    elif ! grep -q -e "$_word" "$tmp/out"; then
        bad "$_desc: no '$_word' in the output"
    else
        ok "$_desc (exit $_rc)"
    fi
}

for n in povray iinfo groff chromium; do
    if env PATH="$bare" sh -c "command -v $n" >/dev/null 2>&1; then
        fail=$((fail + 1))
        echo "FAIL: $n is still on the trimmed PATH"
    fi
done

tp=$build/tests/test_pov
run "test_pov povray without povray: skipped" 77 "povray is missing" \
    env PATH="$bare" "$tp" povray
run "... with TA_REQUIRE=povray: failed" 1 "povray is missing and TA_REQUIRE" \
    env PATH="$bare" TA_REQUIRE=povray "$tp" povray
run "... with TA_REQUIRE=oiio,povray: failed" 1 "povray is missing and TA_REQUIRE" \
    env PATH="$bare" TA_REQUIRE=oiio,povray "$tp" povray
run "... with TA_REQUIRE=oiio: skipped" 77 "povray is missing" \
    env PATH="$bare" TA_REQUIRE=oiio "$tp" povray
run "TA_REQUIRE=povary (unknown): failed" 1 "unknown tool 'povary'" \
    env PATH="$bare" TA_REQUIRE=povary "$tp" povray
run "test_pov emit without povray: runs and passes" 0 "PASSED" \
    env PATH="$bare" TA_REQUIRE=povray "$tp" emit

run "render.sh without povray: skipped" 77 "povray is missing" \
    env PATH="$bare" sh "$src/tests/render.sh" "$build/tools/texanim" "$src/tests/data"
run "... with TA_REQUIRE=povray: failed" 1 "povray is missing and TA_REQUIRE" \
    env PATH="$bare" TA_REQUIRE=povray sh "$src/tests/render.sh" "$build/tools/texanim"
run "render.sh with TA_REQUIRE=povray,nosuch: failed" 1 "unknown tools: nosuch" \
    env PATH="$bare" TA_REQUIRE=povray,nosuch sh "$src/tests/render.sh" "$build/tools/texanim"

run "cli.sh (group pov) without povray: skipped" 77 "skip: pov (povray is missing)" \
    env PATH="$bare" TA_CLI_GROUPS=pov sh "$src/tests/cli.sh" "$build" "$src"
run "... with TA_REQUIRE=povray: failed" 1 "FAIL: pov: povray is missing" \
    env PATH="$bare" TA_CLI_GROUPS=pov TA_REQUIRE=povray sh "$src/tests/cli.sh" "$build" "$src"

wo=$build/tests/webgl_ops
if [ -x "$wo" ]; then
    run "webgl.sh without chromium: skipped" 77 "browser is missing" \
        env -u CHROMIUM PATH="$bare" sh "$src/tests/webgl.sh" "$wo"
    run "... with TA_REQUIRE=browser: failed" 1 "browser is missing and TA_REQUIRE" \
        env -u CHROMIUM PATH="$bare" TA_REQUIRE=browser sh "$src/tests/webgl.sh" "$wo"
fi
run "preview.sh without chromium: skipped" 77 "browser is missing" \
    env -u CHROMIUM PATH="$bare" sh "$src/tests/preview.sh" "$build/tools/texanim"
run "... with TA_REQUIRE=browser: failed" 1 "browser is missing and TA_REQUIRE" \
    env -u CHROMIUM PATH="$bare" TA_REQUIRE=browser sh "$src/tests/preview.sh" "$build/tools/texanim"

run "man-lint.sh without groff: skipped" 77 "groff is missing" \
    env PATH="$bare" sh "$src/tests/man-lint.sh" "$src/man"
run "... with TA_REQUIRE=groff: failed" 1 "groff is missing and TA_REQUIRE" \
    env PATH="$bare" TA_REQUIRE=groff sh "$src/tests/man-lint.sh" "$src/man"

run "mainjob.sh without iinfo: skipped" 77 "checks that need oiio did not run" \
    env PATH="$bare" sh "$src/tests/mainjob.sh" "$build/tools/texanim"
run "... with TA_REQUIRE=oiio: failed" 1 "oiio is missing and TA_REQUIRE" \
    env PATH="$bare" TA_REQUIRE=oiio sh "$src/tests/mainjob.sh" "$build/tools/texanim"

# The locale: LOCPATH pointing at an empty directory hides it.
hidden=1
LOCPATH=$tmp/locales ta_have locale && hidden=0
tl=$build/tests/test_locale
if [ $hidden = 1 ]; then
    run "test_locale without de_DE.UTF-8: skipped" 77 "locale is missing" \
        env LOCPATH="$tmp/locales" "$tl"
    run "... with TA_REQUIRE=locale: failed" 1 "locale is missing and TA_REQUIRE" \
        env LOCPATH="$tmp/locales" TA_REQUIRE=locale "$tl"
else
    echo "skip: LOCPATH does not hide de_DE.UTF-8 here (not in a locale archive)"
    ta_skipped=" locale-hiding"
fi

# The EGL driver (tests/gl, built where EGL and GLESv2 are found): glvnd
# reads its vendor list from __EGL_VENDOR_LIBRARY_FILENAMES when it is set,
# and a file that is not there leaves it no driver.
tg=$build/tests/test_glrun
if [ -x "$tg" ]; then
    noegl=__EGL_VENDOR_LIBRARY_FILENAMES=$tmp/none.json
    if env "$noegl" "$tg" >/dev/null 2>&1; then
        echo "skip: __EGL_VENDOR_LIBRARY_FILENAMES does not hide the EGL driver here"
        ta_skipped="$ta_skipped gl-hiding"
    else
        run "test_glrun without an EGL driver: skipped" 77 "gl is missing" \
            env "$noegl" "$tg"
        run "... with TA_REQUIRE=gl: failed" 1 "gl is missing and TA_REQUIRE" \
            env "$noegl" TA_REQUIRE=gl "$tg"
        printf '#version 300 es\nout highp vec4 c;\nvoid main() { c = vec4(1.0); }\n' \
            >"$tmp/one.frag"
        run "glrun without an EGL driver: exit 77 naming the shader" 77 "one.frag: not rendered" \
            env "$noegl" "$build/tests/glrun" "$tmp/one.frag" "$tmp/one.raw"
        [ ! -e "$tmp/one.raw" ] || bad "glrun without an EGL driver left $tmp/one.raw"
    fi
fi

echo "$pass passed, $fail failed"
if [ "$fail" -gt 0 ]; then exit 1; fi
if [ -n "$ta_skipped" ]; then exit 77; fi
exit 0
