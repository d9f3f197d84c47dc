#!/usr/bin/env bash
# sanitize.sh — the whole test suite again, built with AddressSanitizer and
# UndefinedBehaviorSanitizer into build-sanitize/ (lavapipe included), then a bounded run of each
# libFuzzer target (tests/fuzz), built with Clang into build-fuzz/. Any sanitizer report fails the
# test that caused it. FUZZ_SECONDS (default 30) sets the length of each fuzz run;
# SANITIZE_TESTS and SANITIZE_EXCLUDE (ctest -R and -E regular expressions, default: every test)
# pick the ASan/UBSan tests. Each stage prints its time. ccache is used when it is installed.
# Usage: scripts/sanitize.sh [suite] [fuzz]   (default: both, the suite first)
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

if [[ $stages == *" fuzz "* ]]; then
stage "fuzz build" eval 'cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DECLAIR_FUZZ=ON -DECLAIR_FUZZ_SECONDS="${FUZZ_SECONDS:-30}" "${launcher[@]}" && cmake --build build-fuzz'
stage "fuzz runs" ctest --test-dir build-fuzz --output-on-failure -j2 -L fuzz
fi
