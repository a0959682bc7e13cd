#!/bin/sh
# Checks that texanim(3) documents the whole public C API:
#   man-complete.sh MAN3 INCLUDE_DIR [PENDING]
# Every function declared TA_API in INCLUDE_DIR/texanim/*.h has exactly one
# entry, every struct defined there has one entry, and every member of it
# is described in that entry; the page has no entry for a function, struct
# or member that the headers do not declare.
#
# The entry format (also in a comment at the top of man/texanim.3):
#
#   Function: a .TP paragraph whose tag line (the line after .TP) is a .BI
#   or .B request giving the prototype; the first identifier followed by
#   "(" on the tag line is the function's name:
#       .TP
#       .BI "int ta_scene_create(ta_scene **" out ", const struct ta_scene_params *" p );
#       An empty scene ...
#   At least one line of text (the description: what it does, its errors)
#   follows before the next .TP, .SS, .SH or .RS.
#
#   Struct: a .TP paragraph whose tag line is exactly
#       .B "struct NAME"
#   followed by at least one line of text, then .RS, one .TP per member
#   declaration and .RE. A member's tag line is a .BI request: the type in
#   the first (bold) argument, the member's name in the second (italic)
#   one; members declared together alternate with ", " (an array's bounds
#   go in the argument after the name):
#       .TP
#       .BI "double " x0 ", " x1
#       ... meaning and default ...
#       .TP
#       .BI "double " knots "[TA_SPLINE_MAX_KNOTS][3]"
#   Each member tag is followed by at least one line of text.
#
# The headers are installed without the sources, so they also must not
# send the reader to a file of the source tree (lib/, tests/, tools/,
# backends/, effects/).
#
# PENDING (optional) names functions or structs ("struct NAME") that are
# known to be missing, one per line ('#' starts a comment): they are
# reported but do not fail the test, and a pending name that the page does
# document fails it (the list must shrink as entries are written).
set -eu
man="$1"; inc="$2"; pending="${3:-}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# The headers without comments and preprocessor lines, one file after another.
for h in "$inc"/texanim/*.h; do
    awk '
        { line = $0; out = "" }
        {
            while (line != "") {
                if (incomment) {
                    i = index(line, "*/")
                    if (!i) { line = ""; break }
                    line = substr(line, i + 2); incomment = 0
                } else {
                    i = index(line, "/*")
                    if (!i) { out = out line; line = ""; break }
                    out = out substr(line, 1, i - 1) " "; line = substr(line, i + 2); incomment = 1
                }
            }
            if (out !~ /^[ \t]*#/) print out
        }' "$h"
done > "$dir/headers.c"

# Functions: the identifier before the first "(" of each TA_API line.
awk '/(^|[^A-Za-z0-9_])TA_API[ \t]/ {
        s = $0; sub(/\(.*/, "", s); n = split(s, w, /[^A-Za-z0-9_]+/)
        while (n > 0 && w[n] == "") n--
        print w[n]
    }' "$dir/headers.c" | sort > "$dir/h-funcs"

# Struct members: "struct NAME member" for each member of each definition.
awk '
    /^[ \t]*struct[ \t]+[A-Za-z0-9_]+[ \t]*\{/ {
        s = $0; sub(/^[ \t]*struct[ \t]+/, "", s); sub(/[ \t]*\{.*/, "", s)
        name = s; body = ""; inside = 1; next
    }
    inside && /^[ \t]*\}/ {
        print "struct " name " " > "/dev/stderr"
        n = split(body, decl, ";")
        for (i = 1; i <= n; i++) {
            d = decl[i]; gsub(/\[[^]]*\]/, "", d); gsub(/[ \t]+/, " ", d)
            if (d ~ /^ *$/) continue
            m = split(d, part, ",")
            for (j = 1; j <= m; j++) {
                k = split(part[j], w, /[^A-Za-z0-9_]+/)
                while (k > 0 && w[k] == "") k--
                if (k > 0) print "struct " name " " w[k]
            }
        }
        inside = 0; next
    }
    inside { body = body " " $0 }
' "$dir/headers.c" 2> "$dir/h-structs.tmp" | sort > "$dir/h-members"
sort -u "$dir/h-structs.tmp" | sed 's/ $//' > "$dir/h-structs"

# The page: entries as "f NAME", "s NAME" and "m NAME MEMBER"; an entry
# without text after its tag line is reported as "empty ...".
awk '
    # Splits a request line into its arguments (double quotes group).
    function args(line, a,    n, c, i, cur, q, had) {
        n = 0; cur = ""; q = 0; had = 0
        sub(/^\.[A-Za-z]+[ \t]*/, "", line)
        for (i = 1; i <= length(line); i++) {
            c = substr(line, i, 1)
            if (c == "\"") { if (q) { a[++n] = cur; cur = ""; had = 0 } q = !q; if (q) had = 1; continue }
            if (!q && (c == " " || c == "\t")) { if (cur != "" || had) { a[++n] = cur; cur = ""; had = 0 } continue }
            cur = cur c
        }
        if (cur != "" || had) a[++n] = cur
        return n
    }
    function close_entry() {
        if (pend != "" && !text) print "empty " pend
        pend = ""; text = 0
    }
    /^\.\\"/ { next }
    /^\.(TP|SS|SH|RS|RE|PP|LP|P)([ \t]|$)/ {
        close_entry()
        if ($0 ~ /^\.RS/) { if (sname != "") inlist = 1 }
        else if ($0 ~ /^\.RE/) { inlist = 0; sname = "" }
        else if ($0 !~ /^\.TP/) { if (!inlist) sname = "" }
        tag = ($0 ~ /^\.TP/); next
    }
    tag {
        tag = 0
        if ($0 ~ /^\.B[ \t]+"struct [A-Za-z0-9_]+"[ \t]*$/) {
            s = $0; sub(/^\.B[ \t]+"struct /, "", s); sub(/".*/, "", s)
            print "s " s; sname = s; inlist = 0; pend = "struct " s; next
        }
        if (inlist && $0 ~ /^\.BI[ \t]/) {
            n = args($0, a)
            for (i = 2; i <= n; i += 2)
                if (a[i] ~ /^[A-Za-z_][A-Za-z0-9_]*$/) print "m " sname " " a[i]
            pend = "member " sname "." a[2]; next
        }
        if ($0 ~ /^\.BI?[ \t]/) {
            s = $0; sub(/^\.BI?[ \t]+/, "", s); gsub(/"/, "", s)
            if (match(s, /[A-Za-z_][A-Za-z0-9_]*\(/)) {
                f = substr(s, RSTART, RLENGTH - 1)
                print "f " f; pend = "function " f; next
            }
        }
        next
    }
    pend != "" && $0 !~ /^[ \t]*$/ { text = 1 }
    END { close_entry() }
' "$man" > "$dir/page"

grep '^f ' "$dir/page" | cut -c3- | sort > "$dir/m-funcs"
grep '^s ' "$dir/page" | sed 's/^s /struct /' | sort > "$dir/m-structs"
grep '^m ' "$dir/page" | sed 's/^m /struct /' | sort > "$dir/m-members"
: > "$dir/pending"
[ -n "$pending" ] && sed -e 's/#.*//' -e 's/[ \t]*$//' -e '/^$/d' "$pending" | sort -u > "$dir/pending"

status=0
problem() { echo "$1"; status=1; }

# Missing functions and structs (minus the pending ones), then the rest.
for f in $(sort -u "$dir/m-funcs" | comm -23 "$dir/h-funcs" -); do
    if grep -qx "$f" "$dir/pending"; then echo "pending: $f"; else problem "undocumented function: $f"; fi
done
sort -u "$dir/m-structs" | comm -23 "$dir/h-structs" - | while read -r _ s; do
    if grep -qx "struct $s" "$dir/pending"; then echo "pending: struct $s"; else echo "undocumented struct: $s"; fi
done > "$dir/structs-missing"
cat "$dir/structs-missing"
grep -q '^undocumented' "$dir/structs-missing" && status=1
for f in $(uniq -d "$dir/m-funcs"); do problem "more than one entry for function: $f"; done
for s in $(uniq -d "$dir/m-structs" | cut -d' ' -f2); do problem "more than one entry for struct: $s"; done
for f in $(sort -u "$dir/m-funcs" | comm -13 "$dir/h-funcs" -); do
    problem "entry for a function no header declares: $f"
done
for s in $(sort -u "$dir/m-structs" | comm -13 "$dir/h-structs" - | cut -d' ' -f2); do
    problem "entry for a struct no header defines: $s"
done
# Members: only for structs that have an entry.
sort -u "$dir/m-members" | comm -23 "$dir/h-members" - | while read -r _ s m; do
    grep -qx "struct $s" "$dir/m-structs" && echo "undocumented member: $s.$m"
done > "$dir/members-missing" || true
sort -u "$dir/m-members" | comm -13 "$dir/h-members" - | while read -r _ s m; do
    echo "entry for a member struct $s does not have: $s.$m"
done >> "$dir/members-missing"
if [ -s "$dir/members-missing" ]; then cat "$dir/members-missing"; status=1; fi
if grep '^empty ' "$dir/page"; then status=1; fi
# A pending name that is documented: the list is out of date.
while read -r p; do
    if grep -qx "$p" "$dir/m-funcs" "$dir/m-structs"; then
        problem "pending but documented (remove it from $pending): $p"
    fi
done < "$dir/pending"

# Installed headers stand alone: no path into the source tree.
if grep -nE '(^|[^A-Za-z0-9_])(lib|tests|tools|backends|effects)/[A-Za-z0-9_./-]*' "$inc"/texanim/*.h; then
    problem "the headers above name files of the source tree, which are not installed"
fi

nf=$(wc -l < "$dir/h-funcs"); ns=$(wc -l < "$dir/h-structs"); nm=$(wc -l < "$dir/h-members")
np=$(wc -l < "$dir/pending")
if [ $status -eq 0 ]; then
    echo "texanim(3) has an entry for each of the $nf functions, $ns structs and $nm struct members of the headers ($np pending names excepted)"
fi
exit $status
