#!/usr/bin/env bash
# fuzz-long.sh — the long fuzz run of README, Testing: each libFuzzer target of build-fuzz/ (built
# by scripts/sanitize.sh or the README's commands) for RUNS executions (default 1000000), from
# its corpus, all targets at once; MAX_SECONDS (default none) stops each earlier. Prints per
# target the executions, the seconds, exec/s and peak RSS, and fails if any target found a
# crash, a sanitizer report, a hang (-timeout=TIMEOUT, default 10 s) or ran out of memory
# (-rss_limit_mb=2048). A starved machine makes false timeouts: raise TIMEOUT there.
# WORKERS=N (default 1) splits each target's RUNS over N processes that read each other's
# corpus folders (libFuzzer's units found by one seed the others when they start); the target's
# executions are their sum. Logs and artifacts go to build-fuzz/long-run/.
# Usage: scripts/fuzz-long.sh [TARGET...]   (default: json nff obj scene)
set -uo pipefail
cd "$(dirname "$0")/.."
runs="${RUNS:-1000000}"
out=build-fuzz/long-run
mkdir -p "$out"
targets=("$@")
((${#targets[@]})) || targets=(json nff obj scene)

workers="${WORKERS:-1}"

# worker_name TARGET WORKER: worker 1 keeps the target's historic folder and log names.
worker_name() { if (($2 > 1)); then echo "$1-$2"; else echo "$1"; fi; }

# run TARGET WORKER: one process, reading the other workers' corpus folders too.
run() {
    local t=$1 w=$2 start=$SECONDS
    local name corpora=()
    name=$(worker_name "$t" "$w")
    mkdir -p "$out/corpus-$name"
    for ((k = 1; k <= workers; ++k)); do
        ((k == w)) && continue
        local other
        other=$(worker_name "$t" "$k")
        mkdir -p "$out/corpus-$other"
        corpora+=("$out/corpus-$other")
    done
    build-fuzz/tests/fuzz/fuzz_"$t" -runs="$((runs / workers))" ${MAX_SECONDS:+-max_total_time="$MAX_SECONDS"} -timeout="${TIMEOUT:-10}" \
        -rss_limit_mb=2048 -print_final_stats=1 -seed="$((w * 7919))" -artifact_prefix="$out/$name-" "$out/corpus-$name" \
        "${corpora[@]}" tests/fuzz/corpus/"$t" >"$out/$name.log" 2>&1
    local rc=$?
    local execs rate rss
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$name.log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/$name.log")
    rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$out/$name.log")
    echo "fuzz_$t (worker $w of $workers): exit $rc, ${execs:-?} executions in $((SECONDS - start)) s, ${rate:-?} exec/s, peak RSS ${rss:-?} MB"
    return $rc
}

pids=()
for t in "${targets[@]}"; do
    for ((w = 1; w <= workers; ++w)); do
        run "$t" "$w" &
        pids+=($!)
    done
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
exit $status
