#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/fuzz_*.cpp, clang) and runs each for a while with its
# seed corpus, stopping at the first crash, leak or UB report (exit status 1).
#   scripts/fuzz.sh [SECONDS [TARGET...]]    default: 300 s, every target
# Environment: GESTE_FUZZ_BUILD (build dir, default build-fuzz, the fuzz preset's),
#              GESTE_FUZZ_JOBS (parallel fuzzing processes per target, default 1).
# A target's seeds are the folders named on its "// fuzz-seeds:" line (repository-relative),
# else all of tests/data. New inputs and crash files go to tests/fuzz/corpus-run/ (gitignored).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-300}
[ $# -gt 0 ] && shift
build=${GESTE_FUZZ_BUILD:-build-fuzz}
jobs=${GESTE_FUZZ_JOBS:-1}

if [ ! -f "$build/build.ninja" ]; then
  if [ "$build" = build-fuzz ]; then
    cmake --preset fuzz
  else
    cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DGESTE_BUILD_FUZZ=ON \
          -DGESTE_BUILD_APP=OFF -DGESTE_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  fi
fi

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for source in tests/fuzz/fuzz_*.cpp; do targets+=("$(basename "$source" .cpp)"); done
fi
ninja -C "$build" -j2 "${targets[@]}"

root=$(pwd)
case "$build" in /*) ;; *) build=$root/$build ;; esac
parallel=()
[ "$jobs" -gt 1 ] && parallel=(-jobs="$jobs" -workers="$jobs")

status=0
for target in "${targets[@]}"; do
  seeds=()
  for dir in $(sed -n 's|^// fuzz-seeds:||p' "tests/fuzz/$target.cpp" | head -1); do
    seeds+=("$root/$dir")
  done
  [ ${#seeds[@]} -gt 0 ] || seeds=("$root/tests/data")
  run=$root/tests/fuzz/corpus-run
  corpus=$run/$target
  artifacts=$run/$target-crashes/
  mkdir -p "$corpus" "$artifacts"
  echo "fuzz: $target for ${seconds}s, seeds: ${seeds[*]#$root/}"
  # From the gitignored run folder: libFuzzer's -jobs mode writes fuzz-N.log files there.
  if ! (cd "$run" && "$build/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 \
          -max_len=65536 -timeout=10 -print_final_stats=1 "${parallel[@]}" \
          -artifact_prefix="$artifacts" "$corpus" "${seeds[@]}"); then
    echo "fuzz: $target FAILED; the input is in ${artifacts#$root/}" >&2
    status=1
  fi
done
exit $status
