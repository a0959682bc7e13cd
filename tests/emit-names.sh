#!/bin/sh
# The default names of `texanim emit`: the identifier prefix and the file
# base name come from the scene file's or preset's name by one rule for
# every backend (ta_emit_default_prefix, ta_emit_default_basename), so
#   01-fire.yaml gives the prefix t01fire, color.yaml color_t (a reserved
#   word gets "_t"), a name longer than 16 characters its first 10, '_'
#   and a 5-character hash, a name longer than 64 characters files named
#   by its first 58, '_' and the hash (before, a legal stem of 65 or more
#   characters failed with a message about forbidden characters);
#   two long names that differ only after the cut get different names;
#   every backend takes every such name; --prefix still overrides.
#
# usage: tests/emit-names.sh TEXANIM
set -eu
[ $# -eq 1 ] || { echo "usage: $0 TEXANIM" >&2; exit 2; }
T=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/texanim-names-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM HUP
cd "$tmp"
failed=0
ok() { echo "ok: $1"; }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }

"$T" show flame > flame.yaml 2>/dev/null
long70=$(printf 'a%.0s' $(seq 70))
long200a=$(printf 'x%.0s' $(seq 199))a
long200b=$(printf 'x%.0s' $(seq 199))b
for n in 01-fire color "$long70" "$long200a" "$long200b"; do cp flame.yaml "$n.yaml"; done

# prefix STEM: the prefix of the include emitted for STEM.yaml
prefix_of() { sed -n 's/^#macro \([A-Za-z0-9_]*\)_pigment(.*/\1/p' "$1"; }

if "$T" emit --backend pov --snippet 01-fire.yaml -o p1 >/dev/null 2>err && [ "$(prefix_of p1/01-fire.inc)" = t01fire ]; then
    ok "01-fire.yaml: prefix t01fire, file 01-fire.inc"
else bad "01-fire.yaml: $(cat err) $(ls p1 2>/dev/null)"; fi
if "$T" emit --backend pov --snippet color.yaml -o p2 >/dev/null 2>err && [ "$(prefix_of p2/color.inc)" = color_t ]; then
    ok "color.yaml: prefix color_t (color is reserved)"
else bad "color.yaml: $(cat err)"; fi
if "$T" emit --backend pov --snippet flame -o p3 >/dev/null 2>err && [ "$(prefix_of p3/flame.inc)" = flame ]; then
    ok "preset flame: prefix flame"
else bad "preset flame: $(cat err)"; fi
if "$T" emit --backend pov --snippet --prefix fire flame -o p4 >/dev/null 2>err && [ "$(prefix_of p4/flame.inc)" = fire ]; then
    ok "--prefix fire overrides"
else bad "--prefix fire: $(cat err)"; fi

# a 70-character stem: files of 64 characters ending in the hash
if "$T" emit --backend pov --frames 2 --size 8x8 "$long70.yaml" -o p5 >/dev/null 2>err; then
    f=$(ls p5 | sed -n 's/\.inc$//p')
    p=$(prefix_of "p5/$f.inc")
    if [ ${#f} -eq 64 ] && [ "${f%_*}" = "$(printf 'a%.0s' $(seq 58))" ] && [ ${#p} -eq 16 ] &&
        [ "${p%_*}" = aaaaaaaaaa ] && [ -f "p5/$f-0001.pov" ]; then
        ok "a 70-character stem: files $f.inc, prefix $p"
    else bad "a 70-character stem: files '$f', prefix '$p'"; fi
else bad "a 70-character stem: $(cat err)"; fi
# two 200-character stems differing in the last character
"$T" emit --backend pov --snippet "$long200a.yaml" -o p6 >/dev/null 2>err || bad "200 characters: $(cat err)"
"$T" emit --backend pov --snippet "$long200b.yaml" -o p7 >/dev/null 2>err || bad "200 characters: $(cat err)"
fa=$(ls p6 2>/dev/null) fb=$(ls p7 2>/dev/null)
pa=$(prefix_of "p6/$fa" 2>/dev/null) pb=$(prefix_of "p7/$fb" 2>/dev/null)
if [ -n "$fa" ] && [ -n "$fb" ] && [ "$fa" != "$fb" ] && [ -n "$pa" ] && [ "$pa" != "$pb" ]; then
    ok "two 200-character stems: different files ($fa, $fb) and prefixes ($pa, $pb)"
else bad "two 200-character stems: files '$fa' '$fb', prefixes '$pa' '$pb'"; fi

# every backend takes every such name
for b in rsl pov glsl osl ir; do
    for n in 01-fire color "$long70" "$long200a"; do
        if ! "$T" emit --backend $b --frames 2 --size 8x8 "$n.yaml" -o "all-$b" --force >/dev/null 2>err; then
            bad "$b with $(echo "$n" | cut -c1-20)...: $(cat err)"
        fi
    done
done
ok "every backend took every name (unless a FAIL above)"

echo "emit-names: $failed failed"
[ $failed -eq 0 ]
