# tests/require.sh: sourced by the shell tests (". require.sh"), the same
# rules as test_require() in tests/test_common.h.
#
# A test whose tool is missing reports SKIP (exit 77, Meson's skip code),
# never OK: it runs the checks it can and exits 77 at the end when nothing
# failed. The environment switch TA_REQUIRE, a comma-separated list of the
# tool names below (e.g. TA_REQUIRE=povray,oiio,locale), turns that skip
# into a failure (exit 1, naming the tool): CI sets it for every tool it
# installs, so CI cannot pass by skipping. A name TA_REQUIRE does not know
# is a failure too (a misspelt switch would require nothing).
#
# The tools:
#   povray  POV-Ray 3.7: `povray` on PATH
#   oiio    OpenImageIO's command-line tools: `iinfo` on PATH
#   locale  the comma-decimal locale de_DE.UTF-8 (setlocale succeeds,
#           decimal point ',')
#   groff   `groff` on PATH (the man page lint)
#   glslang the Khronos GLSL reference compiler: `glslangValidator` on PATH
#   osl     Open Shading Language: `oslc` and `testshade` on PATH (built
#           outside the project; CI has none)
#   gl      an EGL/OpenGL ES 3 driver (tests/gl/test_glrun.c checks it
#           by opening a context; no shell test needs it)
#   browser headless Chromium for the browser tests: `chromium` on PATH (or
#           $CHROMIUM), `node`, and playwright-core in tests/browser
#           (`npm ci` there)
#   slurm   Slurm and MUNGE (Debian's slurmctld, slurmd, slurm-client,
#           munge): `slurmctld`, `slurmd`, `sbatch` and `munged` on PATH
#           or in /usr/sbin, and root (slurmd runs the test's jobs as root)
#
# ta_have NAME       true when the tool NAME is there
# ta_required NAME   true when TA_REQUIRE names NAME
# ta_need NAME       the whole test needs NAME: returns when it is there,
#                    otherwise exits 77 (skipped) or 1 (required)
# ta_want NAME       part of the test needs NAME: true when it is there;
#                    otherwise prints a failure (required) or records
#                    NAME as skipped, and is false
# ta_exit FAILED     ends the test: exit 1 when FAILED > 0 or a required
#                    tool was missing, 77 when ta_want skipped checks,
#                    otherwise 0

TA_TOOLS="povray oiio locale groff glslang gl osl browser slurm"
ta_skipped=""
ta_missing_required=""

ta_have() {
    case $1 in
    povray) command -v povray >/dev/null 2>&1 ;;
    oiio) command -v iinfo >/dev/null 2>&1 ;;
    locale) [ "$(LC_ALL=de_DE.UTF-8 locale decimal_point 2>/dev/null)" = , ] ;;
    groff) command -v groff >/dev/null 2>&1 ;;
    glslang) command -v glslangValidator >/dev/null 2>&1 ;;
    osl) command -v oslc >/dev/null 2>&1 && command -v testshade >/dev/null 2>&1 ;;
    gl) false ;; # checked by the C tests that open a context
    browser) { [ -n "${CHROMIUM:-}" ] && [ -x "$CHROMIUM" ] || command -v chromium >/dev/null 2>&1; } &&
        command -v node >/dev/null 2>&1 &&
        [ -f "$(dirname "$0")/browser/node_modules/playwright-core/package.json" ] ;;
    slurm) PATH="$PATH:/usr/sbin:/sbin" command -v slurmctld >/dev/null 2>&1 &&
        PATH="$PATH:/usr/sbin:/sbin" command -v slurmd >/dev/null 2>&1 &&
        PATH="$PATH:/usr/sbin:/sbin" command -v munged >/dev/null 2>&1 &&
        command -v sbatch >/dev/null 2>&1 && [ "$(id -u)" -eq 0 ] ;;
    *) echo "require.sh: no tool named '$1'" >&2; return 1 ;;
    esac
}

# TA_REQUIRE's names that are not tools; prints them, fails when there are.
ta_require_bad() {
    _bad=""
    for _n in $(echo "${TA_REQUIRE:-}" | tr ',' ' '); do
        case " $TA_TOOLS " in
        *" $_n "*) ;;
        *) _bad="$_bad $_n" ;;
        esac
    done
    [ -n "$_bad" ] || return 1
    echo "FAIL: TA_REQUIRE names unknown tools:$_bad (known: $TA_TOOLS)"
    return 0
}

ta_required() {
    case ",${TA_REQUIRE:-}," in
    *",$1,"*) return 0 ;;
    *) return 1 ;;
    esac
}

ta_need() {
    ! ta_require_bad || exit 1
    ta_have "$1" && return 0
    if ta_required "$1"; then
        echo "FAIL: $1 is missing and TA_REQUIRE names it"
        exit 1
    fi
    echo "skip: $1 is missing (TA_REQUIRE=$1 makes this a failure)"
    exit 77
}

ta_want() {
    ta_have "$1" && return 0
    if ta_required "$1"; then
        case " $ta_missing_required " in
        *" $1 "*) ;;
        *) ta_missing_required="$ta_missing_required $1"
           echo "FAIL: $1 is missing and TA_REQUIRE names it" ;;
        esac
    else
        case " $ta_skipped " in *" $1 "*) ;; *) ta_skipped="$ta_skipped $1" ;; esac
    fi
    return 1
}

ta_exit() {
    if ta_require_bad || [ "$1" -gt 0 ] || [ -n "$ta_missing_required" ]; then
        exit 1
    fi
    if [ -n "$ta_skipped" ]; then
        _names=$(echo $ta_skipped | sed 's/ /, /g')
        echo "skip: the checks that need $_names did not run (TA_REQUIRE makes that a failure)"
        exit 77
    fi
    exit 0
}
