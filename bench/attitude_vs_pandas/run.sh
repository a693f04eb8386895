#!/bin/sh
# The speed target (docs/performance.md): the whole `geste attitude` (parse, Eq. 3, TRIAD per sample, 2 Hz
# order-5 zero-phase low-pass of the angles, CSV out) on a 20-minute 1 kHz NI text session,
# against the equivalent vectorized pandas / numpy / scipy script (attitude_pandas.py), both
# timed in this one run by hyperfine, their outputs compared to 0.01°.
#
#   bench/attitude_vs_pandas/run.sh [BUILD_DIR] [RUNS]   (default: build, 5 runs each)
#
# The session (97 MB) and the outputs go to a temporary folder, removed at the end. Needs
# ≈ 700 MB of RAM (pandas' frames). The figures in docs/performance.md come from here.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-"$here/../../build"}
runs=${2:-5}
geste="$build/geste"
python=/usr/bin/python3
if [ ! -x "$geste" ]; then
  echo "attitude_vs_pandas: $geste not found; build it (Release) with:" >&2
  echo "  cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C $build geste" >&2
  exit 2
fi
command -v hyperfine > /dev/null || { echo "attitude_vs_pandas: hyperfine is needed" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# Before the export below: GNU nproc honours OMP_NUM_THREADS.
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')," \
     "$(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
# One thread for numpy's BLAS (the script's steps are not BLAS work; extra threads only add
# noise). pandas and numpy run on one core; geste uses every core by default, and is timed a
# second time with --threads 1 for the one-core comparison.
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
echo "versions: $("$geste" --version), $("$python" -c 'import sys, pandas, numpy, scipy;
print("python %s, pandas %s, numpy %s, scipy %s" % (sys.version.split()[0], pandas.__version__,
      numpy.__version__, scipy.__version__))')"

# 20 minutes at 1 kHz of the hand tumble: every attitude, upside down included, so the
# unwrapping of roll and yaw across ±180° is exercised.
"$geste" simulate calibration --seed 7 --device-seed 2007 --rate 1000 --duration 1200 \
  -o "$tmp/session.txt" --truth-calibration "$tmp/calibration.json"
echo "session: $(wc -c < "$tmp/session.txt") bytes, $(($(wc -l < "$tmp/session.txt") - 7)) rows"

session="$tmp/session.txt"
calibration="$tmp/calibration.json"
hyperfine --warmup 1 --runs "$runs" --export-json "$tmp/times.json" \
  -n geste "$geste attitude $session --calibration $calibration --lowpass 2 --order 5 \
            -o $tmp/geste.csv" \
  -n geste-1-thread "$geste attitude $session --calibration $calibration --lowpass 2 \
                     --order 5 --threads 1 -o $tmp/geste1.csv" \
  -n pandas "$python $here/attitude_pandas.py $session $calibration $tmp/pandas.csv \
             --lowpass 2 --order 5"

"$python" "$here/compare.py" "$tmp/geste.csv" "$tmp/pandas.csv" 0.01
cmp -s "$tmp/geste.csv" "$tmp/geste1.csv" ||
  { echo "attitude_vs_pandas: --threads 1 wrote other bytes than the default" >&2; exit 1; }
echo "geste --threads 1: the same bytes as the default"
"$python" - "$tmp/times.json" <<'PY'
import json, sys
r = {x["command"]: x for x in json.load(open(sys.argv[1]))["results"]}
g, g1, p = r["geste"], r["geste-1-thread"], r["pandas"]
for name, x in (("geste", g), ("geste-1-thread", g1), ("pandas", p)):
    print(f"{name:14s}: wall mean {x['mean']:.3f} s, median {x['median']:.3f} s, "
          f"min {x['min']:.3f} s; cpu user {x['user']:.3f} s + system {x['system']:.3f} s")
cpu = lambda x: x["user"] + x["system"]
for name, x in (("geste", g), ("geste --threads 1", g1)):
    print(f"ratio pandas / {name}: {p['median'] / x['median']:.1f}x wall median, "
          f"{p['min'] / x['min']:.1f}x wall min, {cpu(p) / cpu(x):.1f}x cpu (user + system)")
PY
