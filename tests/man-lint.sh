#!/bin/sh
# Runs every man page through groff's warnings (-ww -z); any warning fails.
# Without groff: exit 77 (skipped), or 1 with TA_REQUIRE=groff
# (tests/require.sh).
set -eu
. "$(dirname "$0")/require.sh"
ta_need groff
status=0
for f in "$1"/*.[135]; do
    out=$(groff -man -ww -z "$f" 2>&1) || status=1
    if [ -n "$out" ]; then
        echo "$f:"
        echo "$out"
        status=1
    fi
done
[ $status -eq 0 ] && echo "man pages clean"
exit $status
