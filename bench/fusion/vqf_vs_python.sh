#!/bin/bash
# The VQF filter in C++ (bench_fusion, BM_VqfUpdate/9) against its Python reference
# (bench/fusion/vqf_reference.py, one numpy loop) on the same BROAD trial; prints both rates and
# the ratio. Run from the repository root after building with -DGESTE_BUILD_BENCH=ON:
#   nice -n 10 cmake --build build --target bench_fusion && bench/fusion/vqf_vs_python.sh
# SAMPLES: how many samples the Python loop runs (it takes ~1 ms each); default 5000.
set -euo pipefail
trial=tests/data/broad/09_undisturbed_fast_rotation_with_breaks_B.hdf5
samples=${SAMPLES:-5000}
py=$(/usr/bin/python3 bench/fusion/vqf_reference.py "$trial" --samples "$samples" 2>&1 | \
     sed -n 's/.*: \([0-9]*\) samples\/s/\1/p')
cpp=$(./build/bench/bench_fusion --benchmark_filter='BM_VqfUpdate/9' \
        --benchmark_min_time=1 --benchmark_format=json 2>/dev/null | \
      /usr/bin/python3 -c 'import json,sys; print(int(json.load(sys.stdin)["benchmarks"][0]["items_per_second"]))')
echo "python reference: $py samples/s ($samples samples)"
echo "geste (C++):      $cpp samples/s"
/usr/bin/python3 -c "print(f'ratio: {$cpp / $py:.0f}x')"
