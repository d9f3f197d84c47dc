#!/usr/bin/env bash
# fuzz-long.sh — the long fuzz run of README, Testing: each libFuzzer target of build-fuzz/ (built
# by scripts/sanitize.sh or the README's commands) for RUNS executions (default 1000000), from
# its corpus, all targets at once; MAX_SECONDS (default none) stops each earlier. Prints per
# target the executions, the seconds, exec/s and peak RSS, and fails if any target found a
# crash, a sanitizer report, a hang (-timeout=TIMEOUT, default 10 s) or ran out of memory
# (-rss_limit_mb=2048). A starved machine makes false timeouts: raise TIMEOUT there.
# Logs and artifacts go to build-fuzz/long-run/.
# Usage: scripts/fuzz-long.sh [TARGET...]   (default: json nff obj scene)
set -uo pipefail
cd "$(dirname "$0")/.."
runs="${RUNS:-1000000}"
out=build-fuzz/long-run
mkdir -p "$out"
targets=("$@")
((${#targets[@]})) || targets=(json nff obj scene)

run() {
    local t=$1 start=$SECONDS
    mkdir -p "$out/corpus-$t"
    build-fuzz/tests/fuzz/fuzz_"$t" -runs="$runs" ${MAX_SECONDS:+-max_total_time="$MAX_SECONDS"} -timeout="${TIMEOUT:-10}" -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$out/$t-" "$out/corpus-$t" tests/fuzz/corpus/"$t" >"$out/$t.log" 2>&1
    local rc=$?
    local execs rate rss
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$t.log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/$t.log")
    rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$out/$t.log")
    echo "fuzz_$t: exit $rc, ${execs:-?} executions in $((SECONDS - start)) s, ${rate:-?} exec/s, peak RSS ${rss:-?} MB"
    return $rc
}

pids=()
for t in "${targets[@]}"; do
    run "$t" &
    pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
exit $status
