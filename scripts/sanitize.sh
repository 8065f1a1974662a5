#!/usr/bin/env bash
# The whole test suite again under AddressSanitizer + UndefinedBehaviorSanitizer (clang-14, -O1,
# the `sanitize` preset, build-san/), then every libFuzzer target for a short time
# (FUZZ_SECONDS each, default 15; fuzz/run.sh). Prints how long each step took.
# Excluded under the sanitizers: SANITIZE_EXCLUDE (a ctest regex, docs/reliability.md says why).
set -euo pipefail
cd "$(dirname "$0")/.."
exclude="${SANITIZE_EXCLUDE:-^$}"
jobs="${SANITIZE_JOBS:-2}"
t0=$(date +%s)
cmake --preset sanitize > build-san.log 2>&1 || { cat build-san.log; exit 1; }
cmake --build build-san -j"$jobs" >> build-san.log 2>&1 || { tail -50 build-san.log; exit 1; }
t1=$(date +%s)
echo "sanitize: build ok in $((t1 - t0)) s (log in build-san.log)"
ctest --preset sanitize -j"$jobs" -E "$exclude"
t2=$(date +%s)
echo "sanitize: tests passed under ASan + UBSan in $((t2 - t1)) s"
BUILD_DIR=build-san SECONDS_PER_TARGET="${FUZZ_SECONDS:-15}" fuzz/run.sh
t3=$(date +%s)
echo "sanitize: fuzzing done in $((t3 - t2)) s; sanitizer steps $((t3 - t0)) s in all"
