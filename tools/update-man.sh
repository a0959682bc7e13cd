#!/bin/sh
# Checks (default) or rewrites (--update) the generated effect reference of
# man/texanim.5:  update-man.sh GEN-MAN-EFFECTS MAN5 [--update]
set -eu
gen="$1"
man="$2"
tmp=$(mktemp)
trap 'rm -f "$tmp" "$tmp.new"' EXIT
"$gen" > "$tmp"
awk -v gen="$tmp" '
  /^\.\\" BEGIN EFFECTS/ { print; while ((getline line < gen) > 0) print line; skip = 1; next }
  /^\.\\" END EFFECTS/ { skip = 0 }
  !skip { print }' "$man" > "$tmp.new"
if [ "${3:-}" = --update ]; then
    cat "$tmp.new" > "$man"
    echo "updated $man"
elif ! cmp -s "$tmp.new" "$man"; then
    diff -u "$man" "$tmp.new" | head -40
    echo "man/texanim.5 is out of date: run ninja -C build update-man" >&2
    exit 1
else
    echo "man/texanim.5 matches the effect descriptors"
fi
