#!/usr/bin/env bash
# test-slurm.sh — the farm scripts on a real Slurm: starts a single-node cluster on localhost in a
# temporary folder (its own munge key and socket, slurm.conf, state and spool; munged, slurmctld
# and slurmd as root on ports of their own), renders SCENE as a 4-piece job array plus the
# dependent merge job (slurm-render.sh --wait), renders it once more in one piece, checks that the
# two files hold the same bytes, prints both times, and stops the daemons it started.
#
#   sudo scripts/farm/test-slurm.sh ECLAIR_BINARY [SCENE [RENDER OPTIONS...]]
#
# Needs Debian's slurm-wlm and munge (scripts/setup.sh installs them). Exit status 0 when the
# images are identical, 1 when not or when a step failed, 77 when it cannot run here (not root,
# no Slurm): the CTest entry SlurmFarm.* turns 77 into a skip with the reason.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
skip() { echo "test-slurm: skipped: $*"; exit 77; }
(($# >= 1)) || { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 1; }
eclair="$(realpath "$1")"
scene="$(realpath "${2:-$here/../../scenes/showcase.json}")"
shift $(($# >= 2 ? 2 : 1))
options=("$@")
((${#options[@]})) || options=(--scale 0.25 --aa adaptive)

[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root (run it with sudo)"
for d in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v "$d" >/dev/null || skip "$d is not installed (Debian packages slurm-wlm and munge)"
done

tmp="$(mktemp -d /tmp/eclair-slurm.XXXXXX)"
chmod 700 "$tmp"
pids=()
stop() {
    for f in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
        [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
    done
    sleep 1
    rm -rf "$tmp"
}
trap stop EXIT
fail() {
    echo "test-slurm: FAILED: $*" >&2
    for log in "$tmp"/*.log "$tmp"/work/logs/*.log; do [ -f "$log" ] && { echo "--- $log" >&2; tail -20 "$log" >&2; }; done
    exit 1
}

# munge: a fresh key and socket, so the test never touches a real cluster's.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
munged --force --socket="$tmp/munge.socket" --key-file="$tmp/munge.key" --pid-file="$tmp/munged.pid" \
    --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" || fail "munged did not start"

node="$(hostname -s)"
base=$((20000 + $$ % 20000))  # ports of this run's own
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/work"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=eclairtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=farm Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -c -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for ((i = 0; i < 60; ++i)); do
    state="$(sinfo -h -n "$node" -o %T 2>/dev/null || true)"
    [ "$state" = "idle" ] && break
    sleep 1
done
[ "$state" = "idle" ] || fail "node $node not idle after 60 s (state '$state')"
echo "test-slurm: single-node cluster up ($node, $(nproc) CPUs, ports $base-$((base + 1)))"

start=$(date +%s%N)
"$here/slurm-render.sh" --pieces 4 --eclair "$eclair" --work "$tmp/work" --wait \
    "$scene" "$tmp/farm.pfm" -- "${options[@]}" | tee "$tmp/submit.out" || fail "the farm render or its merge failed"
array_job=$(sed -n 's/^slurm-render: pieces job \([0-9]*\).*/\1/p' "$tmp/submit.out")
merge_job=$(sed -n 's/^slurm-render: merge job \([0-9]*\).*/\1/p' "$tmp/submit.out")
farm=$((($(date +%s%N) - start) / 1000000))
# Where the farm's time went: each job's start and end as slurmctld recorded them (1 s steps).
scontrol show job -o | awk '{ for (i = 1; i <= NF; ++i) { n = index($i, "="); f[substr($i, 1, n - 1)] = substr($i, n + 1) }
    printf "test-slurm:   job %s %s%s: submitted %s, ran %s -> %s\n", f["JobId"], f["JobName"],
        ("ArrayTaskId" in f ? " task " f["ArrayTaskId"] : ""), f["SubmitTime"], f["StartTime"], f["EndTime"]; delete f }'
start=$(date +%s%N)
"$eclair" render "$scene" "${options[@]}" -q -o "$tmp/single.pfm" || fail "the single render failed"
single=$((($(date +%s%N) - start) / 1000000))
cmp "$tmp/farm.pfm" "$tmp/single.pfm" || fail "the merged farm image differs from the single render"
# On the cluster: from the array's submission to the merge's end, as slurmctld recorded them.
times() { scontrol show job -o "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -1; }
cluster=$(($(date -d "$(times "$merge_job" EndTime)" +%s) - $(date -d "$(times "$array_job" SubmitTime)" +%s)))
echo "test-slurm: 4-piece job array + merge ${cluster} s on the cluster (submission to merge end, 1 s steps)," \
    "$((farm / 1000)).$((farm % 1000 / 100)) s until sbatch --wait returned; single render" \
    "$((single / 1000)).$((single % 1000 / 100)) s; images identical"
