#!/bin/sh
# Prints the version written in include/texanim/version.h (read by meson.build).
h="$(dirname "$0")/../include/texanim/version.h"
maj=$(sed -n 's/^#define TA_VERSION_MAJOR \([0-9]*\).*/\1/p' "$h")
min=$(sed -n 's/^#define TA_VERSION_MINOR \([0-9]*\).*/\1/p' "$h")
pat=$(sed -n 's/^#define TA_VERSION_PATCH \([0-9]*\).*/\1/p' "$h")
echo "$maj.$min.$pat"
