#!/usr/bin/env bash
# Runs every libFuzzer target of BUILD_DIR (default build-fuzz) in turn, for SECONDS each
# (default 15) or, with RUNS set, for that many executions each. Seeds come from
# fuzz/corpus/<target>/ (read only); new inputs go to BUILD_DIR/fuzz-corpus/<target>/, findings
# to BUILD_DIR/fuzz-findings/. Prints one line per target: executions, seconds, corpus size.
# JOBS (default 1) targets run at once, their lines printed in the list's order when all are done.
# Exit status 1 when any target finds a crash, leak, timeout or sanitizer report.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build-fuzz}"
seconds="${SECONDS_PER_TARGET:-15}"
targets=(fuzz_lms_telegram fuzz_lms_stream fuzz_modbus_server fuzz_experiment_yaml
         fuzz_recording_json fuzz_recording_csv fuzz_scene fuzz_carmen)
[ $# -gt 0 ] && targets=("$@")
limit=(-max_total_time="$seconds")
[ -n "${RUNS:-}" ] && limit=(-runs="$RUNS")
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
jobs="${JOBS:-1}"
# One target; its line goes to BUILD_DIR/fuzz-findings/TARGET.line, its status is the exit status.
run_target() {
    local t=$1
    local work="$build/fuzz-corpus/$t" findings="$build/fuzz-findings/$t"
    mkdir -p "$work" "$findings"
    local log="$build/fuzz-findings/$t.log" line="$build/fuzz-findings/$t.line" status=ok
    local start end runs
    start=$(date +%s)
    "$build/fuzz/$t" "${limit[@]}" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$findings/" "$work" "fuzz/corpus/$t" >"$log" 2>&1 || status=FAILED
    end=$(date +%s)
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    printf '%-22s %-6s %12s executions %6ss corpus %s\n' "$t" "$status" "$runs" "$((end - start))" \
        "$(ls "$work" | wc -l)" > "$line"
    [ "$status" = ok ] || grep -E "ERROR|SUMMARY|Test unit written|#[0-9]+ 0x.* in sistr::" "$log" | head -20 >> "$line"
    [ "$status" = ok ]
}
failed=0
running=0
for t in "${targets[@]}"; do
    if [ "$running" -ge "$jobs" ]; then
        wait -n || failed=1
        running=$((running - 1))
    fi
    run_target "$t" &
    running=$((running + 1))
done
for _ in $(seq "$running"); do wait -n || failed=1; done
for t in "${targets[@]}"; do cat "$build/fuzz-findings/$t.line"; done
exit $failed
