#!/usr/bin/env bash
# The whole test suite again under AddressSanitizer + UndefinedBehaviorSanitizer (clang-14, -O1,
# the `sanitize` preset, build-san/), then every libFuzzer target for a short time
# (FUZZ_SECONDS each, default 5; fuzz/run.sh). Prints how long each step took.
# Excluded under the sanitizers by default: the ten end-to-end numerical runs that take 30 s to
# 8 min each there (Eigen and Ceres at -O1 with ASan run 5-20x slower; Release runs them all),
# and the truth generator's tests, which are Python (docs/reliability.md has the times).
# SANITIZE_EXCLUDE='^$' runs everything; it takes a ctest regex.
set -euo pipefail
cd "$(dirname "$0")/.."
heavy='^(diagnose_|CliDiagnose\.(ADescent|TheSmoke)|CliLz\.FieldTest|Characterisation\.SmokeOf'
heavy+='|CalibrationFig6\.(Rerunning|FitsFromDistant)|CliMap\.(Fig2|IntelLog))'
exclude="${SANITIZE_EXCLUDE:-$heavy}"
jobs="${SANITIZE_JOBS:-2}"
t0=$(date +%s)
cmake --preset sanitize > build-san.log 2>&1 || { cat build-san.log; exit 1; }
cmake --build build-san -j"$jobs" >> build-san.log 2>&1 || { tail -50 build-san.log; exit 1; }
t1=$(date +%s)
echo "sanitize: build ok in $((t1 - t0)) s (log in build-san.log)"
ctest --preset sanitize -j"$jobs" -E "$exclude"
t2=$(date +%s)
echo "sanitize: tests passed under ASan + UBSan in $((t2 - t1)) s"
BUILD_DIR=build-san SECONDS_PER_TARGET="${FUZZ_SECONDS:-5}" fuzz/run.sh
t3=$(date +%s)
echo "sanitize: fuzzing done in $((t3 - t2)) s; sanitizer steps $((t3 - t0)) s in all"
