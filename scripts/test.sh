#!/usr/bin/env bash
# Set up, build and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/check-format.sh
scripts/build.sh
if [ "${SISTR_SKIP_SANITIZE:-0}" = 1 ]; then
    ctest --test-dir build --output-on-failure -j"$(nproc)"
    exit 0
fi
# The 33-case diagnose catalogue runs once, under the sanitizers (its second pass): its diagnoses
# come out the same there, to the last digit or next to it (docs/reliability.md), and running it
# twice would take the CI budget's last two minutes. The 34-case held-out set
# (diagnose_held_out_set) runs here, in the Release pass, and not under the sanitizers.
ctest --test-dir build --output-on-failure -j"$(nproc)" -E '^diagnose_concealed_effect_catalogue$'
# Then the same suite under ASan + UBSan and a short run of each fuzz target
# (docs/reliability.md); SISTR_SKIP_SANITIZE=1 stops after the Release tests, the catalogue with them.
scripts/sanitize.sh
