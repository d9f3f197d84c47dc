#!/usr/bin/env bash
# sanitize.sh — the test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in stages:
#   suite   the whole suite again, built with GCC's sanitizers into build-sanitize/ (lavapipe
#           included; about 8 minutes to build and 7 to run on 2 cores);
#   fuzz    a bounded run of each libFuzzer target (tests/fuzz), built with Clang into build-fuzz/;
#   subset  the sanitized subset (tests/sanitized: readers, validation, BVH, triangulation, the
#           CPU reference, the limits and their lavapipe renders), built in the same build-fuzz/
#           against the same sanitized libraries, so it costs only its own test files and the
#           Vulkan backend.
# Any sanitizer report fails the test that caused it. FUZZ_SECONDS (default 30) sets the length of
# each fuzz run; SANITIZE_TESTS and SANITIZE_EXCLUDE (ctest -R and -E regular expressions,
# default: every test) pick the suite's tests. Each stage prints its time. ccache is used when it
# is installed.
# Usage: scripts/sanitize.sh [suite] [fuzz] [subset]   (default: suite and fuzz, in that order)
set -euo pipefail
cd "$(dirname "$0")/.."

# Leaks are checked; only the Vulkan stack's own allocations that live until exit are
# suppressed (scripts/lsan.supp). UBSan reports abort, with the stack.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export ECLAIR_REQUIRE_VULKAN=1 LP_NUM_THREADS=2

launcher=()
if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
stage() {  # stage NAME COMMAND...: runs it and prints how long it took
    local name=$1 start=$SECONDS
    shift
    "$@"
    echo "sanitize.sh: ${name}: $((SECONDS - start)) s"
}

stages=" ${*:-suite fuzz} "
if [[ $stages == *" suite "* ]]; then
stage "ASan/UBSan build" eval 'cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DECLAIR_SANITIZE=ON "${launcher[@]}" &&
    cmake --build build-sanitize'
stage "ASan/UBSan suite" ctest --test-dir build-sanitize --output-on-failure -j2 -R "${SANITIZE_TESTS:-.}" \
    -E "${SANITIZE_EXCLUDE:-^$}"
fi

if [[ $stages == *" fuzz "* || $stages == *" subset "* ]]; then
stage "Clang ASan/UBSan build (fuzz targets, sanitized subset)" eval 'cmake -S . -B build-fuzz -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DECLAIR_FUZZ=ON \
      -DECLAIR_FUZZ_SECONDS="${FUZZ_SECONDS:-30}" "${launcher[@]}" && cmake --build build-fuzz'
fi
if [[ $stages == *" fuzz "* ]]; then
stage "fuzz runs" ctest --test-dir build-fuzz --output-on-failure -j2 -L fuzz
fi
if [[ $stages == *" subset "* ]]; then
stage "sanitized subset" ctest --test-dir build-fuzz --output-on-failure -j2 -L sanitized
fi
