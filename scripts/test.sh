#!/usr/bin/env bash
# Set up, build and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# Then the same suite under ASan + UBSan and a short run of each fuzz target
# (docs/reliability.md); SISTR_SKIP_SANITIZE=1 stops after the Release tests.
[ "${SISTR_SKIP_SANITIZE:-0}" = 1 ] || scripts/sanitize.sh
