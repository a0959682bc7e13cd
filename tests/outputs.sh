#!/bin/sh
# The command-line tool's output files and processes, through its real
# executable:
#   - without --force no file is replaced, even one that appears while the
#     run works: files made during a run at deterministic points (by
#     POV-Ray's stand-in for pov, while emit waits on a FIFO), and two
#     renders started together to the same names (exactly one succeeds, the
#     other says why, no frame is replaced);
#   - an output naming another output of the same run (--sheet as one of the
#     frames, through ./ or a symbolic link) is refused before anything is
#     written;
#   - a write error on standard output (/dev/full, a closed stdout) is an
#     exit 1 with a message, for every command that writes there;
#   - a frame pattern's field width is bounded (%2147483647d and
#     %1000000000d are refused at once with the reason);
#   - a failed emit removes exactly the directories it made;
#   - `texanim pov` stopped by SIGINT, SIGHUP or SIGTERM sent to its process
#     group exits 128 + the signal and leaves no private directory in
#     $TMPDIR, also when PATH has no rm (needs POV-Ray; skipped without it).
# Prints "ok: ..." or "FAIL: ..." per check and "N passed, M failed".
#
# usage: tests/outputs.sh BUILD_DIR
set -eu
. "$(dirname "$0")/require.sh"

[ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
T=$(cd "$1" && pwd)/tools/texanim
[ -x "$T" ] || { echo "$0: no executable $T" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/texanim-outputs-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM HUP
cd "$tmp"

npass=0
nfail=0
ok() {
    npass=$((npass + 1))
    echo "ok: $1"
}
bad() {
    nfail=$((nfail + 1))
    echo "FAIL: $1"
    [ -s err ] && sed -e 's/^/    stderr: /' err | head -n 6
    return 0
}
# expect DESC RC CMD...: CMD's stdout in ./out, stderr in ./err.
expect() {
    _desc=$1 _want=$2
    shift 2
    _rc=0
    "$@" >out 2>err || _rc=$?
    if [ "$_rc" -eq "$_want" ]; then ok "$_desc (exit $_rc)"; else bad "$_desc: exit $_rc, expected $_want"; fi
}
that() {
    _desc=$1
    shift
    if "$@"; then ok "$_desc"; else bad "$_desc"; fi
}
err_has() { grep -F -q -e "$1" err; }
# is DIR "NAMES" (sorted, space-separated, '-' for none)
is() {
    _l=$(ls -A "$1" 2>/dev/null | LC_ALL=C sort | tr '\n' ' ' | sed 's/ $//')
    [ "${_l:--}" = "$2" ] || { echo "    $1 holds: ${_l:--}" >&2; return 1; }
}
# same_as DIR REF_DIR NAME...: each NAME in DIR is byte for byte REF_DIR's.
same_as() {
    _d=$1 _r=$2
    shift 2
    for _f; do cmp -s "$_d/$_f" "$_r/$_f" || return 1; done
}

# ---- 1. no file replaced at the rename ---------------------------------------

# A stand-in for POV-Ray: copies a ready PNG to its +O output; while it
# renders frame $HOOK_FRAME it first writes "theirs" to $HOOK_FILE, a file
# the run checked was absent when it started.
mkdir fake ref
cat >fake/povray <<'EOF'
#!/bin/sh
for a; do
    case $a in +O*) out=${a#+O} ;; +I*) in=${a#+I} ;; esac
done
case $in in f"$HOOK_FRAME".pov | */f"$HOOK_FRAME".pov) printf theirs >"$HOOK_FILE" ;; esac
cp "$FAKE_PNG" "$out"
EOF
chmod +x fake/povray
"$T" render flame --frames 1 --size 16x16 --depth 16 --linear --quiet -o ref/r-%d.png
export FAKE_PNG="$tmp/ref/r-0.png" HOOK_FRAME=1

mkdir h1
expect "pov: a frame file made during the run (no --force)" 1 \
    env PATH="$tmp/fake:$PATH" HOOK_FILE="$tmp/h1/p-1.png" \
    "$T" pov flame --frames 3 --size 16x16 -j1 --quiet -o h1/p-%d.png
that "pov: the message says the file appeared" err_has "h1/p-1.png exists: it appeared while this run was working"
that "pov: the other process's file kept" test "$(cat h1/p-1.png)" = theirs
that "pov: frame 0 written, no frame after the refusal, no temporary file" is h1 "p-0.png p-1.png"

mkdir h2
expect "pov: the GIF and the sheet made during the run (no --force)" 1 \
    env PATH="$tmp/fake:$PATH" HOOK_FILE="$tmp/h2/a.gif" \
    "$T" pov flame --frames 3 --size 16x16 -j1 --quiet --gif h2/a.gif --sheet h2/s.png
that "pov: the GIF refused" err_has "h2/a.gif exists: it appeared"
that "pov: the other process's GIF kept, no temporary file" is h2 "a.gif"
that "pov: its bytes unchanged" test "$(cat h2/a.gif)" = theirs

mkdir h3
printf mine >h3/p-1.png
expect "pov --force: replaces, as asked" 0 \
    env PATH="$tmp/fake:$PATH" HOOK_FILE="$tmp/h3/p-2.png" \
    "$T" pov flame --frames 3 --size 16x16 -j1 --quiet --force -o h3/p-%d.png
# (the stand-in gives every frame the same image)
that "pov --force: frames 1 and 2 are the render's" \
    sh -c 'cmp -s h3/p-1.png h3/p-0.png && cmp -s h3/p-2.png h3/p-0.png'

# Two renders of different scenes to the same new names, started together,
# a few times: exactly one succeeds (each takes the frames in order, so the
# one that loses frame 0 stops there), the other exits 1 saying why, and
# every frame is the winner's. (Large frames, so that both runs are usually
# past their checks before either has a frame: before the rename refused to
# replace, both then exited 0.)
mkdir solo-a solo-b
"$T" render flame --frames 2 --size 768x768 -j1 --quiet -o solo-a/f-%d.png
"$T" render planet --frames 2 --size 768x768 -j1 --quiet -o solo-b/f-%d.png
for n in 1 2 3; do
    rm -rf pair && mkdir pair
    "$T" render flame --frames 2 --size 768x768 -j1 --quiet -o pair/f-%d.png 2>err.a &
    pa=$!
    "$T" render planet --frames 2 --size 768x768 -j1 --quiet -o pair/f-%d.png 2>err.b &
    pb=$!
    ra=0 rb=0
    wait $pa || ra=$?
    wait $pb || rb=$?
    win=
    [ "$ra" -eq 0 ] && [ "$rb" -eq 1 ] && win=a lose=b
    [ "$rb" -eq 0 ] && [ "$ra" -eq 1 ] && win=b lose=a
    if [ -z "$win" ]; then
        cat err.a err.b >err
        bad "two renders to the same names ($n): exit $ra and $rb, expected 0 and 1"
    elif ! grep -q "f-0.png exists" "err.$lose"; then
        cp "err.$lose" err
        bad "two renders ($n): the loser's message does not say f-0.png exists"
    elif ! same_as pair "solo-$win" f-0.png f-1.png; then
        bad "two renders ($n): a frame is not the winner's"
    elif ! is pair "f-0.png f-1.png"; then
        bad "two renders ($n): other files left"
    else
        ok "two renders to the same names ($n): one wrote every frame, the other refused"
    fi
done

# emit, deterministically: emit writes every file under a temporary name,
# then renames them. A FIFO stands at the temporary name of its second file
# (".NAME.tmpPIDe.EXT"), so emit waits in its open until the test opens it.
# Once emit's first temporary file exists (emit is past its checks), the
# test writes "theirs" as the first file, then lets emit go on: emit must
# refuse that file, keep it, and leave none of its own. The FIFO's reader
# is not killed: a signal that reaches it between fork and exec is taken by
# this shell's trap and lost, and the reader then waits in its open for
# ever. It ends when emit closes the FIFO, or after a minute when emit
# never opens it.
"$T" show --preset flame >flame.yaml
mkdir ed
sh -c 'i=0; while [ ! -e go ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
       exec "$0" emit --backend pov --frames 3 flame.yaml -o ed' "$T" >out 2>err &
pe=$!
new1=ed/.flame-0000.pov.tmp${pe}e.pov
new2=ed/.flame-0001.pov.tmp${pe}e.pov
mkfifo "$new2"
: >go
i=0
while [ $i -lt 600 ] && [ ! -e "$new1" ] && kill -0 $pe 2>/dev/null; do
    sleep 0.05
    i=$((i + 1))
done
hooked=0
[ -e "$new1" ] && hooked=1
printf theirs >ed/flame-0000.pov
timeout 60 cat "$new2" >/dev/null &
r1=$!
rc=0
wait $pe || rc=$?
wait $r1 || :
rm -f go "$new2"
if [ $hooked = 0 ]; then
    bad "emit: the hook was not reached (no temporary file of emit's seen)"
else
    that "emit: a file made during the run (no --force): exit 1" test "$rc" -eq 1
    that "emit: the message says the file appeared" err_has "flame-0000.pov exists: it appeared"
    that "emit: the other process's file kept, none of emit's" is ed "flame-0000.pov"
    that "emit: its bytes unchanged" test "$(cat ed/flame-0000.pov)" = theirs
fi

# ---- 2. outputs of one run that are the same file ------------------------------

mkdir c1 c1/sub
ln -s sub c1/link
expect "--sheet naming frame 2 through ./" 2 "$T" render flame --frames 4 --size 16x16 --quiet \
    -o c1/f-%d.png --sheet ./c1/f-2.png
that "the message names both outputs" err_has "frame 2 (-o) and --sheet are the same file"
that "nothing written" is c1 "link sub"
expect "--sheet naming frame 3 through a symbolic link" 2 "$T" render flame --frames 4 --size 16x16 \
    --quiet -o c1/sub/g-%d.png --sheet c1/link/g-3.png
that "nothing written (link)" is c1/sub "-"
expect "--sheet beside the frames" 0 "$T" render flame --frames 4 --size 16x16 --quiet \
    -o c1/f-%d.png --sheet c1/f-sheet.png
expect "--range: a sheet named as a frame outside the range is no collision" 0 "$T" render flame \
    --frames 4 --size 16x16 --range 0:1 --quiet -o c1/sub/h-%d.png --sheet c1/sub/h-3.png

# ---- 3. standard output --------------------------------------------------------

for cmd in "list" "show flame" "show --effect fbm" "check flame" "--version" "--help" "render --help"; do
    # shellcheck disable=SC2086
    expect "texanim $cmd >/dev/full" 1 sh -c "exec \"\$0\" $cmd >/dev/full" "$T"
    that "texanim $cmd >/dev/full: the message" err_has "write error on standard output: No space left on device"
done
expect "emit >/dev/full (the files are written, the summary is not)" 1 sh -c \
    "exec \"\$0\" emit --backend rsl flame -o e-full >/dev/full" "$T"
that "emit >/dev/full: the message" err_has "write error on standard output"
# texanim-bench (built unless -Dbench=disabled) checks its stdout too
if [ -x "$(dirname "$T")/texanim-bench" ]; then
    expect "texanim-bench --help >/dev/full" 1 sh -c 'exec "$0" --help >/dev/full' "$(dirname "$T")/texanim-bench"
    that "texanim-bench --help >/dev/full: the message" err_has "write error on standard output"
fi
expect "list with stdout closed" 1 sh -c 'exec "$0" list >&-' "$T"
that "list with stdout closed: the message" err_has "write error on standard output"
expect "list to a file" 0 "$T" list
that "list to a file: the text" grep -q "^presets:" out

# ---- 4. frame pattern field widths ----------------------------------------------

for w in 2147483647 1000000000 10; do
    expect "-o f-%${w}d.png refused" 2 "$T" render flame --frames 2 --size 8x8 --quiet -o "f-%${w}d.png"
    that "-o f-%${w}d.png: the message" err_has "the field width of the frame number is at most 9"
done
mkdir wd
expect "-o with a field width of 9" 0 "$T" render flame --frames 2 --size 8x8 --quiet -o wd/f-%09d.png
that "the two frames of width 9" is wd "f-000000000.png f-000000001.png"
long=$(printf '%0200d' 0 | tr 0 d)
long=$long/$long/$long/$long/$long/$long/$long
expect "-o whose names do not fit" 2 "$T" render flame --frames 2 --size 8x8 --quiet \
    -o "$long/$long/$long/f-%09d.png"
that "-o whose names do not fit: the message" err_has "the file names are too long"

# ---- 5. a failed emit removes the directories it made ------------------------------

mkdir pre
{
    (
        trap '' XFSZ
        ulimit -f 1 && exec "$T" emit --backend pov --frames 2 flame -o pre/a/b/c
    ) >out 2>err
    st=$?
} 2>/dev/null || :
that "emit on a full disk (ulimit -f 1): exit 1" test "$st" -eq 1
that "emit on a full disk: the message" err_has "File too large"
that "emit on a full disk: pre/a, pre/a/b and pre/a/b/c removed, pre kept" is pre "-"
mkdir -p keep/a
{
    (
        trap '' XFSZ
        ulimit -f 1 && exec "$T" emit --backend pov --frames 2 flame -o keep/a/b/c
    ) >out 2>err
    st=$?
} 2>/dev/null || :
that "emit on a full disk under an existing keep/a: exit 1" test "$st" -eq 1
that "emit on a full disk: keep/a kept, b and c removed" is keep/a "-"

# ---- 6. signals during texanim pov -----------------------------------------------

# pov_signal DESC SIG STATUS [PATH [pid]]: texanim pov in its own session
# (so its process group is its own), the signal sent to the group (or with
# "pid" to texanim alone, which forwards it to POV-Ray) as soon as POV-Ray
# has started on a frame (its log exists), then the exit status and
# $TMPDIR checked.
pov_signal() {
    rm -rf ptmp pout && mkdir ptmp pout
    env PATH="${4:-$PATH}" TMPDIR="$tmp/ptmp" "$setsid" "$T" pov flame --frames 4 --size 256x256 -j1 \
        --quiet -o pout/p-%d.png >out 2>err &
    pid=$!
    i=0
    while [ $i -lt 600 ] && ! ls ptmp/texanim-pov-*/f*.log >/dev/null 2>&1 && kill -0 $pid 2>/dev/null; do
        sleep 0.05
        i=$((i + 1))
    done
    if [ "${5:-}" = pid ]; then
        kill -"$2" "$pid" 2>/dev/null || :
    else
        kill -"$2" -"$pid" 2>/dev/null || :
    fi
    rc=0
    wait $pid || rc=$?
    if [ "$rc" -ne "$3" ]; then
        bad "$1: exit $rc, expected $3"
    elif ! err_has "interrupted after"; then
        bad "$1: no 'interrupted' message"
    elif ! is ptmp "-"; then
        bad "$1: the private directory is left in \$TMPDIR"
    elif [ -n "$(ls -A pout | grep -v '^p-[0-9]*\.png$')" ]; then
        bad "$1: temporary files left: $(ls -A pout | tr '\n' ' ')"
    else
        ok "$1 (exit $rc, \$TMPDIR empty)"
    fi
}

setsid=$(command -v setsid)
if ta_want povray; then
    for n in 1 2 3 4; do
        pov_signal "pov: SIGINT to the process group ($n)" INT 130
    done
    pov_signal "pov: SIGHUP to the process group" HUP 129
    pov_signal "pov: SIGTERM to the process group" TERM 143
    mkdir norm
    ln -s "$(command -v povray)" norm/povray
    pov_signal "pov: SIGINT, PATH without rm" INT 130 "$tmp/norm"
    pov_signal "pov: SIGHUP, PATH without rm" HUP 129 "$tmp/norm"
    pov_signal "pov: SIGINT to texanim alone" INT 130 "$PATH" pid
    pov_signal "pov: SIGTERM to texanim alone" TERM 143 "$PATH" pid
fi

# ---- 7. signals during texanim emit ----------------------------------------------
# emit writes each output under a temporary name as soon as it is made and
# renames them all at the end: a signal once the first temporary file exists
# stops it there, by that signal, leaving neither a temporary file nor the
# directory it made.
emit_signal() {
    rm -rf sig && mkdir sig
    # (a shell starts a background job with SIGINT ignored: env restores it)
    env --default-signal=INT "$T" emit --backend pov --frames 20000 --size 16x16 planet -o sig/a/b \
        >out 2>err &
    pid=$!
    i=0
    while [ $i -lt 600 ] && [ -z "$(ls -A sig/a/b 2>/dev/null)" ] && kill -0 $pid 2>/dev/null; do
        sleep 0.01
        i=$((i + 1))
    done
    seen=$(ls -A sig/a/b 2>/dev/null | head -n 1)
    kill -"$1" "$pid" 2>/dev/null || :
    rc=0
    wait $pid || rc=$?
    if [ -z "$seen" ]; then
        bad "emit: SIG$1: no temporary file seen before the signal"
    elif [ "$rc" -ne "$2" ]; then
        bad "emit: SIG$1 while writing: exit $rc, expected $2"
    elif ! is sig "-"; then
        bad "emit: SIG$1 while writing: left behind"
    else
        ok "emit: SIG$1 while writing: exit $rc, nothing left (first file seen: $seen)"
    fi
}
emit_signal INT 130
emit_signal TERM 143
emit_signal HUP 129

echo "$npass passed, $nfail failed"
ta_exit "$nfail"
