#!/bin/sh
# OSL test (suite 'osl'): every preset's OSL, compiled by oslc and run by
# testshade (Open Shading Language 1.13, built outside the project).
#
# usage: osl.sh TEXANIM OSL_REF
#
# For every preset of `TEXANIM list`, exact and native mode, 128x128, 2 frames:
#   texanim emit --backend osl --size 128x128 --frames 2 [--mode native] PRESET
#   oslc on the shader, the displacement shader and a shader that #includes
#     the include: each must compile with no warning
#   the shader with its point moved along z from testshade's plane z = 1 to
#   the view's (the one line that reads P) and one printf line added after
#   Cout is set (the point, Cout, Fout), run by testshade on a grid at the
#   reference renderer's pixel centres:
#     testshade -g 128 128 --center --scaleuv SU SV --offsetst OU OV
#               --param space world --param ntime T -t 1 PREFIX
#   and compared by OSL_REF with the double C reference at each P:
#     exact mode  max |difference| <= 1e-5 (colour and value), no channel
#                 more than one 8-bit sRGB level apart
#     native mode reported, not asserted
# Exit 77 (skipped) without oslc or testshade, unless TA_REQUIRE contains osl.
set -u
exe=$1
ref=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/require.sh"
ta_need osl
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0 S=128

presets=$("$exe" list | awk '/^presets:/ {p = 1; next} p && NF {print $1}')
printf '%-11s %-6s %-5s %s\n' preset mode frame "result"
for s in $presets; do
    grid=$("$ref" grid "$s" $S $S 2 | sed -n 1p)
    times=$("$ref" grid "$s" $S $S 2 | sed -n 2p)
    set -- $grid
    su=$1 sv=$2 ou=$3 ov=$4 dz=$5
    for mode in exact native; do
        d=$tmp/$s-$mode
        if ! "$exe" emit --backend osl --prefix ta --mode $mode --size ${S}x$S --frames 2 "$s" -o "$d" \
            >"$tmp/log" 2>&1; then
            echo "FAIL: $s $mode: emit"; sed 's/^/    /' "$tmp/log"
            failed=$((failed + 1)); continue
        fi
        printf '#include "%s.h"\nshader t_use(output color C = 0, output float F = 0)\n' "$s" \
            > "$d/use.osl"
        printf '{\n    F = ta_value(P, 0.5);\n    C = ta_color(P, 0.5);\n}\n' >> "$d/use.osl"
        for f in "$s.osl" "${s}_displace.osl" use.osl; do
            out=$(cd "$d" && oslc "$f" 2>&1)
            if [ $? -ne 0 ] || [ -n "$(echo "$out" | grep -v '^Compiled ')" ]; then
                echo "FAIL: $s $mode: oslc $f"; echo "$out" | head -20 | sed 's/^/    /'
                failed=$((failed + 1))
            fi
        done
        sed -e 's|^    point ta_P = transform(space, P);$|    point ta_P = transform(space, P) + point(0.0, 0.0, '"$dz"');|' \
            -e 's|^    Cout = color(\(.*\));$|    Cout = color(\1);\n    printf("%.9g %.9g %.9g %.9g %.9g %.9g %.9g\\n", ta_P[0], ta_P[1], ta_P[2], Cout[0], Cout[1], Cout[2], Fout);|' \
            "$d/$s.osl" > "$d/probe.osl"
        if ! grep -q printf "$d/probe.osl" || ! grep -q "point(0.0, 0.0, $dz)" "$d/probe.osl" || ! (cd "$d" && oslc -o probe.oso probe.osl >/dev/null 2>&1); then
            echo "FAIL: $s $mode: the probe shader"; failed=$((failed + 1)); continue
        fi
        k=0
        for t in $times; do
            (cd "$d" && testshade -g $S $S --center --scaleuv $su $sv --offsetst $ou $ov \
                --param space world --param ntime $t -t 1 probe) > "$d/out.$k" 2>"$d/err.$k"
            lim=1e-5
            [ $mode = exact ] || lim=-1
            res=$("$ref" compare "$s" $t $lim < "$d/out.$k")
            rc=$?
            if [ $rc -ne 0 ]; then
                printf '%-11s %-6s %-5s %s  FAIL\n' "$s" $mode $k "$res"
                head -3 "$d/err.$k" | sed 's/^/    /'
                failed=$((failed + 1))
            else
                printf '%-11s %-6s %-5s %s%s\n' "$s" $mode $k "$res" \
                    "$([ $mode = exact ] && echo "  pass" || echo "  (not asserted)")"
            fi
            k=$((k + 1))
        done
    done
done
echo "osl: $failed failed"
ta_exit $failed
