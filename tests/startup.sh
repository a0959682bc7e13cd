#!/bin/sh
# The CLI's start-up (issue 18) and its image module (tools/imgmod.h):
#  - list, show, check, emit, --help and --version load neither OpenImageIO
#    (nor the image module) nor libmicrohttpd: the objects the dynamic
#    loader initialises (LD_DEBUG=libs) are listed and searched; render,
#    the control, loads both OpenImageIO and the module;
#  - render through the module writes the stored reference frame
#    tests/data/flame-frame3-64.png byte for byte (see tests/cli.sh for
#    how it is made);
#  - a module that is missing, is no shared object, or lacks the table's
#    symbol: render, pov and compare stop at once with "texanim: cannot
#    load the image module PATH: ..." (exit 1) and leave no file, while
#    list still works;
#  - `meson install --destdir`: the installed texanim renders a 16x16
#    frame with the installed module (found below its bin directory), and
#    names the module's path under the prefix once that module is deleted.
# Usage: startup.sh BUILD_DIR SOURCE_DIR MESON PREFIX BINDIR LIBDIR
set -eu
[ $# -eq 6 ] || { echo "usage: $0 BUILD_DIR SOURCE_DIR MESON PREFIX BINDIR LIBDIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
meson=$3 prefix=$4 bindir=$5 libdir=$6
T=$build/tools/texanim
mod=$build/tools/texanim-image.so
[ -x "$T" ] && [ -f "$mod" ] || { echo "$0: no $T or no $mod" >&2; exit 1; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/texanim-startup-XXXXXX")
trap 'rm -rf "$dir"' EXIT
cd "$dir"
unset TEXANIM_IMAGE_MODULE DESTDIR
npass=0
nfail=0
ok() { npass=$((npass + 1)); echo "ok: $1"; }
bad() {
    nfail=$((nfail + 1))
    echo "FAIL: $1"
    [ -s err ] && sed -e 's/^/    stderr: /' err | head -n 6
    return 0
}

# loaded CMD...: runs CMD (its output in out and err) and writes the paths
# of the objects the dynamic loader initialised to libs; CMD's status.
loaded() {
    rm -rf ld && mkdir ld
    _rc=0
    LD_DEBUG=libs LD_DEBUG_OUTPUT="$dir/ld/ld" "$@" >out 2>err || _rc=$?
    cat ld/ld.* 2>/dev/null | sed -n 's/.*calling init: //p' > libs
    return $_rc
}

# The commands that touch no image.
mkdir em
for c in "list" "show flame" "check flame" "emit --backend rsl --force flame -o em/rsl" \
         "emit --backend pov --force flame -o em/pov" "--help" "--version"; do
    # shellcheck disable=SC2086 # the words of c are the arguments
    if ! loaded "$T" $c; then
        bad "texanim $c: exit status"
    elif ! [ -s libs ]; then
        bad "texanim $c: LD_DEBUG=libs listed nothing (cannot tell)"
    elif grep -q -e OpenImageIO -e texanim-image -e microhttpd -e gnutls libs; then
        bad "texanim $c loads $(grep -e OpenImageIO -e texanim-image -e microhttpd -e gnutls libs | tr '\n' ' ')"
    else
        ok "texanim $c: $(wc -l < libs) objects, no OpenImageIO, image module or libmicrohttpd"
    fi
done

# The control: render loads them (so the search above can find them).
if loaded "$T" render flame --frames 1 --size 16x16 --quiet -o "r-%04d.png" &&
   grep -q OpenImageIO libs && grep -qx "$mod" libs; then
    ok "texanim render loads OpenImageIO through $mod"
else
    bad "texanim render: no OpenImageIO or no $mod among the loaded objects"
fi

# Output bytes: the stored reference frame.
ref=$src/tests/data/flame-frame3-64.png
if "$T" render flame --frames 8 --size 64x64 --range 3:3 --depth 16 --linear --quiet \
        -o "fr%d.png" >out 2>err && cmp -s fr3.png "$ref"; then
    ok "render through the module: tests/data/flame-frame3-64.png byte for byte"
else
    bad "render through the module differs from $ref"
fi

# missing MODULE WHY: render, pov and compare with TEXANIM_IMAGE_MODULE=MODULE
# fail with the message (WHY: what dlopen or the check says), and nothing is
# written.
missing() {
    _m=$1 _why=$2
    for c in "render flame --frames 2 --size 16x16 --quiet -o mo/f-%04d.png" \
             "render flame --frames 2 --size 16x16 --quiet --gif mo/a.gif" \
             "pov flame --frames 1 --size 16x16 --quiet -o mo/p-%04d.png" \
             "compare r-0000.png r-0000.png"; do
        _rc=0
        rm -rf mo && mkdir mo
        # shellcheck disable=SC2086
        TEXANIM_IMAGE_MODULE=$_m "$T" $c >out 2>err || _rc=$?
        if [ $_rc -eq 1 ] && grep -qF "texanim: cannot load the image module $_m: " err &&
           grep -qF -e "$_why" err && [ -z "$(ls -A mo)" ]; then
            ok "$c, module $_m: exit 1, $(head -n 1 err)"
        else
            bad "$c with the module $_m: exit $_rc, files: $(ls -A mo | tr '\n' ' ')"
        fi
    done
}
missing "$dir/none.so" "No such file"
# (long enough for the ELF header check)
awk 'BEGIN { for (i = 0; i < 64; i++) print "not a shared object" }' > text.so
missing "$dir/text.so" "invalid ELF header"
lib=$(ls "$build"/libtexanim.so.*.* | head -n 1)
missing "$lib" "it has no symbol texanim_image_module"
if TEXANIM_IMAGE_MODULE=$dir/none.so "$T" list >out 2>err && [ ! -s err ]; then
    ok "list without the module"
else
    bad "list without the module"
fi

# The installed layout.
dest=$dir/dest
if "$meson" install -C "$build" --no-rebuild --quiet --destdir "$dest" >out 2>err; then
    ok "meson install --destdir"
    case $bindir in /*) ibin=$bindir ;; *) ibin=$prefix/$bindir ;; esac
    case $libdir in /*) ilib=$libdir ;; *) ilib=$prefix/$libdir ;; esac
    itx=$dest$ibin/texanim
    imod=$dest$ilib/texanim/texanim-image.so
    [ -f "$imod" ] && ok "the module is installed in LIBDIR/texanim" || bad "no $imod"
    # the library from the destination; nothing else is pointed at
    if LD_LIBRARY_PATH=$dest$ilib loaded "$itx" render flame --frames 1 --size 16x16 --quiet \
            -o "i-%04d.png" && cmp -s i-0000.png r-0000.png && grep -qx "$imod" libs &&
       ! grep -q "$build" libs; then
        ok "the installed texanim renders 16x16 with the installed module (as the build tree's)"
    else
        bad "the installed texanim does not render with $imod"
    fi
    rm -f "$imod"
    _rc=0
    LD_LIBRARY_PATH=$dest$ilib "$itx" render flame --frames 1 --size 16x16 --quiet \
        -o "j-%04d.png" >out 2>err || _rc=$?
    if [ -f "$ilib/texanim/texanim-image.so" ]; then
        echo "note: $ilib/texanim/texanim-image.so is installed on this machine: the missing-module message is not checked"
    elif [ $_rc -eq 1 ] && [ ! -e j-0000.png ] &&
         grep -qF "texanim: cannot load the image module $ilib/texanim/texanim-image.so: " err; then
        ok "the installed module deleted: $(head -n 1 err)"
    else
        bad "the installed module deleted: exit $_rc"
    fi
else
    bad "meson install --destdir $dest"
fi

echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
