#!/bin/sh
# texanim quick start.
#   tools/quickstart.sh        install what is missing, build, run the main job
#   tools/quickstart.sh test   install what is missing, build, run the whole test suite
# Both can be run again: the build is reused and the main job replaces its outputs.
set -eu
cd "$(dirname "$0")/.."

PKGS="meson ninja-build pkg-config gcc g++ libcmocka-dev libfyaml-dev povray povray-includes
libopenimageio-dev openimageio-tools gnuplot-nox valgrind groff-base glslang-tools
libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libmicrohttpd-dev"
# The test suite's browser tests need Debian's Chromium too (and Node.js's npm,
# which is not installed here: Debian's npm would replace the one on the machine).
[ "${1:-}" != test ] || PKGS="$PKGS chromium"
# And a one-node Slurm with MUNGE for tests/slurm.sh (the test starts and stops
# its own daemons; no service is set up).
[ "${1:-}" != test ] || PKGS="$PKGS slurmctld slurmd slurm-client munge"
missing=""
for p in $PKGS; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done
if [ -n "$missing" ]; then
    echo "quickstart: installing$missing"
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -q
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing
fi

[ -f build/build.ninja ] || meson setup build
ninja -C build

if [ "${1:-}" = test ]; then
    # playwright-core for the browser tests, as tests/browser/package-lock.json has it
    lock=tests/browser/package-lock.json
    if command -v npm >/dev/null 2>&1 && { [ ! -f tests/browser/node_modules/.package-lock.json ] ||
        [ $lock -nt tests/browser/node_modules/.package-lock.json ]; }; then
        (cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)
    fi
    meson test -C build --print-errorlogs
else
    build/tools/texanim demo --force -o out
fi
