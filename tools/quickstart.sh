#!/bin/sh
# texanim quick start.
#   tools/quickstart.sh        install what is missing, build, run the main job
#   tools/quickstart.sh test   install what is missing, build, run the whole test suite
# Both can be run again: the build is reused and the main job replaces its outputs.
set -eu
cd "$(dirname "$0")/.."

PKGS="meson ninja-build pkg-config gcc g++ libcmocka-dev libfyaml-dev povray povray-includes
libopenimageio-dev openimageio-tools gnuplot-nox valgrind groff-base glslang-tools
libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri"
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
    meson test -C build --print-errorlogs
else
    build/tools/texanim demo --force -o out
fi
