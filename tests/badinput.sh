#!/bin/sh
# badinput.sh BUILD_DIR: the bad-input catalogue through the real CLI.
#
# Each scene case (a file in tests/badinput/) goes through `texanim check`
# and `texanim render` (frames, a GIF and a contact sheet asked for); each
# must exit with its status, print its message (a substring, and
# FILE:LINE:COL where the error has a position) and leave no file behind
# (output, temporary or hidden). Then the output cases: a frame path through
# a regular file used as a directory, and a full disk simulated with
# RLIMIT_FSIZE (`ulimit -f`: the frame's write fails, the renderer must say
# so, exit 1 and leave neither the frame nor its temporary file; CI runs as
# root, so permission bits would prove nothing). Prints 'N passed, M failed'.
set -u

if [ $# -ne 1 ]; then
    echo "usage: $0 BUILD_DIR" >&2
    exit 2
fi
T=$1/tools/texanim
D=$(cd "$(dirname "$0")" && pwd)/badinput
if [ ! -x "$T" ]; then
    echo "badinput: $T is not an executable" >&2
    exit 2
fi
W=$(mktemp -d "${TMPDIR:-/tmp}/texanim-badinput.XXXXXX") || exit 2
trap 'rm -rf "$W"' EXIT INT TERM
pass=0
fail=0

ok() {
    pass=$((pass + 1))
    echo "ok   $1"
}

bad() {
    fail=$((fail + 1))
    echo "FAIL $1: $2"
    if [ -s "$W/err" ]; then
        sed 's/^/     | /' "$W/err" | head -5
    fi
}

# The files in a directory, hidden ones too (none expected).
leftovers() {
    ls -A "$1" 2>/dev/null | tr '\n' ' '
}

# expect NAME WANT_STATUS GOT_STATUS SUBSTRING [FILE:LINE:COL]
# Checks the status and stderr ($W/err) of the command just run.
expect() {
    if [ "$3" -ne "$2" ]; then
        bad "$1" "exit status $3, expected $2"
    elif ! grep -qF -- "$4" "$W/err"; then
        bad "$1" "no '$4' in the message"
    elif [ -n "${5-}" ] && ! grep -qF -- "$5: " "$W/err"; then
        bad "$1" "no position '$5: ' in the message"
    elif [ -n "$(leftovers "$W/out")" ]; then
        bad "$1" "left files behind: $(leftovers "$W/out")"
    else
        ok "$1"
    fi
}

# scene NAME FILE STATUS SUBSTRING [LINE:COL]: check and render.
scene() {
    name=$1 file=$2 status=$3 msg=$4 pos=
    [ -n "${5-}" ] && pos=$file:$5
    rm -rf "$W/out" && mkdir "$W/out"
    "$T" check "$file" >"$W/log" 2>"$W/err"
    expect "$name (check)" "$status" $? "$msg" "$pos"
    rm -rf "$W/out" && mkdir "$W/out"
    "$T" render "$file" --quiet --threads 1 --frames 2 --size 16x16 -o "$W/out/f-%04d.png" \
        --gif "$W/out/a.gif" --sheet "$W/out/s.png" >"$W/log" 2>"$W/err"
    expect "$name (render)" "$status" $? "$msg" "$pos"
}

# ---- scenes: one case per class ---------------------------------------------

scene "YAML syntax" "$D/syntax.yaml" 1 "YAML syntax error: mismatched flow mapping end" 3:18
scene "wrong type" "$D/wrong-type.yaml" 1 "fbm.scale: expected a number, got 'abc'" 3:18
scene "out of range" "$D/out-of-range.yaml" 1 "fbm.octaves must lie in [0, 16]" 3:20
scene "NaN" "$D/nan.yaml" 1 "fbm.scale: expected a finite number, got '.nan'" 3:18
scene "infinity" "$D/inf.yaml" 1 "fbm.weight: expected a finite number, got '-.inf'" 3:19
scene "unknown key" "$D/unknown-key.yaml" 1 "unknown key 'octave' in fbm; did you mean 'octaves'?" 3:11
scene "unknown effect" "$D/unknown-effect.yaml" 1 "unknown effect 'fbn' in base; did you mean 'fbm'?" 3:5
scene "duplicate key" "$D/duplicate-key.yaml" 1 \
    "duplicate key 'fov' in camera (first given at line 3, column 3)" 5:3
scene "huge number (1e400)" "$D/huge-float.yaml" 1 "fbm.scale: expected a finite number, got '1e400'" 3:18
scene "huge frame count" "$D/huge-frames.yaml" 1 "frames must lie in 1..100000" 2:9
scene "deep nesting (1000 [)" "$D/deep-nesting.yaml" 1 "YAML syntax error: Max depth" 2:69
scene "alias bomb (billion laughs)" "$D/alias-bomb.yaml" 1 "YAML anchors (here &lol0) are not allowed" 3:7
scene "anchor" "$D/anchor.yaml" 1 "YAML anchors (here &n) are not allowed" 2:9
scene "quoted string with escapes (libfyaml leaked on it)" "$D/quoted-escapes.yaml" 1 \
    "fbm.scale: expected a number, got the quoted string '''''''''''''''*'" 4:14
scene "YAML tag" "$D/tag.yaml" 1 "YAML tags (here !!int) are not allowed" 2:9
scene "two documents" "$D/two-documents.yaml" 1 "a scene file holds one YAML document" 2:1
scene "no format version" "$D/no-version.yaml" 1 "missing format version" 1:1
scene "empty file" "$D/empty.yaml" 1 "empty scene file" 1:1
scene "binary garbage" "$D/binary-garbage.bin" 1 "not text: a NUL byte" 1:8
scene "non-UTF-8 key" "$D/non-utf8-key.yaml" 1 "not UTF-8 text: byte 0xe9" 3:13
scene "non-UTF-8 effect name" "$D/non-utf8-name.yaml" 1 "not UTF-8 text: byte 0xff" 3:6
# Valid YAML whose parameters do not go together (the effects' checks, which
# ta_prog_create runs too): reported at the parameter at fault.
scene "list not one per colour" "$D/lowering.yaml" 1 \
    "palettes.functions holds 1 time functions" 6:16
scene "remap with lo above hi" "$D/remap-order.yaml" 1 "remap: lo must be below hi" 4:26
scene "palettes of different sizes" "$D/palette-sizes.yaml" 1 \
    "palettes.palette2 has 2 colours but palette1 has 3" 6:15
scene "no base texture" "$D/no-base.yaml" 1 "the scene has no base texture" 1:1
scene "bound evolve in a loop" "$D/evolve-loop.yaml" 1 \
    "fbm: evolve cannot be bound to time in a looping scene" 4:19
scene "zero wood axis" "$D/wood-axis.yaml" 1 "wood: axis must not be the zero vector" 3:18
scene "hermite tangents not one per colour" "$D/hermite-tangents.yaml" 1 \
    "hermite.tangents holds 3 numbers" 6:15
scene "view overflowing (width)" "$D/view-overflow.yaml" 1 \
    "view.x: the window [-1e+308, 1e+308] overflows" 2:11
scene "view overflowing (noise coordinates)" "$D/view-noise-overflow.yaml" 1 \
    "view: the noise would be sampled at coordinates that overflow" 2:31
scene "perspective camera nearer than 1e-3 of the view" "$D/camera-near.yaml" 1 \
    "camera.distance 1e-05 is below 1e-3 of the view's extent 2" 2:45
scene "eye on the sphere" "$D/camera-inside-sphere.yaml" 1 \
    "camera.distance 1 puts the eye on or inside the sphere of radius 1" 2:59
# A view at 1e12: accepted, with the double precision warning (render and
# check go on; the frame is written).
rm -rf "$W/out" && mkdir "$W/out"
"$T" render "$D/ok-far-view.yaml" --quiet -o "$W/out/f-%d.png" >"$W/log" 2>"$W/err"
st=$?
if [ "$st" -ne 0 ]; then
    bad "view at 1e12 (precision warning)" "exit status $st, expected 0"
elif ! grep -qF "texanim: warning: the noise is sampled at coordinates up to 1.28e+14, past 1e9" "$W/err"; then
    bad "view at 1e12 (precision warning)" "no precision warning"
elif [ "$(leftovers "$W/out")" != "f-0.png " ]; then
    bad "view at 1e12 (precision warning)" "outputs: $(leftovers "$W/out")"
else
    ok "view at 1e12 (precision warning)"
fi
rm -rf "$W/out" && mkdir "$W/out"
"$T" check "$D/ok-far-view.yaml" >"$W/log" 2>"$W/err"
expect "view at 1e12 (check: the precision warning)" 0 $? \
    "texanim: warning: the noise is sampled at coordinates up to 1.28e+14, past 1e9"
# Over the 1 MiB limit (made here, not stored): no position.
{
    echo "texanim: 1"
    head -c 1048576 /dev/zero | tr '\0' '#'
} >"$W/large.yaml"
scene "file over 1 MiB" "$W/large.yaml" 1 "scene file too large"
# 45,000 anchors in 0.5 MB (made here): refused at the first, from the
# parser's events (a built document took 10-48 s to free).
{
    echo "texanim: 1"
    echo "junk:"
    awk 'BEGIN { for (i = 0; i < 45000; i++) print "- &a" i " " i }'
} >"$W/anchors.yaml"
scene "45,000 anchors" "$W/anchors.yaml" 1 "YAML anchors (here &a0) are not allowed" 3:3
scene "missing file" "$W/no-such.yaml" 1 "cannot open scene file: No such file or directory"
mkdir "$W/dir.yaml"
scene "directory as scene" "$W/dir.yaml" 1 "cannot read scene file: Is a directory"

# ---- outputs ----------------------------------------------------------------

# A frame path through a regular file.
rm -rf "$W/out" && mkdir "$W/out"
: >"$W/out/plain"
"$T" render "$D/ok-256.yaml" --quiet -o "$W/out/plain/f-%d.png" >"$W/log" 2>"$W/err"
st=$?
if [ "$st" -ne 1 ]; then
    bad "path through a regular file" "exit status $st, expected 1"
elif ! grep -qF "$W/out/plain/f-0.png" "$W/err"; then
    bad "path through a regular file" "the message does not name $W/out/plain/f-0.png"
elif [ "$(leftovers "$W/out")" != "plain " ] || [ -s "$W/out/plain" ]; then
    bad "path through a regular file" "left files behind: $(leftovers "$W/out")"
else
    ok "path through a regular file"
fi

# A full disk: files of at most 8 blocks (4 KiB in dash, 8 in bash), and a
# 256x256 16-bit frame (some 400 KB). First with SIGXFSZ at its default (the CLI
# must not be killed by it), then ignored by the caller (the write itself
# fails with EFBIG).
for how in default ignored; do
    rm -rf "$W/out" && mkdir "$W/out"
    # (The outer group keeps the shell's own "File size limit exceeded"
    # notice, should the CLI die of SIGXFSZ, out of the test's output.)
    {
        (
            [ "$how" = ignored ] && trap '' XFSZ
            ulimit -f 8 && exec "$T" render "$D/ok-256.yaml" --quiet --depth 16 -o "$W/out/f-%d.png"
        ) >"$W/log" 2>"$W/err"
        st=$?
    } 2>/dev/null
    name="full disk (ulimit -f 8, SIGXFSZ $how)"
    if [ "$st" -ne 1 ]; then
        bad "$name" "exit status $st, expected 1 (left: $(leftovers "$W/out"))"
    elif ! grep -qF "$W/out/f-0.png" "$W/err"; then
        bad "$name" "the message does not name $W/out/f-0.png"
    elif [ -n "$(leftovers "$W/out")" ]; then
        bad "$name" "left files behind: $(leftovers "$W/out")"
    else
        ok "$name"
    fi
done

# A frame pattern's field width beyond 9 (snprintf would make gigabytes of
# padding, or fail), an output that is another output of the same run, and
# an emit into new directories on a full disk (the directories it made go
# too). The same cases with more checks: tests/outputs.sh.
rm -rf "$W/out" && mkdir "$W/out"
"$T" render "$D/ok-256.yaml" --quiet -o "$W/out/f-%2147483647d.png" >"$W/log" 2>"$W/err"
expect "-o with field width 2147483647" 2 $? "the field width of the frame number is at most 9"
rm -rf "$W/out" && mkdir "$W/out"
"$T" render "$D/ok-256.yaml" --quiet --frames 4 --size 16x16 -o "$W/out/f-%d.png" \
    --sheet "$W/out/./f-3.png" >"$W/log" 2>"$W/err"
expect "--sheet naming a frame file" 2 $? "frame 3 (-o) and --sheet are the same file"
rm -rf "$W/out" && mkdir "$W/out"
{
    (
        trap '' XFSZ
        ulimit -f 1 && exec "$T" emit --backend pov --frames 2 "$D/ok-256.yaml" -o "$W/out/a/b/c"
    ) >"$W/log" 2>"$W/err"
    st=$?
} 2>/dev/null
expect "emit into new directories on a full disk" 1 "$st" "File too large"

# ---- images and memory ------------------------------------------------------

# A 74-byte PNG whose header claims 100000x100000 pixels (IHDR with its CRC,
# a small IDAT, IEND; the bytes are written out here). `compare` must refuse
# it by its header, before allocating for it (it used to abort, exit 134,
# with an uncaught std::bad_alloc).
printf '\211PNG\015\012\032\012\000\000\000\015IHDR\000\001\206\240\000\001\206\240\010\002\000\000\000\0470\234\237' \
    >"$W/huge.png"
printf '\000\000\000\021IDATx\234c\140\030\005\243\140\024\014w\000\000\003\350\000\001\263\246\323F' \
    >>"$W/huge.png"
printf '\000\000\000\000IEND\256B\140\202' >>"$W/huge.png"
rm -rf "$W/out" && mkdir "$W/out"
"$T" render "$D/ok-256.yaml" --quiet --size 8x8 -o "$W/small-%d.png" >"$W/log" 2>"$W/err"
"$T" compare "$W/huge.png" "$W/small-0.png" --diff "$W/out/d.png" >"$W/log" 2>"$W/err"
expect "PNG header claiming 100000x100000 (compare)" 1 $? \
    "huge.png: the image claims 100000x100000 pixels in 3 channels; texanim reads images of 1 to 16384x16384 pixels"
"$T" compare "$W/small-0.png" "$W/huge.png" >"$W/log" 2>"$W/err"
expect "PNG header claiming 100000x100000 (second image)" 1 $? "the image claims 100000x100000"

# Out of memory: renders with a GIF or a contact sheet (kept frames, then
# the sheet or the GIF built in memory) under an address-space limit of
# 550 MB, from a few frames (fits) to many (cannot). Each must either
# succeed with its file or exit 1 with "out of memory" and leave nothing;
# never abort (std::bad_alloc, exit 134) or crash (OpenImageIO's GIF
# writer's unchecked mallocs, exit 139). At least the largest must run out.
# Sanitizer runtimes reserve terabytes of address space, so that build
# skips these cases (the test's environment says which build it is).
if [ -n "${TA_SANITIZE-}" ] && [ "$TA_SANITIZE" != none ]; then
    echo "skip out of memory cases (a sanitized build: $TA_SANITIZE)"
else
    ran_out=0
    # (Under the limit here: a 512x512 sheet of 4 frames fits, 16 do not
    # (the sheet's encoding fails, in C++), a GIF of 30 does not (its
    # encoder's memory), and 48 frames do not fit at all (a frame's buffer,
    # in C).)
    for fk in 4:sheet 16:sheet 48:sheet 4:gif 30:gif 48:gif; do
        f=${fk%:*} kind=${fk#*:}
        name="out of memory ($f frames of 512x512, --$kind, ulimit -v 563200)"
        rm -rf "$W/out" && mkdir "$W/out"
        {
            (
                ulimit -v 563200 &&
                    exec "$T" render "$D/ok-256.yaml" --quiet --threads 1 --frames $f \
                        --size 512x512 --$kind "$W/out/x.$([ $kind = gif ] && echo gif || echo png)"
            ) >"$W/log" 2>"$W/err"
            st=$?
        } 2>/dev/null
        if [ "$st" -eq 0 ]; then
            if [ "$(leftovers "$W/out")" = "x.gif " ] || [ "$(leftovers "$W/out")" = "x.png " ]; then
                ok "$name: fits"
            else
                bad "$name" "exit 0 but the output is: $(leftovers "$W/out")"
            fi
        else
            ran_out=$((ran_out + 1))
            expect "$name" 1 "$st" "out of memory"
        fi
    done
    if [ "$ran_out" -eq 0 ]; then
        bad "out of memory" "no render ran out of memory under ulimit -v 563200 (the cases test nothing)"
    else
        ok "out of memory: $ran_out of 6 renders ran out"
    fi
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
