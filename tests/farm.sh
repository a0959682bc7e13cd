#!/bin/bash
# tests/farm.sh TEXANIM: `texanim farm slurm`, `render/pov --missing` and
# `texanim assemble` without a cluster (tests/slurm.sh runs a real one):
# the job's scripts run by hand with the array index Slurm would set, a
# stand-in sbatch that records its arguments, hostile names everywhere
# (quotes, $(...), backticks, newlines, spaces), and the outputs compared
# byte for byte with a local `render --gif --sheet`.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/require.sh"
T=$(readlink -f "$1")
W=$(mktemp -d "${TMPDIR:-/tmp}/texanim-farm.XXXXXX")
W=$(readlink -f "$W")
trap 'rm -rf "$W"' EXIT
export TMPDIR="$W/tmp"
mkdir -p "$TMPDIR"
fail=0
bad() {
    echo "FAIL: $*"
    fail=$((fail + 1))
}
nl='
'
# Shell code that would leave a file named PWNED* under $W if it ran.
hostile="it's \$(touch PWNED1) \`touch PWNED2\`${nl}touch PWNED3; \"q\" ;touch PWNED4"

# --- render --missing
R="$W/ref"
mkdir -p "$R"
"$T" render flame --frames 16 --size 32x24 -q -o "$R/flame-%04d.png" --gif "$R/flame.gif" \
    --sheet "$R/flame-sheet.png" || bad "local render failed"
M="$W/missing"
mkdir -p "$M"
"$T" render flame --frames 16 --size 32x24 -q --range 0:5 -o "$M/flame-%04d.png" || bad "render --range failed"
ino=$(stat -c %i "$M/flame-0003.png")
dead=$(sh -c 'echo $$')
while kill -0 "$dead" 2>/dev/null; do dead=$((dead + 1)); done
echo partial >"$M/.flame-0007.png.tmp$dead.png"  # a writer that died
echo partial >"$M/.flame-0008.png.tmp$$.png"     # a live one (this shell)
echo other >"$M/.other.png.tmp$dead.png"         # not one of the frames
"$T" render flame --frames 16 --size 32x24 --missing -o "$M/flame-%04d.png" --gif "$M/flame.gif" \
    --sheet "$M/flame-sheet.png" >"$W/out" 2>&1 || bad "render --missing failed: $(cat "$W/out")"
grep -q "removed 1 stale temporary file" "$W/out" || bad "--missing: no stale file removed: $(cat "$W/out")"
grep -q "6 of 16 frames on disk, 10 to render" "$W/out" || bad "--missing: wrong plan: $(cat "$W/out")"
[ ! -e "$M/.flame-0007.png.tmp$dead.png" ] || bad "--missing: the dead writer's temporary file is left"
[ -e "$M/.flame-0008.png.tmp$$.png" ] || bad "--missing: a live writer's temporary file was removed"
[ -e "$M/.other.png.tmp$dead.png" ] || bad "--missing: a file of no frame was removed"
[ "$(stat -c %i "$M/flame-0003.png")" = "$ino" ] || bad "--missing replaced a frame"
for f in "$R"/*; do
    cmp -s "$f" "$M/${f##*/}" || bad "--missing: ${f##*/} differs from a full render"
done
"$T" render flame --frames 16 --size 32x24 --missing -o "$M/flame-%04d.png" >"$W/out" 2>&1 ||
    bad "--missing with every frame on disk: exit $?"
grep -q "16 of 16 frames on disk, 0 to render" "$W/out" || bad "--missing, all there: $(cat "$W/out")"
"$T" render flame --frames 16 --size 32x24 --missing --force -o "$M/flame-%04d.png" >/dev/null 2>&1
[ $? -eq 2 ] || bad "--missing --force is not a usage error"
echo junk >"$M/flame-0004.png"
rm "$M/flame-0005.png"
"$T" render flame --frames 16 --size 32x24 --missing -o "$M/flame-%04d.png" >"$W/out" 2>&1 &&
    bad "--missing over an undecodable frame succeeded"
grep -q "flame-0004.png" "$W/out" || bad "--missing does not name the broken frame: $(cat "$W/out")"
[ ! -e "$M/flame-0005.png" ] || bad "--missing wrote frames before failing"
[ "$(cat "$M/flame-0004.png")" = junk ] || bad "--missing replaced the broken frame"

# --- assemble
A="$W/asm"
mkdir -p "$A"
"$T" assemble "$R/flame-%04d.png" --frames 16 --gif "$A/flame.gif" --sheet "$A/flame-sheet.png" -q ||
    bad "assemble failed"
cmp -s "$A/flame.gif" "$R/flame.gif" || bad "assemble: the GIF differs from render --gif"
cmp -s "$A/flame-sheet.png" "$R/flame-sheet.png" || bad "assemble: the sheet differs from render --sheet"
"$T" render flame --frames 16 --size 32x24 -q --range 3:9 --gif "$A/r.gif" --sheet "$A/r.png" \
    --sheet-cols 3 --fps 5 || bad "render --range --gif failed"
"$T" assemble "$R/flame-%04d.png" --range 3:9 --gif "$A/a.gif" --sheet "$A/a.png" --sheet-cols 3 \
    --fps 5 -q || bad "assemble --range failed"
cmp -s "$A/a.gif" "$A/r.gif" && cmp -s "$A/a.png" "$A/r.png" || bad "assemble --range differs from render"
"$T" assemble "$M/flame-%04d.png" --frames 16 --gif "$A/m.gif" >"$W/out" 2>&1 && bad "assemble with broken frames succeeded"
grep -q "frame 4:" "$W/out" && grep -q "frame 5:" "$W/out" && grep -q "2 of the 16 frames" "$W/out" ||
    bad "assemble does not name the missing and broken frames: $(cat "$W/out")"
[ ! -e "$A/m.gif" ] || bad "assemble wrote a GIF of missing frames"

# --- farm slurm: a hostile job directory, scene file and sbatch option
S="$W/scene $hostile.yaml"
"$T" show flame >"$S" 2>/dev/null
J="$W/job $hostile"
"$T" farm slurm "$S" --frames 16 --size 32x24 --chunk 5 --sbatch "--comment=$hostile" \
    --sbatch --time=5 -o "$J" >"$W/out" 2>&1 || bad "farm slurm failed: $(cat "$W/out")"
grep -q "submits 4 tasks of 5 frames" "$W/out" || bad "farm: $(cat "$W/out")"
for f in submit.sh render.sbatch assemble.sbatch; do
    [ -x "$J/$f" ] || bad "farm: $f is missing or not executable"
    sh -n "$J/$f" || bad "farm: $f is not valid sh"
done
grep -q '^#SBATCH --array=0-3$' "$J/render.sbatch" || bad "farm: no --array=0-3"
grep -h '^#SBATCH' "$J"/*.sbatch | grep -v -- '--array=0-3$\|--job-name=texanim-scene_\|--output=logs/' &&
    bad "farm: an #SBATCH line holds something else"
"$T" farm slurm flame -o "$J" >/dev/null 2>&1 && bad "farm over an existing directory without --force"
# sbatch stand-in: records each argument (NUL-separated) and gives job ids.
mkdir -p "$W/bin"
cat >"$W/bin/sbatch" <<'SB'
#!/bin/bash
n=$(($(cat "$SBATCH_LOG.n" 2>/dev/null || echo 40) + 1))
echo "$n" >"$SBATCH_LOG.n"
printf '%s\0' "$@" >"$SBATCH_LOG.$n"
echo "$n;texanim"
SB
chmod +x "$W/bin/sbatch"
out=$(cd / && SBATCH_LOG="$W/sb" PATH="$W/bin:$PATH" "$J/submit.sh") || bad "submit.sh failed: $out"
[ "$out" = "texanim farm: render job 41 (4 tasks), assemble job 42" ] || bad "submit.sh said: $out"
mapfile -d '' a1 <"$W/sb.41"
mapfile -d '' a2 <"$W/sb.42"
want1=(--parsable "--comment=$hostile" --time=5 render.sbatch)
want2=(--parsable --dependency=afterok:41 --kill-on-invalid-dep=yes "--comment=$hostile" --time=5 assemble.sbatch)
[ "${a1[*]}" = "${want1[*]}" ] && [ ${#a1[@]} -eq ${#want1[@]} ] || bad "sbatch (array) got: ${a1[*]}"
[ "${a2[*]}" = "${want2[*]}" ] && [ ${#a2[@]} -eq ${#want2[@]} ] || bad "sbatch (assembly) got: ${a2[*]}"
# The tasks, by hand, from elsewhere, as Slurm would start them.
SLURM_ARRAY_TASK_ID= "$J/render.sbatch" >/dev/null 2>&1
[ $? -eq 2 ] || bad "render.sbatch without an array index did not refuse"
for i in 0 1 2 3; do
    (cd / && SLURM_ARRAY_TASK_ID=$i SLURM_CPUS_PER_TASK=2 "$J/render.sbatch") >"$W/out" 2>&1 ||
        bad "task $i failed: $(cat "$W/out")"
done
(cd / && SLURM_ARRAY_TASK_ID=1 "$J/render.sbatch") >"$W/out" 2>&1 || bad "task 1 again failed"
grep -q "5 of 5 frames on disk, 0 to render" "$W/out" || bad "task 1 again: $(cat "$W/out")"
(cd / && "$J/assemble.sbatch") >"$W/out" 2>&1 || bad "assemble.sbatch failed: $(cat "$W/out")"
# The outputs are named after the scene file's stem in [A-Za-z0-9_-].
name=scene_it_s___touch_PWNED1___touch_PWNED2__touch_PWNED3___q___touch_PWNED4
for k in $(seq 0 15); do
    f=$(printf '%04d.png' "$k")
    cmp -s "$R/flame-$f" "$J/frames/$name-$f" || bad "farm: frame $k differs from the local render"
done
[ "$(ls "$J/frames" | wc -l)" -eq 16 ] || bad "farm: frames/ holds more than the 16 frames: $(ls -A "$J/frames")"
cmp -s "$J/$name.gif" "$R/flame.gif" || bad "farm: the GIF differs from render --gif ($(ls "$J"))"
cmp -s "$J/$name-sheet.png" "$R/flame-sheet.png" || bad "farm: the sheet differs from render --sheet"
[ ! -e "$J/tmp" ] || bad "farm: the job's tmp folder is left"
pwned=$(find "$W" / "$PWD" -maxdepth 1 -name 'PWNED*' 2>/dev/null; find "$W" -name 'PWNED*')
[ -z "$pwned" ] || bad "a hostile name ran as shell code: $pwned"

# --- --no-gif --no-sheet: the assembly only checks the frames
"$T" farm slurm flame --frames 4 --size 16x16 --no-gif --no-sheet -o "$W/chk" >/dev/null || bad "farm --no-gif --no-sheet failed"
(cd / && SLURM_ARRAY_TASK_ID=0 "$W/chk/render.sbatch") >/dev/null 2>&1 || bad "the check job's task failed"
rm "$W/chk/frames/flame-0002.png"
(cd / && "$W/chk/assemble.sbatch") >"$W/out" 2>&1 && bad "the check job passed with a frame missing"
grep -q "frame 2:" "$W/out" || bad "the check job does not name the missing frame: $(cat "$W/out")"
[ -z "$(ls "$W/chk" | grep 'gif\|sheet')" ] || bad "the check job wrote a GIF or sheet"

# --- the default chunk: about a minute of the per-pixel costs in texanim(1)
"$T" farm slurm flame --frames 240 --size 1920x1080 -o "$W/d1" | grep -q "13 tasks of 19 frames" ||
    bad "default chunk (C reference, 1920x1080): $("$T" farm slurm flame --frames 240 --size 1920x1080 -o "$W/d1" --force)"
"$T" farm slurm flame --frames 16 --renderer pov --size 1920x1080 -o "$W/d2" | grep -q "16 tasks of 1 frame " ||
    bad "default chunk (POV-Ray, 1920x1080)"
"$T" farm slurm flame --frames 16 --size 64x64 -o "$W/d3" | grep -q "1 task of 16 frames" ||
    bad "default chunk (small frames): one task"

# --- pov with a TMPDIR holding spaces (POV-Ray splits its options at spaces)
if ta_want povray; then
    mkdir -p "$W/tmp dir $hostile" "$W/p"
    TMPDIR="$W/tmp dir $hostile" "$T" pov flame --frames 2 --size 8x8 -q -o "$W/p/f-%d.png" \
        >"$W/out" 2>&1 || bad "pov with spaces in TMPDIR: $(cat "$W/out")"
fi
[ "$fail" -eq 0 ] && echo "ok: farm, --missing, assemble"
ta_exit "$fail"
