#!/usr/bin/env bash
# Fails, listing them, when clang-format (.clang-format at the top) would change any C++ file
# of the tree; `scripts/check-format.sh --fix` rewrites them instead. CI runs it first
# (scripts/test.sh), before anything is built.
set -euo pipefail
cd "$(dirname "$0")/.."
format=clang-format-14
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [ "${1:-}" = --fix ]; then
    "$format" -i "${files[@]}"
    exit 0
fi
# One process for all files; each file it would change gets "FILE:LINE:COL: error: code should be
# clang-formatted" lines on stderr.
report=$("$format" --dry-run -Werror "${files[@]}" 2>&1 > /dev/null) || true
mapfile -t changed < <(printf '%s\n' "$report" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ ${#changed[@]} -gt 0 ]; then
    echo "format: clang-format would change ${#changed[@]} file(s); scripts/check-format.sh --fix rewrites them:"
    printf '  %s\n' "${changed[@]}"
    exit 1
fi
if [ -n "$report" ]; then
    printf '%s\n' "$report"
    exit 1
fi
echo "format: all ${#files[@]} C++ files as clang-format writes them"
