#!/bin/sh
# The per-op GPU test (tests/gl/ops_cases.h) in a browser (suite 'gpu'):
# headless Chromium's WebGL2 on SwiftShader, driven by playwright-core
# (tests/browser/webgl_ops.mjs), checked against the C float evaluator as
# on llvmpipe. SwiftShader computes a/b as a*(1/b): the division check and
# every exact op (floor and mod of the noise's cells) meet it here.
#
# usage: webgl.sh WEBGL_OPS
#
# Exit 77 (skipped) without the browser tool (Chromium, Node.js and
# tests/browser/node_modules: `npm ci` in tests/browser), unless
# TA_REQUIRE contains browser.
set -u
ops=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/require.sh"
ta_need browser
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$ops" write "$tmp" || exit 1
node "$here/browser/webgl_ops.mjs" "$tmp" || exit 1
"$ops" check "$tmp"
