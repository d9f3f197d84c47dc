#!/usr/bin/env bash
# kernel-instructions.sh — instructions lavapipe's compiled kernels execute for one render: a
# count that the load of a shared machine does not move, for comparing two versions of a kernel
# where wall-clock times swing by 10-20 % (docs/performance.md, "Counting instructions").
#
#   scripts/kernel-instructions.sh [--eclair PATH] SCENE [eclair render options...]
#
# Runs `eclair render SCENE ... -q` under valgrind's callgrind and prints the instructions
# executed in code that belongs to no object file: the kernels llvmpipe compiled at run time
# (the host, the driver and LLVM compiling them are left out). One thread executes at a time
# under valgrind, so the count is the same with any LP_NUM_THREADS; a render takes 50-100 times
# its usual time, so use small images (64 x 64 to 320 x 240). Needs valgrind (Debian: valgrind).
set -euo pipefail

eclair="$(dirname "$0")/../build/eclair"
if [ "${1:-}" = "--eclair" ]; then
    [ $# -ge 2 ] || { echo "kernel-instructions.sh: --eclair needs a path" >&2; exit 2; }
    eclair=$2
    shift 2
fi
if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
    echo "usage: kernel-instructions.sh [--eclair PATH] SCENE [eclair render options...]" >&2
    exit 2
fi
[ -x "$eclair" ] || { echo "kernel-instructions.sh: $eclair: not an executable (build first: scripts/setup.sh)" >&2; exit 2; }
for tool in valgrind callgrind_annotate; do
    command -v "$tool" >/dev/null || { echo "kernel-instructions.sh: $tool not found (apt-get install valgrind)" >&2; exit 2; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" \
        "$eclair" render "$@" -o "$work/image.pfm" -q >"$work/log" 2>&1; then
    echo "kernel-instructions.sh: the render failed:" >&2
    grep -v '^==' "$work/log" >&2 || true
    exit 1
fi
# callgrind_annotate names run-time code "???:0x... [???]" (no file, no object).
callgrind_annotate --threshold=100 "$work/callgrind.out" 2>/dev/null |
    awk '/\[\?\?\?\]$/ { gsub(",", "", $1); sum += $1; n++ }
         END { if (n == 0) { print "kernel-instructions.sh: no run-time code found" > "/dev/stderr"; exit 1 }
               printf "%.0f instructions in %d run-time functions\n", sum, n }'
