#!/bin/sh
# Runs every man page through groff's warnings (-ww -z); any warning fails.
set -eu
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
