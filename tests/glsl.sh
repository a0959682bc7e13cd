#!/bin/sh
# GLSL validation (suite 'glsl'): every GLSL output of every preset and of
# the camera scenes of DATADIR, in both versions, compiled by the Khronos
# reference compiler.
#
# usage: glsl.sh TEXANIM DATADIR
#
#   fragment   texanim emit --backend glsl [--glsl-version 330]: the shader
#              as it is (#version 300 es / 330 core)
#   snippet    behind a prelude that gives #version and precision, and a
#              main() calling PREFIX_value and PREFIX_color
#   shadertoy  behind a prelude with Shadertoy's uniforms and a main()
#              calling mainImage, as Shadertoy wraps it
#
# glslangValidator must accept each with no message. Exit 77 (skipped)
# without glslangValidator, unless TA_REQUIRE contains glslang.
set -u
exe=$1
data=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/require.sh"
ta_need glslang
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0 n=0

check() { # FILE WHAT
    if ! out=$(glslangValidator -S frag "$1" 2>&1) || [ -n "$(echo "$out" | grep -v "^$1\$")" ]; then
        echo "FAIL: $2"
        echo "$out" | head -20 | sed 's/^/    /'
        failed=$((failed + 1))
    fi
    n=$((n + 1))
}

prelude() { # VERSION
    if [ "$1" = 330 ]; then echo "#version 330 core"; else echo "#version 300 es"; fi
    echo "precision highp float;"
}

scenes=$("$exe" list | awk '/^presets:/ {p = 1; next} p && NF {print $1}')
for f in "$data"/camera-*.yaml; do scenes="$scenes $f"; done
for s in $scenes; do
    name=$(basename "$s" .yaml)
    for v in 300es 330; do
        d=$tmp/$name-$v
        if ! "$exe" emit --backend glsl --prefix ta --glsl-version $v --size 64x64 --frames 2 "$s" -o "$d" \
            >"$tmp/log" 2>&1; then
            echo "FAIL: $name: emit --glsl-version $v"; sed 's/^/    /' "$tmp/log"
            failed=$((failed + 1)); continue
        fi
        check "$d/$name.frag" "$name: fragment shader, GLSL $v"
        { prelude $v
          echo "out vec4 t_out;"
          cat "$d/${name}_snippet.glsl"
          echo "void main() { t_out = vec4(ta_color(vec3(gl_FragCoord.xy, 0.5), 0.25), ta_value(vec3(gl_FragCoord.xy, 0.5), 0.75)); }"
        } > "$d/snippet.frag"
        check "$d/snippet.frag" "$name: snippet, GLSL $v"
        { prelude $v
          echo "uniform vec3 iResolution; uniform float iTime; out vec4 t_out;"
          cat "$d/${name}_shadertoy.glsl"
          echo "void main() { mainImage(t_out, gl_FragCoord.xy); }"
        } > "$d/shadertoy.frag"
        check "$d/shadertoy.frag" "$name: Shadertoy form, GLSL $v"
    done
done
# a mediump default cannot lower the snippet's precision: it still compiles
d=$tmp/mediump
"$exe" emit --backend glsl --prefix ta --snippet flame -o "$d" >/dev/null 2>&1
{ echo "#version 300 es"; echo "precision mediump float;"; echo "out vec4 t_out;"
  cat "$d/flame_snippet.glsl"
  echo "void main() { t_out = vec4(ta_color(vec3(gl_FragCoord.xy, 0.5), 0.25), 1.0); }"
} > "$d/m.frag"
check "$d/m.frag" "flame: snippet under a mediump default"
if grep -n "mediump\|lowp" "$d/flame_snippet.glsl" | grep -v "^[0-9]*: \*" >/dev/null; then
    echo "FAIL: the snippet declares a mediump or lowp value"; failed=$((failed + 1))
fi
echo "glsl: $n shaders checked by glslangValidator, $failed failed"
ta_exit $failed
