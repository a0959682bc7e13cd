#!/bin/sh
# POV-Ray includes used as a library's: what a user's own scene does with
# the .inc files of `texanim emit --backend pov --snippet`, rendered by
# povray (skipped, exit 77, without it; see tests/require.sh).
#
# usage: tests/povinc.sh TEXANIM
#
#   two presets' includes with their default prefixes in one scene parse
#   and render (before, both were `ta` and POV-Ray refused to redeclare
#   the functions);
#   the same include twice parses (the include guard);
#   media: density { PREFIX_density(T) } and a density of
#   PREFIX_function(T, 0) under a colour map of one's own render, and
#   density { PREFIX_pigment(T) } fails as the header says;
#   PREFIX_transmit(T): the flame over a checker plane shows the checker
#   where the flame is empty and the fire where it burns;
#   docs/pov-two-times.pov, a lit scene of its own with two spheres from
#   ONE include at two times: each sphere equals, bit for bit in a 16-bit
#   PNG, the same scene made of includes folded at those times (the
#   per-frame scenes' text), and the spheres differ as the times do; the
#   order of ntime and #include does not matter to the macros.
set -eu
[ $# -eq 1 ] || { echo "usage: $0 TEXANIM" >&2; exit 2; }
T=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$(cd "$(dirname "$0")/.." && pwd)
. "$src/tests/require.sh"
ta_need povray

tmp=$(mktemp -d "${TMPDIR:-/tmp}/texanim-povinc-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM HUP
cd "$tmp"
failed=0
ok() { echo "ok: $1"; }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }

# povray SCENE W H OUT [+K...]: a 16-bit linear PNG, no antialiasing, one
# thread; the log in OUT.log
pov() {
    _s=$1 _w=$2 _h=$3 _o=$4; shift 4
    povray +I"$_s" +W"$_w" +H"$_h" +FN16 +O"$_o" -D Antialias=Off File_Gamma=1.0 +WT1 \
        "$@" >"$_o.log" 2>&1
}

prelude='#version 3.7;
global_settings { assumed_gamma 1.0 }'

"$T" emit --backend pov --snippet flame -o inc >/dev/null
"$T" emit --backend pov --snippet planet -o inc >/dev/null

# 1. two presets, default prefixes
{ echo "$prelude"
  echo '#include "inc/flame.inc"'
  echo '#include "inc/planet.inc"'
  echo 'camera { orthographic location <0, 0, 5> look_at 0 right 4*x up 2*y }'
  echo 'plane { z, 0 texture { pigment { flame_pigment(0.3) } finish { ambient 1 diffuse 0 } } clipped_by { box { <-2, -1, -1>, <0, 1, 1> } } }'
  echo 'plane { z, 0 texture { pigment { planet_pigment(0.6) } finish { ambient 1 diffuse 0 } } clipped_by { box { <0, -1, -1>, <2, 1, 1> } } }'
} > two.pov
if pov two.pov 64 32 two.png; then ok "flame.inc and planet.inc (default prefixes) in one scene"
else bad "flame.inc and planet.inc in one scene"; sed 's/^/    /' two.png.log | tail -5; fi

# 2. the same include twice
{ echo "$prelude"
  echo '#include "inc/flame.inc"'
  echo '#include "inc/flame.inc"'
  echo 'camera { orthographic location <0, 0, 5> look_at 0 right 2*x up 2*y }'
  echo 'plane { z, 0 texture { pigment { flame_pigment(0.3) } finish { ambient 1 diffuse 0 } } }'
} > twice.pov
if pov twice.pov 32 32 twice.png; then ok "the same include twice"
else bad "the same include twice"; sed 's/^/    /' twice.png.log | tail -5; fi

# 3. media
for form in density function; do
    { echo "$prelude"
      echo '#include "inc/flame.inc"'
      echo '#declare F = flame_function(0.5, 0);'
      echo 'camera { orthographic location <0, 0, 5> look_at 0 right 2*x up 2*y }'
      echo 'box { <-1, -1, -0.25>, <1, 1, 0.25> hollow texture { pigment { rgbt 1 } } interior { media { emission 1'
      if [ $form = density ]; then
          echo '  density { flame_density(0.5) }'
      else
          echo '  density { function { max(0, min(1, F(x, y, z))) } color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }'
      fi
      echo '} } }'
    } > media-$form.pov
    if pov media-$form.pov 32 32 media-$form.png && "$T" compare media-$form.png media-$form.png >/dev/null; then
        ok "media with a $form density renders"
    else
        bad "media with a $form density"; sed 's/^/    /' media-$form.png.log | tail -5
    fi
done
sed 's/flame_density(0.5)/flame_pigment(0.5)/' media-density.pov > media-bad.pov
if pov media-bad.pov 32 32 media-bad.png; then bad "density { flame_pigment(T) } parsed (the header says it fails)"
else ok "density { flame_pigment(T) } fails, as the header says"; fi

# 3b. an exposed parameter declared after the #include changes what the
# next macro call draws; declared to its default it changes nothing
"$T" emit --backend pov --snippet --expose base.1.amplitude flame -o exp >/dev/null
grep -q '^//   flame_flame_amplitude = 0.9 in \[0, 16\]' exp/flame.inc ||
    bad "the header does not list the exposed parameter with its default and range"
for v in none 0.9 0.3; do
    { echo "$prelude"
      echo '#include "exp/flame.inc"'
      [ $v = none ] || echo "#declare flame_flame_amplitude = $v;"
      echo 'camera { orthographic location <0, 0, 5> look_at 0 right 2*x up 2*y }'
      echo 'plane { z, 0 texture { pigment { flame_pigment(0.5) } finish { ambient 1 diffuse 0 } } }'
    } > exp-$v.pov
    pov exp-$v.pov 32 32 exp-$v.png || bad "exposed parameter $v"
done
if "$T" compare exp-none.png exp-0.9.png --tolerance 0 >/dev/null 2>&1 &&
    ! "$T" compare exp-none.png exp-0.3.png --tolerance 0.01 >/dev/null 2>&1; then
    ok "an exposed parameter declared after the #include reaches the macro"
else bad "an exposed parameter declared after the #include"; fi

# 4. transmit: the flame over a checker plane, and the plane alone, seen
# at the left edge (no fire: the flame's value is 0 beyond |x| = 0.55)
# and at the foot of the flame (fire)
for k in fire none; do
    for at in edge foot; do
        if [ $at = edge ]; then win='location <-0.9, 0, 5> look_at <-0.9, 0, 0> right 0.2*x up 2*y'
        else win='location <0, -0.7, 5> look_at <0, -0.7, 0> right 0.2*x up 0.2*y'; fi
        { echo "$prelude"
          echo '#include "inc/flame.inc"'
          echo "camera { orthographic $win }"
          echo 'plane { z, -0.5 pigment { checker rgb <0.2, 0.3, 0.8> rgb 1 scale 0.05 } finish { ambient 1 diffuse 0 } }'
          [ $k = fire ] && echo 'plane { z, 0 texture { pigment { flame_transmit(0.5) } finish { ambient 1 diffuse 0 } } }'
        } > transmit-$k-$at.pov
        pov transmit-$k-$at.pov 16 16 transmit-$k-$at.png ||
            { bad "transmit scene $k $at"; sed 's/^/    /' transmit-$k-$at.png.log | tail -5; }
    done
done
if "$T" compare transmit-fire-edge.png transmit-none-edge.png --tolerance 0 >/dev/null 2>&1; then
    ok "transmit: where there is no fire the checker shows unchanged"
else bad "transmit: the checker changed where there is no fire"; fi
if [ ! -f transmit-fire-foot.png ] || [ ! -f transmit-none-foot.png ] ||
    "$T" compare transmit-fire-foot.png transmit-none-foot.png --tolerance 0.2 >/dev/null 2>&1; then
    bad "transmit: the fire does not show over the checker"
else ok "transmit: the fire shows over the checker"; fi

# 5. docs/pov-two-times.pov: ONE include, two spheres at two times
"$T" emit --backend pov --frames 5 --size 64x64 --prefix fa flame -o fa >/dev/null
"$T" emit --backend pov --frames 5 --size 64x64 --prefix fb flame -o fb >/dev/null
mkdir -p two-times
cp inc/flame.inc two-times/flame.inc
cp "$src/docs/pov-two-times.pov" two-times/scene.pov
# the reference: the same scene with the includes of the per-frame scenes
# folded at 0.25 (frame 1 of 5) and 0.75 (frame 3); their pigments ignore T
folded() { sed -n '/^\/\/ texanim: a texture/,/^background {/p' "$1" | sed '$d'; }
folded fa/flame-0001.pov > two-times/fa.inc
folded fb/flame-0003.pov > two-times/fb.inc
grep -q 'flame_pigment(0.25)' two-times/scene.pov && grep -q 'flame_pigment(0.75)' two-times/scene.pov ||
    bad "docs/pov-two-times.pov has no spheres at 0.25 and 0.75"
sed -e 's|#include "flame.inc"|#include "fa.inc"\n#include "fb.inc"|' \
    -e 's|flame_pigment(0.25)|fa_pigment(0)|' -e 's|flame_pigment(0.75)|fb_pigment(0)|' \
    two-times/scene.pov > two-times/folded.pov
# both spheres at 0.25; ntime declared after the include
sed 's|flame_pigment(0.75)|flame_pigment(0.25)|' two-times/scene.pov > two-times/same.pov
sed 's|#include "flame.inc"|#include "flame.inc"\n#declare ntime = 0.9;|' two-times/scene.pov > two-times/late.pov
for s in scene folded same late; do
    (cd two-times && pov $s.pov 160 80 $s.png) || { bad "two-times: $s.pov"; sed 's/^/    /' two-times/$s.png.log | tail -5; }
done
# the halves alone (POV-Ray leaves the other columns black)
for s in scene same; do
    (cd two-times && pov $s.pov 160 80 $s-left.png +SC1 +EC80 && pov $s.pov 160 80 $s-right.png +SC81 +EC160) ||
        bad "two-times: halves of $s.pov"
done
cmpt() { "$T" compare "two-times/$1" "two-times/$2" --tolerance "$3" >/dev/null 2>&1; }
if cmpt scene.png folded.png 0; then
    ok "two spheres from one include at 0.25 and 0.75 equal the folded frames, bit for bit"
else bad "two spheres from one include differ from the folded frames"
    "$T" compare two-times/scene.png two-times/folded.png | sed 's/^/    /'; fi
if cmpt scene.png late.png 0; then ok "ntime declared after the include changes nothing the macros draw"
else bad "ntime after the include changed the picture"; fi
if cmpt scene-left.png same-left.png 0; then ok "the left sphere (0.25) does not depend on the right one's time"
else bad "the left sphere changed with the right one's time"; fi
if [ ! -f two-times/scene-right.png ] || cmpt scene-right.png same-right.png 0.05; then
    bad "the right sphere at 0.75 looks like 0.25"
else ok "the right sphere at 0.75 differs from 0.25 by more than 0.05"; fi

echo "povinc: $failed failed"
ta_exit $failed
