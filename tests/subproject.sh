#!/bin/sh
# texanim as a Meson subproject (README, "Use as a Meson subproject"): in a
# temporary directory, a parent C project with subprojects/texanim (a
# symlink to this source tree) is configured with default_library both,
# static and shared and with -Dtexanim:default_library=static; each builds,
# its test program links texanim_dep and calls ta_version and ta_noise3,
# and no texanim tool, test or benchmark is configured (nor C++). Then
# texanim itself is configured at the top level with
# -Ddefault_library=static and shared, and with shared a unit test that
# links the library's internals is built and run.
# Usage: subproject.sh SOURCE_ROOT
set -eu
src=$(cd "$1" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

mkdir -p "$dir/parent/subprojects"
ln -s "$src" "$dir/parent/subprojects/texanim"
cat > "$dir/parent/meson.build" <<'EOF'
project('parent', 'c', default_options: ['c_std=c99'])
texanim_dep = dependency('texanim', fallback: ['texanim', 'texanim_dep'])
test('uses texanim', executable('use_texanim', 'use.c', dependencies: texanim_dep))
EOF
cat > "$dir/parent/use.c" <<'EOF'
#include <stdio.h>
#include <texanim/texanim.h>

int main(void)
{
    double a = ta_noise3(0.25, 0.5, 0.75, 7);
    double b = ta_noise3(1.25, 0.5, 0.75, 7);

    if (ta_version() != TA_VERSION_INT) {
        fprintf(stderr, "ta_version %u, header %u\n", ta_version(), (unsigned)TA_VERSION_INT);
        return 1;
    }
    /* ta_noise3 is in [0,1] and not constant */
    if (!(a >= 0.0 && a <= 1.0 && b >= 0.0 && b <= 1.0 && a != b)) {
        fprintf(stderr, "ta_noise3: %.17g %.17g\n", a, b);
        return 1;
    }
    printf("texanim %s noise %.6f %.6f\n", ta_version_string(), a, b);
    return 0;
}
EOF

# The targets a subproject may have: the library, its SIMD/evaluator
# kernels, the preset embedder and its output (and the parent's program).
allowed='texanim embed presets.c noise_avx2 noise_avx512 eval_portable eval_avx2 eval_avx512 use_texanim'

check() { # NAME KIND(static|shared|both) MESON-ARGS...
    name=$1 kind=$2
    shift 2
    b="$dir/b-$name"
    meson setup "$b" "$dir/parent" -Dbuildtype=debug -Doptimization=0 "$@" > "$b.log" 2>&1 ||
        { tail -30 "$b.log"; fail "$name: configure"; }
    meson introspect --targets "$b" > "$b.targets"
    python3 - "$b.targets" "$allowed" "$kind" <<'EOF' || fail "$name: targets"
import json, sys
targets = json.load(open(sys.argv[1]))
allowed = set(sys.argv[2].split())
extra = sorted(t['name'] for t in targets if t['name'] not in allowed)
if extra:
    sys.exit('targets beyond the library: %s' % ' '.join(extra))
kinds = sorted(t['type'] for t in targets if t['name'] == 'texanim')
want = {'static': ['static library'], 'shared': ['shared library'],
        'both': ['shared library', 'static library']}[sys.argv[3]]
if kinds != want:
    sys.exit('libtexanim is %s, want %s' % (kinds, want))
EOF
    meson introspect --tests "$b" | python3 -c '
import json, sys
names = [t["name"] for t in json.load(sys.stdin)]
sys.exit(0 if names == ["uses texanim"] else "tests: %s" % names)' || fail "$name: tests"
    meson introspect --benchmarks "$b" | python3 -c '
import json, sys
sys.exit(0 if json.load(sys.stdin) == [] else "benchmarks configured")' || fail "$name: benchmarks"
    ! grep -q 'C++ compiler' "$b.log" || fail "$name: C++ configured"
    ninja -C "$b" > "$b.build.log" 2>&1 || { tail -30 "$b.build.log"; fail "$name: build"; }
    meson test -C "$b" --print-errorlogs > "$b.test.log" 2>&1 ||
        { cat "$b.test.log"; fail "$name: test"; }
    # a static texanim is linked in, a shared one is a NEEDED entry
    if readelf -d "$b/use_texanim" | grep -q 'NEEDED.*libtexanim'; then linked=shared; else linked=static; fi
    [ "$kind" = static ] && want=static || want=shared
    [ "$linked" = "$want" ] || fail "$name: use_texanim links texanim $linked, want $want"
    echo "ok: subproject, $name ($linked)"
}

check both both -Ddefault_library=both
check static static -Ddefault_library=static
check shared shared -Ddefault_library=shared
check sub-static static -Dtexanim:default_library=static

# texanim at the top level with a single kind of library: it configures,
# and the unit tests' internal library exists (a static archive).
for kind in static shared; do
    b="$dir/top-$kind"
    meson setup "$b" "$src" -Ddefault_library=$kind > "$b.log" 2>&1 ||
        { tail -30 "$b.log"; fail "top level, $kind: configure"; }
    meson introspect --targets "$b" | python3 -c '
import json, sys
targets = json.load(sys.stdin)
t = {x["name"]: x["type"] for x in targets}
libs = sorted(x["type"] for x in targets if x["name"] == "texanim" and x["type"] != "executable")
if libs != [sys.argv[1] + " library"]:
    sys.exit("libtexanim is %s, want %s library" % (libs, sys.argv[1]))
if sys.argv[1] == "shared" and t.get("texanim_internal") != "static library":
    sys.exit("no static texanim_internal for the unit tests")
if "texanim-bench" not in t or "test_api" not in t:
    sys.exit("the top level lacks its tools or tests")' $kind || fail "top level, $kind: targets"
    echo "ok: top level, default_library=$kind configures"
done
# With a shared library alone the unit tests link the internal archive (the
# library's objects and its SIMD kernels): one of them is built and run.
b="$dir/top-shared"
meson configure "$b" -Dbuildtype=debug > /dev/null
ninja -C "$b" tests/test_noise_simd > "$b.build.log" 2>&1 ||
    { tail -30 "$b.build.log"; fail "top level, shared: test_noise_simd does not build"; }
"$b/tests/test_noise_simd" > "$b.test.log" 2>&1 ||
    { tail -30 "$b.test.log"; fail "top level, shared: test_noise_simd"; }
echo "ok: top level, default_library=shared: test_noise_simd links and passes"
