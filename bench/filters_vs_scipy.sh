#!/bin/sh
# Zero-phase order-5 Butterworth (2 Hz low-pass at 1 kHz) on 6 channels x 3.6 M samples:
# Geste's filtfiltChannels against scipy.signal.sosfiltfilt, on the same data, in the same run.
# Prints both times, the ratio, and how far Geste's output is from scipy's.
#
#   bench/filters_vs_scipy.sh [BUILD_DIR]     (default: build; a Release build with
#                                              -DGESTE_BUILD_BENCH=ON, target bench_filters)
#
# Needs ~1.5 GB of RAM (scipy's temporaries). Both sides run single-threaded (sosfilt does not
# use BLAS; OPENBLAS_NUM_THREADS=1 anyway). The figures in docs/performance.md come from here.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-"$here/../build"}
bench="$build/bench/bench_filters"
python=/usr/bin/python3
if [ ! -x "$bench" ]; then
  echo "filters_vs_scipy: $bench not found; build it with:" >&2
  echo "  cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGESTE_BUILD_BENCH=ON" >&2
  echo "  ninja -C $build bench_filters" >&2
  exit 2
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "environment: OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}" \
     "OPENBLAS_L2_SIZE=${OPENBLAS_L2_SIZE:-unset} GESTE_DSP_ISA=${GESTE_DSP_ISA:-unset}"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1

"$python" "$here/scipy_filtfilt.py" "$tmp" --repetitions 5 > "$tmp/scipy.json"
"$bench" --data="$tmp/x.f64" --reference="$tmp/y_scipy.f64" \
  --benchmark_filter='BM_FiltfiltSixChannels/' --benchmark_repetitions=5 \
  --benchmark_format=json --benchmark_out="$tmp/geste.json" > "$tmp/geste.out" 2>&1
grep 'max |geste' "$tmp/geste.out" || true

"$python" - "$tmp/scipy.json" "$tmp/geste.json" <<'EOF'
import json, sys
scipy_run = json.load(open(sys.argv[1]))
geste_run = json.load(open(sys.argv[2]))
runs = [b for b in geste_run["benchmarks"] if b.get("run_type") == "iteration"]
real = [b["real_time"] for b in runs]  # ms (the benchmark's unit)
cpu = [b["cpu_time"] for b in runs]
g_min, g_med = min(real), sorted(real)[len(real) // 2]
s_min, s_med = scipy_run["min_ms"], scipy_run["median_ms"]
s_cpu, g_cpu = scipy_run["cpu_min_ms"], min(cpu)
print(f"scipy {scipy_run['scipy']} sosfiltfilt: wall min {s_min:.1f} ms, median {s_med:.1f} ms; "
      f"cpu min {s_cpu:.1f} ms ({len(scipy_run['times_ms'])} runs)")
print(f"geste filtfiltChannels:   wall min {g_min:.1f} ms, median {g_med:.1f} ms; "
      f"cpu min {g_cpu:.1f} ms ({len(real)} repetitions)")
print(f"ratio scipy / geste: {s_min / g_min:.1f}x (wall min), {s_med / g_med:.1f}x "
      f"(wall median), {s_cpu / g_cpu:.1f}x (cpu min)")
EOF
