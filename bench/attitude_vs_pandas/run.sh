#!/bin/sh
# The issue's speed target: the whole `geste attitude` (parse, Eq. 3, TRIAD per sample, 2 Hz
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
# One thread for numpy's BLAS: geste is single-threaded too, and the machine is shared.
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
  -n pandas "$python $here/attitude_pandas.py $session $calibration $tmp/pandas.csv \
             --lowpass 2 --order 5"

"$python" "$here/compare.py" "$tmp/geste.csv" "$tmp/pandas.csv" 0.01
"$python" - "$tmp/times.json" <<'PY'
import json, sys
r = {x["command"]: x for x in json.load(open(sys.argv[1]))["results"]}
g, p = r["geste"], r["pandas"]
for name, x in (("geste", g), ("pandas", p)):
    print(f"{name:6s}: wall mean {x['mean']:.3f} s, median {x['median']:.3f} s, "
          f"min {x['min']:.3f} s; cpu user {x['user']:.3f} s + system {x['system']:.3f} s")
cpu = lambda x: x["user"] + x["system"]
print(f"ratio pandas / geste: {p['median'] / g['median']:.1f}x wall median, "
      f"{p['min'] / g['min']:.1f}x wall min, {cpu(p) / cpu(g):.1f}x cpu (user + system)")
PY
