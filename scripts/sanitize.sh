#!/usr/bin/env bash
# The test suite again under AddressSanitizer + UndefinedBehaviorSanitizer (clang-14, -O1, the
# `sanitize` preset, build-san/), then every libFuzzer target for a short time (FUZZ_SECONDS
# each, default 5; fuzz/run.sh). Prints how long each step took.
# Two passes: the tests with ASan's stack-use-after-return check on (the preset's options), then
# the end-to-end numerical runs (the downwash descent's diagnosis and the truth generator's
# catalogue, 43 diagnoses, among them) and the four public logs' mapping with it off (ASan's
# default), which it makes twice as slow (15 s to 3 min each without it). Every test runs but
# the wandering-encoder flights' mapping tests (four flights of 6600-8400 scans for the accuracy
# goals, one mapped twice for the blindness to cmd_* and the scene; 15-40 s each in Release, the
# blindness test 200 s here: numerical goals and an identity the Release run checks, on code the
# first pass runs here too, in CliLzWander's mapping of a wandering flight, surface patches and
# all), the truth generator's three Python-only ones too (they run no code a sanitizer
# instruments, 45 s of a core), and the diagnose held-out set with its recordings' check (34
# diagnoses, about 80 s of two cores in Release; the Release pass runs them, as it does not run
# the catalogue). UBSan does not instrument Eigen's and Ceres' headers (scripts/ubsan-ignore.txt
# says why). docs/reliability.md has the times.
# SANITIZE_EXCLUDE (a ctest regex) leaves tests out, e.g. for a quicker run by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
heavy='^(CliDiagnose\.TheSmoke|CliLz\.FieldTest|Characterisation\.SmokeOf'
heavy+='|CalibrationFig6\.(Rerunning|FitsFromDistant)|CliMap\.(Fig2|APlanarLog)|Logs/CliMapPublicLog\.'
heavy+='|CliDiagnose\.ADescentThroughSmoke|diagnose_concealed_effect_catalogue)'
release_only='^((Tuning|HeldOut)/CliMapWander\.|CliMapWander\.PosesAreBitIdentical|diagnose_held_out_)'
exclude="${SANITIZE_EXCLUDE:-^\$}|$release_only"
jobs="${SANITIZE_JOBS:-2}"
t0=$(date +%s)
cmake --preset sanitize > build-san.log 2>&1 || { cat build-san.log; exit 1; }
cmake --build build-san -j"$jobs" >> build-san.log 2>&1 || { tail -50 build-san.log; exit 1; }
t1=$(date +%s)
echo "sanitize: build ok in $((t1 - t0)) s (log in build-san.log)"
ctest --preset sanitize -j"$jobs" -E "$exclude|$heavy"
t2=$(date +%s)
echo "sanitize: tests passed under ASan + UBSan in $((t2 - t1)) s"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=0" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0" \
    ctest --test-dir build-san --output-on-failure -j"$jobs" --timeout 900 -R "$heavy" -E "$exclude"
t2b=$(date +%s)
echo "sanitize: the end-to-end numerical runs passed under ASan + UBSan in $((t2b - t2)) s"
# The fuzz targets two at a time (one core each).
fuzz_status=0
BUILD_DIR=build-san JOBS=2 SECONDS_PER_TARGET="${FUZZ_SECONDS:-5}" fuzz/run.sh || fuzz_status=$?
t3=$(date +%s)
[ "$fuzz_status" = 0 ] || exit "$fuzz_status"
echo "sanitize: fuzzing done in $((t3 - t2b)) s; sanitizer steps $((t3 - t0)) s in all"
