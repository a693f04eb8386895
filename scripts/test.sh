#!/usr/bin/env bash
# Runs the whole test suite: builds the Release tree if needed, then every ctest test
# (GoogleTest suites and the Qt Test suites, offscreen).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/build.ninja ] || cmake --preset release
cmake --build --preset release
export QT_QPA_PLATFORM=offscreen
ctest --preset release "$@"
