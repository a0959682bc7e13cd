#!/bin/bash
# tests/slurm.sh TEXANIM: `texanim farm slurm` on a real one-node Slurm
# (munged, slurmctld and slurmd brought up in a temporary directory on free
# ports, as root without systemd, and torn down by PID).
#
# Two jobs of the 16-frame preset flame, in a job directory whose name holds
# quotes, $(...), backticks and spaces, with a hostile --sbatch string:
#   C reference: one task fails (a directory stands where its frame goes),
#     the assembly job is cancelled by Slurm; the directory is removed and
#     submit.sh run again;
#   POV-Ray: one task's texanim is killed with SIGKILL while POV-Ray renders
#     a frame (a povray on PATH that waits, for that frame only, in the
#     first submission), after writing the chunk's first frame; a stale
#     temporary frame of a dead writer is planted; submit.sh is run again.
# After the resubmission: every frame byte-identical to a local render,
# GIF and sheet identical to `render/pov --gif --sheet`, the frame written
# before the kill not replaced, only the missing frames rendered, no
# temporary file left, no shell code of the names run, nothing left running.
set -u
here=$(cd "$(dirname "$0")" && pwd)
export PATH="$PATH:/usr/sbin:/sbin" # the daemons
. "$here/require.sh"
ta_need slurm
T=$(readlink -f "$1")
W=$(mktemp -d "${TMPDIR:-/tmp}/texanim-slurm.XXXXXX")
W=$(readlink -f "$W")
export TMPDIR="$W/tmp"
mkdir -p "$TMPDIR"
fail=0
phase() { echo "[$SECONDS s] $*"; }
bad() {
    echo "FAIL: $*"
    fail=$((fail + 1))
}

# Processes of this test: the daemons by PID, and whatever else refers to
# the folder (slurmstepd is re-parented to PID 1; its log and spool are
# here; the waiting povray's script is here).
daemons=""
ours() {
    {
        local d p args
        for d in /proc/[0-9]*; do
            p=${d#/proc/}
            [ "$p" != $$ ] && [ "$p" != "$BASHPID" ] || continue
            args=()
            mapfile -d '' args 2>/dev/null <"$d/cmdline" || continue
            [[ "${args[*]}" == *"$W"* ]] && echo "$p"
        done
        find /proc/[0-9]*/cwd /proc/[0-9]*/fd -maxdepth 1 -lname "$W*" 2>/dev/null | cut -d/ -f3
    } | sort -u
}
teardown() {
    local p i
    rm -f "$W/hold"
    for p in $daemons; do kill -TERM "$p" 2>/dev/null; done
    for i in $(seq 1 40); do
        [ -z "$(ours)" ] && break
        sleep 0.25
    done
    for p in $(ours); do kill -KILL "$p" 2>/dev/null; done
    for p in $daemons; do wait "$p" 2>/dev/null; done
}
cleanup() {
    teardown
    rm -rf "$W"
}
trap cleanup EXIT

# Bounded waits: wait_until SECONDS COMMAND...
wait_until() {
    local n=$(($1 * 4))
    shift
    while [ "$n" -gt 0 ]; do
        "$@" && return 0
        sleep 0.25
        n=$((n - 1))
    done
    return 1
}

free_port() {
    local p i
    for i in $(seq 1 100); do
        p=$((20000 + RANDOM % 40000))
        [ "$p" != "${1:-}" ] || continue
        if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
            echo "$p"
            return 0
        fi
    done
    return 1
}

# munge: the key 0400 in a 0700 folder, the socket's folder 0755.
mkdir -p "$W/munge" "$W/run" "$W/state" "$W/spool" "$W/log"
chmod 0700 "$W/munge"
chmod 0755 "$W/run" "$W"
head -c 1024 /dev/urandom >"$W/munge/munge.key"
chmod 0400 "$W/munge/munge.key"
munged --foreground --socket="$W/run/munge.socket" --key-file="$W/munge/munge.key" \
    --pid-file="$W/run/munged.pid" --seed-file="$W/munge/seed" --log-file="$W/log/munged.log" \
    >"$W/log/munged.out" 2>&1 &
daemons="$daemons $!"
if ! wait_until 10 test -S "$W/run/munge.socket"; then
    echo "FAIL: munged did not start:"
    cat "$W/log/munged.out" "$W/log/munged.log" 2>/dev/null
    exit 1
fi

p1=$(free_port) && p2=$(free_port "$p1") || { echo "FAIL: no free port"; exit 1; }
user=$(id -un)
export SLURM_CONF="$W/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=texanim
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$p1
SlurmdPort=$p2
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$W/run/munge.socket
SlurmUser=$user
SlurmdUser=root
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/run/slurmctld.pid
SlurmdPidFile=$W/run/slurmd.pid
SlurmctldLogFile=$W/log/slurmctld.log
SlurmdLogFile=$W/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true
MpiDefault=none
ReturnToService=2
KillWait=2
SchedulerParameters=batch_sched_delay=0,sched_interval=1
SchedulerType=sched/builtin
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -c -f "$SLURM_CONF" >"$W/log/slurmctld.out" 2>&1 &
daemons="$daemons $!"
slurmd -D -N localhost -f "$SLURM_CONF" >"$W/log/slurmd.out" 2>&1 &
daemons="$daemons $!"
up() { scontrol ping 2>/dev/null | grep -q UP && [ "$(sinfo -h -o %T 2>/dev/null)" = idle ]; }
if ! wait_until 30 up; then
    echo "FAIL: the one-node cluster did not come up:"
    scontrol ping 2>&1
    sinfo 2>&1
    tail -n 20 "$W"/log/*
    exit 1
fi

phase "the cluster is up"
# Job states.
state() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort -u | tr '\n' ' '; }
task_state() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
gone() { [ -z "$(squeue -h -j "$1" 2>/dev/null)" ]; }
# submit DIR: runs DIR/submit.sh, sets $array and $final.
submit() {
    local out
    out=$(cd / && "$1/submit.sh" 2>&1)
    echo "$out"
    array=$(echo "$out" | sed -n 's/.*render job \([0-9]*\) .*/\1/p')
    final=$(echo "$out" | sed -n 's/.*assemble job \([0-9]*\).*/\1/p')
    [ -n "$array" ] && [ -n "$final" ]
}
finish() {
    wait_until 90 gone "$array,$final" || bad "$2: the jobs did not finish in 90 s ($(state "$array") / $(state "$final"))"
}

# (shell code that would leave a file named PWNED* somewhere under $W)
hostile="job it's \$(touch PWNED1) \`touch PWNED2\` \"q\" ;touch PWNED3"
comment="c'\$(touch PWNED4)\`touch PWNED5\`;touch PWNED6"

# Local references.
mkdir -p "$W/ref-c" "$W/ref-pov"
"$T" render flame --frames 16 --size 32x24 --quiet -o "$W/ref-c/flame-%04d.png" \
    --gif "$W/ref-c/flame.gif" --sheet "$W/ref-c/flame-sheet.png" || bad "local render failed"

compare_job() { # DIR REF WHAT
    local k f
    for k in $(seq 0 15); do
        f=$(printf 'flame-%04d.png' "$k")
        cmp -s "$1/frames/$f" "$2/$f" || bad "$3: frame $k differs from the local render"
    done
    cmp -s "$1/flame.gif" "$2/flame.gif" || bad "$3: the GIF differs from render --gif"
    cmp -s "$1/flame-sheet.png" "$2/flame-sheet.png" || bad "$3: the sheet differs from render --sheet"
    [ -z "$(find "$1" -name '.*.tmp*')" ] || bad "$3: temporary files left: $(find "$1" -name '.*.tmp*')"
    [ ! -e "$1/tmp" ] || bad "$3: the job's tmp folder is left"
    [ -z "$(ls -A "$TMPDIR")" ] || bad "$3: files left in TMPDIR: $(ls -A "$TMPDIR")"
}

phase "local render done"
# --- C reference: a failing task, then resubmission.
J="$W/c $hostile"
"$T" farm slurm flame --frames 16 --size 32x24 --chunk 4 --sbatch "--comment=$comment" \
    --sbatch --cpus-per-task=1 -o "$J" || bad "farm slurm (C) failed"
mkdir "$J/frames/flame-0009.png" # task 2 cannot --missing over it
if submit "$J"; then
    finish "$J" "C, first submission"
    [ "$(task_state "${array}_2")" = FAILED ] || bad "C: task 2 is $(task_state "${array}_2"), not FAILED"
    [ "$(state "$final")" = "CANCELLED " ] || bad "C: the assembly is $(state "$final"), not CANCELLED"
    grep -q "flame-0009.png" "$J/logs/render-${array}_2.log" || bad "C: task 2's log does not name the frame"
else
    bad "C: submit.sh failed"
fi
phase "C: first submission done"
rmdir "$J/frames/flame-0009.png"
ino=$(stat -c %i "$J/frames/flame-0000.png" 2>/dev/null)
if submit "$J"; then
    finish "$J" "C, resubmission"
    [ "$(state "$array")" = "COMPLETED " ] || bad "C: the resubmitted array is $(state "$array")"
    [ "$(state "$final")" = "COMPLETED " ] || bad "C: the assembly is $(state "$final"): $(cat "$J"/logs/assemble-"$final".log)"
    log=$J/logs/render-${array}_2.log
    grep -q "frame 4/4" "$log" && ! grep -q "frames on disk" "$log" ||
        bad "C: task 2 did not render its 4 frames: $(cat "$log")"
    grep -q "4 of 4 frames on disk, 0 to render" "$J/logs/render-${array}_0.log" ||
        bad "C: task 0 of the resubmission rendered again: $(cat "$J/logs/render-${array}_0.log")"
    [ "$(stat -c %i "$J/frames/flame-0000.png")" = "$ino" ] || bad "C: frame 0 was replaced"
else
    bad "C: resubmission failed"
fi
phase "C: resubmission done"
compare_job "$J" "$W/ref-c" C

# --- POV-Ray: a task killed with SIGKILL, then resubmission.
if ta_want povray; then
    mkdir -p "$W/ref-pov" "$W/hook"
    "$T" pov flame --frames 16 --size 24x16 --quiet -o "$W/ref-pov/flame-%04d.png" \
        --gif "$W/ref-pov/flame.gif" --sheet "$W/ref-pov/flame-sheet.png" || bad "local pov failed"
    phase "local pov done"
    real=$(command -v povray)
    cat >"$W/hook/povray" <<HOOK
#!/bin/sh
# Frame 5 (task 1's second frame) waits until the test kills the task.
case "\$*" in
*+If5.pov\ *)
    echo \$PPID >'$W/hook/waiting.tmp'
    mv '$W/hook/waiting.tmp' '$W/hook/waiting'
    while [ -e '$W/hold' ]; do sleep 0.2; done
    exit 1 ;;
esac
exec '$real' "\$@"
HOOK
    chmod +x "$W/hook/povray"
    touch "$W/hold"
    J="$W/pov $hostile"
    "$T" farm slurm flame --renderer pov --frames 16 --size 24x16 --chunk 4 \
        --sbatch "--comment=$comment" -o "$J" || bad "farm slurm (pov) failed"
    if PATH="$W/hook:$PATH" submit "$J"; then
        if wait_until 60 test -e "$W/hook/waiting"; then
            phase "pov: task 1 waits in frame 5"
            # SIGKILL to the task's texanim (scancel -s KILL would send SIGTERM
            # first, which texanim handles).
            kill -KILL "$(cat "$W/hook/waiting")" || bad "pov: the task's texanim could not be killed"
        else
            bad "pov: task 1 never reached frame 5"
        fi
        finish "$J" "pov, first submission"
        scontrol -o show job "${array}_1" | grep -q 'JobState=FAILED.*ExitCode=137:0' ||
            bad "pov: task 1 did not end by SIGKILL: $(scontrol -o show job "${array}_1" | grep -o 'JobState=[^ ]*\|ExitCode=[^ ]*' | tr '\n' ' ')"
        [ "$(state "$final")" = "CANCELLED " ] || bad "pov: the assembly is $(state "$final"), not CANCELLED"
    else
        bad "pov: submit.sh failed"
    fi
    rm -f "$W/hold"
    phase "pov: first submission done"
    [ -e "$J/frames/flame-0004.png" ] || bad "pov: frame 4 was not written before the kill"
    [ ! -e "$J/frames/flame-0005.png" ] || bad "pov: frame 5 exists after the kill"
    ino=$(stat -c %i "$J/frames/flame-0004.png" 2>/dev/null)
    # A temporary frame of a writer that died (a PID that is no longer used).
    dead=$(sh -c 'echo $$')
    while kill -0 "$dead" 2>/dev/null; do dead=$((dead + 1)); done
    echo partial >"$J/frames/.flame-0006.png.tmp$dead.png"
    if submit "$J"; then
        finish "$J" "pov, resubmission"
        [ "$(state "$final")" = "COMPLETED " ] || bad "pov: the assembly is $(state "$final"): $(cat "$J"/logs/assemble-"$final".log)"
        log=$J/logs/render-${array}_1.log
        grep -q "1 of 4 frames on disk, 3 to render" "$log" || bad "pov: task 1 did not render just its 3 missing frames: $(cat "$log")"
        grep -q "removed 1 stale temporary file" "$log" || bad "pov: the stale temporary frame was not removed"
        [ "$(stat -c %i "$J/frames/flame-0004.png")" = "$ino" ] || bad "pov: frame 4 was replaced"
    else
        bad "pov: resubmission failed"
    fi
    phase "pov: resubmission done"
    compare_job "$J" "$W/ref-pov" pov
fi

pwned=$(find "$W" / "$PWD" -maxdepth 1 -name 'PWNED*' 2>/dev/null; find "$W" -name 'PWNED*')
[ -z "$pwned" ] || bad "a hostile name ran as shell code: $pwned"
teardown
phase "torn down"
left=$(ours)
[ -z "$left" ] || bad "processes left running: $(for p in $left; do tr '\0' ' ' <"/proc/$p/cmdline"; echo; done)"
[ "$fail" -eq 0 ] && echo "ok: farm slurm on a one-node Slurm"
ta_exit "$fail"
