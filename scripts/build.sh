#!/usr/bin/env bash
# Configures and builds sistr in ./build (Release unless BUILD_TYPE says otherwise).
# A unity build (16 sources per compilation): a third of the CPU time of one file at a time,
# since most of it goes to parsing Eigen, Ceres and GoogleTest again for every file. The
# `release` preset builds one file at a time, for quick incremental builds while developing.
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
cmake -S . -B build -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 \
    > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "build: ok in $(($(date +%s) - t0)) s (log in build.log)"
