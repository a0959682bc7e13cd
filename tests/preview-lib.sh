# tests/preview-lib.sh: sourced by the shell tests that start
# `texanim preview` (tests/preview.sh, tests/bench-preview.sh).
#
# pv_url OUT ERR   waits up to 10 s for the URL the server prints to OUT
#                  and prints it; returns 0, 77 when this texanim has no
#                  preview server (ERR says so), 1 when no URL came
pv_url() {
    _n=0
    while [ $_n -lt 100 ]; do
        _u=$(grep -m1 '^http://127\.0\.0\.1:[0-9]*/?token=[0-9a-f]\{32\}$' "$1" 2>/dev/null)
        if [ -n "$_u" ]; then
            echo "$_u"
            return 0
        fi
        grep -q 'built without the preview server' "$2" 2>/dev/null && return 77
        sleep 0.1
        _n=$((_n + 1))
    done
    return 1
}
