#!/usr/bin/env bash
# worker-timeline.sh — how busy lavapipe's worker threads keep the cores during one render: the
# share of the render's span in which they run, and a line per 120 ms of what ran each
# millisecond (docs/performance.md, "Session 18").
#
#   scripts/worker-timeline.sh [--eclair PATH] SCENE [eclair render options...]
#
# Runs `eclair render SCENE ... -q` under `perf record -e task-clock -F 20000` (samples every
# 50 µs of each thread's CPU time), takes lavapipe's workers to be the threads that ran code
# llvmpipe compiled (perf names it perf-PID.map), and the render to be the run of their activity
# without a gap over 30 ms that holds most of it. Prints one character a millisecond — '#'
# every core busy, '=' three quarters, '-' half, '.' less, 'm' the main thread alone, ' ' idle —
# then "busy share" = the workers' CPU time over the span times the hardware threads. perf
# slows the render; compare shares, not times. Needs perf (Debian: linux-perf) and python3.
set -euo pipefail

eclair="$(dirname "$0")/../build/eclair"
if [ "${1:-}" = "--eclair" ]; then
    [ $# -ge 2 ] || { echo "worker-timeline.sh: --eclair needs a path" >&2; exit 2; }
    eclair=$2
    shift 2
fi
if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
    echo "usage: worker-timeline.sh [--eclair PATH] SCENE [eclair render options...]" >&2
    exit 2
fi
[ -x "$eclair" ] || { echo "worker-timeline.sh: $eclair: not an executable (build first: scripts/setup.sh)" >&2; exit 2; }
for tool in perf python3; do
    command -v "$tool" >/dev/null || { echo "worker-timeline.sh: $tool not found (apt-get install linux-perf python3)" >&2; exit 2; }
done
cores=$(nproc)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! perf record -q -F 20000 -e task-clock -o "$work/perf.data" "$eclair" render "$@" -o "$work/image.pfm" -q \
        >"$work/log" 2>&1; then
    echo "worker-timeline.sh: the render (or perf) failed:" >&2
    cat "$work/log" >&2
    exit 1
fi
perf script -i "$work/perf.data" -F pid,tid,time,ip,dso >"$work/samples" 2>/dev/null
python3 - "$work/samples" "$cores" <<'PY'
import collections, sys
path, cores = sys.argv[1], int(sys.argv[2])
per_ms = collections.defaultdict(collections.Counter)
jit = collections.Counter()  # each thread's samples in code llvmpipe compiled (perf-PID.map)
samples = collections.Counter()
main = None
for line in open(path):
    fields = line.split()  # "PID/TID TIME: IP (DSO)"
    if len(fields) < 2 or '/' not in fields[0]:
        continue
    (pid, tid), t = fields[0].split('/', 1), fields[1].rstrip(':')
    main = main or pid
    ms = int(float(t) * 1000)
    per_ms[ms][tid] += 1
    samples[tid] += 1
    if '/perf-' in line and '.map' in line:
        jit[tid] += 1
if not samples:
    sys.exit("worker-timeline.sh: perf recorded no samples")
pool = [t for t in jit if t != main]  # lavapipe's workers: the threads that ran kernels
active = sorted(m for m in per_ms if any(per_ms[m][w] for w in pool))
if not active:
    sys.exit("worker-timeline.sh: no worker thread ran")
runs, start, prev = [], active[0], active[0]
for m in active[1:]:
    if m - prev > 30:
        runs.append((start, prev))
        start = m
    prev = m
runs.append((start, prev))
work = lambda r: sum(per_ms[m][w] for m in range(r[0], r[1] + 1) for w in pool)
lo, hi = max(runs, key=work)
full = 20 * cores  # samples a millisecond with every core busy
line, busy = '', 0
for m in range(lo, hi + 1):
    w = sum(per_ms[m][x] for x in pool)
    busy += w
    share = w / full
    line += ('#' if share >= 0.9 else '=' if share >= 0.6 else '-' if share >= 0.3 else '.' if w else
             'm' if per_ms[m][main] else ' ')
for i in range(0, len(line), 120):
    print(line[i:i + 120])
span = hi - lo + 1
print(f"span {span} ms, {len(pool)} worker threads busy {busy / 20:.1f} ms of {span * cores} ms on "
      f"{cores} hardware threads: busy share {busy / 20 / (span * cores):.2f}")
PY
